"""Plan nodes: goals, control structures and process-module actions (paper 001 §4.1-4.2).

A plan is a tree of immutable nodes.  Every node carries

* ``id`` -- stable and content-independent: assigned at creation, kept by every rewrite
  (``dataclasses.replace`` keeps it), so the projection can log per node and the planner can
  say which node a flaw came from across plan versions;
* ``label`` -- a short human-readable name (the path segment, see :class:`app.planlib.tree.Plan`);
* ``tags`` -- free markers transformation rules match on (``"action:put1"``, ``"trip"``);
* ``doc`` -- where the node came from (the instruction sentence), for explanations.

Control structures: :class:`Seq`, :class:`Par`, :class:`TryInOrder`,
:class:`WithFailureHandling` (retry with the next designator solution), :class:`ForEach`,
:class:`LikelyLet` (bindings filled by probcog before projection).  :class:`Goal` nodes state the
intention of their body; the leaves are :class:`Primitive` process-module actions.
"""
from __future__ import annotations

import uuid
from dataclasses import dataclass, field, fields, replace
from typing import ClassVar, Union

from app.importer.types import Quant
from app.planlib.designators import (ActionDesig, Designator, LocationDesig, Missing, ObjectDesig,
                                     Value, Var, check_value)
from app.planlib.errors import PlanStructureError
from app.planlib.occasions import GoalSpec


def new_id() -> str:
    """A fresh node id (random, so ids of separately built nodes never clash)."""
    return uuid.uuid4().hex[:12]


class IdGen:
    """Deterministic ids for builders (``n1``, ``n2`` ...): the same input gives the same plan JSON."""

    def __init__(self, prefix: str = "n") -> None:
        self.prefix, self.count = prefix, 0

    def __call__(self) -> str:
        self.count += 1
        return f"{self.prefix}{self.count}"


@dataclass(frozen=True)
class Node:
    """Base of every plan node."""

    kind: ClassVar[str] = "node"
    id: str = field(default_factory=new_id, kw_only=True)
    label: str = field(default="", kw_only=True)
    tags: tuple[str, ...] = field(default=(), kw_only=True)
    doc: str = field(default="", kw_only=True)

    def __post_init__(self) -> None:
        if not isinstance(self.id, str) or not self.id:
            raise PlanStructureError(f"{self.kind} node needs a non-empty string id, got {self.id!r}")
        if isinstance(self.tags, str) or not all(isinstance(t, str) for t in self.tags):
            raise PlanStructureError(f"{self.kind} node tags must be strings, got {self.tags!r}")
        object.__setattr__(self, "tags", tuple(sorted(set(self.tags))))
        for f in fields(self):
            if f.name in ("nodes",):
                v = getattr(self, f.name)
                if isinstance(v, list):
                    object.__setattr__(self, f.name, tuple(v))
                    v = tuple(v)
                if not all(isinstance(c, Node) for c in v):
                    raise PlanStructureError(f"{self.kind}.{f.name} must hold plan nodes, got {v!r}")
            elif f.name == "body":
                v = getattr(self, f.name)
                if v is not None and not isinstance(v, Node):
                    raise PlanStructureError(f"{self.kind}.body must be a plan node, got {v!r}")

    def children(self) -> tuple["Node", ...]:
        """The sub-plans, in execution order."""
        return ()

    def with_children(self, children: tuple["Node", ...]) -> "Node":
        """A copy (same id) with new children; returns ``self`` when nothing changed."""
        if children:
            raise PlanStructureError(f"{self.kind} node has no children")
        return self

    def name(self) -> str:
        return self.label or self.kind

    def tagged(self, *tags: str) -> "Node":
        return replace(self, tags=tuple(sorted(set(self.tags) | set(tags))))


# --- control structures ------------------------------------------------------------------
@dataclass(frozen=True)
class _Composite(Node):
    nodes: tuple[Node, ...] = ()

    def children(self) -> tuple[Node, ...]:
        return self.nodes

    def with_children(self, children: tuple[Node, ...]) -> Node:
        if len(children) == len(self.nodes) and all(a is b for a, b in zip(children, self.nodes)):
            return self
        return replace(self, nodes=tuple(children))


@dataclass(frozen=True)
class Seq(_Composite):
    """Run the sub-plans one after the other; fail as soon as one fails."""

    kind: ClassVar[str] = "seq"


@dataclass(frozen=True)
class Par(_Composite):
    """Run the sub-plans concurrently (RPL ``par``); succeed when all succeed."""

    kind: ClassVar[str] = "par"


@dataclass(frozen=True)
class TryInOrder(_Composite):
    """Try the alternatives in order until one succeeds (RPL ``try-in-order``)."""

    kind: ClassVar[str] = "try-in-order"


@dataclass(frozen=True)
class _Wrapper(Node):
    """A node with exactly one body."""

    def children(self) -> tuple[Node, ...]:
        body = getattr(self, "body")
        return () if body is None else (body,)

    def with_children(self, children: tuple[Node, ...]) -> Node:
        old = self.children()
        if len(children) == len(old) and all(a is b for a, b in zip(children, old)):
            return self
        if len(children) > 1:
            raise PlanStructureError(f"{self.kind} node has a single body, got {len(children)} children")
        return replace(self, body=children[0] if children else None)


@dataclass(frozen=True)
class WithFailureHandling(_Wrapper):
    """Run ``body``; on a failure of a kind in ``failures`` (all kinds when empty) ask the next
    solution of the designators named in ``advance`` (their ``ref``; all designators of the failed
    action when empty) and run ``body`` again, at most ``retries`` more times (paper 003)."""

    kind: ClassVar[str] = "with-failure-handling"
    body: Node | None = None
    retries: int = 3
    advance: tuple[str, ...] = ()
    failures: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.retries, int) or self.retries < 0:
            raise PlanStructureError(f"retries must be an integer >= 0, got {self.retries!r}")


@dataclass(frozen=True)
class ForEach(_Wrapper):
    """Run ``body`` once per item of ``items`` with ``vars`` bound to it.

    ``items`` is a tuple of values (one value per var, or a tuple of values when several vars),
    a :class:`Var` bound later (a schema parameter), or an object designator with quantifier
    ``all`` resolved against the belief state (``(all objects (type Cup) (in cupboard))``)."""

    kind: ClassVar[str] = "for-each"
    vars: tuple[str, ...] = ()
    items: Value = ()
    body: Node | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.vars or not all(isinstance(v, str) and v.startswith("?") for v in self.vars):
            raise PlanStructureError(f"for-each needs variables written '?name', got {self.vars!r}")
        object.__setattr__(self, "items", check_value(self.items, "for-each items"))
        if isinstance(self.items, Designator) and self.items.quantifier != "all":
            raise PlanStructureError("for-each over a designator needs quantifier 'all'")


@dataclass(frozen=True)
class LikelyLetSpec:
    """What to ask probcog: the most likely values of ``vars`` given ``evidence``.

    ``query`` holds atom patterns with the variables (``sitsAtIn(Anna, ?seat-anna, ?meal)``),
    ``evidence`` ground atoms (``takesPartIn(Anna, M)``); ``model`` names the model the pipeline
    loads.  ``mode`` is ``most-likely`` (the argmax per variable) or ``threshold`` (every value whose
    probability is at least ``threshold``, as a tuple: "which utensils").  ``args`` are named
    inputs (``("persons", ("Anna", "Bert"))``), plan variables there are bound by instantiation."""

    vars: tuple[str, ...]
    query: tuple[str, ...]
    evidence: tuple[str, ...] = ()
    model: str = ""
    mode: str = "most-likely"
    threshold: float | None = None
    args: tuple[tuple[str, Value], ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "args", tuple((k, check_value(v, f"likely-let arg {k}")) for k, v in self.args))
        if self.mode not in ("most-likely", "threshold"):
            raise PlanStructureError(f"likely-let mode must be most-likely or threshold, got {self.mode!r}")
        if self.mode == "threshold" and self.threshold is None:
            raise PlanStructureError("likely-let mode 'threshold' needs a threshold")
        if not self.vars or not all(v.startswith("?") for v in self.vars):
            raise PlanStructureError(f"likely-let needs variables written '?name', got {self.vars!r}")


@dataclass(frozen=True)
class LikelyLet(_Wrapper):
    """``(likely-let ((?seat (sitsAtIn Anna ?seat M))) body)``: variables whose values probcog
    infers.  ``bindings`` is ``None`` until :func:`app.planlib.tree.bind_likely_lets` fills it (and
    substitutes the values into ``body``); an unbound likely-let cannot be projected."""

    kind: ClassVar[str] = "likely-let"
    spec: LikelyLetSpec | None = None
    body: Node | None = None
    bindings: tuple[tuple[str, Value], ...] | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.spec, LikelyLetSpec):
            raise PlanStructureError(f"likely-let needs a LikelyLetSpec, got {self.spec!r}")


@dataclass(frozen=True)
class Goal(_Wrapper):
    """A goal statement and the sub-plan that achieves it (``None``: not expanded yet / no method)."""

    kind: ClassVar[str] = "goal"
    goal: GoalSpec | None = None
    body: Node | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.goal, GoalSpec):
            raise PlanStructureError(f"goal node needs a goal statement, got {self.goal!r}")

    def name(self) -> str:
        return self.label or str(self.goal.name).lower()


# --- process-module actions --------------------------------------------------------------
Obj = Union[ObjectDesig, Var, Missing]
LocParam = Union[LocationDesig, Var, Missing]
Arm = Union[str, Var, Missing]
Amount = Union[Quant, Missing, None]
_PARAM_TYPES: dict[str, tuple[type, ...]] = {
    "to": (LocationDesig, Var, Missing), "at": (LocationDesig, Var, Missing),
    "arm": (str, Var, Missing), "amount": (Quant, Missing, Var, type(None)),
    "duration": (Quant, Missing, Var, type(None)), "instrument": (ObjectDesig, Var, Missing, type(None)),
    "source": (ObjectDesig, Var, Missing, type(None))}

FREE_ARM = Missing("arm", "a free arm, chosen when the action runs")


@dataclass(frozen=True)
class Primitive(Node):
    """A leaf run by a process module (``process``); its parameters are designators."""

    kind: ClassVar[str] = "primitive"
    verb: ClassVar[str] = "primitive"
    process: ClassVar[str] = ""

    def __post_init__(self) -> None:
        super().__post_init__()
        for key, value in self.params():
            allowed = _PARAM_TYPES.get(key, (ObjectDesig, Var, Missing))
            if not isinstance(value, allowed):
                names = "/".join(t.__name__ for t in allowed)
                raise PlanStructureError(f"{self.verb}.{key} must be a {names}, got {value!r}")

    def params(self) -> tuple[tuple[str, object], ...]:
        base = {"id", "label", "tags", "doc"}
        return tuple((f.name, getattr(self, f.name)) for f in fields(self) if f.name not in base)

    def action_designator(self) -> ActionDesig:
        """``(an action (type picking-up) (object ...) (arm ...))``, for rendering and rules."""
        return ActionDesig((("type", self.verb),) + tuple(
            ("object" if k == "obj" else k, v) for k, v in self.params() if v is not None))

    def name(self) -> str:
        return self.label or self.verb


@dataclass(frozen=True)
class Navigate(Primitive):
    verb: ClassVar[str] = "navigate"
    process: ClassVar[str] = "navigation"
    to: LocParam = Missing("to", "no goal location")


@dataclass(frozen=True)
class Detect(Primitive):
    """Perceive: anchor an object designator to a percept (``perceive``)."""

    verb: ClassVar[str] = "perceive"
    process: ClassVar[str] = "perception"
    obj: Obj = Missing("obj", "no object")


@dataclass(frozen=True)
class PickUp(Primitive):
    verb: ClassVar[str] = "pick-up"
    process: ClassVar[str] = "manipulation"
    obj: Obj = Missing("obj", "no object")
    arm: Arm = FREE_ARM


@dataclass(frozen=True)
class PutDown(Primitive):
    verb: ClassVar[str] = "put-down"
    process: ClassVar[str] = "manipulation"
    obj: Obj = Missing("obj", "no object")
    at: LocParam = Missing("at", "no location")
    arm: Arm = FREE_ARM


@dataclass(frozen=True)
class Open(Primitive):
    verb: ClassVar[str] = "open"
    process: ClassVar[str] = "manipulation"
    obj: Obj = Missing("obj", "no object")


@dataclass(frozen=True)
class Close(Primitive):
    verb: ClassVar[str] = "close"
    process: ClassVar[str] = "manipulation"
    obj: Obj = Missing("obj", "no object")


@dataclass(frozen=True)
class TurnOn(Primitive):
    verb: ClassVar[str] = "turn-on"
    process: ClassVar[str] = "manipulation"
    obj: Obj = Missing("obj", "no device")


@dataclass(frozen=True)
class TurnOff(Primitive):
    verb: ClassVar[str] = "turn-off"
    process: ClassVar[str] = "manipulation"
    obj: Obj = Missing("obj", "no device")


@dataclass(frozen=True)
class Fill(Primitive):
    """Fill the held ``container`` with ``content`` (from ``source``: a faucet, a package)."""

    verb: ClassVar[str] = "fill"
    process: ClassVar[str] = "manipulation"
    container: Obj = Missing("container", "no container")
    content: Obj = Missing("content", "no content")
    amount: Amount = None
    source: Obj | None = None


@dataclass(frozen=True)
class Pour(Primitive):
    """Pour from the held ``source`` container into ``target``."""

    verb: ClassVar[str] = "pour"
    process: ClassVar[str] = "manipulation"
    source: Obj = Missing("source", "no container to pour from")
    target: Obj = Missing("target", "no container to pour into")
    amount: Amount = None


@dataclass(frozen=True)
class Stir(Primitive):
    verb: ClassVar[str] = "stir"
    process: ClassVar[str] = "manipulation"
    container: Obj = Missing("container", "no container")
    instrument: Obj | None = None
    duration: Amount = None


@dataclass(frozen=True)
class Flip(Primitive):
    verb: ClassVar[str] = "flip"
    process: ClassVar[str] = "manipulation"
    obj: Obj = Missing("obj", "no object")
    instrument: Obj | None = None


@dataclass(frozen=True)
class Wait(Primitive):
    verb: ClassVar[str] = "wait"
    process: ClassVar[str] = "wait"
    duration: Amount = Missing("duration", "no duration")


PRIMITIVE_TYPES: dict[str, type[Primitive]] = {c.verb: c for c in (
    Navigate, Detect, PickUp, PutDown, Open, Close, TurnOn, TurnOff, Fill, Pour, Stir, Flip, Wait)}
NODE_TYPES: dict[str, type[Node]] = {c.__name__: c for c in (
    Seq, Par, TryInOrder, WithFailureHandling, ForEach, LikelyLet, Goal, *PRIMITIVE_TYPES.values())}
