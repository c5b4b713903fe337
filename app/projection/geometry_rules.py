"""Geometry the reasoning rules share: entity positions and extents in the belief, the diner's
frame of a seat, and candidate base poses around a target (paper 003's ``(to reach)`` / ``(to see)``).

Everything here reads the belief state only: the robot reasons with what it believes (a chair
that was moved but not perceived is still where the map says).
"""
from __future__ import annotations

import math
from functools import lru_cache

from app.projection import furniture as fz
from app.projection.belief import BeliefState
from app.projection.navmap import CLEARANCE, clearance, footprint_free
from app.projection.placement import BasePose
from app.projection.robot import RobotModel
from app.projection.shapes2d import Circle, Rect, intersects

REACH_RADII = (0.5, 0.6, 0.7, 0.75, 0.8)
SEE_RADII = (0.8, 1.0, 1.3, 1.6)
ANGLE_OFFSETS = (0.0, 0.3, -0.3, 0.6, -0.6, 1.0, -1.0)
MAX_POSES = 10
DOCK = 0.5          # m of straight final approach (see pm_navigation._dock)
PROBE = 0.005       # m: the centre point of an item placed beside a landmark (as a small disc)
LEVEL = 0.15        # m: items whose top is this close to the landmark's share its level
UNDER_TOL = 0.005   # m: an item whose top is this close to a landmark's bottom lies under it
MAX_STEPS = 4       # items stepped past to find a free spot beside a landmark


def unit(a: float) -> tuple[float, float]:
    return math.cos(a), math.sin(a)


def entity_point(belief: BeliefState, eid: str) -> tuple[float, float, float]:
    """Centre x, y and top z of an object or piece of furniture, as believed."""
    if eid in belief.objects_:
        b = belief.objects_[eid]
        return b.pose[0], b.pose[1], b.top
    f = belief.furniture[eid]
    return f.center[0], f.center[1], f.size[2]


def half_extent(belief: BeliefState, eid: str | None, direction: tuple[float, float], size=None, yaw=0.0,
                round_=False) -> float:
    """Half the extent of an entity (or of a size at ``yaw``) along ``direction``."""
    if eid is not None:
        if eid in belief.objects_:
            b = belief.objects_[eid]
            size, yaw, round_ = b.geom.size, b.pose[3], b.geom.primitive == "cylinder"
        elif eid in belief.furniture:
            f = belief.furniture[eid]
            size, yaw, round_ = f.size, f.yaw, False
        else:
            return 0.0
    if size is None:
        return 0.0
    if round_:
        return max(size[0], size[1]) / 2
    c, s = math.cos(yaw), math.sin(yaw)
    ax, ay = direction[0] * c + direction[1] * s, -direction[0] * s + direction[1] * c
    return abs(ax) * size[0] / 2 + abs(ay) * size[1] / 2


def chair_forward(belief: BeliefState, chair: str) -> tuple[float, float]:
    """The direction a person sitting on ``chair`` faces (furniture fronts are on local -y)."""
    f = belief.furniture[chair]
    return math.sin(f.yaw), -math.cos(f.yaw)


def nearest_seat_chair(belief: BeliefState, x: float, y: float) -> str | None:
    seats = belief.spec.seats_of()
    if not seats:
        return None
    return min(seats, key=lambda s: math.dist(belief.furniture[s.chair].center, (x, y))).chair


def table_in_front(belief: BeliefState, chair: str) -> str | None:
    """The table a chair stands at (the seat's table, else the nearest table)."""
    for s in belief.spec.seats:
        if s.chair == chair:
            return s.table
    tables = [f for f in belief.furniture.values() if f.kind == "table"]
    if not tables:
        return None
    c = belief.furniture[chair].center
    return min(tables, key=lambda t: math.dist(t.center, c)).id


def edge_point(belief: BeliefState, table: str, x: float, y: float) -> tuple[float, float]:
    """The point of the table's edge nearest to (x, y)."""
    f = belief.furniture[table]
    r = fz.footprint(f)
    lx, ly = r.to_local(x, y)
    return r.to_world(max(-r.hx, min(r.hx, lx)), max(-r.hy, min(r.hy, ly)))


def approach_directions(belief: BeliefState, around: str | None, x: float, y: float) -> list[float]:
    """Headings (from the target outwards) to stand at, best first."""
    if around is None or around not in belief.furniture:
        return [a * math.pi / 2 for a in range(4)]
    f = belief.furniture[around]
    front = math.atan2(-math.cos(f.yaw), math.sin(f.yaw))
    if f.kind == "chair":                       # a chair is handled from behind its backrest
        return [front + math.pi, front + math.pi / 2, front - math.pi / 2]
    if f.kind != "table":
        return [front]
    r = fz.footprint(f)
    lx, ly = r.to_local(x, y)
    edges = [(r.hx - lx, 0.0), (r.hx + lx, math.pi), (r.hy - ly, math.pi / 2), (r.hy + ly, -math.pi / 2)]
    return [f.yaw + a for _, a in sorted(edges)]


def moving_obstacles(belief: BeliefState, around: str | None) -> tuple[tuple[str, Rect], ...]:
    """The open door / drawer of a container the robot is about to use: keep out of its way."""
    if around in belief.furniture and belief.furniture[around].kind in ("cupboard", "drawer"):
        rect = fz.moving_footprint(belief.furniture[around], True)
        return ((f"{around}.open", rect),) if rect is not None else ()
    return ()


def base_poses(belief: BeliefState, robot: RobotModel, point: tuple[float, float, float], around: str | None,
               purpose: str = "reach") -> tuple[BasePose, ...]:
    obstacles = belief.obstacles() + moving_obstacles(belief, around)
    if around in belief.furniture and around not in belief.known_furniture:     # do not stand on a chair
        obstacles += ((around, fz.footprint(belief.furniture[around])),)
    dirs = tuple(approach_directions(belief, around, point[0], point[1]))
    key = tuple(round(v, 3) for v in point)
    poses = _poses(robot, key, dirs, obstacles, belief.spec.bounds, purpose)
    here = belief.robot_pose
    if _serves(robot, here, point, purpose) \
            and footprint_free(Rect(here[0], here[1], robot.half, robot.half, here[2]), obstacles, 0.0):
        return (BasePose(*here),) + tuple(p for p in poses if p.as_tuple() != tuple(here))
    return poses


def _serves(robot: RobotModel, pose, point, purpose: str) -> bool:
    """Whether the robot can already reach (or see) ``point`` from ``pose``."""
    if purpose == "reach":
        return any(robot.can_reach(pose, a, point) for a in ("left", "right"))
    x, y, yaw = pose
    dist = math.dist((x, y), point[:2])
    bearing = (math.atan2(point[1] - y, point[0] - x) - yaw + math.pi) % (2 * math.pi) - math.pi
    return SEE_RADII[0] * 0.5 <= dist <= SEE_RADII[-1] and abs(bearing) < robot.camera_fov / 2 * 0.8


@lru_cache(maxsize=8192)
def _poses(robot: RobotModel, point, dirs, obstacles, bounds, purpose) -> tuple[BasePose, ...]:
    out: list[tuple[bool, int, BasePose]] = []
    x0, y0, x1, y1 = bounds
    radii = REACH_RADII if purpose == "reach" else SEE_RADII
    for d in dirs:
        for off in ANGLE_OFFSETS:
            for r in radii:
                ux, uy = unit(d + off)
                x, y = point[0] + r * ux, point[1] + r * uy
                h = robot.half
                if not (x0 + h <= x <= x1 - h and y0 + h <= y <= y1 - h):
                    continue
                face = math.atan2(point[1] - y, point[0] - x)
                turn = math.atan2(robot.shoulder_y, r)       # bring one shoulder in line with the target
                yaw = next((w for w in (face, face + turn, face - turn)
                            if footprint_free(Rect(x, y, h, h, w), obstacles)
                            and (purpose != "reach" or any(robot.can_reach((x, y, w), a, point)
                                                           for a in ("left", "right")))), None)
                if yaw is None:
                    continue
                # best: a pose the base can drive straight into from a point where it may turn
                px, py = x - DOCK * math.cos(yaw), y - DOCK * math.sin(yaw)
                dock_ok = clearance(obstacles, px, py) >= robot.radius + CLEARANCE
                out.append((not dock_ok, len(out), BasePose(round(x, 4), round(y, 4), round(yaw, 4))))
                break                      # the nearest radius in this direction is enough
            if len(out) >= 2 * MAX_POSES:
                break
    return tuple(p for _, _, p in sorted(out)[:MAX_POSES])


# --- free spots beside a landmark ----------------------------------------------------------
def ground(belief: BeliefState, eid: str | None) -> set[str]:
    """The landmark and the items under it (a napkin and place mat below a fork): they never block
    a spot beside it.  Under = its footprint holds the landmark's centre and its top is not above
    the landmark's bottom (the belief's supports name the table, not the mat in between)."""
    if eid not in belief.objects_:
        return set()
    lm = belief.objects_[eid]
    bottom = lm.pose[2] - lm.geom.size[2] / 2
    centre = Circle(lm.pose[0], lm.pose[1], 0.001)
    return {eid} | {o.id for o in belief.objects_.values()
                    if o.support is not None and o.top <= bottom + UNDER_TOL and intersects(centre, o.shape())}


def taken(belief: BeliefState, p, ground: set[str]):
    """The believed item on the landmark's level whose footprint holds the point ``p``, if any."""
    probe = Circle(p[0], p[1], PROBE)
    for o in belief.objects_.values():
        if o.id in ground or o.id == belief.placing or o.support is None or abs(o.top - p[2]) > LEVEL:
            continue
        if intersects(probe, o.shape()):
            return o
    return None


def first_free(belief: BeliefState, u: tuple[float, float], p, dist: float, ground: set[str],
               clearance_: float) -> float:
    """How far along ``u`` from ``p`` the nearest free spot is, starting at ``dist``: "right of the
    fork" with the plate there means right of the plate too (a direction names a half-plane; the
    item goes to its nearest free spot).  ``clearance_`` is the placed item's half extent plus a gap."""
    for _ in range(MAX_STEPS):
        hit = taken(belief, (p[0] + u[0] * dist, p[1] + u[1] * dist, p[2]), ground)
        if hit is None:
            return dist
        hx, hy, _ = entity_point(belief, hit.id)
        along = (hx - p[0]) * u[0] + (hy - p[1]) * u[1]
        dist = max(dist, along + half_extent(belief, hit.id, u) + clearance_)
        ground = ground | {hit.id}
    return dist
