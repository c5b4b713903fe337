"""The projected robot (a PR2): geometry from ``robot.yaml``, durations from ``durations.yaml``.

Both files give every figure with its source; this module only reads them and offers the few
computations the process modules share (motion-profile times, reach tests, carry poses).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from importlib import resources

import yaml

from app.projection import furniture as fz
from app.projection.errors import ProjectionError
from app.projection.kbview import is_a


def _load(name: str) -> dict:
    try:
        data = yaml.safe_load(resources.files("app.projection").joinpath(name).read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ProjectionError(f"cannot read projection data file {name}: {exc}") from exc
    return data


def _values(tree: dict) -> dict:
    """``{key: {value: v, unit, source}}`` (nested one level or flat) -> ``{key: v}``."""
    out = {}
    for k, v in tree.items():
        if isinstance(v, dict) and "value" in v:
            out[k] = v["value"]
        elif isinstance(v, dict):
            out.update(_values(v))
    return out


@dataclass(frozen=True)
class Durations:
    forward_speed: float
    sideways_speed: float
    backward_speed: float
    rotation_speed: float
    acceleration: float
    rotation_accel: float
    goal_overhead: float
    detect: float
    pick_up: float
    pick_up_both: float
    put_down: float
    put_down_both: float
    per_stacked: float
    open_door: float
    close_door: float
    open_drawer: float
    close_drawer: float
    turn_on: float
    turn_off: float
    flip: float
    stir_stroke: float
    stir_default_strokes: int
    fill_overhead: float
    tap_flow: float
    pour_overhead: float
    pour_flow: float
    default_amount: float


def profile_time(distance: float, vmax: float, amax: float) -> float:
    """Time to cover ``distance`` from rest to rest with a trapezoidal velocity profile."""
    d = abs(distance)
    if d <= vmax * vmax / amax:                       # triangular: never reaches vmax
        return 2.0 * math.sqrt(d / amax)
    return d / vmax + vmax / amax


def profile_position(t: float, distance: float, vmax: float, amax: float) -> float:
    """Distance covered after ``t`` seconds on the profile of :func:`profile_time`."""
    total = profile_time(distance, vmax, amax)
    t = min(max(t, 0.0), total)
    ta = min(vmax / amax, total / 2)
    vpeak = amax * ta
    if t <= ta:
        return 0.5 * amax * t * t
    if t <= total - ta:
        return 0.5 * amax * ta * ta + vpeak * (t - ta)
    rest = total - t
    return distance - 0.5 * amax * rest * rest


@dataclass(frozen=True)
class RobotModel:
    name: str
    footprint: float
    base_height: float
    torso: tuple[float, float, float]
    torso_offset: float
    shoulder_x: float
    shoulder_y: float
    shoulder_z: tuple[float, float]
    reach: float
    min_reach: float
    payload: float
    camera: tuple[float, float, float]
    camera_fov: float
    camera_range: float
    carry: dict = field(compare=False)
    stackable: tuple[str, ...] = ()
    two_handed: tuple[str, ...] = ()
    durations: Durations | None = None

    @property
    def half(self) -> float:
        return self.footprint / 2

    @property
    def radius(self) -> float:
        """Circumscribed radius of the footprint (what a turn on the spot sweeps)."""
        return self.footprint / math.sqrt(2)

    def body_parts(self) -> list[fz.Part]:
        h = self.half
        tx, ty, tz = self.torso
        return [fz.Part((h, h, self.base_height / 2), (0.0, 0.0, self.base_height / 2)),
                fz.Part((tx / 2, ty / 2, (tz - self.base_height) / 2),
                        (self.torso_offset, 0.0, (tz + self.base_height) / 2))]

    def shoulder(self, pose: tuple[float, float, float], arm: str) -> tuple[float, float]:
        x, y, yaw = pose
        sy = self.shoulder_y if arm == "left" else -self.shoulder_y
        c, s = math.cos(yaw), math.sin(yaw)
        return x + c * self.shoulder_x - s * sy, y + s * self.shoulder_x + c * sy

    def reach_distance(self, pose: tuple[float, float, float], arm: str, target: tuple[float, float, float]) -> float:
        """Distance from the shoulder (torso at the best height) to ``target``."""
        sx, sy = self.shoulder(pose, arm)
        zlo, zhi = self.shoulder_z
        dz = 0.0 if zlo <= target[2] <= zhi else min(abs(target[2] - zlo), abs(target[2] - zhi))
        return math.sqrt((target[0] - sx) ** 2 + (target[1] - sy) ** 2 + dz * dz)

    def can_reach(self, pose: tuple[float, float, float], arm: str, target: tuple[float, float, float]) -> bool:
        x, y, yaw = pose
        ahead = math.cos(yaw) * (target[0] - x) + math.sin(yaw) * (target[1] - y)
        d = self.reach_distance(pose, arm, target)
        return ahead > self.min_reach * 0.5 and self.min_reach <= d <= self.reach

    def carry_offset(self, arm: str) -> tuple[float, float, float]:
        return tuple(self.carry[arm])

    def is_stackable(self, cls: str) -> bool:
        return any(is_a(cls, c) for c in self.stackable)

    def needs_both_hands(self, cls: str) -> bool:
        return any(is_a(cls, c) for c in self.two_handed)

    def nav_time(self, distance: float, turn: float) -> float:
        d = self.durations
        return (profile_time(distance, d.forward_speed, d.acceleration)
                + profile_time(turn, d.rotation_speed, d.rotation_accel))


@cache
def load_robot() -> RobotModel:
    raw = _load("robot.yaml")
    r = _values(raw)
    durations = Durations(**_values(_load("durations.yaml")))
    return RobotModel(
        name=raw.get("name", "robot"), footprint=r["footprint"], base_height=r["base_height"],
        torso=tuple(r["torso"]), torso_offset=r["torso_offset"], shoulder_x=r["shoulder_x"],
        shoulder_y=r["shoulder_y"], shoulder_z=tuple(r["shoulder_z"]), reach=r["reach"], min_reach=r["min_reach"],
        payload=r["payload"], camera=tuple(r["camera"]), camera_fov=math.radians(r["camera_fov"]),
        camera_range=r["camera_range"],
        carry={"left": tuple(r["carry_left"]), "right": tuple(r["carry_right"]), "both": tuple(r["carry_both"])},
        stackable=tuple(r["stackable"]), two_handed=tuple(r["two_handed"]), durations=durations)
