"""Plans from formal instructions (paper 001 §3.4): ``FormalHowTo`` -> the "almost working" plan.

Each :class:`ActionInstance` becomes a goal whose designators are built from its roles
(objectActedOn, the spatial relations of purposeOf-Generic, instruments, amounts, durations); the
how-to becomes ``(methodForAction task ...)``, a goal over the sequence of those goals.  What the
text does not say stays an explicit :class:`Missing` marker for probcog or defaults to fill.
The concept -> goal table is ``data/concepts.yaml``; concepts it lacks are looked up through
their ontology superclasses.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence

from app.importer.types import ActionInstance, FormalHowTo, ObjectInstance, SpatialRelation
from app.planlib.designators import (ActionDesig, Designator, LocationDesig, Missing, ObjectDesig, Value,
                                     region_of)
from app.planlib.errors import GenerationError, MethodError
from app.planlib.methods import goal_node
from app.planlib.occasions import (Achieve, Contains, GoalSpec, IsOpen, Loc, Not, ObjectInHand, Perceive,
                                   Perform, SwitchedOn)
from app.planlib.plan import Goal, IdGen, Node, Seq
from app.planlib.tree import Plan
from app.planlib.vocab import load_data

Superclasses = Callable[[str], Iterable[str]]


def kb_superclasses() -> Superclasses | None:
    """Superclasses of a concept from the project ontology (``None`` if the kb cannot say)."""
    try:
        from app.kb.ontology import load_ontology
    except ImportError:
        return None
    onto = load_ontology()
    return lambda concept: onto.superclasses(concept) if onto.has_class(concept) else ()


def concept_entry(concept: str, superclasses: Superclasses | None = None) -> dict | None:
    """The concepts.yaml entry of a concept, or of its nearest listed superclass."""
    table = load_data("concepts.yaml")
    if concept in table:
        return table[concept]
    for sup in (superclasses(concept) if superclasses else ()):
        if sup in table:
            return table[sup]
    return None


# --- designators from roles --------------------------------------------------------------
def _regions() -> frozenset[str]:
    return frozenset(load_data("regions.yaml").get("regions", ()))


def object_designator(inst: ObjectInstance, known: Mapping[str, Designator] | None = None) -> Designator:
    """``(isa cup1 DrinkingMug)`` -> ``(an object (type DrinkingMug) (lemma cup))`` (ref ``cup1``);
    a region noun ("center" part_of placemat1) -> ``(a location (region center) (of placemat))``.

    A co-referring mention ("it", "the plate" again) of an instance in ``known`` gets the very
    designator of its first mention, so one entity has one description throughout the plan."""
    if known is not None and inst.id in known:
        return known[inst.id]
    if inst.lemma in _regions():
        of: Value = object_designator(inst.part_of, known) if inst.part_of is not None else \
            Missing("of", f"the {inst.lemma} of what is not said")
        return region_of(inst.lemma, of, tuple(inst.properties), ref=inst.id)
    type_: Value = inst.concept if inst.concept else Missing("type", f"no ontology concept for {inst.lemma!r}")
    props: list[tuple[str, Value]] = [("type", type_), ("lemma", inst.lemma)]
    props += [("property", p) for p in inst.properties]
    if inst.part_of is not None:
        props.append(("part-of", object_designator(inst.part_of, known)))
    return ObjectDesig(tuple(props), quantifier="the" if inst.coref else "a", ref=inst.id)


def mentions(howto: FormalHowTo) -> dict[str, Designator]:
    """Instance id -> the designator of its first full (non-coreferring) mention in the how-to."""
    known: dict[str, Designator] = {}

    def visit(inst: ObjectInstance | None) -> None:
        if inst is None:
            return
        visit(inst.part_of)
        if not inst.coref and inst.id not in known:
            known[inst.id] = object_designator(inst, known)

    for inst in howto.task_args:
        visit(inst)
    for a in howto.actions:
        for inst in (*a.object_acted_on, *a.instrument, *a.from_location, *(r.ground for r in a.purpose)):
            visit(inst)
    return known


Designate = Callable[[ObjectInstance], Designator]


def location_designator(relations: Sequence[SpatialRelation], des: Designate = object_designator,
                        ref: str | None = None) -> LocationDesig | Missing:
    """The conjunction of the post-condition relations: ``(a location (toTheLeftOf ...) ...)``."""
    if not relations:
        return Missing("purposeOf-Generic", "the instruction does not say where")
    return LocationDesig(tuple((r.relation, des(r.ground)) for r in relations), ref=ref)


def _objects(action: ActionInstance, des: Designate) -> list[Value]:
    objs = [des(o) for o in action.object_acted_on]
    return objs or [Missing("objectActedOn", "the instruction names no object")]


def _as_object(value: Value, role: str) -> Value:
    if isinstance(value, LocationDesig):  # "put it in the middle" as an object: not a physical thing
        return Missing(role, f"{value.describe()} is a region, not an object")
    return value


# --- goal builders (one per ``goal:`` name in concepts.yaml) ------------------------------
def _place(a: ActionInstance, entry: dict, des: Designate) -> list[GoalSpec]:
    loc = location_designator(a.purpose, des, ref=f"{a.id}-goal-location")
    return [Achieve(Loc(_as_object(o, "objectActedOn"), loc)) for o in _objects(a, des)]


Builder = Callable[[ActionInstance, dict, Designate], list[GoalSpec]]


def _unary(make: Callable[[Value], GoalSpec]) -> Builder:
    return lambda a, entry, des: [make(_as_object(o, "objectActedOn")) for o in _objects(a, des)]


def _content(a: ActionInstance, des: Designate) -> Value:
    if a.instrument:
        return des(a.instrument[0])
    of = next((q.of for q in a.amounts if q.of), None)
    if of:
        return ObjectDesig((("type", Missing("type", f"no concept for {of!r}")), ("lemma", of)))
    return Missing("content", "the instruction does not say what to fill in")


def _fill(a: ActionInstance, entry: dict, des: Designate) -> list[GoalSpec]:
    amount = a.amounts[0] if a.amounts else None
    return [Achieve(Contains(_as_object(o, "objectActedOn"), _content(a, des), amount)) for o in _objects(a, des)]


def _pour(a: ActionInstance, entry: dict, des: Designate) -> list[GoalSpec]:
    target = des(a.purpose[0].ground) if a.purpose else \
        Missing("purposeOf-Generic", "the instruction does not say where to pour")
    amount = a.amounts[0] if a.amounts else None
    return [Achieve(Contains(_as_object(target, "purposeOf-Generic"), _as_object(o, "objectActedOn"), amount))
            for o in _objects(a, des)]


def _perform(a: ActionInstance, entry: dict, des: Designate) -> list[GoalSpec]:
    action_type = entry.get("action") or a.concept
    out = []
    objects: list[Value] = _objects(a, des) if a.object_acted_on or entry.get("needs_object", True) else [None]
    for o in objects:
        props: list[tuple[str, Value]] = [("type", action_type), ("concept", a.concept)]
        if o is not None:
            props.append(("object", o))
        props += [("instrument", des(i)) for i in a.instrument]
        if a.duration is not None:
            props.append(("duration", a.duration))
        elif action_type == "waiting":
            props.append(("duration", Missing("duration", "the instruction gives no duration")))
        props += [("amount", q) for q in a.amounts]
        if a.purpose:
            props.append(("location", location_designator(a.purpose, des)))
        out.append(Perform(ActionDesig(tuple(props), ref=a.id)))
    return out


BUILDERS: dict[str, Builder] = {
    "place": _place,
    "hold": _unary(lambda o: Achieve(ObjectInHand(o))),
    "open": _unary(lambda o: Achieve(IsOpen(o))),
    "close": _unary(lambda o: Achieve(Not(IsOpen(o)))),
    "switch-on": _unary(lambda o: Achieve(SwitchedOn(o))),
    "switch-off": _unary(lambda o: Achieve(Not(SwitchedOn(o)))),
    "fill": _fill,
    "pour": _pour,
    "perceive": _unary(lambda o: Perceive(o)),
    "perform": _perform,
}


def goals_for_action(action: ActionInstance, ids: IdGen, superclasses: Superclasses | None = None,
                     des: Designate = object_designator) -> tuple[Goal, ...]:
    """The goal node(s) of one action instance (one per object acted on), methods expanded."""
    entry = concept_entry(action.concept, superclasses)
    tags = [f"action:{action.id}", f"concept:{action.concept}", f"step:{action.step_index}"]
    tags += [f"missing:{r}" for r in action.missing_roles]
    doc = action.text + (f" [when: {action.condition}]" if action.condition else "")
    if entry is None or entry.get("goal") == "none":  # no method: an explicit gap
        spec = Perform(ActionDesig((("type", action.concept), ("object", _objects(action, des)[0])), ref=action.id))
        return (goal_node(spec, ids, tags=tuple(tags), doc=doc, label=f"{action.concept}({action.id})"),)
    builder = BUILDERS.get(entry.get("goal", ""))
    if builder is None:
        raise MethodError(f"concepts.yaml: {action.concept} names unknown goal builder {entry.get('goal')!r}")
    specs = builder(action, entry, des)
    return tuple(goal_node(s, ids, entry.get("method"), tags=tuple(tags), doc=doc) for s in specs)


def plan_from_howto(howto: FormalHowTo, superclasses: Superclasses | None = None) -> Plan:
    """``(methodForAction (task args) (actionSequence ...))`` -> the generated plan.

    Negated actions ("do not stir") are not plan steps; they are listed in the plan's meta."""
    if not isinstance(howto, FormalHowTo):
        raise GenerationError(f"plan_from_howto wants a FormalHowTo, got {type(howto).__name__}")
    if not howto.task:
        raise GenerationError(f"the how-to {howto.title!r} has no task concept")
    ids = IdGen()
    superclasses = superclasses if superclasses is not None else kb_superclasses()
    known = mentions(howto)

    def des(inst: ObjectInstance) -> Designator:
        return object_designator(inst, known)

    steps: list[Node] = []
    skipped = []
    for action in howto.actions:
        if action.negated:
            skipped.append(action.id)
            continue
        steps.extend(goals_for_action(action, ids, superclasses, des))
    args = tuple(("object", des(o)) for o in howto.task_args)
    top = Perform(ActionDesig((("type", howto.task),) + args))
    root = Goal(top, Seq(tuple(steps), id=ids(), label="actionSequence"), id=ids(),
                label=f"methodForAction {howto.task}", tags=("method-for-action",), doc=howto.title)
    meta: list[tuple[str, Value]] = [("title", howto.title)]
    if howto.source:
        meta.append(("source", howto.source))
    if skipped:
        meta.append(("negated-actions", tuple(skipped)))
    return Plan(root, task=howto.task, meta=tuple(meta))
