"""Devices and materials: open/close (physical door and drawer bodies), turn on/off, fill, pour,
stir, flip, wait.  Effects are symbolic occasions (``IsOpen``, ``SwitchedOn``, ``Contains``) with
durations from ``durations.yaml``; the physical part is the door or drawer that swings or slides
(and may hit the robot: an unexpected ``Collision``), carrying the drawer's contents along.
"""
from __future__ import annotations

import math

from app.planlib.designators import Quant  # the importer's amount type, as plans carry it
from app.projection import failures as F
from app.projection import furniture as fz
from app.projection.sim import Sim

#: litres per unit of the amounts the importer produces
LITRES = {"milliliter": 0.001, "liter": 1.0, "litre": 1.0, "cup": 0.24, "tablespoon": 0.015,
          "teaspoon": 0.005, "ounce": 0.0296, "pint": 0.473, "full": 0.25, "piece": 0.05}
SECONDS = {"second": 1.0, "minute": 60.0, "hour": 3600.0}


def litres(amount: Quant | None, default: float) -> float:
    if not isinstance(amount, Quant):
        return default
    return amount.value * LITRES.get(amount.unit, default)


def seconds(duration: Quant | None) -> float | None:
    if isinstance(duration, Quant) and duration.unit in SECONDS:
        return duration.value * SECONDS[duration.unit]
    return None


def _free_reaching_arm(sim: Sim, target, what: str) -> str:
    free = [a for a in ("left", "right") if sim.hands[a] is None]
    if not free:
        raise F.GripperOccupied(f"both grippers are busy; cannot {what}")
    for a in free:
        if sim.robot.can_reach(sim.pose, a, target):
            return a
    raise F.Unreachable(f"cannot {what}: out of reach from ({sim.pose[0]:.2f}, {sim.pose[1]:.2f})")


def handle_point(sim: Sim, fid: str) -> tuple[float, float, float]:
    return fz.handle_point(sim.belief.furniture[fid], sim.is_open.get(fid, False))


def set_open(sim: Sim, fid: str, want: bool, task: str | None, t0: float) -> float:
    """Open (``want``) or close a cupboard door, a drawer, or a device door (symbolic)."""
    f = sim.belief.furniture.get(fid)
    if f is None or not (f.kind in ("cupboard", "drawer") or f.device):
        raise F.DeviceFailure(f"{fid} has nothing to open or close")
    moving = f"{fid}.door" if f.kind == "cupboard" else f"{fid}.drawer"
    contents = [o for o, _ in sorted(sim.support.items()) if _in_drawer(sim, o, fid)] if f.kind == "drawer" else []
    sim.rec.expect(task, [f"LocChange({moving})"] + [f"LocChange({o})" for o in contents])
    if sim.is_open.get(fid, False) == want:
        return t0
    _free_reaching_arm(sim, handle_point(sim, fid), f"{'open' if want else 'close'} {fid}")
    d = sim.robot.durations
    if f.kind == "drawer":
        t1 = t0 + (d.open_drawer if want else d.close_drawer)
    else:
        t1 = t0 + (d.open_door if want else d.close_door)
    if f.kind in ("cupboard", "drawer"):
        x, y, yaw = fz.moving_pose(f, want)
        sim.world.set_pose(moving, (x, y, 0.0), yaw)
        sim.rec.event("LocChange", (moving,), t1)
        if contents:
            k = f.drawer_travel if want else -f.drawer_travel
            dx, dy = math.sin(f.yaw) * k, -math.cos(f.yaw) * k
            for o in contents:
                (ox, oy, oz), q = sim.world.full_pose(o)
                sim.world.set_pose(o, (ox + dx, oy + dy, oz), q)
                b = sim.belief.objects_[o]
                sim.belief.update_object(o, pose=(b.pose[0] + dx, b.pose[1] + dy, b.pose[2], b.pose[3]))
                sim.rec.event("LocChange", (o,), t1)
        pts = sim.world.closest(moving, sim.robot.name, 0.0)
        if pts and ("robot", moving) not in sim.contacts:
            sim.rec.event("Collision", (moving, "robot"), t1)
            sim.rec.begin("Contact", (moving, "robot"), t1)
            sim.contacts.add(("robot", moving))
    sim.is_open[fid] = want
    sim.belief.set_open(fid, want)
    for dom in ("W", "B"):
        (sim.rec.begin if want else sim.rec.end)("IsOpen", (fid,), t1, dom)
    return t1


def _in_drawer(sim: Sim, obj: str, fid: str) -> bool:
    seen, sup = set(), sim.support.get(obj)
    while sup in sim.support and sup not in seen:
        seen.add(sup)
        sup = sim.support[sup]
    surf = sim.layout.surfaces.get(sup) if sup else None
    return bool(surf and surf.moves_with_drawer and surf.owner == fid)


def switch(sim: Sim, fid: str, on: bool, task: str | None, t0: float) -> float:
    f = sim.belief.furniture.get(fid)
    sim.rec.expect(task, [])
    if f is None or not f.device:
        raise F.DeviceFailure(f"{fid} is not a device that can be switched")
    if (fid in sim.switched_on) == on:
        return t0
    x, y = fz.to_world(f, 0.0, -f.size[1] / 2)
    _free_reaching_arm(sim, (x, y, min(f.size[2], 1.0)), f"switch {fid} {'on' if on else 'off'}")
    t1 = t0 + (sim.robot.durations.turn_on if on else sim.robot.durations.turn_off)
    (sim.switched_on.add if on else sim.switched_on.discard)(fid)
    for dom in ("W", "B"):
        (sim.rec.begin if on else sim.rec.end)("SwitchedOn", (fid,), t1, dom)
    return t1


def _set_contains(sim: Sim, container: str, content: str, litres_: float, t: float) -> None:
    held = sim.contents.setdefault(container, {})
    before = held.get(content, 0.0)
    held[content] = max(before + litres_, 0.0)
    if before <= 1e-9 < held[content]:
        for dom in ("W", "B"):
            sim.rec.begin("Contains", (container, content), t, dom)
    elif held[content] <= 1e-9 < before:
        for dom in ("W", "B"):
            sim.rec.end("Contains", (container, content), t, dom)


def fill(sim: Sim, container: str, content: str, amount, task: str | None, t0: float) -> float:
    sim.rec.expect(task, [])
    if container not in sim.carried:
        raise F.ObjectNotInHand(f"fill: the robot does not hold {container}")
    d = sim.robot.durations
    vol = litres(amount, d.default_amount)
    t1 = t0 + d.fill_overhead + vol / d.tap_flow
    _set_contains(sim, container, content, vol, t1)
    return t1


def pour(sim: Sim, source: str, target: str, amount, task: str | None, t0: float) -> float:
    sim.rec.expect(task, [])
    if source not in sim.carried:
        raise F.ObjectNotInHand(f"pour: the robot does not hold {source}")
    have = sim.contents.get(source, {})
    if not any(v > 1e-9 for v in have.values()):
        raise F.DeviceFailure(f"pour: {source} is empty")
    d = sim.robot.durations
    total = sum(have.values())
    vol = min(litres(amount, total), total)
    t1 = t0 + d.pour_overhead + vol / d.pour_flow
    for content, v in sorted(have.items()):
        share = vol * v / total
        _set_contains(sim, source, content, -share, t1)
        _set_contains(sim, target, content, share, t1)
    return t1


def stir(sim: Sim, container: str, instrument: str | None, duration, task: str | None, t0: float) -> float:
    sim.rec.expect(task, [])
    if instrument and instrument not in sim.carried:
        raise F.ObjectNotInHand(f"stir: the robot does not hold {instrument}")
    d = sim.robot.durations
    secs = seconds(duration)
    return t0 + (secs if secs is not None else d.stir_stroke * d.stir_default_strokes)


def flip(sim: Sim, obj: str, instrument: str | None, task: str | None, t0: float) -> float:
    sim.rec.expect(task, [])
    if instrument and instrument not in sim.carried:
        raise F.ObjectNotInHand(f"flip: the robot does not hold {instrument}")
    return t0 + sim.robot.durations.flip


def wait(sim: Sim, duration, task: str | None, t0: float) -> float:
    sim.rec.expect(task, [])
    secs = seconds(duration)
    if secs is None:
        raise F.DesignatorUnresolved(f"wait: no duration in seconds/minutes/hours ({duration})")
    return t0 + secs
