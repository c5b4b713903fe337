"""Exact inference on a ground BLN with pgmpy's VariableElimination, one query atom at a time.

For each query atom only its *relevant* network counts (ancestors of the query and the evidence);
that network, reduced by the evidence, falls into connected components and only the query's component
is eliminated. Components are cached (factors, pgmpy model, min-fill order), so the twelve seating atoms
of the meals query share one elimination set-up. MAP (for ``:argmax``) is max-product elimination with
traceback over the component. A partition function of zero means the evidence is impossible: that is
reported as :class:`UnsatisfiableEvidenceError`, never as NaN.
"""
from __future__ import annotations

import math
import warnings
from functools import lru_cache

import numpy as np

from app.probcog.errors import InferenceError, UnsatisfiableEvidenceError
from app.probcog.ground import Component, GroundNetwork, components, relevant

MAX_WIDTH_BITS = 22  # largest intermediate factor exact inference accepts: 2**22 entries


def reduced_factor(net: GroundNetwork, i: int, keep: set[int]):
    """Node ``i``'s CPT as (scope, table) with evidence fixed; scope = unobserved node ids."""
    node = net.nodes[i]
    scope = list(node.parents) + [i]
    idx = tuple(net.evidence[j] if j in net.evidence else slice(None) for j in scope)
    return [j for j in scope if j not in net.evidence], node.cpt[idx]


def elimination_order(scopes: list[list[int]], variables: list[int], cards: dict[int, int]):
    """Greedy min-degree order (ties broken by min-fill) and its width in bits (log2 of the largest factor it creates)."""
    adj = {v: set() for v in variables}
    for s in scopes:
        for a in s:
            adj[a].update(x for x in s if x != a)
    order, width = [], 0.0
    remaining = set(variables)
    while remaining:
        degree = min(len(adj[x]) for x in remaining)
        candidates = [x for x in remaining if len(adj[x]) == degree]
        v = min(candidates, key=lambda x: (_fill(adj, x), x)) if len(candidates) < 64 else min(candidates)
        nb = adj[v]
        width = max(width, sum(math.log2(cards[x]) for x in nb | {v}))
        for a in nb:
            adj[a].update(b for b in nb if b != a)
            adj[a].discard(v)
        remaining.discard(v)
        del adj[v]
        order.append(v)
    return order, width


def _fill(adj: dict[int, set[int]], v: int) -> int:
    nb = list(adj[v])
    return sum(1 for k, a in enumerate(nb) for b in nb[k + 1:] if b not in adj[a])


def _absorb_unary(factors: list[tuple[list[int], np.ndarray]]):
    """Multiply each one-variable factor (a prior reduced by the evidence) into a larger factor over
    the same variable: the product is unchanged and elimination has half the factors to handle."""
    out = [(list(s), t) for s, t in factors if len(s) != 1]
    home = {}
    for k, (scope, _) in enumerate(out):
        for v in scope:
            home.setdefault(v, k)
    for scope, table in factors:
        if len(scope) != 1:
            continue
        k = home.get(scope[0])
        if k is None:
            out.append((list(scope), table))
            home[scope[0]] = len(out) - 1
            continue
        target_scope, target = out[k]
        shape = [len(table) if v == scope[0] else 1 for v in target_scope]
        out[k] = (target_scope, target * table.reshape(shape))
    return out


@lru_cache(maxsize=1)
def _pgmpy():
    """pgmpy's classes, imported lazily (about 2 s) and without its deprecation chatter."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FutureWarning)
        from pgmpy.factors.discrete import DiscreteFactor
        from pgmpy.inference import VariableElimination
        from pgmpy.models import DiscreteMarkovNetwork
    return DiscreteFactor, VariableElimination, DiscreteMarkovNetwork


class _Prepared:
    def __init__(self, net: GroundNetwork, comp: Component):
        DiscreteFactor, VariableElimination, DiscreteMarkovNetwork = _pgmpy()
        self.variables = comp.variables
        cards = {v: len(net.nodes[v].values) for v in comp.variables}
        keep = set(comp.variables)
        reduced = _absorb_unary([reduced_factor(net, f, keep) for f in comp.factors])
        scopes = [scope for scope, _ in reduced]
        self.factors = [DiscreteFactor([str(v) for v in scope], list(table.shape),
                                       np.ascontiguousarray(table).ravel()) for scope, table in reduced]
        self.order, self.width = elimination_order(scopes, comp.variables, cards)
        self.ve = None
        if self.width <= MAX_WIDTH_BITS:
            mn = DiscreteMarkovNetwork()
            mn.add_nodes_from(str(v) for v in comp.variables)
            mn.add_edges_from({(str(min(a, b)), str(max(a, b))) for s in scopes
                               for k, a in enumerate(s) for b in s[k + 1:]})
            mn.add_factors(*self.factors)
            self.ve = VariableElimination(mn)

    def marginal(self, v: int) -> np.ndarray:
        if self.ve is None:
            raise InferenceError(f"exact inference needs a factor of 2^{self.width:.0f} entries "
                                 f"(limit 2^{MAX_WIDTH_BITS}): use sampling")
        if len(self.variables) == 1:
            from pgmpy.factors import factor_product
            phi = factor_product(*self.factors) if len(self.factors) > 1 else self.factors[0]
            values = np.asarray(phi.values, dtype=float)
        else:
            order = [str(x) for x in self.order if x != v]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                phi = self.ve.query([str(v)], elimination_order=order, joint=True, show_progress=False)
            values = np.asarray(phi.values, dtype=float)
        total = values.sum()
        if not np.isfinite(total) or total <= 0:
            raise UnsatisfiableEvidenceError("the evidence has probability zero under the model and "
                                             "its hard constraints")
        return values / total

    def mpe(self) -> dict[int, int]:
        """Most probable joint assignment of the component's variables (max-product + traceback)."""
        from pgmpy.factors import factor_product
        if self.width > MAX_WIDTH_BITS:
            raise InferenceError(f"MAP needs a factor of 2^{self.width:.0f} entries: too wide")
        working = list(self.factors)
        trace = []
        for v in self.order:
            name = str(v)
            involved = [f for f in working if name in f.variables]
            working = [f for f in working if name not in f.variables]
            phi = factor_product(*involved) if len(involved) > 1 else involved[0]
            trace.append((name, phi))
            if len(phi.variables) > 1:
                working.append(phi.maximize([name], inplace=False))
            elif float(np.max(phi.values)) <= 0:
                raise UnsatisfiableEvidenceError("the evidence has probability zero under the model")
        assignment: dict[str, int] = {}
        for name, phi in reversed(trace):
            others = [(x, assignment[x]) for x in phi.variables if x != name]
            red = phi.reduce(others, inplace=False) if others else phi
            if float(np.max(red.values)) <= 0:
                raise UnsatisfiableEvidenceError("the evidence has probability zero under the model")
            assignment[name] = int(np.argmax(red.values))
        return {int(k): v for k, v in assignment.items()}


class ExactEngine:
    """Exact marginals and MAP on one ground network; caches the prepared components."""

    def __init__(self, net: GroundNetwork):
        self.net = net
        self._cache: dict[frozenset, _Prepared] = {}
        self._by_query: dict[tuple, _Prepared] = {}
        self._checked = False

    def component_of(self, ids) -> Component:
        keep = relevant(self.net, ids)
        target = set(ids)
        for comp in components(self.net, keep):
            if target & set(comp.variables):
                if not target <= set(comp.variables):
                    raise InferenceError("the atoms do not share one component")
                return comp
        raise InferenceError("query atom is observed")

    def prepared(self, ids) -> _Prepared:
        ids_key = tuple(sorted(ids))
        hit = self._by_query.get(ids_key)
        if hit is not None:
            return hit
        comp = self.component_of(ids)
        key = frozenset(comp.variables)
        if key not in self._cache:
            self._cache[key] = _Prepared(self.net, comp)
        self._by_query[ids_key] = self._cache[key]
        return self._cache[key]

    def width(self, ids) -> float:
        return self.prepared(ids).width

    def check_evidence(self) -> None:
        """Every component the evidence touches must have a positive partition function."""
        if self._checked:
            return
        for comp in components(self.net, relevant(self.net, [])):
            prep = self._cache.setdefault(frozenset(comp.variables), _Prepared(self.net, comp))
            if prep.width <= MAX_WIDTH_BITS:
                prep.marginal(comp.variables[0])
        self._checked = True

    def marginal(self, i: int) -> np.ndarray:
        if i in self.net.evidence:
            out = np.zeros(len(self.net.nodes[i].values))
            out[self.net.evidence[i]] = 1.0
            return out
        return self.prepared([i]).marginal(i)

    def mpe(self, ids) -> dict[int, int]:
        """MAP values of ``ids`` (their component's most probable explanation)."""
        out = {i: self.net.evidence[i] for i in ids if i in self.net.evidence}
        rest = [i for i in ids if i not in self.net.evidence]
        by_comp: dict[frozenset, list[int]] = {}
        for i in rest:
            by_comp.setdefault(frozenset(self.component_of([i]).variables), []).append(i)
        for group in by_comp.values():
            assignment = self.prepared(group).mpe()
            out.update({i: assignment[i] for i in group})
        return out
