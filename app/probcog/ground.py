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
    for pred in model.predicates:
        if pred.logical:
            continue
        for args in product(*(net.constants[t] for t in pred.arg_types)):
            net.add(Node(atom_name(pred.name, args), model.values(pred.name), (), np.empty(0)))
    tables: dict[int, np.ndarray] = {}
    for i, node in enumerate(list(net.nodes)):
        _attach(net, model, i, logical, tables)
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


def _attach(net: GroundNetwork, model: Model, i: int, logical: dict, tables: dict) -> None:
    node = net.nodes[i]
    pred, args_text = node.name.split("(", 1)
    args = tuple(args_text[:-1].split(",")) if args_text[:-1] else ()
    agg = model.aggregator_for(pred)
    if agg is not None:
        binding = dict(zip(agg.child.args, args))
        types = model.variable_types(agg)
        parents = []
        for consts in product(*(net.constants[types[v]] for v in agg.over)):
            b = dict(binding, **dict(zip(agg.over, consts)))
            parents.append(net.index[atom_name(agg.parent.predicate, [b[v] for v in agg.parent.args])])
        _set_aggregate(net, i, parents, agg.function)
        return
    binding_frags = []
    for frag in model.fragments_for(pred):
        binding = dict(zip(frag.child.args, args))
        if frag.precondition is not None:
            types = precondition_types(model, frag)
            holds = simplify(frag.precondition, binding, lambda v: net.constants[types[v]],
                             _known_logical(model, logical))
            if holds is not True:
                if holds is not False:
                    raise ModelError(f"precondition of {frag.child} mentions a random atom")
                continue
        binding_frags.append((frag, binding))
    if len(binding_frags) != 1:
        raise ModelError(f"{node.name}: {len(binding_frags)} fragments apply (exactly one must)")
    frag, binding = binding_frags[0]
    if frag.table is None:
        raise ModelError(f"fragment {frag.child} has no parameters: learn the model first")
    table = tables.get(id(frag))
    if table is None:
        cards = [len(model.parent_values(frag, p)) for p in frag.parents]
        table = tables[id(frag)] = np.asarray(frag.table, dtype=float).reshape(cards + [len(node.values)])
    parents = []
    for axis, par in reversed(list(enumerate(frag.parents))):
        if isinstance(par, str):
            table = np.take(table, model.parent_values(frag, par).index(binding[par]), axis=axis)
    for par in frag.parents:
        if isinstance(par, Atom):
            parents.append(net.index[atom_name(par.predicate, [binding[v] for v in par.args])])
    node.parents, node.cpt = tuple(parents), table


def _deterministic(truth: np.ndarray) -> np.ndarray:
    return np.stack([truth, ~truth], axis=-1).astype(float)


def _set_aggregate(net: GroundNetwork, i: int, parents: list[int], function: str) -> None:
    reduce = np.logical_or if function == "OR" else np.logical_and
    node = net.nodes[i]
    while len(parents) > _MAX_FANIN:  # chain: aux = f(first chunk); then f(aux, next chunk) ...
        chunk, parents = parents[:_MAX_FANIN], parents[_MAX_FANIN:]
        aux = net.add(Node(f"{node.name}#{function}{len(net.nodes)}", BOOL_VALUES, (), np.empty(0), "aggregate"))
        _set_aggregate(net, aux, chunk, function)
        parents = [aux] + parents
    grids = np.indices([2] * len(parents)) == 0  # value index 0 is True
    truth = reduce.reduce(grids, axis=0) if parents else np.array(function == "AND")
    node.parents, node.cpt, node.kind = tuple(parents), _deterministic(truth), "aggregate"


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
    rank = {n: k for k, n in enumerate(net.order)}
    for i in sorted(parent, key=rank.__getitem__):
        groups.setdefault(find(i), Component([], [])).variables.append(i)
    for i in keep:
        scope = [j for j in (i,) + net.nodes[i].parents if j in parent]
        if scope:
            comp = groups[find(scope[0])]
            comp.factors.append(i)
            comp.has_constraints |= net.nodes[i].kind == "constraint"
    return list(groups.values())


__all__ = ["GroundNetwork", "Node", "Component", "ground", "relevant", "components", "atom_name",
           "collect_constants"]
