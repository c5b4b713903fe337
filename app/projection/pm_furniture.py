"""Moving light furniture (a chair): grasp its backrest with both hands, drag it, let it go.

A PR2 cannot lift a 5 kg chair (1.8 kg per arm) but it can drag one, which is what the paper's
``remove-collision-threat-temporarily`` transformation needs (001 §4.4): both grippers are busy
while it does.  Expected events: ``PickUp`` / ``PutDown`` and ``LocChange`` of the chair; where the
robot leaves the chair enters its map, so later drives avoid it.
"""
from __future__ import annotations

import math

from app.projection import failures as F
from app.projection.placement import Placement
from app.projection.shapes2d import Rect
from app.projection.sim import Sim

DRAG_GAP = 0.05       # m between the base's front and the chair it drags
RELEASE_SLACK = 0.5   # m the arms can still shift a chair when letting it go


def _backrest(sim: Sim, fid: str) -> tuple[float, float, float]:
    f = sim.belief.furniture[fid]
    (x, y, _), yaw = sim.world.pose(fid)
    dy = f.size[1] / 2 - 0.02                      # the backrest is on the chair's local +y side
    return x - math.sin(yaw) * dy, y + math.cos(yaw) * dy, f.size[2] - 0.05


def grab(sim: Sim, fid: str, task: str | None, t0: float, ref: str | None = None) -> float:
    f = sim.belief.furniture[fid]
    sim.rec.expect(task, [f"PickUp({fid})", f"LocChange({fid})", f"CollisionEnd(robot, {fid})"])
    if fid in sim.carried:
        return t0
    if not f.movable:
        raise F.NotGraspable(f"{fid} is fixed furniture")
    if any(sim.hands.values()):
        raise F.GripperOccupied(f"dragging {fid} needs both hands; holding "
                                f"{sorted(set(filter(None, sim.hands.values())))}")
    target = _backrest(sim, fid)
    if not all(sim.robot.can_reach(sim.pose, a, target) for a in ("left", "right")):
        raise F.Unreachable(f"the backrest of {fid} is out of reach from ({sim.pose[0]:.2f}, {sim.pose[1]:.2f})")
    t1 = t0 + sim.robot.durations.pick_up_both
    (x, y, _), yaw = sim.world.pose(fid)
    ahead = sim.robot.half + f.size[1] / 2 + DRAG_GAP
    sim.carried[fid] = (ahead, 0.0, 0.0, yaw - sim.pose[2])
    for pair in sorted(p for p in sim.contacts if fid in p):
        sim.rec.event("CollisionEnd", pair, t1)
        sim.rec.end("Contact", pair, t1)
        sim.contacts.discard(pair)
    sim.hands["left"] = sim.hands["right"] = fid
    sim.move_robot(sim.pose)
    sim.rec.event("LocChange", (fid,), t1)
    for dom in ("W", "B"):
        sim.rec.event("PickUp", (fid,), t1, dom)
        sim.rec.begin("ObjectInHand", (fid, "both"), t1, dom)
    sim.rec.begin("Attached", ("robot", fid), t1)
    sim.belief.holding["left"].append(fid)
    sim.belief.holding["right"].append(fid)
    sim.belief.known_furniture.pop(fid, None)
    sim.belief.map_version += 1
    if ref:
        sim.belief.anchors[ref] = fid
    return t1


def release(sim: Sim, fid: str, place: Placement, task: str | None, t0: float) -> float:
    """Leave the dragged chair at the placement (on the floor, keeping its heading)."""
    sim.rec.expect(task, [f"PutDown({fid})", f"LocChange({fid})"])
    if sim.hands.get("left") != fid:
        raise F.ObjectNotInHand(f"the robot does not hold {fid}")
    f = sim.belief.furniture[fid]
    (x, y, _), yaw = sim.world.pose(fid)
    if math.dist((place.x, place.y), (x, y)) > RELEASE_SLACK:
        raise F.Unreachable(f"{fid} is dragged at ({x:.2f}, {y:.2f}); ({place.x:.2f}, {place.y:.2f}) is farther "
                            f"than {RELEASE_SLACK} m: drive there first")
    t1 = t0 + sim.robot.durations.put_down_both
    sim.carried.pop(fid)
    sim.hands["left"] = sim.hands["right"] = None
    sim.world.set_pose(fid, (place.x, place.y, 0.0), yaw)
    sim.trace_object(fid, t1)
    sim.rec.event("LocChange", (fid,), t1)
    for other, _, dist in sim.world.touching(fid):
        if dist < -0.005:
            sim.rec.event("Collision", (fid, other), t1)
            sim.rec.begin("Contact", (fid, other), t1)
            sim.contacts.add((fid, other))
    for dom in ("W", "B"):
        sim.rec.event("PutDown", (fid,), t1, dom)
        sim.rec.end("ObjectInHand", (fid, "both"), t1, dom)
    sim.rec.end("Attached", ("robot", fid), t1)
    for arm in ("left", "right"):
        sim.belief.holding[arm].remove(fid)
    sim.belief.know_furniture(fid, Rect(place.x, place.y, f.size[0] / 2, f.size[1] / 2, yaw))
    return t1
