"""The navigation process module: plan on the belief map, follow the path in the world.

Expected events: ``LocChange(robot)`` and ``LocChange(o)`` of every carried object.  Along the path
the base and the carried objects are checked against the bodies near each sample with pybullet's
``getClosestPoints`` (a numpy AABB pre-filter keeps the pairs few).  A new contact is a
``Collision`` (unexpected: the module did not plan it); the base pushes what is light enough to be
pushed (a chair, an object on the floor: ``LocChange``) and stops at what is not (``BlockedByObstacle``).
"""
from __future__ import annotations

import math

import numpy as np

from app.projection import failures as F
from app.projection.navmap import CLEARANCE, clearance, footprint_free, grid_for, plan_path
from app.projection.shapes2d import Rect
from app.projection.robot import profile_position, profile_time
from app.projection.sim import Sim

STEP = 0.1            # m between collision samples when driving
TURN_STEP = 0.25      # rad between samples when turning
CONTACT = 0.005       # m: closer than this counts as touching
BLOCK_DEPTH = 0.01    # m of penetration into an immovable body that stops the base
CHECK_KINDS = ("wall", "furniture", "door", "drawer", "object")
REPLANS = 2
MAX_PUSH = 0.4       # m a chair can be shoved in one drive before it jams
SHORT_MOVE = 1.5      # m: shorter repositionings are one quasi-holonomic move if the footprint fits


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _turn(out, t, x, y, yaw, ang, d) -> tuple[float, float]:
    if abs(ang) < 1e-4:
        return t, yaw
    dur = profile_time(ang, d.rotation_speed, d.rotation_accel)
    n = max(1, int(abs(ang) / TURN_STEP) + 1)
    for k in range(1, n + 1):
        tk = dur * k / n
        out.append((t + tk, x, y, yaw + math.copysign(profile_position(tk, abs(ang), d.rotation_speed,
                                                                          d.rotation_accel), ang)))
    return t + dur, wrap(yaw + ang)


def motion(start, waypoints, goal_yaw, d, escape=(0.0, 0.0)) -> list[tuple[float, float, float, float]]:
    """Timed samples (t, x, y, yaw): an ``escape`` move (dx, dy) first, a turn on the spot towards
    the path, one continuous drive along the polyline (one speed-up, one slow-down: the local
    planner takes the corners without stopping), and a turn on the spot to the goal heading."""
    x, y, yaw = start
    t = 0.0
    out = [(0.0, x, y, yaw)]
    dist = math.hypot(*escape)
    if dist > 0:
        dur = profile_time(dist, d.backward_speed, d.acceleration)
        n = max(1, int(dist / STEP) + 1)
        for k in range(1, n + 1):
            tk = dur * k / n
            s = profile_position(tk, dist, d.backward_speed, d.acceleration) / dist
            out.append((tk, x + s * escape[0], y + s * escape[1], yaw))
        x, y = x + escape[0], y + escape[1]
        t = dur
    pts = [(x, y)] + [p for p in waypoints[1:]]
    segs = [(a, b, math.dist(a, b)) for a, b in zip(pts, pts[1:]) if math.dist(a, b) > 1e-6]
    if segs:
        (ax, ay), (bx, by), _ = segs[0]
        t, yaw = _turn(out, t, x, y, yaw, wrap(math.atan2(by - ay, bx - ax) - yaw), d)
        total = sum(L for _, _, L in segs)
        dur = profile_time(total, d.forward_speed, d.acceleration)
        n = max(1, int(total / STEP) + 1)
        for k in range(1, n + 1):
            tk = dur * k / n
            s = profile_position(tk, total, d.forward_speed, d.acceleration)
            for (ax, ay), (bx, by), L in segs:
                if s <= L + 1e-9:
                    break
                s -= L
            f = min(s / L, 1.0)
            out.append((t + tk, ax + (bx - ax) * f, ay + (by - ay) * f, math.atan2(by - ay, bx - ax)))
        t += dur
        x, y, yaw = bx, by, math.atan2(by - ay, bx - ax)
    _turn(out, t, x, y, yaw, wrap(goal_yaw - yaw), d)
    return out


def holonomic(start, goal, d) -> list[tuple[float, float, float, float]]:
    """A short quasi-holonomic move: translate (forward fast, sideways slowly) while turning."""
    x, y, yaw = start
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = goal[0] - x, goal[1] - y
    fwd, side = abs(c * dx + s * dy), abs(-s * dx + c * dy)
    ang = wrap(goal[2] - yaw)
    speed = d.forward_speed if fwd >= side * 3 else d.sideways_speed
    dur = max(profile_time(math.hypot(dx, dy), speed, d.acceleration),
              profile_time(ang, d.rotation_speed, d.rotation_accel))
    n = max(2, int(max(math.hypot(dx, dy) / STEP, abs(ang) / TURN_STEP)) + 1)
    return [(dur * k / n, x + dx * k / n, y + dy * k / n, yaw + ang * k / n) for k in range(n + 1)]


def _holonomic_ok(sim: Sim, goal) -> bool:
    x, y, yaw = sim.pose
    if math.dist((x, y), goal[:2]) > SHORT_MOVE:
        return False
    obstacles = sim.belief.obstacles()
    ang = wrap(goal[2] - yaw)
    h = sim.robot.half
    n = max(2, int(math.dist((x, y), goal[:2]) / 0.05) + int(abs(ang) / 0.1) + 1)
    return all(footprint_free(Rect(x + (goal[0] - x) * k / n, y + (goal[1] - y) * k / n, h, h, yaw + ang * k / n),
                              obstacles, 0.0) for k in range(n + 1))


def _away_from_contacts(sim: Sim) -> tuple[float, float] | None:
    """Touching something (the bumper knows): the unit direction away from it, else None."""
    touching = sorted(b for a, b in sim.contacts if a == "robot")
    ux = uy = 0.0
    for other in touching:
        for p in sim.world.closest(sim.robot.name, other, CONTACT):
            ux, uy = ux + p[5][0] - p[6][0], uy + p[5][1] - p[6][1]
    norm = math.hypot(ux, uy)
    return (ux / norm, uy / norm) if norm > 1e-9 else None


def _escape(sim: Sim, goal, heading: float) -> tuple[float, float]:
    """A short holonomic move (back, back-sideways, sideways) that gives the base room to turn
    towards ``heading`` (the path's first leg), and, when the bumper touches something, takes it
    away from that."""
    obstacles = sim.belief.obstacles()
    x, y, yaw = sim.pose
    need = sim.robot.radius + CLEARANCE
    away = _away_from_contacts(sim)
    if away is None:
        if math.dist((x, y), goal[:2]) < 0.05 or clearance(obstacles, x, y) >= need:
            return 0.0, 0.0
        if abs(wrap(heading - yaw)) < 0.3:
            return 0.0, 0.0
    h = sim.robot.half
    rels = (math.pi, math.pi - 0.5, math.pi + 0.5, math.pi - 1.0, math.pi + 1.0, math.pi / 2, -math.pi / 2,
            0.5, -0.5, 0.0)
    fallback = None
    for dist in (0.1, 0.2, 0.3, 0.45, 0.6, 0.8):
        for rel in rels:
            dx, dy = dist * math.cos(yaw + rel), dist * math.sin(yaw + rel)
            if away is not None and dx * away[0] + dy * away[1] < 0.05:
                continue
            if not all(footprint_free(Rect(x + dx * f, y + dy * f, h, h, yaw), obstacles, 0.0) for f in (0.5, 1.0)):
                continue
            if clearance(obstacles, x + dx, y + dy) >= need:
                return dx, dy
            fallback = fallback or (dx, dy)
    return fallback if away is not None and fallback else (0.0, 0.0)


def _dock(grid, path, goal, tight: bool) -> list:
    """End with a straight drive along the goal heading, so the base turns away from furniture
    (``tight``: turning at the goal itself would sweep a believed obstacle)."""
    if len(path) < 2:
        return path
    for back in (0.5, 0.35, 0.2):
        pre = (goal[0] - back * math.cos(goal[2]), goal[1] - back * math.sin(goal[2]))
        if math.dist(path[-2], goal[:2]) <= back + 1e-6 and not tight:
            break
        if grid.is_free(*grid.cell(*pre)) and grid.line_free(path[-2], pre, skip=0.25 if len(path) == 2 else 0.0):
            return path[:-1] + [pre, path[-1]]
    return path


def _candidates(sim: Sim, movers: list[str]) -> tuple[list[str], np.ndarray]:
    names, boxes = [], []
    skip = set(movers) | {sim.robot.name}
    for body, info in sim.world.info.items():
        if info.kind in CHECK_KINDS and info.name not in skip:
            lo, hi = sim.world.client.getAABB(body)
            names.append(info.name)
            boxes.append((lo[0], lo[1], hi[0], hi[1]))
    return names, np.array(boxes).reshape(-1, 4)


def navigate(sim: Sim, goal: tuple[float, float, float], task: str | None, t0: float, attempt: int = 0) -> float:
    """Drive to ``goal`` (x, y, yaw); returns the end time or raises a navigation failure.

    Blocked by something movable it did not know of, the module marks it in the map and replans
    (a move_base-style recovery), at most :data:`REPLANS` times; the collision stays in the trace."""
    d = sim.robot.durations
    carried = sim.held_objects()
    sim.rec.expect(task, ["LocChange(robot)"] + [f"LocChange({o})" for o in carried])
    # plan with the circumscribed radius: turning at any waypoint then sweeps nothing believed
    grid = grid_for(sim.spec.bounds, sim.belief.obstacles(), sim.robot.radius + CLEARANCE)
    if math.dist(sim.pose[:2], goal[:2]) < 0.01 and abs(wrap(sim.pose[2] - goal[2])) < 0.02:
        return t0                                     # already there
    samples = None
    path = plan_path(grid, sim.pose[:2], goal[:2])
    ahead = path[1] if path and len(path) > 1 else goal
    escape = _escape(sim, goal, math.atan2(ahead[1] - sim.pose[1], ahead[0] - sim.pose[0]))
    if escape != (0.0, 0.0):
        path = plan_path(grid, (sim.pose[0] + escape[0], sim.pose[1] + escape[1]), goal[:2])
    if path is not None:
        tight = clearance(sim.belief.obstacles(), goal[0], goal[1]) < sim.robot.radius + CLEARANCE
        samples = motion(sim.pose, _dock(grid, path, goal, tight), goal[2], d, escape)
    if _holonomic_ok(sim, goal):
        short = holonomic(sim.pose, goal, d)
        if samples is None or short[-1][0] < samples[-1][0]:
            samples = short
    if samples is None:
        raise F.NoPath(f"no path on the belief map from ({sim.pose[0]:.2f}, {sim.pose[1]:.2f}) "
                       f"to ({goal[0]:.2f}, {goal[1]:.2f})", t0 + d.goal_overhead)
    t_start = t0 + d.goal_overhead
    if len(samples) <= 1:
        return t_start
    movers = [sim.robot.name] + carried
    names, boxes = _candidates(sim, movers)
    reach = sim.robot.radius + max((math.hypot(*sim.carried[o][:2]) + 0.25 for o in carried), default=0.0)
    pts = np.array([(s[1], s[2]) for s in samples])
    near = ((boxes[None, :, 0] <= pts[:, None, 0] + reach) & (boxes[None, :, 2] >= pts[:, None, 0] - reach)
            & (boxes[None, :, 1] <= pts[:, None, 1] + reach) & (boxes[None, :, 3] >= pts[:, None, 1] - reach))
    for o in [sim.robot.name] + carried:
        sim.rec.event("LocChange", (o,), t_start)
    sim.rec.event("LocChange", ("robot",), t_start, "B")
    for o in movers:
        sim.rec.begin("Moving", (o if o != sim.robot.name else "robot",), t_start)
    sim.rec.begin("Moving", ("robot",), t_start, "B")
    prev = samples[0]
    blocked: str | None = None
    pushed: dict[str, float] = {}
    t_end = t_start + samples[-1][0]
    for k, (ts, x, y, yaw) in enumerate(samples[1:], start=1):
        t = t_start + ts
        idx = np.nonzero(near[k])[0]
        touching_now: set[tuple[str, str]] = set()
        if len(idx) or sim.contacts:
            sim.move_robot((x, y, yaw))
            for j in idx:
                other = names[j]
                for mover in movers:
                    pts_ = sim.world.closest(mover, other, CONTACT)
                    if not pts_:
                        continue
                    p = min(pts_, key=lambda q: q[8])
                    a = "robot" if mover == sim.robot.name else mover
                    touching_now.add((a, other))
                    if (a, other) not in sim.contacts:
                        sim.rec.event("Collision", (a, other), t)
                        sim.rec.begin("Contact", (a, other), t)
                        sim.contacts.add((a, other))
                    if p[8] < 0 and mover == sim.robot.name:
                        if sim.world.info[sim.world.ids[other]].movable and _push(sim, other, p, t, pushed):
                            continue
                        if p[8] < -BLOCK_DEPTH:
                            blocked = other
            mover_names = {"robot", *carried}
            for pair in sorted(p_ for p_ in sim.contacts - touching_now if p_[0] in mover_names):
                sim.rec.event("CollisionEnd", pair, t)
                sim.rec.end("Contact", pair, t)
                sim.contacts.discard(pair)
        if blocked:
            sim.move_robot(prev[1:])
            t_end = t
            break
        prev = (ts, x, y, yaw)
        if k % 5 == 0:
            sim.rec.trace.robot_path.append((t, x, y, yaw))
    sim.move_robot(prev[1:])
    sim.trace_robot(t_end)
    for o in carried:
        sim.trace_object(o, t_end)
    for o in movers + sorted(pushed):
        sim.rec.end("Moving", (o if o != sim.robot.name else "robot",), t_end)
    sim.rec.end("Moving", ("robot",), t_end, "B")
    sim.belief.robot_pose = sim.pose
    sim.set_robot_place(t_end)
    if blocked:
        info = sim.world.info[sim.world.ids[blocked]]
        if info.movable and blocked in sim.belief.furniture:     # the bump marks it in the map
            f = sim.belief.furniture[blocked]
            (bx, by, _), byaw = sim.world.pose(blocked)
            rect = Rect(bx, by, f.size[0] / 2, f.size[1] / 2, byaw)
            sim.belief.know_furniture(blocked, rect)
            h = sim.robot.half
            if attempt < REPLANS and footprint_free(Rect(goal[0], goal[1], h, h, goal[2]), ((blocked, rect),), 0.0):
                return navigate(sim, goal, task, t_end, attempt + 1)
        raise F.BlockedByObstacle(f"the base ran into {blocked} at ({prev[1]:.2f}, {prev[2]:.2f})", t_end)
    return t_end


def _push(sim: Sim, other: str, p, t: float, pushed: dict[str, float]) -> bool:
    """The base shoves a light body out of its way (along the contact normal, in the floor plane);
    False when the body is jammed against something that does not move (a table, a wall) or has
    been shoved :data:`MAX_PUSH` already (it tips or sticks: the bumper stops the base)."""
    nx, ny = p[7][0], p[7][1]
    norm = math.hypot(nx, ny)
    if norm < 1e-9 or pushed.get(other, 0.0) > MAX_PUSH:
        return False
    depth = p[8] - 0.001
    pushed[other] = pushed.get(other, 0.0) - depth
    pos, q = sim.world.full_pose(other)
    new = (pos[0] + nx / norm * depth, pos[1] + ny / norm * depth, pos[2])
    sim.world.set_pose(other, new, q)
    for name, _, dist in sim.world.touching(other, 0.0):
        if dist < -BLOCK_DEPTH and not sim.world.info[sim.world.ids[name]].movable:
            sim.world.set_pose(other, pos, q)
            return False
    sim.trace_object(other, t)
    if not sim.rec.is_open("Moving", (other,)):
        sim.rec.event("LocChange", (other,), t)
        sim.rec.begin("Moving", (other,), t)
    return True
