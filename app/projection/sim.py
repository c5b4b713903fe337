"""The state of one running projection: world, belief, robot pose, what is held, the recorder.

Process modules change the world through :class:`Sim` so that every change is logged as the
paper's events and occasions in one place (supports, locations, hands, the robot's place).
"""
from __future__ import annotations

import math
import random

from app.planlib.resolution import RuleRegistry
from app.projection.belief import ARMS, BeliefState
from app.projection.layout import Layout
from app.projection.robot import RobotModel
from app.projection.shapes2d import Rect
from app.projection.trace import Recorder
from app.projection.world import World

NEAR = 0.8   # m from a piece of furniture's footprint within which the robot is "at" it


class Sim:
    def __init__(self, layout: Layout, robot: RobotModel, registry: RuleRegistry, seed: int = 0) -> None:
        self.layout = layout
        self.spec = layout.spec
        self.robot = robot
        self.registry = registry
        self.rng = random.Random(seed)
        self.world = World(layout, robot)
        self.belief = BeliefState(layout)
        self.rec = Recorder()
        self.pose = tuple(layout.spec.robot_start)
        self.hands: dict[str, str | None] = {a: None for a in ARMS}
        self.carried: dict[str, tuple[float, float, float, float]] = {}
        self.support: dict[str, str | None] = {o.id: o.support for o in layout.objects.values()}
        self.contacts: set[tuple[str, str]] = set()
        self.secondary: dict[str, list[str]] = {}    # further supporters of an object (plate on napkin and mat)
        self.is_open: dict[str, bool] = dict(self.world.door_open)
        self.switched_on: set[str] = set()
        self.contents: dict[str, dict[str, float]] = {}
        self.placing: str | None = None          # the object a location designator is resolved for
        self.place_name = ""
        self.move_robot(self.pose)
        self._start_occasions()

    def start_at(self, pose: tuple[float, float, float]) -> None:
        """Start the robot elsewhere than the scene says (before anything ran)."""
        for dom in ("W", "B"):
            self.rec.discard("Loc", ("robot", self.place_name), dom)
        self.rec.trace.robot_path.clear()
        self.move_robot(pose)
        self.belief.robot_pose = self.pose
        self.place_name = self.robot_place()
        for dom in ("W", "B"):
            self.rec.begin("Loc", ("robot", self.place_name), 0.0, dom)
        self.trace_robot(0.0)

    # --- names -------------------------------------------------------------------------
    def owner(self, support: str | None) -> str:
        if support is None:
            return "robot"
        surf = self.layout.surfaces.get(support)
        return surf.owner if surf else support

    def place_of(self, obj: str) -> str:
        """Where an object is, symbolically: the furniture under its stack, or ``robot``."""
        seen, sup = set(), self.support.get(obj)
        while sup in self.support and sup not in seen:
            seen.add(sup)
            sup = self.support[sup]
        return self.owner(sup)

    def robot_place(self, pose=None) -> str:
        x, y, _ = pose or self.pose
        best, best_d = None, NEAR
        for f in self.spec.furniture:
            r = Rect(f.center[0], f.center[1], f.size[0] / 2, f.size[1] / 2, f.yaw)
            lx, ly = r.to_local(x, y)
            d = math.hypot(max(abs(lx) - r.hx, 0), max(abs(ly) - r.hy, 0)) - self.robot.half
            if d < best_d and not f.movable:
                best, best_d = f.id, d
        return best or self.spec.room_at(x, y) or "floor"

    # --- occasions ---------------------------------------------------------------------
    def _start_occasions(self) -> None:
        for obj, sup in self.support.items():
            self.rec.begin("Supporting", (self.owner(sup), obj), 0.0)
            place = self.place_of(obj)
            self.rec.begin("Loc", (obj, place), 0.0)
            self.rec.begin("Loc", (obj, place), 0.0, "B")
        self.place_name = self.robot_place()
        self.rec.begin("Loc", ("robot", self.place_name), 0.0)
        self.rec.begin("Loc", ("robot", self.place_name), 0.0, "B")
        self.trace_robot(0.0)

    def set_support(self, obj: str, support: str | None, t: float) -> None:
        """Change what ``obj`` stands on (None: held); updates Supporting and Loc of its stack."""
        old = self.support.get(obj, None)
        if old == support and obj in self.support:
            return
        stack = [obj] + self.stacked_on(obj)
        old_places = {o: self.place_of(o) for o in stack}
        self.rec.end("Supporting", (self.owner(old), obj), t)
        self.support[obj] = support
        if support is not None:
            self.rec.begin("Supporting", (self.owner(support), obj), t)
        for o in stack:
            new_place = self.place_of(o)
            if new_place != old_places[o]:
                self.rec.end("Loc", (o, old_places[o]), t)
                self.rec.begin("Loc", (o, new_place), t)

    def stacked_on(self, obj: str) -> list[str]:
        out, frontier = [], [obj]
        while frontier:
            cur = frontier.pop(0)
            for o, s in self.support.items():
                if s == cur and o not in out:
                    out.append(o)
                    frontier.append(o)
        return out

    def set_robot_place(self, t: float) -> None:
        name = self.robot_place()
        if name != self.place_name:
            for dom in ("W", "B"):
                self.rec.end("Loc", ("robot", self.place_name), t, dom)
                self.rec.begin("Loc", ("robot", name), t, dom)
            self.place_name = name

    def believe_place(self, obj: str, place: str, t: float) -> None:
        for args in self.rec.open_matching("Loc", obj, "B"):
            if args[1] != place:
                self.rec.end("Loc", args, t, "B")
        self.rec.begin("Loc", (obj, place), t, "B")

    # --- carried objects ---------------------------------------------------------------
    def carried_world_pose(self, obj: str, pose=None) -> tuple[tuple[float, float, float], float]:
        x, y, yaw = pose or self.pose
        dx, dy, dz, dyaw = self.carried[obj]
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + c * dx - s * dy, y + s * dx + c * dy, dz), yaw + dyaw

    def move_robot(self, pose) -> None:
        """Put the robot body and everything it carries at ``pose`` (no logging)."""
        self.pose = tuple(pose)
        self.world.set_pose(self.robot.name, (pose[0], pose[1], 0.0), pose[2])
        for obj in self.carried:
            pos, yaw = self.carried_world_pose(obj)
            self.world.set_pose(obj, pos, yaw)

    def trace_robot(self, t: float) -> None:
        self.rec.trace.robot_path.append((t, self.pose[0], self.pose[1], self.pose[2]))

    def trace_object(self, obj: str, t: float) -> None:
        pos, _ = self.world.pose(obj)
        self.rec.trace.object_paths.setdefault(obj, []).append((t, pos[0], pos[1], pos[2]))

    def held_objects(self) -> list[str]:
        return sorted(self.carried)

    def arm_holding(self, obj: str) -> str | None:
        for arm, held in self.hands.items():
            if held is not None and (held == obj or obj in self.stacked_on(held)):
                return arm
        return None
