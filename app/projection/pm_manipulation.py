"""The manipulation process module: pick up and put down, with reach, gripper and payload checks.

Expected events: ``PickUp(o)`` / ``PutDown(o)``, ``LocChange`` of the object and of what stands on
it, and, after a put-down, ``Collision(o, s)`` only with what the object was meant to stand on (the
target surface, the designator's landmarks, table coverings the robot believes are there).  The
put-down pose comes from a location designator; the object is lowered onto whatever the world has
there (vertical ray tests), then a short physics settle shows what supports it and whether it
tilted or fell.
"""
from __future__ import annotations

import math

from app.projection import failures as F
from app.projection.kbview import is_a
from app.projection.placement import Placement
from app.projection.sim import Sim
from app.projection.trace import Interval
from app.projection.world import SETTLE_DT, SETTLE_STEPS

COVERING = "TableCovering"     # things meant to be stood on (place mats, table cloths)
FELL = 0.05                    # m an object may move while settling before it counts as displaced
SETTLE_S = SETTLE_DT * SETTLE_STEPS


def _mass(sim: Sim, objs: list[str]) -> float:
    return sum(sim.layout.objects[o].geom.mass for o in objs)


def _container_closed(sim: Sim, obj: str) -> str | None:
    seen, sup = set(), sim.support.get(obj)
    while sup in sim.support and sup not in seen:
        seen.add(sup)
        sup = sim.support[sup]
    surf = sim.layout.surfaces.get(sup) if sup else None
    if surf and surf.container and not sim.is_open.get(surf.container, True):
        return surf.container
    return None


def _arm_for(sim: Sim, obj: str, arm: str | None, target) -> tuple[list[str], str | None]:
    """The arm(s) to use, and the held object to stack onto (plates onto plates)."""
    cls = sim.layout.objects[obj].cls
    if sim.robot.needs_both_hands(cls):
        if any(sim.hands.values()):
            raise F.GripperOccupied(f"{obj} needs both hands; holding {sorted(set(filter(None, sim.hands.values())))}")
        if not all(sim.robot.can_reach(sim.pose, a, target) for a in ("left", "right")):
            raise F.Unreachable(f"{obj} is out of reach of both arms")
        return ["left", "right"], None
    arms = [arm] if arm in ("left", "right") else ["left", "right"]
    for a in arms:
        if sim.hands[a] is None:
            if sim.robot.can_reach(sim.pose, a, target):
                return [a], None
    for a in arms:
        held = sim.hands[a]
        if held and sim.hands["left"] != sim.hands["right"] and sim.robot.is_stackable(cls) \
                and all(sim.robot.is_stackable(sim.layout.objects[o].cls) for o in [held] + sim.stacked_on(held)):
            if sim.robot.can_reach(sim.pose, a, target):
                return [a], ([held] + sim.stacked_on(held))[-1]
    if all(sim.hands[a] for a in arms):
        raise F.GripperOccupied(f"no free gripper for {obj}: holding {sorted(set(filter(None, sim.hands.values())))}")
    raise F.Unreachable(f"{obj} is out of reach from ({sim.pose[0]:.2f}, {sim.pose[1]:.2f})")


def pick_up(sim: Sim, obj: str, arm: str | None, task: str | None, t0: float, ref: str | None = None) -> float:
    d = sim.robot.durations
    stack = sim.stacked_on(obj)
    sim.rec.expect(task, [f"PickUp({obj})", f"LocChange({obj})", f"CollisionEnd({obj}, _)"]
                   + [f"LocChange({o})" for o in stack])
    if obj in sim.carried:
        return t0
    closed = _container_closed(sim, obj)
    if closed:
        raise F.NotGraspable(f"{obj} is inside {closed}, which is closed")
    cls = sim.layout.objects[obj].cls
    if stack and not (sim.robot.needs_both_hands(cls) or all(
            sim.robot.is_stackable(sim.layout.objects[o].cls) for o in [obj] + stack)):
        raise F.NotGraspable(f"{', '.join(stack)} stand(s) on {obj}")
    (x, y, z), yaw = sim.world.pose(obj)
    arms, onto = _arm_for(sim, obj, arm, (x, y, z))
    carried = ([sim.hands[arms[0]]] + sim.stacked_on(sim.hands[arms[0]])) if onto else []
    limit = sim.robot.payload * len(arms)
    if _mass(sim, [obj] + stack + carried) > limit:
        raise F.PayloadExceeded(f"{obj} with {len(stack)} object(s) on it weighs "
                                f"{_mass(sim, [obj] + stack):.2f} kg; the arm(s) carry {limit:.1f} kg")
    t1 = t0 + (d.pick_up_both if len(arms) == 2 else d.pick_up) + d.per_stacked * len(stack)
    geom = sim.layout.objects[obj].geom
    key = "both" if len(arms) == 2 else arms[0]
    cx, cy, cz = sim.robot.carry_offset(key)
    if onto:
        below = sim.carried[onto]
        dz = below[2] + sim.layout.objects[onto].geom.size[2] / 2 + geom.size[2] / 2 + 0.001
        sim.carried[obj] = (below[0], below[1], dz, 0.0)
    else:
        sim.carried[obj] = (cx, cy, cz + geom.size[2] / 2, yaw - sim.pose[2])
    base = sim.carried[obj]
    c, s = math.cos(-sim.pose[2]), math.sin(-sim.pose[2])
    for o in stack:                      # keep what stands on it where it stands, relative to it
        (ox, oy, oz), oyaw = sim.world.pose(o)
        dx, dy = ox - x, oy - y
        sim.carried[o] = (base[0] + c * dx - s * dy, base[1] + s * dx + c * dy, base[2] + oz - z, oyaw - sim.pose[2])
    _end_contacts(sim, obj, t1)
    sim.set_support(obj, onto, t1)
    for a in arms:
        if not onto:
            sim.hands[a] = obj
    sim.move_robot(sim.pose)
    for o in [obj] + stack:
        sim.rec.event("LocChange", (o,), t1)
        sim.trace_object(o, t1)
    sim.rec.event("PickUp", (obj,), t1)
    sim.rec.event("PickUp", (obj,), t1, "B")
    sim.rec.begin("ObjectInHand", (obj, key), t1)
    sim.rec.begin("ObjectInHand", (obj, key), t1, "B")
    sim.rec.begin("Attached", ("robot", obj), t1)
    for a in arms:
        sim.belief.holding[a].append(obj)
    sim.belief.update_object(obj, support=None)
    sim.believe_place(obj, "robot", t1)
    if ref:
        sim.belief.anchors[ref] = obj
    return t1


def _end_contacts(sim: Sim, obj: str, t: float) -> None:
    for pair in sorted(p for p in sim.contacts if obj in p):
        sim.rec.event("CollisionEnd", pair, t)
        sim.rec.end("Contact", pair, t)
        sim.contacts.discard(pair)
    for s in sim.secondary.pop(obj, []):
        sim.rec.end("Supporting", (s, obj), t)


def _drop_height(sim: Sim, obj: str, place: Placement, skip: set[str]) -> float:
    """Top of whatever is under the object's footprint at the target (vertical rays)."""
    geom = sim.layout.objects[obj].geom
    top = (place.ceiling - 0.005) if place.ceiling else place.z + 0.6
    c, s = math.cos(place.yaw), math.sin(place.yaw)
    hx, hy = geom.size[0] * 0.45, geom.size[1] * 0.45
    pts = [(place.x + c * dx - s * dy, place.y + s * dx + c * dy)
           for dx, dy in ((0, 0), (hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy), (hx, 0), (-hx, 0), (0, hy), (0, -hy))]
    hits = sim.world.client.rayTestBatch([(px, py, top) for px, py in pts], [(px, py, -0.01) for px, py in pts])
    zs = [h[3][2] for h in hits if h[0] >= 0 and sim.world.info[h[0]].name not in skip]
    return max(zs) if zs else 0.0


def put_down(sim: Sim, obj: str, place: Placement, arm: str | None, task: str | None, t0: float) -> float:
    d = sim.robot.durations
    held_arm = sim.arm_holding(obj)
    if held_arm is None:
        raise F.ObjectNotInHand(f"the robot does not hold {obj}")
    stack = sim.stacked_on(obj)
    arms = [a for a, h in sim.hands.items() if h == obj] or [held_arm]
    intended = {sim.owner(place.surface), *place.refs, *stack}
    for b in sim.belief.objects_.values():
        if b.id != obj and b.support is not None and is_a(b.cls, COVERING) \
                and math.hypot(b.pose[0] - place.x, b.pose[1] - place.y) < 0.3:
            intended.add(b.id)
    sim.rec.expect(task, [f"PutDown({obj})", f"LocChange({obj})"] + [f"LocChange({o})" for o in stack]
                   + [f"Collision({obj}, {s})" for s in sorted(intended)])
    for a in arms:
        if not sim.robot.can_reach(sim.pose, a, place.point()):
            raise F.Unreachable(f"({place.x:.2f}, {place.y:.2f}) is out of reach of the {a} arm "
                                f"from ({sim.pose[0]:.2f}, {sim.pose[1]:.2f})")
    t1 = t0 + (d.put_down_both if len(arms) == 2 else d.put_down) + d.per_stacked * len(stack)
    geom = sim.layout.objects[obj].geom
    skip = {obj, *stack, *sim.carried}
    z = _drop_height(sim, obj, place, skip) + geom.size[2] / 2 + 0.001
    (ox, oy, oz), oyaw = sim.world.pose(obj)
    sim.world.set_pose(obj, (place.x, place.y, z), place.yaw)
    c, s = math.cos(place.yaw - oyaw), math.sin(place.yaw - oyaw)
    for o in stack:
        (px, py, pz), pyaw = sim.world.pose(o)
        dx, dy = px - ox, py - oy
        sim.world.set_pose(o, (place.x + c * dx - s * dy, place.y + s * dx + c * dy, z + pz - oz), pyaw + place.yaw - oyaw)
    for o in [obj] + stack:
        sim.carried.pop(o, None)
    for a in arms:
        if sim.hands[a] == obj:
            sim.hands[a] = None
    moved = sim.world.settle([obj] + stack)
    supporters = _supporters(sim, obj)
    primary = supporters[0] if supporters else "floor"
    sim.set_support(obj, _support_id(sim, primary, obj), t1)
    sim.secondary[obj] = [s_ for s_ in supporters[1:]]
    for s_ in sim.secondary[obj]:
        sim.rec.begin("Supporting", (s_, obj), t1)
    for other in supporters + [n for n, _, dist in sim.world.touching(obj) if dist < -0.003 and n not in supporters]:
        if other in stack:
            continue
        sim.rec.event("Collision", (obj, other), t1)
        sim.rec.begin("Contact", (obj, other), t1)
        sim.contacts.add((obj, other))
    for o in [obj] + stack:
        sim.rec.event("LocChange", (o,), t1)
        sim.trace_object(o, t1)
        if moved.get(o, 0.0) > FELL:
            sim.rec.trace.intervals.append(Interval("Moving", (o,), t1 - SETTLE_S, t1, "W"))
    for ev_dom in ("W", "B"):
        sim.rec.event("PutDown", (obj,), t1, ev_dom)
    for dom in ("W", "B"):
        for args in sim.rec.open_matching("ObjectInHand", obj, dom):
            sim.rec.end("ObjectInHand", args, t1, dom)
    sim.rec.end("Attached", ("robot", obj), t1)
    for a in ("left", "right"):
        if obj in sim.belief.holding[a]:
            sim.belief.holding[a].remove(obj)
    sim.belief.update_object(obj, pose=(place.x, place.y, place.z + geom.size[2] / 2, place.yaw),
                             support=place.surface)
    sim.believe_place(obj, sim.belief.support_owner(place.surface), t1)
    return t1


def _supporters(sim: Sim, obj: str) -> list[str]:
    """Bodies the settled object rests on, the highest contact first."""
    (_, _, z), _ = sim.world.pose(obj)
    found: dict[str, float] = {}
    for other, nz, cz in sim.world.contacts(obj):
        if nz > 0.5 and cz < z:
            found[other] = max(found.get(other, -1.0), cz)
    for other, normal, dist in sim.world.touching(obj):
        if other not in found and normal[2] > 0.5 and dist < 0.002:
            found[other] = sim.world.aabb(other)[1][2]
    return sorted(found, key=lambda n: (-found[n], n))


def _support_id(sim: Sim, name: str, obj: str) -> str:
    """A furniture supporter is named by its surface (``cupboard.shelf-0``), objects by their id."""
    if name in sim.support or name == "floor":
        return name
    (_, _, z), _ = sim.world.pose(obj)
    surfs = [s for s in sim.layout.surfaces.values() if s.owner == name]
    if not surfs:
        return name
    return min(surfs, key=lambda s: abs(z - s.z)).id
