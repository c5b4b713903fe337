"""The plan as a whole: an immutable tree with an id index, queries and structure-sharing edits.

Transformation rules work by pattern-directed retrieval (paper 001 §4.2): find nodes by predicate
or tag, ask their intention (the chain of enclosing goals: "why is the robot going to the
cupboard?" -> ``Achieve(ObjectInHand(cup))`` -> ``Achieve(Loc(cup, table))``), and replace a node.
Every edit returns a *new* :class:`Plan`; only the path from the root to the changed node is
rebuilt, every other subtree is the very same object as in the parent plan.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field, fields, replace

from app.planlib.designators import Designator, Value, Var, substitute, substitute_ref
from app.planlib.errors import LibraryError, NodeNotFound, PlanStructureError
from app.planlib.occasions import GoalSpec, Occasion
from app.planlib.plan import ForEach, Goal, LikelyLet, LikelyLetSpec, Node, Seq, WithFailureHandling

PLAN_SCHEMA_VERSION = 1


@dataclass(frozen=True)
class Param:
    """A plan-schema parameter: ``Param("?persons", "seats", "who sits where")``."""

    name: str
    kind: str = "value"     # value | seats | objects | string | location
    doc: str = ""

    def __post_init__(self) -> None:
        if not self.name.startswith("?"):
            raise PlanStructureError(f"parameter names are written '?name', got {self.name!r}")


@dataclass(frozen=True)
class _Entry:
    node: Node
    parent: str | None
    index: int
    path: str


@dataclass(frozen=True)
class Plan:
    """``(methodForAction (task args) body)`` as a node tree.

    ``task`` is the task concept ("SettingATable"), ``params`` the schema parameters still open
    (empty for an instantiated plan), ``meta`` free provenance pairs (title, source URL)."""

    root: Node
    task: str = ""
    params: tuple[Param, ...] = ()
    meta: tuple[tuple[str, Value], ...] = ()
    schema_version: int = PLAN_SCHEMA_VERSION
    _index: dict = field(default=None, init=False, repr=False, compare=False)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        if not isinstance(self.root, Node):
            raise PlanStructureError(f"a plan's root must be a plan node, got {self.root!r}")
        index: dict[str, _Entry] = {}
        stack: list[tuple[Node, str | None, int, str]] = [(self.root, None, 0, "/" + self.root.name())]
        while stack:
            node, parent, i, path = stack.pop()
            if node.id in index:
                raise PlanStructureError(f"node id {node.id!r} occurs twice ({index[node.id].path} and {path})")
            index[node.id] = _Entry(node, parent, i, path)
            kids = node.children()
            names = [k.name() for k in kids]
            for j, kid in reversed(list(enumerate(kids))):
                seg = names[j] if names.count(names[j]) == 1 else f"{names[j]}[{j}]"
                stack.append((kid, node.id, j, f"{path}/{seg}"))
        object.__setattr__(self, "_index", index)

    # --- queries -------------------------------------------------------------------------
    def __contains__(self, node_id: str) -> bool:
        return node_id in self._index

    def __len__(self) -> int:
        return len(self._index)

    def get(self, node_id: str) -> Node:
        try:
            return self._index[node_id].node
        except KeyError:
            raise NodeNotFound(node_id) from None

    def path(self, node_id: str) -> str:
        """Human-readable path, e.g. ``/SettingATable/seq/achieve[2]/achieve/pick-up``."""
        self.get(node_id)
        return self._index[node_id].path

    def parent(self, node_id: str) -> Node | None:
        self.get(node_id)
        pid = self._index[node_id].parent
        return None if pid is None else self._index[pid].node

    def ancestors(self, node_id: str) -> tuple[Node, ...]:
        """Enclosing nodes, nearest first."""
        out, cur = [], self.parent(node_id)
        while cur is not None:
            out.append(cur)
            cur = self.parent(cur.id)
        return tuple(out)

    def intention(self, node_id: str) -> tuple[Goal, ...]:
        """The goals this node serves, nearest first (the node itself excluded)."""
        return tuple(n for n in self.ancestors(node_id) if isinstance(n, Goal))

    def nodes(self) -> Iterator[Node]:
        """Every node, depth first in execution order."""
        yield from walk(self.root)

    def find(self, pred: Callable[[Node], bool]) -> tuple[Node, ...]:
        return tuple(n for n in self.nodes() if pred(n))

    def find_tag(self, tag: str) -> tuple[Node, ...]:
        return self.find(lambda n: tag in n.tags)

    def find_type(self, *types: type) -> tuple[Node, ...]:
        return self.find(lambda n: isinstance(n, types))

    def goals(self, occasion_type: type[Occasion] | None = None,
              goal_type: type[GoalSpec] | None = None) -> tuple[Goal, ...]:
        """Goal nodes, optionally only ``Achieve(<occasion_type>)`` or one goal statement type."""
        def ok(n: Node) -> bool:
            if not isinstance(n, Goal):
                return False
            if goal_type is not None and not isinstance(n.goal, goal_type):
                return False
            return occasion_type is None or isinstance(getattr(n.goal, "occasion", None), occasion_type)
        return self.find(ok)  # type: ignore[return-value]

    # --- edits (each returns a new plan) --------------------------------------------------
    def replace(self, node_id: str, new: Node) -> "Plan":
        """Put ``new`` where ``node_id`` is; untouched subtrees are shared with this plan."""
        self.get(node_id)
        chain = [node_id]
        while (pid := self._index[chain[-1]].parent) is not None:
            chain.append(pid)
        current = new
        for child_id, parent_id in zip(chain, chain[1:]):
            parent = self._index[parent_id].node
            kids = list(parent.children())
            kids[self._index[child_id].index] = current
            current = parent.with_children(tuple(kids))
        return replace(self, root=current)

    def update(self, node_id: str, **changes: object) -> "Plan":
        """Change fields of one node, keeping its id."""
        return self.replace(node_id, replace(self.get(node_id), **changes))

    def remove(self, node_id: str) -> "Plan":
        parent = self.parent(node_id)
        if parent is None:
            raise PlanStructureError("cannot remove the root of a plan")
        kids = tuple(k for k in parent.children() if k.id != node_id)
        return self.replace(parent.id, parent.with_children(kids))

    def insert(self, parent_id: str, index: int, node: Node) -> "Plan":
        """Insert ``node`` as child number ``index`` of a composite node."""
        parent = self.get(parent_id)
        kids = list(parent.children())
        kids.insert(index, node)
        return self.replace(parent_id, parent.with_children(tuple(kids)))


def walk(node: Node) -> Iterator[Node]:
    yield node
    for kid in node.children():
        yield from walk(kid)


def _subst_any(value: object, env: Mapping[str, Value]) -> object:
    if isinstance(value, (Designator, Var, tuple)):
        return substitute(value, env)  # type: ignore[arg-type]
    if isinstance(value, (Occasion, GoalSpec)):
        changes = {f.name: _subst_any(getattr(value, f.name), env) for f in fields(value)}
        if all(changes[k] is getattr(value, k) for k in changes):
            return value
        return replace(value, **changes)
    return value


def substitute_node(node: Node, env: Mapping[str, Value]) -> Node:
    """``node`` with plan variables bound in ``env`` replaced everywhere below (ids kept).

    Variables re-bound by an inner ``for-each`` are left alone inside it (lexical scope)."""
    if isinstance(node, ForEach):
        inner = {k: v for k, v in env.items() if k not in node.vars}
        items = substitute(node.items, env)
        body = substitute_node(node.body, inner) if node.body is not None else None
        if items is node.items and body is node.body:
            return node
        return replace(node, items=items, body=body)
    changes: dict[str, object] = {}
    if "?" in node.label:
        changes["label"] = substitute_ref(node.label, env)
    if any("?" in t for t in node.tags):
        changes["tags"] = tuple(substitute_ref(t, env) or t for t in node.tags)
    if isinstance(node, WithFailureHandling) and any("?" in r for r in node.advance):
        changes["advance"] = tuple(substitute_ref(r, env) or r for r in node.advance)
    for f in fields(node):
        if f.name in ("id", "label", "tags", "doc", "nodes", "body", "spec", "bindings", "advance"):
            continue
        old = getattr(node, f.name)
        new = _subst_any(old, env)
        if new is not old:
            changes[f.name] = new
    if isinstance(node, LikelyLet) and node.spec is not None and node.spec.args:
        args = tuple((k, substitute(v, env)) for k, v in node.spec.args)
        if any(a[1] is not b[1] for a, b in zip(args, node.spec.args)):
            changes["spec"] = replace(node.spec, args=args)
    if changes:
        node = replace(node, **changes)
    return node.with_children(tuple(substitute_node(k, env) for k in node.children()))


def substitute_plan(plan: Plan, env: Mapping[str, Value]) -> Plan:
    return replace(plan, root=substitute_node(plan.root, env))


def bind_likely_lets(plan: Plan, binder: Callable[[LikelyLetSpec], Mapping[str, Value]]) -> Plan:
    """Fill every unbound :class:`LikelyLet` with ``binder(spec)`` (the pipeline passes a function
    over probcog's ``likely_let``) and substitute the values into its body."""
    for node in plan.find_type(LikelyLet):
        assert isinstance(node, LikelyLet) and node.spec is not None
        if node.bindings is not None:
            continue
        values = dict(binder(node.spec))
        lacking = [v for v in node.spec.vars if v not in values]
        if lacking:
            raise LibraryError(f"likely-let {node.id}: the binder gave no value for {', '.join(lacking)}")
        current = plan.get(node.id)
        assert isinstance(current, LikelyLet)
        body = substitute_node(current.body, values) if current.body is not None else None
        plan = plan.replace(node.id, replace(current, body=body,
                                             bindings=tuple((v, values[v]) for v in node.spec.vars)))
    return plan


def unroll_for_each(plan: Plan, node_id: str | None = None) -> Plan:
    """Replace ``for-each`` nodes over literal item tuples (all, or the one given) by a sequence of
    the body, once per item; copies get the ids ``<body id>.<i>`` so they stay stable."""
    if node_id is not None:
        return _unroll_one(plan, plan.get(node_id))
    while loops := [n for n in plan.find_type(ForEach) if isinstance(n.items, tuple)]:  # type: ignore[union-attr]
        plan = _unroll_one(plan, loops[0])
    return plan


def _unroll_one(plan: Plan, target: Node) -> Plan:
    if not isinstance(target, ForEach) or not isinstance(target.items, tuple):
        raise PlanStructureError(f"node {target.id} is not a for-each over a list of items")
    copies = []
    for i, item in enumerate(target.items):
        values = item if len(target.vars) > 1 else (item,)
        if not isinstance(values, tuple) or len(values) != len(target.vars):
            raise PlanStructureError(f"for-each {target.id}: item {item!r} does not fit {target.vars}")
        if target.body is not None:
            body = substitute_node(target.body, dict(zip(target.vars, values)))
            copies.append(_suffix_ids(body, f".{i}"))
    seq = Seq(tuple(copies), id=target.id, label=target.label or "for-each", tags=target.tags,
              doc=target.doc)
    return plan.replace(target.id, seq)


def _suffix_ids(node: Node, suffix: str) -> Node:
    kids = tuple(_suffix_ids(k, suffix) for k in node.children())
    return replace(node.with_children(kids), id=node.id + suffix)
