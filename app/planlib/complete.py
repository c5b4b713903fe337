"""The *defaults* stage of plan completion: fill what a how-to leaves to its discourse context.

A generated plan keeps every gap of the text as an explicit :class:`Missing` marker or as an
underspecified designator ("in the center" of what? "to the right" of what?).  Readers close such
gaps from the sentences before: "place the napkin left of the center of the place mat ... place
the plate in the center" means the centre of the place mat.  The rules here do the same, stated
over designator structure only (never over words of a page), declared in ``data/defaults.yaml``
and applied in order.  Every fill is recorded three times: in the returned
:class:`AppliedDefault` list, as a ``default:<rule>`` tag on the goal node, and in the plan's
``meta["defaults"]``, so nothing is a silent guess.  probcog's fills (``likely-let``) are a
separate stage (:func:`app.planlib.tree.bind_likely_lets`).
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, fields, replace

from app.planlib.designators import (LOCATION_STRUCTURAL_KEYS, Designator, LocationDesig, Missing, ObjectDesig,
                                     Value, describe, iter_values)
from app.planlib.errors import CompletionError, MethodError
from app.planlib.generate import Superclasses, kb_superclasses
from app.planlib.occasions import ROBOT, Achieve, GoalSpec, Loc, Occasion, Perform
from app.planlib.plan import Goal, Node
from app.planlib.tree import Plan
from app.planlib.vocab import load_data, relation_phrase

#: node fields that hold structure or text, not designators
_NOT_VALUES = frozenset({"id", "label", "tags", "doc", "nodes", "body", "bindings", "advance"})


@dataclass(frozen=True)
class DefaultRule:
    """One declared default: what it ``fills``, the ``sources`` it tries in order, its explanation."""

    name: str
    fills: str
    role: str
    sources: tuple[str, ...]
    explanation: str


@dataclass(frozen=True)
class AppliedDefault:
    """A fill: ``rule`` set ``role`` of a designator of goal ``node_id`` to ``value``, because ``explanation``."""

    rule: str
    node_id: str
    role: str
    value: Value
    explanation: str


@dataclass(frozen=True)
class StillMissing:
    """A gap no default could fill (left to probcog, the user, or a failing projection)."""

    node_id: str
    role: str
    reason: str


@dataclass(frozen=True)
class Completion:
    plan: Plan
    applied: tuple[AppliedDefault, ...]
    still_missing: tuple[StillMissing, ...]


def default_rules() -> tuple[DefaultRule, ...]:
    """The rules of ``data/defaults.yaml``, in order; a malformed entry is a :class:`CompletionError`."""
    try:
        data = load_data("defaults.yaml")
    except MethodError as exc:
        raise CompletionError(str(exc)) from exc
    out = []
    for i, entry in enumerate(data.get("rules") or ()):
        try:
            rule = DefaultRule(entry["name"], entry["fills"], entry["role"], tuple(entry["sources"]),
                               " ".join(str(entry["explanation"]).split()))
        except (KeyError, TypeError) as exc:
            raise CompletionError(f"defaults.yaml: rule #{i + 1} lacks {exc}") from None
        if rule.fills not in FILLERS:
            raise CompletionError(f"defaults.yaml: rule {rule.name!r} fills unknown gap kind {rule.fills!r}")
        unknown = [s for s in rule.sources if s not in SOURCES]
        if unknown:
            raise CompletionError(f"defaults.yaml: rule {rule.name!r} names unknown source(s) {unknown}")
        out.append(rule)
    return tuple(out)


# --- discourse context ---------------------------------------------------------------------
def placement_goals(plan: Plan) -> tuple[Goal, ...]:
    """``Achieve(Loc(obj, loc))`` goals of things (not the robot), in execution order."""
    return tuple(g for g in plan.goals(occasion_type=Loc)
                 if isinstance(g.goal, Achieve) and g.goal.occasion.obj != ROBOT)


def _locations(goal: Goal) -> Iterator[LocationDesig]:
    loc = goal.goal.occasion.loc  # type: ignore[union-attr]
    yield from (v for v in iter_values(loc) if isinstance(v, LocationDesig))


@dataclass(frozen=True)
class _Context:
    """What a source may look at: the goal being completed, the goals before it, the task."""

    plan: Plan
    before: tuple[Goal, ...]          # nearest first
    site: LocationDesig               # the designator holding the gap
    region: str = ""
    direction: Designator | None = None
    superclasses: Superclasses | None = None


def _preceding_region_landmark(ctx: _Context) -> tuple[Value, str] | None:
    """The ``of`` of a region named by the nearest preceding placement (same region name first)."""
    found: list[tuple[bool, int, Value, Goal]] = []
    for n, g in enumerate(ctx.before):
        for d in _locations(g):
            of = d.get("of")
            if d.has("region") and isinstance(of, Designator):
                found.append((d.get("region") != ctx.region, n, of, g))
    if not found:
        return None
    _, _, of, g = min(found, key=lambda f: f[:2])
    return of, f"the nearest preceding placement that names a region's landmark ({_goal_words(g)})"


def _task_argument(ctx: _Context) -> tuple[Value, str] | None:
    top = ctx.plan.root.goal if isinstance(ctx.plan.root, Goal) else None
    if isinstance(top, Perform):
        arg = next((v for v in top.action.all("object") if isinstance(v, ObjectDesig)), None)
        if arg is not None:
            return arg, f"the argument of the task {ctx.plan.task}"
    return None


def _same_designator_landmark(ctx: _Context) -> tuple[Value, str] | None:
    """A landmark named with the direction itself ("the right of the plate") or beside it."""
    own = ctx.direction.get("part-of") if ctx.direction is not None else None
    if isinstance(own, ObjectDesig):
        return own, "the landmark the direction is a part of"
    for _, v in ctx.site.relations():
        if isinstance(v, ObjectDesig) and v is not ctx.direction and _direction_relation(v, ctx.superclasses) is None:
            return v, "the landmark named in the same instruction"
    return None


def _preceding_placed_object(ctx: _Context) -> tuple[Value, str] | None:
    for g in ctx.before:
        obj = g.goal.occasion.obj  # type: ignore[union-attr]
        if isinstance(obj, ObjectDesig):
            return obj, f"the object placed just before ({_goal_words(g)})"
    return None


SOURCES = {
    "preceding-region-landmark": _preceding_region_landmark,
    "task-argument": _task_argument,
    "same-designator-landmark": _same_designator_landmark,
    "preceding-placed-object": _preceding_placed_object,
}


def _goal_words(g: Goal) -> str:
    return f"goal {g.id}: {g.doc}" if g.doc else f"goal {g.id}: {g.goal.describe()}"  # type: ignore[union-attr]


def _direction_relation(d: Value, superclasses: Superclasses | None) -> str | None:
    """The relation a direction designator (type a ``Side`` concept, no ``of``) stands for."""
    if not isinstance(d, ObjectDesig) or not isinstance(d.type, str):
        return None
    table = load_data("defaults.yaml").get("directions") or {}
    for concept in (d.type, *(superclasses(d.type) if superclasses else ())):
        if concept in table:
            return str(table[concept])
    return None


# --- the gap kinds (``fills``) ----------------------------------------------------------------
@dataclass(frozen=True)
class _Gap:
    site: LocationDesig        # the designator to rewrite
    key: str                   # identifies the gap for "could not fill" bookkeeping
    ctx_extra: dict
    fill: Callable[[Value], LocationDesig]      # the landmark found -> the rewritten site
    words: dict                # for the explanation


def _region_gaps(goal: Goal, superclasses: Superclasses | None) -> Iterator[_Gap]:
    for d in _locations(goal):
        if d.has("region") and isinstance(d.get("of"), Missing):
            region = str(d.get("region"))
            yield _Gap(d, f"region-of:{d}", {"region": region},
                       lambda v, d=d: d.with_prop("of", v), {"region": region})


def _direction_gaps(goal: Goal, superclasses: Superclasses | None) -> Iterator[_Gap]:
    for d in _locations(goal):
        for i, (k, v) in enumerate(d.props):
            rel = None if k in LOCATION_STRUCTURAL_KEYS else _direction_relation(v, superclasses)
            if rel is None:
                continue

            def fill(value: Value, d=d, i=i, rel=rel) -> LocationDesig:
                props = d.props[:i] + ((rel, value),) + d.props[i + 1:]
                return replace(d, props=props)
            yield _Gap(d, f"direction:{i}:{d}", {"direction": v},
                       fill, {"direction": describe(v), "relation": relation_phrase(rel)})


FILLERS = {"region-of": _region_gaps, "bare-direction": _direction_gaps}


# --- rewriting a designator everywhere below a goal ---------------------------------------------
def _swap(value: object, old: Designator, new: Designator) -> object:
    if value is old or (isinstance(value, Designator) and value == old):
        return new
    if isinstance(value, Designator):
        props = tuple((k, _swap(v, old, new)) for k, v in value.props)
        return value if all(a[1] is b[1] for a, b in zip(props, value.props)) else replace(value, props=props)
    if isinstance(value, tuple):
        out = tuple(_swap(v, old, new) for v in value)
        return value if all(a is b for a, b in zip(out, value)) else out
    if isinstance(value, (Occasion, GoalSpec)):
        changes = {f.name: _swap(getattr(value, f.name), old, new) for f in fields(value)}
        return value if all(changes[k] is getattr(value, k) for k in changes) else replace(value, **changes)
    return value


def swap_in_node(node: Node, old: Designator, new: Designator) -> Node:
    """``node`` (ids kept) with every occurrence of ``old`` replaced by ``new``; unchanged subtrees shared."""
    changes = {}
    for f in fields(node):
        if f.name in _NOT_VALUES:
            continue
        cur = getattr(node, f.name)
        if isinstance(cur, (Designator, tuple, Occasion, GoalSpec)):
            swapped = _swap(cur, old, new)
            if swapped is not cur:
                changes[f.name] = swapped
    if changes:
        node = replace(node, **changes)
    return node.with_children(tuple(swap_in_node(k, old, new) for k in node.children()))


# --- the stage -------------------------------------------------------------------------------
def complete_plan(plan: Plan, superclasses: Superclasses | None = None,
                  rules: tuple[DefaultRule, ...] | None = None) -> Completion:
    """Apply the default rules in order to every placement goal; record every fill.

    A plan without gaps comes back as the very same object."""
    if not isinstance(plan, Plan):
        raise CompletionError(f"complete_plan wants a planlib Plan, got {type(plan).__name__}")
    rules = default_rules() if rules is None else rules
    if superclasses is None:
        superclasses = kb_superclasses()
    applied: list[AppliedDefault] = []
    for rule in rules:
        unfillable: set[tuple[str, str]] = set()
        for gid in [g.id for g in placement_goals(plan)]:
            while True:
                goals = placement_goals(plan)
                n = next(i for i, g in enumerate(goals) if g.id == gid)
                goal = goals[n]
                gap = next((x for x in FILLERS[rule.fills](goal, superclasses) if (gid, x.key) not in unfillable), None)
                if gap is None:
                    break
                ctx = _Context(plan, tuple(reversed(goals[:n])), gap.site, superclasses=superclasses, **gap.ctx_extra)
                found = next((r for s in rule.sources if (r := SOURCES[s](ctx)) is not None), None)
                if found is None:
                    unfillable.add((gid, gap.key))
                    continue
                value, source = found
                new_site = gap.fill(value)
                new_goal = swap_in_node(goal, gap.site, new_site).tagged(f"default:{rule.name}")
                plan = plan.replace(gid, new_goal)
                words = {"value": describe(value), "source": source, **gap.words}
                applied.append(AppliedDefault(rule.name, gid, rule.role, value, rule.explanation.format(**words)))
    if applied:
        record = tuple((a.rule, a.node_id, a.role, str(a.value)) for a in applied)
        old = tuple(r for k, v in plan.meta if k == "defaults" for r in v)  # type: ignore[union-attr]
        plan = replace(plan, meta=tuple((k, v) for k, v in plan.meta if k != "defaults")
                       + (("defaults", old + record),))
    return Completion(plan, tuple(applied), still_missing(plan, superclasses))


def still_missing(plan: Plan, superclasses: Superclasses | None = None) -> tuple[StillMissing, ...]:
    """Every :class:`Missing` marker left in a goal statement, and every direction still without
    a landmark (process-module defaults such as "a free arm" are chosen when the action runs and
    are not gaps of the plan)."""
    out = []
    for g in plan.find_type(Goal):
        for m in dict.fromkeys(_missing_in(g.goal)):  # type: ignore[attr-defined]
            out.append(StillMissing(g.id, m.role, m.reason))
    for g in placement_goals(plan):
        for gap in _direction_gaps(g, superclasses):
            out.append(StillMissing(g.id, "landmark", f"{gap.words['direction']} gives a direction but no landmark"))
    return tuple(out)


def _missing_in(value: object) -> Iterator[Missing]:
    if isinstance(value, Missing):
        yield value
    elif isinstance(value, (Designator, tuple)):
        yield from (m for m in iter_values(value) if isinstance(m, Missing))  # type: ignore[arg-type]
    elif isinstance(value, (Occasion, GoalSpec)):
        for f in fields(value):
            yield from _missing_in(getattr(value, f.name))
