"""The robot's belief state: what it thinks is where, what it holds, which doors are open.

It starts from the semantic map (static furniture with ``in_map: true``; movable chairs are not in
it) and a prior of where each object usually is (its scene pose, not yet perceived).  Perception
updates it; navigation plans on it, never on the world.  It implements planlib's ``Belief``
protocol so the reasoning rules can ground designators against it.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace

from app.projection import furniture as fz
from app.projection.kbview import ObjectGeometry, is_a
from app.projection.layout import Layout, object_shape
from app.projection.shapes2d import Rect, Shape

ARMS = ("left", "right")


@dataclass(frozen=True)
class BeliefObject:
    id: str
    cls: str
    geom: ObjectGeometry
    pose: tuple[float, float, float, float]   # x, y, z (centre), yaw
    support: str | None                        # surface or object id; None while held
    perceived_at: float | None = None

    def shape(self) -> Shape:
        return object_shape(self.geom, self.pose[0], self.pose[1], self.pose[3])

    @property
    def top(self) -> float:
        return self.pose[2] + self.geom.size[2] / 2


class BeliefState:
    def __init__(self, layout: Layout) -> None:
        self.layout = layout
        self.spec = layout.spec
        self.furniture = {f.id: f for f in layout.spec.furniture}
        self.known_furniture: dict[str, Rect] = {f.id: fz.footprint(f) for f in layout.spec.furniture if f.in_map}
        self.walls = [fz.wall_part(w) for w in layout.spec.walls]
        self.open: dict[str, bool] = {f.id: False for f in layout.spec.furniture if f.kind in ("cupboard", "drawer")}
        self.objects_: dict[str, BeliefObject] = {
            o.id: BeliefObject(o.id, o.cls, o.geom, o.pose, o.support) for o in layout.objects.values()}
        self.holding: dict[str, list[str]] = {a: [] for a in ARMS}
        self.anchors: dict[str, str] = {}
        self.map_version = 0
        self.robot_pose = layout.spec.robot_start
        self.placing: str | None = None     # the object a location is being resolved for
        self.placed: set[str] = set()       # objects the robot has put down in this projection

    # --- planlib's Belief protocol ------------------------------------------------------
    def objects(self) -> Iterable[str]:
        return list(self.objects_)

    def object_type(self, obj: str) -> str | None:
        if obj in self.objects_:
            return self.objects_[obj].cls
        f = self.furniture.get(obj)
        return f.cls if f else None

    def object_properties(self, obj: str) -> Mapping[str, object]:
        b = self.objects_.get(obj)
        if b is None:
            return {}
        props: dict[str, object] = {"name": obj}
        if b.support is not None:
            props["on"] = self.support_owner(b.support)
            container = self.container_of(obj)
            if container:
                props["in"] = container
        return props

    def is_a(self, cls: str, superclass: str) -> bool:
        return is_a(cls, superclass)

    def free_arms(self) -> Sequence[str]:
        return [a for a in ARMS if not self.holding[a]]

    def anchored(self, ref: str) -> object | None:
        return self.anchors.get(ref)

    # --- geometry the rules and process modules ask -------------------------------------
    def support_owner(self, support: str) -> str:
        """The furniture (or object) an object stands on: ``cupboard.shelf-0`` -> ``cupboard``."""
        surf = self.layout.surfaces.get(support)
        return surf.owner if surf else support

    def container_of(self, obj: str) -> str | None:
        seen = set()
        sup = self.objects_[obj].support if obj in self.objects_ else None
        while sup in self.objects_ and sup not in seen:
            seen.add(sup)
            sup = self.objects_[sup].support
        surf = self.layout.surfaces.get(sup) if sup else None
        return surf.container if surf else None

    def held_by(self, obj: str) -> str | None:
        for arm, objs in self.holding.items():
            if obj in objs:
                return arm
        return None

    def stacked_on(self, obj: str) -> list[str]:
        """Objects standing (directly or not) on ``obj``, bottom-up."""
        out, frontier = [], [obj]
        while frontier:
            cur = frontier.pop(0)
            for o in self.objects_.values():
                if o.support == cur and o.id not in out:
                    out.append(o.id)
                    frontier.append(o.id)
        return out

    def obstacles(self) -> tuple[tuple[str, Rect], ...]:
        """What the navigation map is built from: walls, known furniture, open doors/drawers."""
        out = [(f"wall:{i}", Rect(x, y, part.half[0], part.half[1], yaw))
               for i, (part, x, y, yaw) in enumerate(self.walls)]
        out += sorted(self.known_furniture.items())
        for fid, is_open in sorted(self.open.items()):
            if fid in self.known_furniture:
                rect = fz.moving_footprint(self.furniture[fid], is_open)
                if rect is not None:
                    out.append((f"{fid}.moving", rect))
        return tuple(out)

    # --- updates ---------------------------------------------------------------------------
    def set_open(self, fid: str, is_open: bool) -> None:
        if self.open.get(fid) != is_open:
            self.open[fid] = is_open
            self.map_version += 1

    def know_furniture(self, fid: str, rect: Rect) -> None:
        if self.known_furniture.get(fid) != rect:
            self.known_furniture[fid] = rect
            self.map_version += 1

    def update_object(self, obj: str, **changes) -> None:
        self.objects_[obj] = replace(self.objects_[obj], **changes)
