"""Grounding a BLN for a set of constants and evidence: the mixed network of paper 001, section 5.2.

Every ground atom of every random predicate becomes a node with the CPT of its fragment (parameter
parents fixed to the bound constant); aggregators become deterministic OR/AND nodes; every grounding of a
hard constraint that the evidence does not already decide becomes a deterministic node observed True.
:func:`relevant` and :func:`components` then cut the network down to what a query needs: the ancestors
of the query and the evidence (other nodes are barren and sum out), split into the connected
components left once the evidence is fixed -- most utensil atoms end up in small, separate components.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from itertools import product

import numpy as np

from app.probcog.database import Database
from app.probcog.errors import DatabaseError, ModelError, UnsatisfiableEvidenceError
from app.probcog.logic import free_variables, ground_atoms, simplify, truth_table, variable_types
from app.probcog.model import BOOL_VALUES, Atom, Fragment, Model

MAX_GROUND_ATOMS = 200_000  # refuse larger groundings (a request must not exhaust the server)
_MAX_CONSTRAINT_ATOMS = 20  # a deterministic node's truth table has 2**atoms entries
_MAX_FANIN = 4  # aggregator parents per deterministic node; larger fan-ins are chained (small factors)


@dataclass(eq=False)
class Node:
    name: str
    values: tuple[str, ...]
    parents: tuple[int, ...]
    cpt: np.ndarray  # shape (parent cards..., own card): P(self | parents)
    kind: str = "random"  # random | aggregate | constraint


@dataclass(eq=False)
class GroundNetwork:
    model: Model
    constants: dict[str, tuple[str, ...]]
    nodes: list[Node] = field(default_factory=list)
    index: dict[str, int] = field(default_factory=dict)
    evidence: dict[int, int] = field(default_factory=dict)
    children: list[list[int]] = field(default_factory=list)
    order: list[int] = field(default_factory=list)  # topological
    constraint_nodes: list[int] = field(default_factory=list)
    _anc_evidence: set[int] | None = None
    _rank: dict[int, int] | None = None  # position in ``order``

    def add(self, node: Node) -> int:
        self.index[node.name] = len(self.nodes)
        self.nodes.append(node)
        return len(self.nodes) - 1

    def ancestors(self, ids) -> set[int]:
        seen, stack = set(), list(ids)
        while stack:
            n = stack.pop()
            if n not in seen:
                seen.add(n)
                stack.extend(self.nodes[n].parents)
        return seen


def atom_name(predicate: str, args) -> str:
    return f"{predicate}({','.join(args)})"


def collect_constants(model: Model, atoms) -> dict[str, tuple[str, ...]]:
    """Constants per type: the guaranteed ones plus those the atoms mention (typed by position)."""
    consts = {d.name: list(d.values) for d in model.domains}
    for a in atoms:
        pred = model.predicate_map.get(a.predicate)
        if pred is None:
            raise DatabaseError(f"unknown predicate {a.predicate!r} in {a}")
        if len(a.args) != len(pred.arg_types):
            raise DatabaseError(f"{a}: {a.predicate} takes {len(pred.arg_types)} arguments")
        for c, t in zip(a.args, pred.arg_types):
            if c.startswith("?"):
                continue
            if c not in consts[t]:
                if model.domain_map[t].values:
                    raise DatabaseError(f"{a}: {c!r} is not a constant of type {t} "
                                        f"(known: {', '.join(model.domain_map[t].values)})")
                consts[t].append(c)
    return {t: tuple(v) for t, v in consts.items()}


def ground(model: Model, evidence: Database, extra_atoms=()) -> GroundNetwork:
    """The mixed network for the constants of ``evidence`` (and of ``extra_atoms``, e.g. queries)."""
    net = GroundNetwork(model, collect_constants(model, list(evidence.atoms) + list(extra_atoms)))
    size = sum(int(np.prod([len(net.constants[t]) for t in p.arg_types])) for p in model.predicates)
    if size > MAX_GROUND_ATOMS:
        raise ModelError(f"grounding would create {size} atoms (limit {MAX_GROUND_ATOMS}): too many constants")
    ev = {}
    for a in evidence.atoms:
        pred = model.predicate(a.predicate)
        if a.value not in model.values(a.predicate):
            raise DatabaseError(f"{a}: {a.value!r} is not a value of {a.predicate} "
                                f"({', '.join(model.values(a.predicate))})")
        if not pred.logical:
            ev[atom_name(a.predicate, a.args)] = a.value
    logical = {a.key: a.value for a in evidence.atoms if model.predicate(a.predicate).logical}
    atoms = []
    for pred in model.predicates:
        if pred.logical:
            continue
        values = model.values(pred.name)
        for args in product(*(net.constants[t] for t in pred.arg_types)):
            atoms.append((net.add(Node(atom_name(pred.name, args), values, (), np.empty(0))), pred.name, args))
    shared = _Shared(net, model, logical)
    for i, pred, args in atoms:
        _attach(net, model, i, pred, args, shared)
    for name, value in ev.items():
        i = net.index[name]
        net.evidence[i] = net.nodes[i].values.index(value)
    _add_constraints(net, model, logical)
    _finish(net)
    return net


def precondition_types(model: Model, frag: Fragment) -> dict[str, str]:
    """Types of the fragment's variables and of those the precondition quantifies."""
    inner = variable_types(frag.precondition, lambda p: model.predicate(p).arg_types)
    return {**inner, **model.variable_types(frag)}


def _known_logical(model: Model, logical: dict):
    def known(pred: str, args):
        if model.predicate(pred).logical:
            return logical.get((pred, args), "False" if model.predicate(pred).range == "Boolean" else None)
        return None
    return known


class _Shared:
    """What every node of one grounding reuses: tables sliced for parameter constants, the
    deterministic OR/AND tables, per-fragment plans (where each parent's arguments come from), the
    precondition variable types and the logical-atom lookup."""

    def __init__(self, net: GroundNetwork, model: Model, logical: dict):
        self.tables: dict[tuple, np.ndarray] = {}
        self.truth: dict[tuple[str, int], np.ndarray] = {}
        self.plans: dict[int, tuple] = {}
        self.known = _known_logical(model, logical)
        self.net, self.model = net, model

    def plan(self, frag: Fragment):
        """(parameter positions in the child's arguments, parent atoms as (predicate, positions),
        the precondition's domain function or None)."""
        hit = self.plans.get(id(frag))
        if hit is None:
            pos = {v: k for k, v in enumerate(frag.child.args)}
            params = tuple(pos[p] for p in frag.parents if isinstance(p, str))
            atoms = tuple((p.predicate, tuple(pos[v] for v in p.args)) for p in frag.parents if isinstance(p, Atom))
            domain = None
            if frag.precondition is not None:
                types = precondition_types(self.model, frag)
                domain = lambda v: self.net.constants[types[v]]  # noqa: E731
            hit = self.plans[id(frag)] = (params, atoms, domain)
        return hit


def _attach(net: GroundNetwork, model: Model, i: int, pred: str, args: tuple[str, ...],
            shared: _Shared) -> None:
    node = net.nodes[i]
    agg = model.aggregator_for(pred)
    if agg is not None:
        binding = dict(zip(agg.child.args, args))
        types = model.variable_types(agg)
        parents = []
        for consts in product(*(net.constants[types[v]] for v in agg.over)):
            b = dict(binding, **dict(zip(agg.over, consts)))
            parents.append(net.index[atom_name(agg.parent.predicate, [b[v] for v in agg.parent.args])])
        _set_aggregate(net, i, parents, agg.function, shared.truth)
        return
    applies = []
    for frag in model.fragments_for(pred):
        domain = shared.plan(frag)[2]
        if domain is not None:
            holds = simplify(frag.precondition, dict(zip(frag.child.args, args)), domain, shared.known)
            if holds is not True:
                if holds is not False:
                    raise ModelError(f"precondition of {frag.child} mentions a random atom")
                continue
        applies.append(frag)
    if len(applies) != 1:
        raise ModelError(f"{node.name}: {len(applies)} fragments apply (exactly one must)")
    frag = applies[0]
    if frag.table is None:
        raise ModelError(f"fragment {frag.child} has no parameters: learn the model first")
    param_pos, atom_plan, _ = shared.plan(frag)
    key = (id(frag), tuple(args[k] for k in param_pos))
    table = shared.tables.get(key)  # nodes whose parameters take the same constants share it
    if table is None:
        table = model.table_array(frag)
        binding = dict(zip(frag.child.args, args))
        for axis, par in reversed(list(enumerate(frag.parents))):
            if isinstance(par, str):
                table = np.take(table, model.parent_values(frag, par).index(binding[par]), axis=axis)
        table.setflags(write=False)
        shared.tables[key] = table
    index = net.index
    node.parents = tuple(index[f"{p}({','.join([args[k] for k in pos])})"] for p, pos in atom_plan)
    node.cpt = table


def _deterministic(truth: np.ndarray) -> np.ndarray:
    return np.stack([truth, ~truth], axis=-1).astype(float)


def _set_aggregate(net: GroundNetwork, i: int, parents: list[int], function: str, truth: dict) -> None:
    node = net.nodes[i]
    while len(parents) > _MAX_FANIN:  # chain: aux = f(first chunk); then f(aux, next chunk) ...
        chunk, parents = parents[:_MAX_FANIN], parents[_MAX_FANIN:]
        aux = net.add(Node(f"{node.name}#{function}{len(net.nodes)}", BOOL_VALUES, (), np.empty(0), "aggregate"))
        _set_aggregate(net, aux, chunk, function, truth)
        parents = [aux] + parents
    key = (function, len(parents))
    if key not in truth:  # the same deterministic table for every node with this function and fan-in
        reduce = np.logical_or if function == "OR" else np.logical_and
        grids = np.indices([2] * len(parents)) == 0  # value index 0 is True
        truth[key] = _deterministic(reduce.reduce(grids, axis=0) if parents else np.array(function == "AND"))
        truth[key].setflags(write=False)
    node.parents, node.cpt, node.kind = tuple(parents), truth[key], "aggregate"


def _add_constraints(net: GroundNetwork, model: Model, logical: dict) -> None:
    known_logical = _known_logical(model, logical)

    def known(pred, args):
        if model.predicate(pred).logical:
            return known_logical(pred, args)
        i = net.index[atom_name(pred, args)]
        return net.nodes[i].values[net.evidence[i]] if i in net.evidence else None

    seen = set()
    for c in model.constraints:
        types = variable_types(c.formula, lambda p: model.predicate(p).arg_types)
        free = free_variables(c.formula)
        domain = lambda v: net.constants[types[v]]  # noqa: E731
        count = int(np.prod([len(domain(v)) for v in free]))
        if count > MAX_GROUND_ATOMS:
            raise ModelError(f"the constraint '{c.text}' has {count} groundings (limit {MAX_GROUND_ATOMS}): "
                             "too many constants")
        for consts in product(*(domain(v) for v in free)):
            binding = dict(zip(free, consts))
            g = simplify(c.formula, binding, domain, known)
            if g is True:
                continue
            if g is False:
                shown = ", ".join(f"{k}={v}" for k, v in binding.items())
                raise UnsatisfiableEvidenceError(f"the evidence violates the hard constraint "
                                                 f"'{c.text}' (for {shown})")
            atoms = ground_atoms(g)
            if len(atoms) > _MAX_CONSTRAINT_ATOMS:
                raise ModelError(f"a grounding of '{c.text}' mentions {len(atoms)} atoms "
                                 f"(limit {_MAX_CONSTRAINT_ATOMS})")
            ids = [net.index[atom_name(p, a)] for p, a in atoms]
            table = truth_table(g, atoms, model.values)
            perm = np.argsort(ids)
            key = (tuple(sorted(ids)), np.transpose(table, perm).tobytes())
            if key in seen:
                continue
            seen.add(key)
            if not table.any():
                raise UnsatisfiableEvidenceError(f"the hard constraint '{c.text}' cannot hold "
                                                 f"for {binding}")
            cid = net.add(Node(f"constraint#{len(net.constraint_nodes)}:{c.text}|{binding}", BOOL_VALUES,
                               tuple(ids), _deterministic(table), "constraint"))
            net.evidence[cid] = 0
            net.constraint_nodes.append(cid)


def _finish(net: GroundNetwork) -> None:
    net.children = [[] for _ in net.nodes]
    indeg = [len(n.parents) for n in net.nodes]
    for i, n in enumerate(net.nodes):
        for p in n.parents:
            net.children[p].append(i)
    order = [i for i, d in enumerate(indeg) if d == 0]
    k = 0
    while k < len(order):
        for c in net.children[order[k]]:
            indeg[c] -= 1
            if indeg[c] == 0:
                order.append(c)
        k += 1
    if len(order) != len(net.nodes):
        raise ModelError("the ground network has a cycle: the fragments are not acyclic")
    net.order = order


@dataclass(eq=False)
class Component:
    """Unobserved nodes connected through the evidence-reduced factors, and those factors."""
    variables: list[int]  # topological order
    factors: list[int]  # node ids whose CPT touches ``variables``
    has_constraints: bool = False


def relevant(net: GroundNetwork, query_ids) -> set[int]:
    """Ancestors of the query atoms and of every observed node (including constraint nodes)."""
    if net._anc_evidence is None:
        net._anc_evidence = net.ancestors(net.evidence)
    return net._anc_evidence | net.ancestors(query_ids)


def components(net: GroundNetwork, keep: set[int]) -> list[Component]:
    """Split the unobserved nodes of ``keep`` into components linked by shared factors."""
    parent = {i: i for i in keep if i not in net.evidence}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for i in keep:
        scope = [j for j in (i,) + net.nodes[i].parents if j in parent]
        for a, b in zip(scope, scope[1:]):
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[ra] = rb
    groups: dict[int, Component] = {}
    if net._rank is None:
        net._rank = {n: k for k, n in enumerate(net.order)}
    for i in sorted(parent, key=net._rank.__getitem__):
        groups.setdefault(find(i), Component([], [])).variables.append(i)
    for i in keep:
        scope = [j for j in (i,) + net.nodes[i].parents if j in parent]
        if scope:
            comp = groups[find(scope[0])]
            comp.factors.append(i)
            comp.has_constraints |= net.nodes[i].kind == "constraint"
    return list(groups.values())


def component_of(net: GroundNetwork, keep: set[int], start: int) -> Component:
    """The component of :func:`components` that holds the unobserved node ``start``, found by a walk
    from it without building the others (``keep`` must be closed under ancestors, as
    :func:`relevant`'s sets are); variables and factors come in the order ``components`` gives."""
    seen, stack, factors = {start}, [start], set()
    while stack:
        v = stack.pop()
        for f in (v, *net.children[v]):
            if f in keep and f not in factors:
                factors.add(f)
                for j in (f, *net.nodes[f].parents):
                    if j not in seen and j not in net.evidence:
                        seen.add(j)
                        stack.append(j)
    if net._rank is None:
        net._rank = {n: k for k, n in enumerate(net.order)}
    comp = Component(sorted(seen, key=net._rank.__getitem__), [f for f in keep if f in factors])
    comp.has_constraints = any(net.nodes[f].kind == "constraint" for f in comp.factors)
    return comp


__all__ = ["GroundNetwork", "Node", "Component", "ground", "relevant", "components", "component_of",
           "atom_name", "collect_constants"]
