"""What location designators resolve to: base poses for the robot and put-down poses for objects."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class BasePose:
    """Where the robot stands: x, y, heading (radians)."""

    x: float
    y: float
    yaw: float

    def as_tuple(self) -> tuple[float, float, float]:
        return self.x, self.y, self.yaw


@dataclass(frozen=True)
class Placement:
    """Where an object goes: centre x, y and yaw on ``surface`` (a surface or object id, at height
    ``z``); ``refs`` are the landmarks the designator named (the object may touch them)."""

    x: float
    y: float
    yaw: float
    surface: str
    z: float
    refs: tuple[str, ...] = ()
    ceiling: float | None = None

    def point(self) -> tuple[float, float, float]:
        return self.x, self.y, self.z
