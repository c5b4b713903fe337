"""Importance sampling on a ground BLN, vectorized over samples with numpy.

Components without hard constraints use likelihood weighting. Components with constraint nodes use a
SampleSearch-style sampler (Gogate & Dechter): each atom that occurs in a constraint is drawn from its
CPT restricted to the values that still extend to a full assignment satisfying every ground constraint
(a memoized backtracking search decides this), so no sample is ever rejected; the importance weight
carries the probability mass of the values kept (the *backtrack-free* proposal is computed exactly,
which keeps the estimator unbiased). Plain likelihood weighting on the same network (``respect=False``)
is available to show why this matters: its weights collapse to zero from about five persons on.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.probcog.errors import UnsatisfiableEvidenceError
from app.probcog.ground import Component, GroundNetwork


@dataclass(frozen=True)
class SampleResult:
    marginals: dict[int, np.ndarray]
    ess: float
    samples: int
    algorithm: str
    best: dict[int, int]  # the highest-weight sample (an approximate MAP)


class _Oracle:
    """Decides, for a prefix of values of the constrained atoms, whether a solution extends it."""

    def __init__(self, net: GroundNetwork, atoms: list[int], cons: list[int]):
        pos = {a: k for k, a in enumerate(atoms)}
        self.n = len(atoms)
        self.domains = []
        for a in atoms:  # static pruning: values of probability 0 given fully observed parents
            node = net.nodes[a]
            if all(p in net.evidence for p in node.parents):
                row = node.cpt[tuple(net.evidence[p] for p in node.parents)]
                self.domains.append([v for v in range(len(node.values)) if row[v] > 0])
            else:
                self.domains.append(list(range(len(node.values))))
        self.by_var: list[list[tuple[list[int], np.ndarray]]] = [[] for _ in atoms]
        for c in cons:
            node = net.nodes[c]
            scope = [pos[p] for p in node.parents]
            table = node.cpt[..., 0] > 0.5
            entry = (scope, table)
            for s in set(scope):
                self.by_var[s].append(entry)
        self.memo: dict[tuple, bool] = {}

    def _locally_ok(self, prefix: tuple) -> bool:
        k = len(prefix) - 1
        for scope, table in self.by_var[k]:
            idx = tuple(prefix[s] if s < len(prefix) else slice(None) for s in scope)
            if not table[idx].any():
                return False
        return True

    def solvable(self, prefix: tuple) -> bool:
        hit = self.memo.get(prefix)
        if hit is not None:
            return hit
        ok = (not prefix or self._locally_ok(prefix))
        if ok and len(prefix) < self.n:
            ok = any(self.solvable(prefix + (v,)) for v in self.domains[len(prefix)])
        self.memo[prefix] = ok
        return ok


def _draw(probs: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    if probs.shape[1] == 2:
        return (rng.random(len(probs)) * (probs[:, 0] + probs[:, 1]) >= probs[:, 0]).astype(np.int64)
    cum = np.cumsum(probs, axis=1)
    u = rng.random(len(probs)) * cum[:, -1]
    return np.minimum((cum <= u[:, None]).sum(axis=1), probs.shape[1] - 1)


def sample_component(net: GroundNetwork, comp: Component, targets: list[int], samples: int,
                     rng: np.random.Generator, respect: bool = True) -> SampleResult:
    values: dict[int, np.ndarray] = {}
    weights = np.ones(samples)
    cons = [f for f in comp.factors if net.nodes[f].kind == "constraint"]
    constrained = [v for v in comp.variables if any(v in net.nodes[c].parents for c in cons)]
    use_search = respect and bool(cons)
    oracle = _Oracle(net, constrained, cons) if use_search else None
    if oracle is not None and not oracle.solvable(()):
        raise UnsatisfiableEvidenceError("no assignment satisfies the hard constraints given the evidence")
    cpos = {a: k for k, a in enumerate(constrained)}
    prefix = np.zeros((samples, len(constrained)), dtype=np.int64)
    code = np.zeros(samples, dtype=np.int64)  # the prefix as one mixed-radix number (while it fits)
    radix = 1

    def column(j: int) -> np.ndarray:
        return values[j] if j in values else np.full(samples, net.evidence[j])

    for v in comp.variables:
        node = net.nodes[v]
        card = len(node.values)
        flat = node.cpt.reshape(-1, card)
        if node.parents:
            row = np.ravel_multi_index([column(p) for p in node.parents], node.cpt.shape[:-1])
            probs = flat[row]
        else:
            probs = np.broadcast_to(flat[0], (samples, card))
        if use_search and v in cpos:
            k = cpos[v]
            if radix < 2 ** 62:
                _, first, inverse = np.unique(code, return_index=True, return_inverse=True)
                keys = prefix[first, :k]
            else:
                keys, inverse = np.unique(prefix[:, :k], axis=0, return_inverse=True)
            masks = np.array([[oracle.solvable(tuple(int(x) for x in key) + (val,)) for val in range(card)]
                              for key in keys], dtype=float)
            probs = probs * masks[inverse.ravel()]
            mass = probs.sum(axis=1)
            weights *= mass
            probs = np.where(mass[:, None] > 0, probs, 1.0)
        drawn = probs.argmax(axis=1) if node.kind == "aggregate" else _draw(probs, rng)
        values[v] = drawn.astype(np.int16)  # value indices; keeps many samples of many atoms small
        if v in cpos:
            prefix[:, cpos[v]] = drawn
            if radix < 2 ** 62:
                code = code * card + drawn
                radix *= card
    for f in comp.factors:
        if f in values or (use_search and net.nodes[f].kind == "constraint"):
            continue
        node = net.nodes[f]
        idx = tuple(column(p) for p in node.parents) + (np.full(samples, net.evidence[f]),)
        weights *= node.cpt[idx]
    total = weights.sum()
    if total <= 0:
        raise UnsatisfiableEvidenceError(
            "every sample has weight zero: the evidence is impossible under the model"
            + ("" if use_search else " (or too unlikely for likelihood weighting with hard constraints)"))
    marginals = {}
    for t in targets:
        card = len(net.nodes[t].values)
        marginals[t] = np.bincount(values[t], weights=weights, minlength=card) / total
    best_k = int(np.argmax(weights))
    best = {v: int(values[v][best_k]) for v in comp.variables}
    ess = float(total ** 2 / np.square(weights).sum())
    algorithm = "SampleSearch" if use_search else "likelihood weighting"
    return SampleResult(marginals, ess, samples, algorithm, best)
