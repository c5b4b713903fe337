"""Goal methods: the plan library's generic plans (paper 001 §4.1; HTN methods, paper 002).

Which method achieves which goal is data (``data/methods.yaml``); a method is a small expansion
function registered here by name, ``fn(spec, ids) -> body``.  Sub-goals are expanded by their own
methods, so every process-module action ends up below the chain of goals it serves, e.g.
``navigate (to reach cup)`` < ``Achieve(ObjectInHand(cup))`` < ``Achieve(Loc(cup, table))``.
Failure handling follows paper 003: navigation and grasping are retried with the next solution
of their location designator.
"""
from __future__ import annotations

from collections.abc import Callable

from app.planlib.designators import (ActionDesig, LocationDesig, Missing, ObjectDesig, Value, Var,
                                     an_object, to_reach, to_see)
from app.planlib.errors import MethodError
from app.planlib.occasions import (ROBOT, Achieve, Contains, GoalSpec, Loc, Not, ObjectInHand, Perceive,
                                   Perform)
from app.planlib.plan import (FREE_ARM, Close, Detect, Fill, Flip, Goal, IdGen, Navigate, Node, Open,
                              PickUp, Pour, PutDown, Seq, Stir, TurnOff, TurnOn, Wait,
                              WithFailureHandling)
from app.planlib.vocab import load_data

Expansion = Callable[[GoalSpec, IdGen], Node]
METHODS: dict[str, Expansion] = {}
#: how often navigation/grasping is retried with the next designator solution
RETRIES = 2


def method(name: str) -> Callable[[Expansion], Expansion]:
    def register(fn: Expansion) -> Expansion:
        METHODS[name] = fn
        return fn
    return register


def goal_key(spec: GoalSpec) -> str:
    """``Achieve/Loc``, ``Achieve/Not/IsOpen``, ``Perceive``, ``Perform/stirring``."""
    if isinstance(spec, Achieve):
        occ, parts = spec.occasion, ["Achieve"]
        while isinstance(occ, Not):
            parts.append("Not")
            occ = occ.occasion
        return "/".join(parts + [occ.name])
    if isinstance(spec, Perform):
        return f"Perform/{spec.action.type}"
    return spec.name


def method_for(spec: GoalSpec) -> str | None:
    """The name of the default method of a goal (``None`` when the library has none)."""
    name = load_data("methods.yaml").get(goal_key(spec))
    if name is not None and name not in METHODS:
        raise MethodError(f"methods.yaml names method {name!r} for {goal_key(spec)}, which is not defined")
    return name


def _ref(value: Value) -> str:
    return getattr(value, "ref", None) or (value.name if isinstance(value, Var) else "")


def goal_node(spec: GoalSpec, ids: IdGen, method_name: str | None = None, **node: object) -> Goal:
    """A goal node with its body expanded by ``method_name`` (default: :func:`method_for`).

    A goal without a method gets no body and the tag ``no-method``: an explicit gap."""
    name = method_name or method_for(spec)
    gid = ids()
    tags = tuple(node.pop("tags", ()))  # type: ignore[arg-type]
    if name is None:
        return Goal(spec, None, id=gid, tags=tags + ("no-method",), **node)  # type: ignore[arg-type]
    if name not in METHODS:
        raise MethodError(f"no goal method named {name!r} (known: {', '.join(sorted(METHODS))})")
    subject = _goal_subject(spec)
    label = node.pop("label", None) or (f"{name}({subject})" if subject else name)
    return Goal(spec, METHODS[name](spec, ids), id=gid, label=label,  # type: ignore[arg-type]
                tags=tags + (f"method:{name}",), **node)  # type: ignore[arg-type]


def _goal_subject(spec: GoalSpec) -> str:
    if isinstance(spec, Achieve):
        occ = spec.occasion
        while isinstance(occ, Not):
            occ = occ.occasion
        return _ref(occ.objects()[0])
    if isinstance(spec, Perceive):
        return _ref(spec.obj)
    if isinstance(spec, Perform):
        return _ref(spec.action.get("object"))
    return ""


def _reach(target: Value) -> LocationDesig:
    return to_reach(target, ref=f"reach-{_ref(target)}" if _ref(target) else None)


def _retrying(body: Node, ids: IdGen, *designators: LocationDesig) -> WithFailureHandling:
    refs = tuple(d.ref for d in designators if d.ref)
    return WithFailureHandling(body, retries=RETRIES, advance=refs, id=ids())


def _obj_of(spec: GoalSpec) -> Value:
    if isinstance(spec, Achieve):
        return spec.occasion.objects()[0] if not isinstance(spec.occasion, Not) else \
            spec.occasion.occasion.objects()[0]
    raise MethodError(f"{goal_key(spec)} has no object")


@method("transport")
def transport(spec: GoalSpec, ids: IdGen) -> Node:
    """Achieve(Loc(obj, loc)): fetch obj, go where loc can be reached, put obj down there."""
    assert isinstance(spec, Achieve) and isinstance(spec.occasion, Loc)
    obj, loc = spec.occasion.obj, spec.occasion.loc
    if obj == ROBOT:
        return Navigate(loc, id=ids())
    reach = _reach(loc)
    return Seq((goal_node(Achieve(ObjectInHand(obj)), ids),
                _retrying(Seq((Navigate(reach, id=ids()), PutDown(obj, loc, FREE_ARM, id=ids())), id=ids()),
                          ids, reach)), id=ids())


@method("fetch")
def fetch(spec: GoalSpec, ids: IdGen) -> Node:
    """Achieve(ObjectInHand(obj)): find obj, go where it can be reached, pick it up with a free arm."""
    assert isinstance(spec, Achieve) and isinstance(spec.occasion, ObjectInHand)
    obj = spec.occasion.obj
    arm = spec.occasion.arm if spec.occasion.arm is not None else FREE_ARM
    reach = _reach(obj)
    return Seq((goal_node(Perceive(obj), ids),
                _retrying(Seq((Navigate(reach, id=ids()), PickUp(obj, arm, id=ids())), id=ids()),
                          ids, reach)), id=ids())


@method("find")
def find(spec: GoalSpec, ids: IdGen) -> Node:
    """Perceive(obj): go where obj is likely visible (its likely location), perceive it."""
    assert isinstance(spec, Perceive)
    see = to_see(spec.obj, ref=f"see-{_ref(spec.obj)}" if _ref(spec.obj) else None)
    return _retrying(Seq((Navigate(see, id=ids()), Detect(spec.obj, id=ids())), id=ids()), ids, see)


def _device_method(action: type) -> Expansion:
    def expand(spec: GoalSpec, ids: IdGen) -> Node:
        obj = _obj_of(spec)
        reach = _reach(obj)
        return Seq((Navigate(reach, id=ids()), action(obj, id=ids())), id=ids())
    expand.__doc__ = f"go where the object can be reached, {action.verb} it"
    return expand


method("open")(_device_method(Open))
method("close")(_device_method(Close))
method("switch-on")(_device_method(TurnOn))
method("switch-off")(_device_method(TurnOff))


def _source_of(content: Value) -> ObjectDesig:
    return an_object(Missing("type", "where the content comes from (faucet, package)"),
                     ("source-of", content),
                     ref=f"source-{_ref(content)}" if _ref(content) else None)


@method("fill")
def fill(spec: GoalSpec, ids: IdGen) -> Node:
    """Achieve(Contains(container, content)): hold the container under the content's source, fill."""
    assert isinstance(spec, Achieve) and isinstance(spec.occasion, Contains)
    occ = spec.occasion
    source = _source_of(occ.content)
    return Seq((goal_node(Achieve(ObjectInHand(occ.container)), ids),
                Navigate(_reach(source), id=ids()),
                Fill(occ.container, occ.content, occ.amount, source, id=ids())), id=ids())


@method("pour")
def pour(spec: GoalSpec, ids: IdGen) -> Node:
    """Achieve(Contains(target, content)) by pouring: hold what holds the content, go to the target, pour."""
    assert isinstance(spec, Achieve) and isinstance(spec.occasion, Contains)
    occ = spec.occasion
    return Seq((goal_node(Achieve(ObjectInHand(occ.content)), ids),
                Navigate(_reach(occ.container), id=ids()),
                Pour(occ.content, occ.container, occ.amount, id=ids())), id=ids())


def _tool_first(action: ActionDesig, ids: IdGen) -> list[Node]:
    tool = action.get("instrument")
    return [goal_node(Achieve(ObjectInHand(tool)), ids)] if isinstance(tool, (ObjectDesig, Var)) else []


@method("stir")
def stir(spec: GoalSpec, ids: IdGen) -> Node:
    """Perform stirring: hold the stirring tool, go to the container, stir (for the duration)."""
    assert isinstance(spec, Perform)
    a = spec.action
    target = a.get("object", Missing("objectActedOn", "nothing to stir"))
    tool = a.get("instrument", Missing("instrument", "no stirring tool given"))
    return Seq((*_tool_first(a, ids), Navigate(_reach(target), id=ids()),
                Stir(target, tool, a.get("duration"), id=ids())), id=ids())


@method("flip")
def flip(spec: GoalSpec, ids: IdGen) -> Node:
    """Perform flipping: hold the tool (a spatula) if any, go to the object, flip it."""
    assert isinstance(spec, Perform)
    a = spec.action
    target = a.get("object", Missing("objectActedOn", "nothing to flip"))
    return Seq((*_tool_first(a, ids), Navigate(_reach(target), id=ids()),
                Flip(target, a.get("instrument"), id=ids())), id=ids())


@method("wait")
def wait(spec: GoalSpec, ids: IdGen) -> Node:
    """Perform waiting: wait for the stated duration (a missing duration stays a marker)."""
    assert isinstance(spec, Perform)
    return Wait(spec.action.get("duration", Missing("duration", "the instruction gives no duration")),
                id=ids())


__all__ = ["METHODS", "RETRIES", "method", "goal_key", "method_for", "goal_node"]
