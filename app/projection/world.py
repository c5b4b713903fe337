"""The pybullet world of one projection: one ``BulletClient(DIRECT)``, bodies from primitive boxes
and cylinders, and the few physics queries the process modules need.

Objects are static bodies (mass 0) except while they settle after a put-down: then only the placed
object (and what it may push) is dynamic, so a settle costs a few dozen cheap steps instead of a
whole-world simulation.  Collision checks are per pair (``getClosestPoints``), sight is ray tests.
"""
from __future__ import annotations

import contextlib
import math
import os
import sys
from dataclasses import dataclass

import pybullet
from pybullet_utils.bullet_client import BulletClient

from app.projection import furniture as fz
from app.projection.layout import Layout
from app.projection.robot import RobotModel

SETTLE_DT = 1.0 / 120.0
SETTLE_STEPS = 30          # 0.25 s: enough to see a plate tilt or a cup start to fall
FALL_STEPS = 150           # continue up to 1.25 s more when something is still moving
REST_SPEED = 0.02          # m/s below which an object counts as resting


def quat(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def yaw_of(q) -> float:
    x, y, z, w = q
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


@contextlib.contextmanager
def _quiet_stdout():
    """pybullet's C code prints ``argv[0]=`` to fd 1 on connect; keep stdout clean (``--json``)."""
    try:
        sys.stdout.flush()
        saved = os.dup(1)
    except (OSError, ValueError):
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


@dataclass
class BodyInfo:
    name: str
    kind: str            # "floor" | "wall" | "furniture" | "door" | "drawer" | "object" | "robot"
    movable: bool = False


class World:
    """The simulated world state (ground truth) of one projection."""

    def __init__(self, layout: Layout, robot: RobotModel) -> None:
        self.layout = layout
        with _quiet_stdout():
            self.client = BulletClient(connection_mode=pybullet.DIRECT)
        c = self.client
        c.setGravity(0, 0, -9.81)
        c.setPhysicsEngineParameter(fixedTimeStep=SETTLE_DT, numSolverIterations=20, deterministicOverlappingPairs=1)
        self.ids: dict[str, int] = {}
        self.info: dict[int, BodyInfo] = {}
        self.mass: dict[str, float] = {}
        x0, y0, x1, y1 = layout.spec.bounds
        floor = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=[(x1 - x0) / 2 + 1, (y1 - y0) / 2 + 1, 0.05])
        self._add("floor", "floor", c.createMultiBody(0, floor, -1, [(x0 + x1) / 2, (y0 + y1) / 2, -0.05]))
        for w in layout.spec.walls:
            part, x, y, yaw = fz.wall_part(w)
            self._add(w.id, "wall", self._compound([part], (x, y, 0.0), yaw))
        self.door_open: dict[str, bool] = {}
        for f in layout.spec.furniture:
            self._add(f.id, "furniture", self._compound(fz.main_parts(f), (f.center[0], f.center[1], 0.0), f.yaw),
                      movable=f.movable)
            moving = fz.moving_parts(f)
            if moving:
                x, y, yaw = fz.moving_pose(f, False)
                self._add(f"{f.id}.{'door' if f.kind == 'cupboard' else 'drawer'}",
                          "door" if f.kind == "cupboard" else "drawer", self._compound(moving, (x, y, 0.0), yaw))
                self.door_open[f.id] = False
        for o in layout.objects.values():
            sx, sy, sz = o.geom.size
            if o.geom.primitive == "cylinder":
                shape = c.createCollisionShape(pybullet.GEOM_CYLINDER, radius=max(sx, sy) / 2, height=sz)
            else:
                shape = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=[sx / 2, sy / 2, sz / 2])
            x, y, z, yaw = o.pose
            body = c.createMultiBody(0, shape, -1, [x, y, z], quat(yaw))
            c.changeDynamics(body, -1, lateralFriction=0.8, restitution=0.0, linearDamping=0.1, angularDamping=0.3)
            self._add(o.id, "object", body, movable=True)
            self.mass[o.id] = o.geom.mass
        self._add(robot.name, "robot", self._compound(robot.body_parts(), (0.0, 0.0, 0.0), 0.0))

    # --- construction ---------------------------------------------------------------------
    def _add(self, name: str, kind: str, body: int, movable: bool = False) -> None:
        self.ids[name] = body
        self.info[body] = BodyInfo(name, kind, movable)

    def _compound(self, parts: list[fz.Part], pos: tuple[float, float, float], yaw: float) -> int:
        c = self.client
        shape = c.createCollisionShapeArray(
            [pybullet.GEOM_BOX] * len(parts), halfExtents=[list(p.half) for p in parts],
            collisionFramePositions=[list(p.pos) for p in parts])
        return c.createMultiBody(0, shape, -1, list(pos), quat(yaw))

    def close(self) -> None:
        try:
            self.client.disconnect()
        except pybullet.error:
            pass

    # --- poses ---------------------------------------------------------------------------
    def name_of(self, body: int) -> str:
        return self.info[body].name

    def kind_of(self, name: str) -> str:
        return self.info[self.ids[name]].kind

    def pose(self, name: str) -> tuple[tuple[float, float, float], float]:
        pos, q = self.client.getBasePositionAndOrientation(self.ids[name])
        return pos, yaw_of(q)

    def full_pose(self, name: str):
        return self.client.getBasePositionAndOrientation(self.ids[name])

    def set_pose(self, name: str, pos, yaw_or_quat) -> None:
        q = quat(yaw_or_quat) if isinstance(yaw_or_quat, (int, float)) else yaw_or_quat
        self.client.resetBasePositionAndOrientation(self.ids[name], list(pos), list(q))

    def aabb(self, name: str):
        return self.client.getAABB(self.ids[name])

    # --- queries -------------------------------------------------------------------------
    def closest(self, a: str, b: str, distance: float = 0.0):
        """Closest points of ``a`` and ``b`` within ``distance`` (negative distance = penetration)."""
        return self.client.getClosestPoints(self.ids[a], self.ids[b], distance)

    def penetration(self, a: str, b: str, distance: float = 0.0) -> float | None:
        pts = self.closest(a, b, distance)
        return min(p[8] for p in pts) if pts else None

    def rays(self, starts: list, ends: list, ignore: str | None = None) -> list[str | None]:
        """The first body each ray hits (its name; ``ignore``\'s body is looked through)."""
        out = []
        for start, end, hit in zip(starts, ends, self.client.rayTestBatch(starts, ends)):
            for _ in range(3):
                if hit[0] < 0 or ignore is None or self.info[hit[0]].name != ignore:
                    break
                f = hit[2] + 1e-3
                start = [a + (b - a) * f for a, b in zip(start, end)]
                hit = self.client.rayTest(start, end)[0]
            out.append(self.info[hit[0]].name if hit[0] >= 0 else None)
        return out

    def contacts(self, name: str) -> list[tuple[str, float, float]]:
        """Bodies touching ``name``: (other, normal z on the other's side, contact point z)."""
        out = []
        for p in self.client.getContactPoints(bodyA=self.ids[name]):
            other = self.info[p[2]].name
            out.append((other, p[7][2], p[5][2]))
        return out

    def touching(self, name: str, margin: float = 0.002) -> list[tuple[str, tuple, float]]:
        """Bodies within ``margin``: (other, normal on B pointing to A, distance), per closest pair."""
        body = self.ids[name]
        self.client.performCollisionDetection()
        lo, hi = self.client.getAABB(body)
        lo = [v - margin for v in lo]
        hi = [v + margin for v in hi]
        out = []
        for other, _ in (self.client.getOverlappingObjects(lo, hi) or []):
            if other == body or self.info[other].kind == "robot":
                continue
            pts = self.client.getClosestPoints(body, other, margin)
            if pts:
                best = min(pts, key=lambda p: p[8])
                out.append((self.info[other].name, best[7], best[8]))
        return out

    # --- physics -------------------------------------------------------------------------
    def settle(self, names: list[str]) -> dict[str, float]:
        """Let ``names`` fall and come to rest; returns how far (m) each one moved."""
        c = self.client
        start = {n: self.pose(n)[0] for n in names}
        for n in names:
            c.changeDynamics(self.ids[n], -1, mass=self.mass[n])
            c.resetBaseVelocity(self.ids[n], [0, 0, 0], [0, 0, 0])
        steps = 0
        while steps < SETTLE_STEPS + FALL_STEPS:
            c.stepSimulation()
            steps += 1
            if steps >= SETTLE_STEPS and all(
                    math.hypot(*c.getBaseVelocity(self.ids[n])[0]) < REST_SPEED for n in names):
                break
        moved = {}
        for n in names:
            c.resetBaseVelocity(self.ids[n], [0, 0, 0], [0, 0, 0])
            c.changeDynamics(self.ids[n], -1, mass=0)
            p = self.pose(n)[0]
            moved[n] = math.dist(p, start[n])
        return moved
