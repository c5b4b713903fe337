"""Plan failures: what a process module signals when an action cannot be done (cf. pycram's failures).

They are raised inside the interpreter, caught by failure-handling control structures, and recorded
in the task log by class name; they never escape :func:`app.projection.project`.
"""
from __future__ import annotations


class PlanFailure(Exception):
    """Base class of every failure of a projected action; ``time`` is when it was noticed."""

    def __init__(self, message: str = "", time: float | None = None) -> None:
        super().__init__(message)
        self.time = time


class ObjectNotFound(PlanFailure):
    """Perception did not see the object (out of view, occluded, behind a closed door)."""


class DesignatorUnresolved(PlanFailure):
    """No (further) solution for a designator in the current belief state."""


class NavigationFailure(PlanFailure):
    """The base could not reach the goal pose."""


class NoPath(NavigationFailure):
    """No collision-free path on the belief map."""


class BlockedByObstacle(NavigationFailure):
    """The base ran into something it cannot push (a table, a wall) while following the path."""


class ManipulationFailure(PlanFailure):
    """An arm action failed."""


class Unreachable(ManipulationFailure):
    """The target is outside the arm's reach from the current base pose."""


class GripperOccupied(ManipulationFailure):
    """The gripper(s) the action needs already hold something."""


class ObjectNotInHand(ManipulationFailure):
    """Putting down an object the robot does not hold."""


class PayloadExceeded(ManipulationFailure):
    """The object (with everything standing on it) is heavier than the arm(s) may carry."""


class NotGraspable(ManipulationFailure):
    """Something stands on the object, or it is inside a closed container."""


class PlacementFailure(ManipulationFailure):
    """The put-down pose is not free or not supported."""


class DeviceFailure(PlanFailure):
    """A device or material action failed (door already open, no liquid to pour, ...)."""
