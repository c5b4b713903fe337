"""The perception process module: an object is seen only if it is in the camera's view cone and
range and at least one ray from the camera reaches it first (a closed cupboard door, a drawer's
front or another object in the way occlude it).

Expected event: ``ObjectPerceived(obj)`` in the belief; the world gets ``ObjectVisible(obj)`` for
the detection's duration.  Success updates the believed pose and anchors the designator.
"""
from __future__ import annotations

import math

from app.projection import failures as F
from app.projection.sim import Sim
from app.projection.shapes2d import Rect
from app.projection.trace import Interval


def camera_position(sim: Sim, pose=None) -> tuple[float, float, float]:
    x, y, yaw = pose or sim.pose
    cx, cy, cz = sim.robot.camera
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * cx - s * cy, y + s * cx + c * cy, cz


def sample_points(sim: Sim, obj: str) -> list[tuple[float, float, float]]:
    """Points of the object the rays aim at: centre, top centre, and the top's edges."""
    (x, y, z), yaw = sim.world.pose(obj)
    sx, sy, sz = sim.layout.objects[obj].geom.size
    top = z + sz / 2 - 0.002
    c, s = math.cos(yaw), math.sin(yaw)
    pts = [(x, y, z), (x, y, top)]
    for dx, dy in ((sx * 0.4, 0), (-sx * 0.4, 0), (0, sy * 0.4), (0, -sy * 0.4)):
        pts.append((x + c * dx - s * dy, y + s * dx + c * dy, top))
    return pts


def visible(sim: Sim, obj: str, pose=None) -> tuple[bool, str]:
    """Whether ``obj`` is visible from ``pose`` (default: now), and why not."""
    cam = camera_position(sim, pose)
    x, y, yaw = pose or sim.pose
    (ox, oy, oz), _ = sim.world.pose(obj)
    dist = math.dist(cam, (ox, oy, oz))
    if dist > sim.robot.camera_range:
        return False, f"{obj} is {dist:.1f} m away (camera range {sim.robot.camera_range} m)"
    bearing = math.atan2(oy - cam[1], ox - cam[0]) - yaw
    bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
    if abs(bearing) > sim.robot.camera_fov / 2:
        return False, f"{obj} is outside the field of view ({math.degrees(bearing):.0f} deg off the heading)"
    pts = sample_points(sim, obj)
    hits = sim.world.rays([cam] * len(pts), pts, ignore=sim.robot.name)
    if obj in hits:
        return True, ""
    blockers = sorted({h for h in hits if h and h != obj})
    return False, f"{obj} is occluded by {', '.join(blockers) or 'nothing it could hit'}"


def perceive(sim: Sim, obj: str, task: str | None, t0: float, ref: str | None = None) -> float:
    d = sim.robot.durations
    sim.rec.expect(task, [f"ObjectPerceived({obj})"])
    t1 = t0 + d.detect
    if obj in sim.carried:
        ok, why = True, ""
    else:
        ok, why = visible(sim, obj)
    if not ok:
        raise F.ObjectNotFound(f"cannot see {obj}: {why}", t1)
    sim.rec.trace.intervals.append(Interval("ObjectVisible", (obj,), t0, t1, "W"))
    sim.rec.event("ObjectPerceived", (obj,), t1, "B")
    (x, y, z), yaw = sim.world.pose(obj)
    sim.belief.update_object(obj, pose=(x, y, z, yaw), perceived_at=t1,
                             support=sim.support.get(obj))
    sim.believe_place(obj, sim.place_of(obj), t1)
    if ref:
        sim.belief.anchors[ref] = obj
    return t1


def perceive_furniture(sim: Sim, fid: str, task: str | None, t0: float, ref: str | None = None) -> float:
    """Look at a piece of furniture (a chair): its true pose enters the belief map."""
    sim.rec.expect(task, [f"ObjectPerceived({fid})"])
    t1 = t0 + sim.robot.durations.detect
    f = sim.belief.furniture[fid]
    (x, y, _), yaw = sim.world.pose(fid)
    cam = camera_position(sim)
    bearing = (math.atan2(y - cam[1], x - cam[0]) - sim.pose[2] + math.pi) % (2 * math.pi) - math.pi
    if math.dist(cam[:2], (x, y)) > sim.robot.camera_range or abs(bearing) > sim.robot.camera_fov / 2:
        raise F.ObjectNotFound(f"cannot see {fid}: not in the field of view", t1)
    sim.rec.trace.intervals.append(Interval("ObjectVisible", (fid,), t0, t1, "W"))
    sim.rec.event("ObjectPerceived", (fid,), t1, "B")
    sim.belief.know_furniture(fid, Rect(x, y, f.size[0] / 2, f.size[1] / 2, yaw))
    if ref:
        sim.belief.anchors[ref] = fid
    return t1
