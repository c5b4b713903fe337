"""Footprints in the floor plane: oriented rectangles and circles, with exact intersection tests.

Scene validation, the belief map and the location designators reason in 2D; pybullet is only asked
where 3D contact matters (collisions along a path, settling after a put-down).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Union


@dataclass(frozen=True)
class Rect:
    """An oriented rectangle: centre, half sizes along its own axes, yaw in radians."""

    cx: float
    cy: float
    hx: float
    hy: float
    yaw: float = 0.0

    def corners(self) -> list[tuple[float, float]]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return [(self.cx + c * dx - s * dy, self.cy + s * dx + c * dy)
                for dx, dy in ((self.hx, self.hy), (-self.hx, self.hy), (-self.hx, -self.hy), (self.hx, -self.hy))]

    def axes(self) -> list[tuple[float, float]]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return [(c, s), (-s, c)]

    def to_local(self, x: float, y: float) -> tuple[float, float]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = x - self.cx, y - self.cy
        return c * dx + s * dy, -s * dx + c * dy

    def to_world(self, lx: float, ly: float) -> tuple[float, float]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return self.cx + c * lx - s * ly, self.cy + s * lx + c * ly

    def bounds(self) -> tuple[float, float, float, float]:
        xs, ys = zip(*self.corners())
        return min(xs), min(ys), max(xs), max(ys)

    def grown(self, margin: float) -> "Rect":
        return Rect(self.cx, self.cy, self.hx + margin, self.hy + margin, self.yaw)


@dataclass(frozen=True)
class Circle:
    cx: float
    cy: float
    r: float

    def bounds(self) -> tuple[float, float, float, float]:
        return self.cx - self.r, self.cy - self.r, self.cx + self.r, self.cy + self.r

    def grown(self, margin: float) -> "Circle":
        return Circle(self.cx, self.cy, self.r + margin)


Shape = Union[Rect, Circle]


def _project(points: list[tuple[float, float]], axis: tuple[float, float]) -> tuple[float, float]:
    vals = [p[0] * axis[0] + p[1] * axis[1] for p in points]
    return min(vals), max(vals)


def _rect_circle_distance(rect: Rect, circle: Circle) -> float:
    """Signed-ish distance from the circle's boundary to the rectangle (negative = overlap)."""
    lx, ly = rect.to_local(circle.cx, circle.cy)
    qx, qy = abs(lx) - rect.hx, abs(ly) - rect.hy
    outside = math.hypot(max(qx, 0.0), max(qy, 0.0))
    inside = min(max(qx, qy), 0.0)
    return outside + inside - circle.r


def intersects(a: Shape, b: Shape, tol: float = 0.0) -> bool:
    """True when the interiors overlap by more than ``tol`` (metres); touching is not overlapping."""
    if isinstance(a, Circle) and isinstance(b, Circle):
        return math.hypot(a.cx - b.cx, a.cy - b.cy) < a.r + b.r - tol
    if isinstance(a, Circle):
        a, b = b, a
    if isinstance(b, Circle):
        return _rect_circle_distance(a, b) < -tol
    pa, pb = a.corners(), b.corners()
    for axis in a.axes() + b.axes():
        amin, amax = _project(pa, axis)
        bmin, bmax = _project(pb, axis)
        if amax - tol <= bmin or bmax - tol <= amin:
            return False
    return True


def contains(outer: Rect, inner: Shape, tol: float = 0.001) -> bool:
    """True when ``inner`` lies inside ``outer`` (up to ``tol``)."""
    if isinstance(inner, Circle):
        lx, ly = outer.to_local(inner.cx, inner.cy)
        return abs(lx) + inner.r <= outer.hx + tol and abs(ly) + inner.r <= outer.hy + tol
    for x, y in inner.corners():
        lx, ly = outer.to_local(x, y)
        if abs(lx) > outer.hx + tol or abs(ly) > outer.hy + tol:
            return False
    return True


def contains_point(outer: Rect, x: float, y: float, tol: float = 0.0) -> bool:
    lx, ly = outer.to_local(x, y)
    return abs(lx) <= outer.hx + tol and abs(ly) <= outer.hy + tol


def center(shape: Shape) -> tuple[float, float]:
    return shape.cx, shape.cy
