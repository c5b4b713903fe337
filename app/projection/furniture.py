"""Furniture kinds as primitive boxes: the parts each kind is made of, its surfaces, its moving part.

Everything is in the furniture's local frame (origin at the floor centre of its footprint, front on
local -y) and turned into world coordinates with :func:`to_world`.  A cupboard is hollow (panels and
shelves) with a hinged door body; a drawer unit has a sliding drawer body; both are *containers*:
what stands on their inner surfaces is hidden and out of reach while they are closed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from app.projection.scene import FurnitureSpec, Wall
from app.projection.shapes2d import Rect

PANEL = 0.02     # board thickness of cupboards and drawers
TABLE_TOP = 0.03
LEG = 0.05
CHAIR_SEAT_Z = 0.46


@dataclass(frozen=True)
class Part:
    """A box: half extents and centre in the owning body's frame."""

    half: tuple[float, float, float]
    pos: tuple[float, float, float]


@dataclass(frozen=True)
class Surface:
    """A horizontal surface objects can stand on; ``ceiling`` limits object height inside containers."""

    id: str
    owner: str
    rect: Rect
    z: float
    ceiling: float | None = None
    container: str | None = None
    moves_with_drawer: bool = False


def to_world(f: FurnitureSpec, lx: float, ly: float) -> tuple[float, float]:
    c, s = math.cos(f.yaw), math.sin(f.yaw)
    return f.center[0] + c * lx - s * ly, f.center[1] + s * lx + c * ly


def _box(x0: float, x1: float, y0: float, y1: float, z0: float, z1: float) -> Part:
    return Part(((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2), ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2))


def main_parts(f: FurnitureSpec) -> list[Part]:
    """The static body of a piece of furniture (without door or drawer)."""
    w, d, h = f.size
    X, Y = w / 2, d / 2
    if f.kind == "block":
        return [_box(-X, X, -Y, Y, 0, h)]
    if f.kind == "table":
        legs = [_box(sx * (X - 0.04) - LEG / 2, sx * (X - 0.04) + LEG / 2, sy * (Y - 0.04) - LEG / 2,
                     sy * (Y - 0.04) + LEG / 2, 0, h - TABLE_TOP) for sx in (-1, 1) for sy in (-1, 1)]
        return [_box(-X, X, -Y, Y, h - TABLE_TOP, h)] + legs
    if f.kind == "chair":
        legs = [_box(sx * (X - 0.02) - 0.02, sx * (X - 0.02) + 0.02, sy * (Y - 0.02) - 0.02,
                     sy * (Y - 0.02) + 0.02, 0, CHAIR_SEAT_Z - 0.04) for sx in (-1, 1) for sy in (-1, 1)]
        return [_box(-X, X, -Y, Y, CHAIR_SEAT_Z - 0.04, CHAIR_SEAT_Z), _box(-X, X, Y - 0.04, Y, CHAIR_SEAT_Z, h)] + legs
    t = PANEL
    if f.kind == "cupboard":
        s0 = f.shelves[0]
        parts = [_box(-X, X, -Y, Y, 0, s0), _box(-X, -X + t, -Y, Y, s0, h), _box(X - t, X, -Y, Y, s0, h),
                 _box(-X + t, X - t, Y - t, Y, s0, h), _box(-X + t, X - t, -Y, Y - t, h - t, h)]
        parts += [_box(-X + t, X - t, -Y, Y - t, s - t, s) for s in f.shelves[1:]]
        return parts
    if f.kind == "drawer":
        b, top = f.drawer_bottom, f.drawer_bottom + f.drawer_height
        return [_box(-X, X, -Y, Y, 0, b - t), _box(-X, -X + t, -Y, Y, b - t, top),
                _box(X - t, X, -Y, Y, b - t, top), _box(-X + t, X - t, Y - t, Y, b - t, top),
                _box(-X, X, -Y, Y, top, h)]
    raise ValueError(f.kind)


def wall_part(w: Wall) -> tuple[Part, float, float, float]:
    """The wall as one box in its own frame plus its world pose (x, y, yaw)."""
    (x0, y0), (x1, y1) = w.start, w.end
    length = math.hypot(x1 - x0, y1 - y0)
    part = Part((length / 2, w.thickness / 2, w.height / 2), (0.0, 0.0, w.height / 2))
    return part, (x0 + x1) / 2, (y0 + y1) / 2, math.atan2(y1 - y0, x1 - x0)


def moving_parts(f: FurnitureSpec) -> list[Part]:
    """The door (cupboard) or drawer body in its own frame (origin at its centre on the floor)."""
    w, d, h = f.size
    t = PANEL
    if f.kind == "cupboard":
        s0 = f.shelves[0]
        return [Part((w / 2, t / 2, (h - s0 + 0.02) / 2), (0.0, 0.0, (h + s0 - 0.02) / 2))]
    if f.kind == "drawer":
        X, Y = w / 2 - t, d / 2
        b, top = f.drawer_bottom, f.drawer_bottom + f.drawer_height - 0.005
        return [_box(-X, X, -Y, Y - t, b - t, b),                       # bottom board
                _box(-w / 2, w / 2, -Y - t, -Y, b - 2 * t, top),        # front panel
                _box(-X, -X + t, -Y, Y - t, b, top), _box(X - t, X, -Y, Y - t, b, top),
                _box(-X + t, X - t, Y - 2 * t, Y - t, b, top)]
    return []


def moving_pose(f: FurnitureSpec, is_open: bool) -> tuple[float, float, float]:
    """World pose (x, y, yaw) of the door / drawer body for the given state."""
    w, d, _ = f.size
    t = PANEL
    if f.kind == "drawer":
        x, y = to_world(f, 0.0, -f.drawer_travel if is_open else 0.0)
        return x, y, f.yaw
    sign = -1.0 if f.door_hinge == "west" else 1.0
    hx, hy = sign * w / 2, -d / 2 - t                   # the hinge, local
    if not is_open:
        lx, ly, yaw = hx - sign * w / 2, hy + t / 2, 0.0
    else:                                               # swung out by 90 degrees towards local -y
        lx, ly, yaw = hx - sign * t / 2, hy - w / 2, sign * math.pi / 2
    x, y = to_world(f, lx, ly)
    return x, y, f.yaw + yaw


def moving_footprint(f: FurnitureSpec, is_open: bool) -> Rect | None:
    """2D footprint of the door / drawer body (for the belief map)."""
    if f.kind not in ("cupboard", "drawer"):
        return None
    x, y, yaw = moving_pose(f, is_open)
    w, d, _ = f.size
    if f.kind == "cupboard":
        return Rect(x, y, w / 2, PANEL / 2, yaw)
    return Rect(x, y, w / 2, d / 2 + PANEL / 2, yaw)


def footprint(f: FurnitureSpec) -> Rect:
    return Rect(f.center[0], f.center[1], f.size[0] / 2, f.size[1] / 2, f.yaw)


def surfaces(f: FurnitureSpec) -> list[Surface]:
    """The surfaces of ``f`` in world coordinates (drawer surface: in the closed position)."""
    w, d, h = f.size
    t = PANEL
    if f.kind in ("block", "table"):
        return [Surface(f.id, f.id, Rect(f.center[0], f.center[1], w / 2, d / 2, f.yaw), h)]
    if f.kind == "cupboard":
        out = []
        for i, s in enumerate(f.shelves):
            ceiling = f.shelves[i + 1] - t if i + 1 < len(f.shelves) else h - t
            cx, cy = to_world(f, 0.0, -t / 2)
            out.append(Surface(f"{f.id}.shelf-{i}", f.id, Rect(cx, cy, w / 2 - t, d / 2 - t / 2, f.yaw), s,
                               ceiling, container=f.id))
        return out
    if f.kind == "drawer":
        cx, cy = to_world(f, 0.0, -t / 2)
        return [Surface(f"{f.id}.drawer", f.id, Rect(cx, cy, w / 2 - 2 * t, d / 2 - 1.5 * t, f.yaw),
                        f.drawer_bottom, f.drawer_bottom + f.drawer_height, container=f.id,
                        moves_with_drawer=True)]
    return []


def handle_point(f: FurnitureSpec, is_open: bool) -> tuple[float, float, float]:
    """Where the robot grasps to open or close: the drawer's front, the door's free edge, or the
    front centre of a device (its door, knob or switch)."""
    w, d, h = f.size
    if f.kind == "drawer":
        z = f.drawer_bottom + f.drawer_height / 2
        x, y = to_world(f, 0.0, -d / 2 - 0.03 - (f.drawer_travel if is_open else 0.0))
        return x, y, z
    z = min(h * 0.6, 1.0)
    if f.kind == "cupboard":
        sign = 1.0 if f.door_hinge == "west" else -1.0      # the free edge is opposite the hinge
        if is_open:
            x, y = to_world(f, -sign * w / 2, -d / 2 - PANEL - w + 0.05)
        else:
            x, y = to_world(f, sign * (w / 2 - 0.05), -d / 2 - 0.03)
        return x, y, z
    x, y = to_world(f, 0.0, -d / 2 - 0.03)
    return x, y, z
