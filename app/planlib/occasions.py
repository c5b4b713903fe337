"""Occasions and goal statements (paper 001 §4.2, Table 1a).

An *occasion* is a state of the world that holds over a time interval; a *goal* states the
intention of a piece of plan: ``Achieve(Loc(cup, table))`` means "the code below is there to make
the cup be on the table".  The projection evaluates occasions on its trace (``Holds(occ, t)``) and
the planner asks for the goal chain of a node to learn why the robot does something.

Beyond Table 1a, the plan library needs a few device/container states to state the purpose of the
other action concepts (opening, turning on, filling): :class:`IsOpen`, :class:`SwitchedOn`,
:class:`Contains`, and :class:`Not` for their negation (closing, turning off).
"""
from __future__ import annotations

from dataclasses import dataclass, fields
from typing import ClassVar, Union

from app.importer.types import Quant
from app.planlib.designators import (ActionDesig, LocationDesig, Missing, ObjectDesig,
                                     Var, describe)
from app.planlib.errors import DesignatorError

#: the robot itself, as the object of ``Loc(ROBOT, loc)`` and ``Moving(ROBOT)``
ROBOT = ObjectDesig((("type", "Robot"),), quantifier="the", ref="robot")

ObjArg = Union[ObjectDesig, Var, Missing]
LocArg = Union[LocationDesig, Var, Missing]


def _check(value: object, allowed: tuple[type, ...], what: str) -> None:
    if not isinstance(value, allowed):
        names = "/".join(t.__name__ for t in allowed)
        raise DesignatorError(f"{what} must be a {names}, got {type(value).__name__}: {value!r}")


@dataclass(frozen=True)
class Occasion:
    """Base of occasion statements; :meth:`objects` lists the designators it is about."""

    name: ClassVar[str] = "occasion"

    def objects(self) -> tuple[object, ...]:
        return tuple(getattr(self, f.name) for f in fields(self))

    def __post_init__(self) -> None:
        for f, v in zip((f.name for f in fields(self)), self.objects()):
            if f in ("arm", "amount"):
                continue
            allowed = (LocationDesig, Var, Missing) if f == "loc" else (
                (Occasion,) if f == "occasion" else (ObjectDesig, Var, Missing))
            _check(v, allowed, f"{self.name}.{f}")

    def __str__(self) -> str:
        args = " ".join(str(a) for a in self.objects() if a is not None)
        return f"({self.name} {args})"

    def describe(self) -> str:
        return f"{self.name}(" + ", ".join(describe(a) for a in self.objects() if a is not None) + ")"


@dataclass(frozen=True)
class Loc(Occasion):
    """``Loc(obj, loc)``: the object (or :data:`ROBOT`) is at the location."""

    name: ClassVar[str] = "Loc"
    obj: ObjArg
    loc: LocArg

    def describe(self) -> str:
        return f"{describe(self.obj)} {describe(self.loc)}"


@dataclass(frozen=True)
class ObjectInHand(Occasion):
    """The object is carried by the robot (in ``arm`` when it matters)."""

    name: ClassVar[str] = "ObjectInHand"
    obj: ObjArg
    arm: str | Missing | Var | None = None


@dataclass(frozen=True)
class Contact(Occasion):
    """Two objects are currently colliding."""

    name: ClassVar[str] = "Contact"
    obj1: ObjArg
    obj2: ObjArg


@dataclass(frozen=True)
class Supporting(Occasion):
    """``bottom`` supports ``top`` (``top`` is standing on ``bottom``)."""

    name: ClassVar[str] = "Supporting"
    bottom: ObjArg
    top: ObjArg


@dataclass(frozen=True)
class Attached(Occasion):
    """The two objects are attached to each other."""

    name: ClassVar[str] = "Attached"
    obj1: ObjArg
    obj2: ObjArg


@dataclass(frozen=True)
class ObjectVisible(Occasion):
    """The object is visible to the robot."""

    name: ClassVar[str] = "ObjectVisible"
    obj: ObjArg


@dataclass(frozen=True)
class Moving(Occasion):
    """The object (or the robot) is moving."""

    name: ClassVar[str] = "Moving"
    obj: ObjArg


@dataclass(frozen=True)
class IsOpen(Occasion):
    """A container or its door (cupboard, drawer, fridge) is open."""

    name: ClassVar[str] = "IsOpen"
    obj: ObjArg


@dataclass(frozen=True)
class SwitchedOn(Occasion):
    """A powered device (stove, toaster, faucet) is switched on."""

    name: ClassVar[str] = "SwitchedOn"
    obj: ObjArg


@dataclass(frozen=True)
class Contains(Occasion):
    """``container`` holds ``content`` (an ``amount`` of it, when stated)."""

    name: ClassVar[str] = "Contains"
    container: ObjArg
    content: ObjArg
    amount: Quant | Missing | None = None


@dataclass(frozen=True)
class Not(Occasion):
    """The negated occasion: ``Achieve(Not(IsOpen(cupboard)))`` closes the cupboard."""

    name: ClassVar[str] = "Not"
    occasion: Occasion


# --- goal statements ---------------------------------------------------------------------
@dataclass(frozen=True)
class GoalSpec:
    """Base of goal statements (what a :class:`app.planlib.plan.Goal` node intends)."""

    name: ClassVar[str] = "goal"


@dataclass(frozen=True)
class Achieve(GoalSpec):
    """Make ``occasion`` hold (if it does not already)."""

    name: ClassVar[str] = "Achieve"
    occasion: Occasion

    def __post_init__(self) -> None:
        _check(self.occasion, (Occasion,), "Achieve.occasion")

    def __str__(self) -> str:
        return f"(achieve {self.occasion})"


@dataclass(frozen=True)
class Perceive(GoalSpec):
    """Find the object and anchor its designator to a percept."""

    name: ClassVar[str] = "Perceive"
    obj: ObjArg

    def __post_init__(self) -> None:
        _check(self.obj, (ObjectDesig, Var, Missing), "Perceive.obj")

    def __str__(self) -> str:
        return f"(perceive {self.obj})"


@dataclass(frozen=True)
class Perform(GoalSpec):
    """Perform an action designator (CRAM's ``perform``): for actions with no state to achieve
    (waiting, stirring) and for the top-level ``(methodForAction task ...)``."""

    name: ClassVar[str] = "Perform"
    action: ActionDesig

    def __post_init__(self) -> None:
        _check(self.action, (ActionDesig,), "Perform.action")

    def __str__(self) -> str:
        return f"(perform {self.action})"


OCCASION_TYPES: dict[str, type[Occasion]] = {c.name: c for c in (
    Loc, ObjectInHand, Contact, Supporting, Attached, ObjectVisible, Moving, IsOpen, SwitchedOn,
    Contains, Not)}
GOAL_TYPES: dict[str, type[GoalSpec]] = {c.name: c for c in (Achieve, Perceive, Perform)}

__all__ = ["ROBOT", "Occasion", "Loc", "ObjectInHand", "Contact", "Supporting", "Attached",
           "ObjectVisible", "Moving", "IsOpen", "SwitchedOn", "Contains", "Not", "GoalSpec",
           "Achieve", "Perceive", "Perform", "OCCASION_TYPES", "GOAL_TYPES"]
