"""Exact inference on a ground BLN with pgmpy's VariableElimination.

For each query atom only its *relevant* network counts (ancestors of the query and the evidence);
that network, reduced by the evidence, falls into connected components and only the query's component
is eliminated, by pgmpy's default (greedy tensor-contraction) elimination. Components are cached
(factors, pgmpy Markov network), and the atoms that share a component are answered by one pgmpy query
(``joint=False``): the twelve seating atoms of the meals query cost one contraction, not twelve.
Utensil atoms keep one component each: merging them by person would give 166-variable components of
width 2^14 instead of 30 variables of width 2^5. MAP (for ``:argmax``) is max-product elimination
with traceback along a min-degree/min-fill order. A partition function of zero means the evidence is
impossible: that is reported as :class:`UnsatisfiableEvidenceError`, never as NaN.
"""
from __future__ import annotations

import heapq
import math
import warnings
from functools import lru_cache

import numpy as np

from app.probcog.errors import InferenceError, UnsatisfiableEvidenceError
from app.probcog.ground import Component, GroundNetwork, component_of, components, relevant

MAX_WIDTH_BITS = 22  # largest intermediate factor exact inference accepts: 2**22 entries
JOINT_BITS = 16  # one pgmpy query answers atoms of a component while their joint has <= 2**16 entries


def reduced_factor(net: GroundNetwork, i: int, keep: set[int]):
    """Node ``i``'s CPT as (scope, table) with evidence fixed; scope = unobserved node ids."""
    node = net.nodes[i]
    scope = list(node.parents) + [i]
    idx = tuple(net.evidence[j] if j in net.evidence else slice(None) for j in scope)
    return [j for j in scope if j not in net.evidence], node.cpt[idx]


def elimination_order(scopes: list[list[int]], variables: list[int], cards: dict[int, int],
                      fill_ties: bool = True):
    """Greedy min-degree order (ties broken by min-fill unless ``fill_ties`` is off, then by id) and
    its width in bits (log2 of the largest factor it creates). Nodes of degree 0 or 1 add no fill,
    so their ties skip the count."""
    adj = {v: set() for v in variables}
    for s in scopes:
        for a in s:
            adj[a].update(s)
    for v, nb in adj.items():
        nb.discard(v)
    bits = {v: math.log2(cards[v]) for v in variables}
    order, width = [], 0.0
    heap = [(len(nb), v) for v, nb in adj.items()]  # (degree, id); stale entries are skipped
    heapq.heapify(heap)
    while adj:
        degree, v = heapq.heappop(heap)
        if v not in adj or len(adj[v]) != degree:
            continue
        if fill_ties and degree > 1:
            candidates = [v]
            while heap and heap[0][0] == degree:
                x = heapq.heappop(heap)[1]
                if x in adj and len(adj[x]) == degree and x not in candidates:
                    candidates.append(x)
            if len(candidates) < 64:
                v = min(candidates, key=lambda x: (_fill(adj, x), x))
            for x in candidates:
                if x != v:
                    heapq.heappush(heap, (degree, x))
        nb = adj.pop(v)
        width = max(width, bits[v] + sum(bits[x] for x in nb))
        for a in nb:
            adj[a].update(nb)
            adj[a].discard(a)
            adj[a].discard(v)
            heapq.heappush(heap, (len(adj[a]), a))
        order.append(v)
    return order, width


def _fill(adj: dict[int, set[int]], v: int) -> int:
    nb = list(adj[v])
    return sum(len(nb) - 1 - len(adj[a] & adj[v]) for a in nb) // 2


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
        self.cards = cards = {v: len(net.nodes[v].values) for v in comp.variables}
        keep = set(comp.variables)
        reduced = _absorb_unary([reduced_factor(net, f, keep) for f in comp.factors])
        self.scopes = scopes = [scope for scope, _ in reduced]
        self.factors = [DiscreteFactor([str(v) for v in scope], list(table.shape),
                                       np.ascontiguousarray(table).ravel()) for scope, table in reduced]
        # the width guards pgmpy's contraction, which picks its own order: plain min-degree is enough
        # to bound it; max-product follows our order, so MAP computes the min-fill one (``order``)
        self.width = elimination_order(scopes, comp.variables, cards, fill_ties=False)[1]
        self._order: tuple[list[int], float] | None = None
        self.ve = None
        if self.width <= MAX_WIDTH_BITS:
            mn = DiscreteMarkovNetwork()
            mn.add_nodes_from(str(v) for v in comp.variables)
            mn.add_edges_from({(str(min(a, b)), str(max(a, b))) for s in scopes
                               for k, a in enumerate(s) for b in s[k + 1:]})
            mn.add_factors(*self.factors)
            self.ve = VariableElimination(mn)

    @property
    def order(self) -> list[int]:
        """Min-degree elimination order with min-fill ties (MAP eliminates along it)."""
        if self._order is None:
            self._order = elimination_order(self.scopes, self.variables, self.cards)
        return self._order[0]

    def _require_narrow(self) -> None:
        if self.ve is None:
            raise InferenceError(f"exact inference needs a factor of 2^{self.width:.0f} entries "
                                 f"(limit 2^{MAX_WIDTH_BITS}): use sampling")

    def marginal(self, v: int) -> np.ndarray:
        return self.marginals([v])[v]

    def marginals(self, ids: list[int]) -> dict[int, np.ndarray]:
        """Normalized marginals of some of the component's variables. They come from pgmpy queries
        over several variables at once (``joint=False``) as long as the joint of those variables stays
        small (2^JOINT_BITS entries) and keeping them to the end leaves the order narrow."""
        self._require_narrow()
        out: dict[int, np.ndarray] = {}
        for chunk in self._chunks(list(dict.fromkeys(ids))):
            out.update(zip(chunk, self._query(chunk)))
        return out

    def _chunks(self, ids: list[int]):
        chunk, chunk_bits = [], 0.0
        for v in ids:
            b = math.log2(self.cards[v])
            if chunk and chunk_bits + b > JOINT_BITS:
                yield from self._narrow(chunk)
                chunk, chunk_bits = [], 0.0
            chunk.append(v)
            chunk_bits += b
        if chunk:
            yield from self._narrow(chunk)

    def _narrow(self, chunk: list[int]):
        """The chunk itself if an order that keeps its variables to the end stays within the limit
        (their joint is the last factor), else its variables one at a time."""
        if len(chunk) > 1 and elimination_order(self.scopes + [chunk], self.variables, self.cards,
                                                fill_ties=False)[1] > MAX_WIDTH_BITS:
            yield from ([v] for v in chunk)
        else:
            yield chunk

    def _query(self, chunk: list[int]) -> list[np.ndarray]:
        if len(self.variables) == 1:
            from pgmpy.factors import factor_product
            phi = factor_product(*self.factors) if len(self.factors) > 1 else self.factors[0]
            tables = [np.asarray(phi.values, dtype=float)]
        else:
            names = [str(v) for v in chunk]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                # pgmpy's default ("greedy") elimination: one tensor contraction of the component's factors
                res = self.ve.query(names, joint=len(names) == 1, show_progress=False)
            phis = [res] if len(names) == 1 else [res[n] for n in names]
            tables = [np.asarray(phi.values, dtype=float) for phi in phis]
        out = []
        for values in tables:
            total = values.sum()
            if not np.isfinite(total) or total <= 0:
                raise UnsatisfiableEvidenceError("the evidence has probability zero under the model and "
                                                 "its hard constraints")
            out.append(values / total)
        return out

    def mpe(self) -> dict[int, int]:
        """Most probable joint assignment of the component's variables (max-product + traceback)."""
        from pgmpy.factors import factor_product
        order = self.order
        if self._order[1] > MAX_WIDTH_BITS:
            raise InferenceError(f"MAP needs a factor of 2^{self._order[1]:.0f} entries: too wide")
        working = list(self.factors)
        trace = []
        for v in order:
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
        self._evidence_components: list[Component] | None = None
        self._verified: set[frozenset] = set()  # evidence components known to be satisfiable

    def component_of(self, ids) -> Component:
        free = [i for i in ids if i not in self.net.evidence]
        if not free:
            raise InferenceError("query atom is observed")
        comp = component_of(self.net, relevant(self.net, ids), free[0])
        if not set(ids) <= set(comp.variables):
            raise InferenceError("the atoms do not share one component")
        return comp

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

    def check_evidence(self, covered=()) -> None:
        """Every component the evidence touches must have a positive partition function. A component
        inside one of the ``covered`` prepared components is skipped: that component's partition
        function is the product of those of the evidence components in it (the query's extra
        ancestors sum out to one), so the caller's query of it checks them."""
        if self._evidence_components is None:
            self._evidence_components = components(self.net, relevant(self.net, []))
        inside = [set(p.variables) for p in covered if p.ve is not None]
        for comp in self._evidence_components:
            key = frozenset(comp.variables)
            if key in self._verified or any(key <= big for big in inside):
                continue
            prep = self._cache.get(key)
            if prep is None:
                prep = self._cache[key] = _Prepared(self.net, comp)
            if prep.width <= MAX_WIDTH_BITS:
                prep.marginal(comp.variables[0])
            self._verified.add(key)

    def marginal(self, i: int) -> np.ndarray:
        return self.marginals([i])[i]

    def marginals(self, ids) -> dict[int, np.ndarray]:
        """Marginals of ``ids`` after checking the evidence; atoms of one component share a query."""
        out: dict[int, np.ndarray] = {}
        groups: dict[int, tuple[_Prepared, list[int]]] = {}
        for i in dict.fromkeys(ids):
            if i in self.net.evidence:
                out[i] = np.zeros(len(self.net.nodes[i].values))
                out[i][self.net.evidence[i]] = 1.0
                continue
            prep = self.prepared([i])
            groups.setdefault(id(prep), (prep, []))[1].append(i)
        self.check_evidence([prep for prep, _ in groups.values()])
        for prep, group in groups.values():
            out.update(prep.marginals(group))
        return out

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
