"""A scene spec turned into world geometry: object poses on their supports, checked to fit.

Objects are placed support-first (a plate on a plate on a shelf), their height from the support's
top.  An object must lie inside its furniture surface (centre over its support when it stands on
another object), must not reach above a shelf's ceiling, and must not overlap any other object at
the same height: otherwise :class:`ObjectDoesNotFitError` says which object and why.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

from app.projection import furniture as fz
from app.projection.errors import ObjectDoesNotFitError, SceneFormatError, UnknownObjectClassError
from app.projection.kbview import ObjectGeometry, has_class, object_geometry
from app.projection.scene import SceneSpec, load_scene_spec, normalize_name
from app.projection.shapes2d import Circle, Rect, Shape, contains, contains_point, intersects

FIT_TOLERANCE = 0.002  # metres an object may stick out or overlap before the scene is rejected


@dataclass(frozen=True)
class PlacedObject:
    id: str
    cls: str
    geom: ObjectGeometry
    pose: tuple[float, float, float, float]   # centre x, y, z and yaw (radians)
    support: str                               # surface id or object id


def object_shape(geom: ObjectGeometry, x: float, y: float, yaw: float) -> Shape:
    """The object's 2D footprint at a pose."""
    if geom.primitive == "cylinder":
        return Circle(x, y, max(geom.size[0], geom.size[1]) / 2)
    return Rect(x, y, geom.size[0] / 2, geom.size[1] / 2, yaw)


@dataclass(frozen=True)
class Layout:
    spec: SceneSpec
    surfaces: dict[str, fz.Surface]
    objects: dict[str, PlacedObject]

    @property
    def name(self) -> str:
        return self.spec.name

    def container_of(self, support: str) -> str | None:
        """The container (cupboard, drawer unit) an object ends up in, following stacks down."""
        seen = set()
        while support in self.objects and support not in seen:
            seen.add(support)
            support = self.objects[support].support
        surf = self.surfaces.get(support)
        return surf.container if surf else None


def _place(spec: SceneSpec, surfaces: dict[str, fz.Surface]) -> dict[str, PlacedObject]:
    by_id = {o.id: o for o in spec.objects}
    placed: dict[str, PlacedObject] = {}
    tops: dict[str, float] = {}

    def place(oid: str, chain: tuple[str, ...]) -> None:
        if oid in placed:
            return
        if oid in chain:
            raise SceneFormatError(f"scene {spec.name!r}: objects stand on each other in a cycle: {' -> '.join(chain + (oid,))}")
        o = by_id[oid]
        geom = object_geometry(o.cls, o.id)
        if o.support in surfaces:
            surf = surfaces[o.support]
            x, y = surf.rect.to_world(*o.at)
            z0, yaw, frame = surf.z, surf.rect.yaw + o.yaw, surf.rect
            shape = object_shape(geom, x, y, yaw)
            if not contains(frame, shape, FIT_TOLERANCE):
                raise ObjectDoesNotFitError(f"object {oid!r} ({o.cls}) at {o.at} sticks out of its support {o.support!r}")
            if surf.ceiling is not None and z0 + geom.size[2] > surf.ceiling + FIT_TOLERANCE:
                raise ObjectDoesNotFitError(
                    f"object {oid!r} ({o.cls}, {geom.size[2]:.3f} m high) does not fit under the ceiling of {o.support!r} "
                    f"({surf.ceiling - z0:.3f} m free)")
        elif o.support in by_id:
            place(o.support, chain + (oid,))
            base = placed[o.support]
            bx, by, _, byaw = base.pose
            c, s = math.cos(byaw), math.sin(byaw)
            x, y = bx + c * o.at[0] - s * o.at[1], by + s * o.at[0] + c * o.at[1]
            z0, yaw = tops[o.support], byaw + o.yaw
            base_shape = object_shape(base.geom, bx, by, byaw)
            inside = (math.hypot(x - bx, y - by) <= base_shape.r if isinstance(base_shape, Circle)
                      else contains_point(base_shape, x, y))
            if not inside:
                raise ObjectDoesNotFitError(f"object {oid!r} at {o.at} is not over its support object {o.support!r}")
            under = base.support
            while under in placed:
                under = placed[under].support
            surf = surfaces.get(under)
            if surf is not None and surf.ceiling is not None and z0 + geom.size[2] > surf.ceiling + FIT_TOLERANCE:
                raise ObjectDoesNotFitError(f"object {oid!r}: the stack on {under!r} is higher than its ceiling")
        else:
            raise ObjectDoesNotFitError(f"object {oid!r} stands on {o.support!r}, which is neither a surface "
                                        f"nor an object of scene {spec.name!r}")
        placed[oid] = PlacedObject(oid, o.cls, geom, (x, y, z0 + geom.size[2] / 2, yaw), o.support)
        tops[oid] = z0 + geom.size[2]

    for o in spec.objects:
        place(o.id, ())
    return placed


def check_overlaps(objects: dict[str, PlacedObject]) -> None:
    """No two objects may share volume (a stack touches, it does not overlap)."""
    items = list(objects.values())
    shapes = [object_shape(p.geom, p.pose[0], p.pose[1], p.pose[3]) for p in items]
    for i, a in enumerate(items):
        az0, az1 = a.pose[2] - a.geom.size[2] / 2, a.pose[2] + a.geom.size[2] / 2
        for j in range(i + 1, len(items)):
            b = items[j]
            bz0, bz1 = b.pose[2] - b.geom.size[2] / 2, b.pose[2] + b.geom.size[2] / 2
            if min(az1, bz1) - max(az0, bz0) <= FIT_TOLERANCE:
                continue
            if intersects(shapes[i], shapes[j], FIT_TOLERANCE):
                raise ObjectDoesNotFitError(f"objects {a.id!r} and {b.id!r} overlap")


def check_furniture(spec: SceneSpec) -> None:
    x0, y0, x1, y1 = spec.bounds
    for f in spec.furniture:
        if not has_class(f.cls):
            raise UnknownObjectClassError(f"furniture {f.id!r}: class {f.cls!r} is not in the ontology")
        bx0, by0, bx1, by1 = fz.footprint(f).bounds()
        if bx0 < x0 - 1e-6 or by0 < y0 - 1e-6 or bx1 > x1 + 1e-6 or by1 > y1 + 1e-6:
            raise ObjectDoesNotFitError(f"furniture {f.id!r} lies outside the scene bounds {spec.bounds}")
    static = [f for f in spec.furniture if not f.movable]
    for i, a in enumerate(static):
        for b in static[i + 1:]:
            if intersects(fz.footprint(a), fz.footprint(b), FIT_TOLERANCE):
                raise ObjectDoesNotFitError(f"furniture {a.id!r} and {b.id!r} overlap")


def build_layout(spec: SceneSpec) -> Layout:
    check_furniture(spec)
    surfaces = {s.id: s for f in spec.furniture for s in fz.surfaces(f)}
    objects = _place(spec, surfaces)
    check_overlaps(objects)
    return Layout(spec, surfaces, objects)


def load_layout(name: str) -> Layout:
    """The checked layout of a shipped scene (cached per process)."""
    return _load_layout(normalize_name(name))


@cache
def _load_layout(name: str) -> Layout:
    return build_layout(load_scene_spec(name))
