"""The projection's reasoning rules, registered into planlib's rule registry (paper 003).

Object designators: a named seat is its chair; furniture by class (the dining table and its
chairs first); objects by class with ``in``/``on`` constraints, the graspable ones (top of a stack,
not behind a closed door, not already placed) first.  Location designators: ``(to reach X)`` and
``(to see X)`` give base poses; spatial relations (in front of a chair, left/right of, behind,
the centre or a corner of something, on a surface, next to) give put-down placements, composed
in the diner's frame of the seat.  Each rule yields several solutions, best first, so a failed
navigation or put-down can retry with the next one.
"""
from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from functools import lru_cache

from app.planlib.designators import Designator, LocationDesig, ObjectDesig
from app.planlib.resolution import RuleRegistry
from app.planlib.rules import builtin_registry
from app.projection import furniture as fz
from app.projection import geometry_rules as G
from app.projection.belief import BeliefState
from app.projection.kbview import is_a
from app.projection.placement import Placement
from app.projection.robot import RobotModel
from app.projection.shapes2d import Circle, contains_point, intersects

GAP = 0.02          # m between neighbouring items of a place setting
EDGE_GAP = 0.03     # m between the table edge and an item placed in front of a chair
LEFT = ("toTheLeftOf",)
RIGHT = ("toTheRightOf",)
FRONT = ("inFrontOf-Generally", "belowOf")
BEHIND = ("behind-Generally", "aboveOf")
SIDE = ("toTheSideOf",)
NEAR = ("near", "nextTo")
CENTER = ("inCenterOf",)
ON = ("on-Physical", "on-UnderspecifiedSurface", "covers-Generic")
IN = ("in-ContGeneric", "in-UnderspecifiedContainer")
AT = ("to-UnderspecifiedLocation", "at-UnderspecifiedLocation", "place-setting-of")
SKIP_KEYS = {"frame"}
#: object designator keys that are not symbolic properties to compare (as in planlib's rule)
NOT_CHECKED = frozenset({"type", "lemma", "name", "property", "part-of", "for", "in", "on", "at"})


def _entities(reg: RuleRegistry, value, belief: BeliefState) -> list[str]:
    """The entity a landmark designator currently refers to (its first solution), as a list."""
    if isinstance(value, str):
        return [value] if (value in belief.objects_ or value in belief.furniture) else []
    if isinstance(value, ObjectDesig):
        for sol in reg.resolve(value, belief):
            if isinstance(sol.value, str):
                return [sol.value]
    return []


# --- object rules ------------------------------------------------------------------------
def _furniture_rule(d: Designator, belief: BeliefState) -> Iterator[str]:
    wanted = d.type
    name = d.get("name")
    if isinstance(name, str):
        for s in belief.spec.seats_of():
            if s.name == name:
                yield s.chair
                return
        if name in belief.furniture:
            yield name
        return  # a named thing is that thing or nothing, never another of its type
    if not isinstance(wanted, str):
        return
    dining = belief.spec.dining_table
    seat_chairs = [s.chair for s in belief.spec.seats_of()]
    matches = [f for f in belief.furniture.values() if is_a(f.cls, wanted)]
    order = lambda f: (f.id != dining, f.id not in seat_chairs,  # noqa: E731
                       seat_chairs.index(f.id) if f.id in seat_chairs else 0, f.id)
    for f in sorted(matches, key=order):
        yield f.id


def _object_rule(reg: RuleRegistry):
    def objects_graspable_first(d: Designator, belief: BeliefState) -> Iterator[str]:
        wanted, name = d.type, d.get("name")
        if isinstance(name, str) and name in belief.objects_:
            yield name
            return
        if not isinstance(wanted, str):
            return
        checks = [(k, v) for k, v in d.props if k not in NOT_CHECKED and isinstance(v, (str, int, float, bool))]
        inside = [e for v in d.all("in") for e in _entities(reg, v, belief)]
        on = [e for v in d.all("on") for e in _entities(reg, v, belief)]
        cands = []
        for b in belief.objects_.values():
            if not is_a(b.cls, wanted):
                continue
            if d.has("in") and belief.container_of(b.id) not in inside:
                continue
            if d.has("on") and (b.support is None or belief.support_owner(b.support) not in on):
                continue
            props = belief.object_properties(b.id)
            if not all(props.get(k) == v for k, v in checks):
                continue
            container = belief.container_of(b.id)
            closed = bool(container and not belief.open.get(container, True))
            covered = bool(belief.stacked_on(b.id))
            placed = b.id in belief.placed
            held = belief.held_by(b.id) is not None
            x, y, _ = G.entity_point(belief, b.id)
            dist = math.dist((x, y), belief.robot_pose[:2])
            cands.append(((not held, placed, covered, closed and not inside, round(dist, 3), b.id), b.id))
        for _, oid in sorted(cands):
            yield oid
    return objects_graspable_first


# --- placements ----------------------------------------------------------------------------
class _Frame:
    """Forward (away from the diner) and left directions."""

    def __init__(self, fwd: tuple[float, float]) -> None:
        n = math.hypot(*fwd) or 1.0
        self.f = (fwd[0] / n, fwd[1] / n)
        self.l = (-self.f[1], self.f[0])

    def yaw_for(self, size, round_: bool) -> float:
        a = math.atan2(self.f[1], self.f[0])
        if round_ or size is None:
            return a
        return a if size[0] >= 2 * size[1] else a + math.pi / 2


def _placed_extent(belief: BeliefState, frame: _Frame, u) -> float:
    obj = belief.placing
    if obj is None or obj not in belief.objects_:
        return 0.05
    b = belief.objects_[obj]
    round_ = b.geom.primitive == "cylinder"
    return G.half_extent(belief, None, u, b.geom.size, frame.yaw_for(b.geom.size, round_), round_)


def _region_point(reg, d: LocationDesig, belief: BeliefState, frame: _Frame) -> Iterator[tuple[str, tuple]]:
    region = str(d.get("region"))
    quals = {str(q) for q in (d.get("qualifiers") or ())}
    for eid in _entities(reg, d.get("of"), belief):
        x, y, z = G.entity_point(belief, eid)
        hf, hl = G.half_extent(belief, eid, frame.f), G.half_extent(belief, eid, frame.l)
        fx = (1 if "top" in quals or region in ("top", "back") else -1 if region in ("front", "bottom") or "bottom" in quals else 0)
        lx = (1 if "left" in quals else -1 if "right" in quals else 0)
        scale = 1.0 if region in ("corner", "edge", "top", "back", "front", "bottom", "end", "rim") else 0.5
        if region in ("center", "centre", "middle", "surface"):
            fx = lx = 0
        sides = (lx,)
        if region == "side" and lx == 0 and fx == 0:
            sides = (1, -1)                # "the side" of a thing: its left or right half, the free one first
        points = [(x + frame.f[0] * fx * hf * scale + frame.l[0] * s * hl * scale,
                   y + frame.f[1] * fx * hf * scale + frame.l[1] * s * hl * scale, z) for s in sides]
        ground = G.ground(belief, eid)
        for p in sorted(points, key=lambda p: G.taken(belief, p, ground) is not None):
            yield eid, p


def _contributions(reg, rel: str, value, belief: BeliefState, frame: _Frame) -> list[tuple]:
    """Alternatives of one relation: (landmark, point or None, surface or None)."""
    out: list[tuple] = []
    if isinstance(value, LocationDesig):
        if value.has("region"):
            for eid, p in _region_point(reg, value, belief, frame):
                out.append((f"{eid}#{value.get('region')}", p, None, eid))
        else:
            for pl in itertools.islice(_placements(reg, value, belief), 3):
                out.append(("loc", (pl.x, pl.y, pl.z), pl.surface, None))
        if rel in ON + IN + AT + CENTER:
            return out
        ents = [(lm, p, s, ref) for lm, p, s, ref in out]
        out = []
        for lm, p, s, ref in ents:
            out.extend(_offsets(rel, lm, p, None, belief, frame, ref))
        return out
    for eid in _entities(reg, value, belief):
        x, y, z = G.entity_point(belief, eid)
        f = belief.furniture.get(eid)
        if rel in ON + IN:
            if f is not None:
                out.append((eid, None, eid, eid))
            else:
                out.append((eid, (x, y, z), eid, eid))
        elif rel in FRONT and f is not None and f.kind == "chair":
            table = G.table_in_front(belief, eid)
            if table is None:
                continue
            ex, ey = G.edge_point(belief, table, f.center[0], f.center[1])
            fw = G.chair_forward(belief, eid)
            depth = _placed_extent(belief, _Frame(fw), fw) + EDGE_GAP
            out.append((eid, (ex + fw[0] * depth, ey + fw[1] * depth, belief.furniture[table].size[2]), table, eid))
        elif rel in CENTER + AT:
            if f is not None and f.kind == "chair":
                out.extend(_contributions(reg, FRONT[0], eid, belief, frame))
            else:
                out.append((eid, (x, y, z), None, eid))
        else:
            out.extend(_offsets(rel, eid, (x, y, z), eid, belief, frame, eid))
    return out


def _offsets(rel, lm, p, eid, belief, frame: _Frame, ref) -> list[tuple]:
    dirs = {**{r: [frame.l] for r in LEFT}, **{r: [(-frame.l[0], -frame.l[1])] for r in RIGHT},
            **{r: [frame.f] for r in BEHIND}, **{r: [(-frame.f[0], -frame.f[1])] for r in FRONT},
            **{r: [frame.l, (-frame.l[0], -frame.l[1])] for r in SIDE},
            **{r: [(-frame.l[0], -frame.l[1]), frame.l, frame.f, (-frame.f[0], -frame.f[1])] for r in NEAR}}
    out, later = [], []
    ground = G.ground(belief, ref)
    for u in dirs.get(rel, []):
        gap = GAP if eid is not None else 0.0
        dist = G.half_extent(belief, eid, u) + _placed_extent(belief, frame, u) + gap
        free = G.first_free(belief, u, p, dist, ground, _placed_extent(belief, frame, u) + GAP)
        out.append((lm, (p[0] + u[0] * free, p[1] + u[1] * free, p[2]), None, ref))
        if free != dist:                   # the adjacent spot (on what is there) stays a next solution
            later.append((lm, (p[0] + u[0] * dist, p[1] + u[1] * dist, p[2]), None, ref))
    return out + later


def _frame_of(reg, d: LocationDesig, belief: BeliefState) -> _Frame:
    for v in d.all("frame"):
        for eid in _entities(reg, v, belief):
            if eid in belief.furniture and belief.furniture[eid].kind == "chair":
                return _Frame(G.chair_forward(belief, eid))
    for rel, v in d.relations():
        if rel in FRONT and isinstance(v, ObjectDesig):
            for eid in _entities(reg, v, belief):
                if eid in belief.furniture and belief.furniture[eid].kind == "chair":
                    return _Frame(G.chair_forward(belief, eid))
    ref = next((e for _, v in d.relations() for e in _entities(reg, v, belief)), None)
    if ref is None and d.has("of"):
        ref = next(iter(_entities(reg, d.get("of"), belief)), None)
    if ref is not None:
        x, y, _ = G.entity_point(belief, ref)
        chair = G.nearest_seat_chair(belief, x, y)
        if chair:
            return _Frame(G.chair_forward(belief, chair))
    return _Frame((0.0, 1.0))


def _surface_under(belief: BeliefState, x: float, y: float, hint: str | None) -> tuple[str, float] | None:
    if hint in belief.objects_:
        return hint, belief.objects_[hint].top
    cands = [s for s in belief.layout.surfaces.values()
             if (hint is None or s.owner == hint) and contains_point(s.rect, x, y) and s.ceiling is None]
    if not cands and hint is not None:
        cands = [s for s in belief.layout.surfaces.values() if s.owner == hint]
    if not cands:
        return None
    s = max(cands, key=lambda s: s.z)
    return s.id, s.z


def _placements(reg, d: LocationDesig, belief: BeliefState) -> Iterator[Placement]:
    frame = _frame_of(reg, d, belief)
    rels = [(k, v) for k, v in d.relations() if k not in SKIP_KEYS]
    if d.has("region") and d.has("of"):
        rels = [("to-UnderspecifiedLocation", LocationDesig((("region", d.get("region")),
                                                             ("qualifiers", d.get("qualifiers") or ()),
                                                             ("of", d.get("of")))))] + rels
    options = [_contributions(reg, k, v, belief, frame) for k, v in rels]
    if not rels or any(not o for o in options):
        return
    obj = belief.placing
    b = belief.objects_.get(obj) if obj else None
    yaw = frame.yaw_for(b.geom.size if b else None, bool(b and b.geom.primitive == "cylinder"))
    for combo in itertools.islice(itertools.product(*options), 12):
        anchor, landmark, surface, refs = None, None, None, []
        for lm, p, surf, ref in combo:
            if ref:
                refs.append(ref)
            if surf is not None and surface is None:
                surface = surf
            if p is None:
                continue
            if anchor is None:
                anchor, landmark = list(p), lm
            elif lm == landmark and lm in belief.objects_:
                # a second relation to the same landmark adds its offset ("behind and right of the plate")
                lx, ly, _ = G.entity_point(belief, lm)
                anchor[0] += p[0] - lx
                anchor[1] += p[1] - ly
        if anchor is None:
            if surface is None:
                continue
            anchor = list(_free_spot(belief, surface))
        under = _surface_under(belief, anchor[0], anchor[1], surface)
        if under is None:
            continue
        sid, z = under
        ceiling = belief.layout.surfaces[sid].ceiling if sid in belief.layout.surfaces else None
        yield Placement(round(anchor[0], 4), round(anchor[1], 4), round(yaw, 4), sid, round(z, 4),
                        tuple(dict.fromkeys(refs)), ceiling)


def _free_spot(belief: BeliefState, owner: str) -> tuple[float, float, float]:
    """A point on ``owner``'s surface not taken by a believed object (nearest to the robot first)."""
    surfs = [s for s in belief.layout.surfaces.values() if s.owner == owner]
    if owner in belief.objects_:
        x, y, z = G.entity_point(belief, owner)
        return x, y, z
    rx, ry, _ = belief.robot_pose
    best = None
    for s in surfs:
        for i in range(-8, 9):
            for j in range(-6, 7):
                lx, ly = i * s.rect.hx / 9, j * s.rect.hy / 7
                x, y = s.rect.to_world(lx, ly)
                probe = Circle(x, y, 0.08)
                if any(intersects(probe, o.shape()) for o in belief.objects_.values() if o.support is not None
                       and abs(o.pose[2] - s.z) < 0.3):
                    continue
                d = math.dist((x, y), (rx, ry))
                if best is None or d < best[0]:
                    best = (d, (x, y, s.z))
    return best[1] if best else (*belief.furniture[owner].center, belief.furniture[owner].size[2])


# --- base poses ----------------------------------------------------------------------------
def _target_points(reg, value, belief: BeliefState) -> Iterator[tuple[tuple[float, float, float], str | None]]:
    if isinstance(value, LocationDesig):
        for pl in itertools.islice(_placements(reg, value, belief), 4):
            yield pl.point(), belief.support_owner(pl.surface) if pl.surface not in belief.objects_ else \
                _furniture_under(belief, pl.surface)
        return
    for eid in _entities(reg, value, belief):
        if eid in belief.objects_:
            container = belief.container_of(eid)
            yield G.entity_point(belief, eid), container or _furniture_under(belief, eid)
        else:
            f = belief.furniture[eid]
            if f.kind in ("cupboard", "drawer") or f.device:
                yield handle_point_belief(belief, eid), eid
            else:
                yield G.entity_point(belief, eid), eid


def handle_point_belief(belief: BeliefState, fid: str) -> tuple[float, float, float]:
    return fz.handle_point(belief.furniture[fid], belief.open.get(fid, False))


def _furniture_under(belief: BeliefState, eid: str) -> str | None:
    seen = set()
    while eid in belief.objects_ and eid not in seen:
        seen.add(eid)
        sup = belief.objects_[eid].support
        if sup is None:
            return None
        eid = belief.support_owner(sup)
    return eid if eid in belief.furniture else None


def _pose_rule(reg, robot: RobotModel, purpose: str):
    def rule(d: Designator, belief: BeliefState) -> Iterator[object]:
        for point, around in _target_points(reg, d.get("object"), belief):
            yield from G.base_poses(belief, robot, point, around, purpose)
    rule.__name__ = f"base-pose-to-{purpose}"
    return rule


@lru_cache(maxsize=4)
def projection_registry(robot: RobotModel) -> RuleRegistry:
    """planlib's built-in rules plus the projection's geometric ones (one registry per robot)."""
    reg = builtin_registry()
    # ours subsumes planlib's objects-by-type and also honours (in ...) / (on ...): a next solution
    # of "a cup in the cupboard" must never be the cup on the sink
    reg.remove("objects-by-type")
    reg.rule("object", requires=("type",), priority=60, name="furniture-by-type")(_furniture_rule)
    reg.rule("object", requires=("type",), priority=55, name="objects-graspable-first")(_object_rule(reg))
    reg.rule("location", values={"to": "reach"}, priority=50, name="to-reach")(_pose_rule(reg, robot, "reach"))
    reg.rule("location", values={"to": "see"}, priority=50, name="to-see")(_pose_rule(reg, robot, "see"))
    reg.rule("location", priority=10, name="spatial-relations",
             when=lambda d: d.get("to") is None and not d.has("pose")
             and (bool([k for k, _ in d.relations() if k not in SKIP_KEYS]) or d.has("region")))(
        lambda d, belief: _placements(reg, d, belief))
    return reg
