"""The plan interpreter: runs a planlib plan tree on simulated time (paper 001 §4.1).

Control structures keep their RPL meaning: ``seq`` stops at the first failure, ``par`` starts its
branches together (they share the robot's resources: base, arms, head, so only what can overlap
does), ``try-in-order`` takes the first alternative that works, ``with-failure-handling`` retries
its body with the next solution of the named designators (paper 003), ``for-each`` binds its
variables per item.  Designators are resolved when the action runs, against the belief state.
Every node run becomes a task record; failures are plan failures, never exceptions to the caller.
"""
from __future__ import annotations

import math
from collections.abc import Iterator

from app.planlib.designators import Designator, Missing, ObjectDesig, Var
from app.planlib.errors import NoSolution
from app.planlib.plan import (Close, Detect, Fill, Flip, ForEach, Goal, LikelyLet, Navigate, Node, Open, Par,
                              PickUp, Pour, Primitive, PutDown, Seq, Stir, TryInOrder, TurnOff, TurnOn, Wait,
                              WithFailureHandling)
from app.planlib.resolution import Resolution
from app.planlib.tree import Plan, substitute_node
from app.projection import failures as F
from app.projection import pm_devices as dev
from app.projection.errors import PlanInputError
from app.projection.pm_furniture import grab, release
from app.projection.pm_manipulation import pick_up, put_down
from app.projection.pm_navigation import navigate
from app.projection.pm_perception import perceive, perceive_furniture
from app.projection.placement import BasePose, Placement
from app.projection.sim import Sim
from app.projection.trace import TaskRecord


class Resources:
    """When the base, the arms and the head are free (exclusive use, or shared by standing still)."""

    def __init__(self) -> None:
        self.excl: dict[str, float] = {}
        self.shared: dict[str, float] = {}

    def start(self, t: float, exclusive: tuple[str, ...], shared: tuple[str, ...]) -> float:
        for r in exclusive:
            t = max(t, self.excl.get(r, 0.0), self.shared.get(r, 0.0))
        for r in shared:
            t = max(t, self.excl.get(r, 0.0))
        return t

    def done(self, end: float, exclusive: tuple[str, ...], shared: tuple[str, ...]) -> None:
        for r in exclusive:
            self.excl[r] = max(self.excl.get(r, 0.0), end)
        for r in shared:
            self.shared[r] = max(self.shared.get(r, 0.0), end)


def _resources(node: Primitive) -> tuple[tuple[str, ...], tuple[str, ...]]:
    if isinstance(node, Navigate):
        return ("base",), ()
    if isinstance(node, Detect):
        return ("head",), ("base",)
    if isinstance(node, Wait):
        return (), ()
    arm = getattr(node, "arm", None)
    arms = (arm,) if isinstance(arm, str) and arm in ("left", "right") else ("left", "right")
    return arms, ("base",)


class Interpreter:
    def __init__(self, sim: Sim, plan: Plan) -> None:
        self.sim = sim
        self.plan = plan
        self.res = Resources()
        self.scopes: list[dict[str, Resolution]] = []
        self.stack: list[str] = []
        self._order = 0
        self._fail_time = 0.0     # when the failure being propagated was noticed
        self._prim_start = 0.0    # when the last primitive actually started (after waiting for resources)

    # --- running ---------------------------------------------------------------------------
    def run(self) -> tuple[float, str | None]:
        """Run the plan from t = 0; returns the end time and the failure that ended it (if any)."""
        try:
            return self.exec(self.plan.root, 0.0), None
        except F.PlanFailure as exc:
            end = max((r.end for r in self.sim.rec.trace.tasks), default=0.0)
            return end, f"{type(exc).__name__}: {exc}"

    def exec(self, node: Node, t: float) -> float:
        start = t
        parent = self.stack[-1] if self.stack else None
        self._order += 1
        order = self._order
        self.stack.append(node.id)
        try:
            end = self._dispatch(node, t)
        except F.PlanFailure as exc:
            self._log(node, self._start_of(node, start), self._fail_time, parent, "failed", exc, order)
            raise
        finally:
            self.stack.pop()
        self._log(node, self._start_of(node, start), end, parent, "succeeded", None, order)
        return end

    def _start_of(self, node: Node, t: float) -> float:
        return self._prim_start if isinstance(node, Primitive) else t

    def _log(self, node: Node, start: float, end: float, parent, outcome: str, exc, order: int) -> None:
        kind = node.verb if isinstance(node, Primitive) else node.kind
        path = self.plan.path(node.id) if node.id in self.plan else node.name()
        self.sim.rec.trace.tasks.append(TaskRecord(
            node.id, path, kind, node.name(), start, max(end, start), outcome,
            type(exc).__name__ if exc else None, str(exc) if exc else "", parent, order))

    def _dispatch(self, node: Node, t: float) -> float:
        if isinstance(node, Primitive):
            return self._primitive(node, t)
        if isinstance(node, Seq):
            for child in node.nodes:
                t = self._run_child(child, t)
            return t
        if isinstance(node, Par):
            return max((self._run_child(c, t) for c in node.nodes), default=t)
        if isinstance(node, TryInOrder):
            last: F.PlanFailure | None = None
            for child in node.nodes:
                try:
                    return self._run_child(child, t)
                except F.PlanFailure as exc:
                    last, t = exc, self._fail_time
            raise last or F.PlanFailure("try-in-order without alternatives")
        if isinstance(node, WithFailureHandling):
            return self._with_failure_handling(node, t)
        if isinstance(node, ForEach):
            return self._for_each(node, t)
        if isinstance(node, LikelyLet):
            if node.bindings is None:
                raise PlanInputError(f"likely-let {node.id} is unbound: fill it (probcog) before projecting")
            return self._run_child(node.body, t) if node.body is not None else t
        if isinstance(node, Goal):
            if node.body is None:
                self._fail_time = t
                raise F.DesignatorUnresolved(f"goal {node.goal} has no method to achieve it")
            return self._run_child(node.body, t)
        raise PlanInputError(f"the projection cannot run a {type(node).__name__} node ({node.id})")

    def _run_child(self, child: Node | None, t: float) -> float:
        return t if child is None else self.exec(child, t)

    def _with_failure_handling(self, node: WithFailureHandling, t: float) -> float:
        scope: dict[str, Resolution] = {}
        self.scopes.append(scope)
        try:
            for attempt in range(node.retries + 1):
                try:
                    return self._run_child(node.body, t)
                except F.PlanFailure as exc:
                    t = self._fail_time
                    names = {c.__name__ for c in type(exc).__mro__}
                    if node.failures and not names & set(node.failures) or attempt == node.retries:
                        raise
                    keys = [k for k in (node.advance or tuple(scope)) if k in scope]
                    if not keys:
                        raise
                    try:
                        for k in keys:
                            scope[k].next_solution()
                    except NoSolution:
                        raise exc from None
            raise AssertionError("unreachable")
        finally:
            self.scopes.pop()

    def _for_each(self, node: ForEach, t: float) -> float:
        items = node.items
        if isinstance(items, ObjectDesig):           # (all objects ...): one named designator per match
            found = dict.fromkeys(s.value for s in self.sim.registry.resolve(items, self.sim.belief))
            items = tuple(ObjectDesig((("type", self.sim.belief.object_type(o)), ("name", o)), quantifier="the",
                                      ref=o) for o in found if isinstance(o, str))
        if not isinstance(items, tuple):
            self._fail_time = t
            raise F.DesignatorUnresolved(f"for-each {node.id}: items {items} are not bound")
        for item in items:
            values = item if len(node.vars) > 1 else (item,)
            body = substitute_node(node.body, dict(zip(node.vars, values))) if node.body is not None else None
            t = self._run_child(body, t)
        return t

    # --- designators -----------------------------------------------------------------------
    def resolve(self, d: object, what: str):
        """The current solution of a designator parameter (object id, BasePose or Placement)."""
        if isinstance(d, Missing):
            raise F.DesignatorUnresolved(f"{what} is missing: {d.reason or d.role}")
        if isinstance(d, Var):
            raise F.DesignatorUnresolved(f"{what} is the unbound plan variable {d.name}")
        if isinstance(d, str):
            return d
        if not isinstance(d, Designator):
            raise F.DesignatorUnresolved(f"{what}: cannot resolve {d!r}")
        key = d.ref or str(d)
        for scope in reversed(self.scopes):
            if key in scope and scope[key].designator == d:
                return self._current(scope[key], what)
        cursor = self.sim.registry.reference(d, self.sim.belief)
        if self.scopes:
            self.scopes[-1][key] = cursor
        return self._current(cursor, what)

    @staticmethod
    def _current(cursor: Resolution, what: str):
        try:
            return cursor.current.value
        except NoSolution as exc:
            raise F.DesignatorUnresolved(f"{what}: {exc}") from None

    def _obj(self, d, what: str) -> str:
        v = self.resolve(d, what)
        if not isinstance(v, str):
            raise F.DesignatorUnresolved(f"{what}: resolved to {v!r}, not an object")
        return v

    def _held_first(self) -> str | None:
        held = [h for h in self.sim.hands.values() if h]
        return held[0] if held else None

    # --- primitives -----------------------------------------------------------------------
    def _primitive(self, node: Primitive, t: float) -> float:
        excl, shared = _resources(node)
        start = self.res.start(t, excl, shared)
        self._prim_start = start
        self._fail_time = start
        sim = self.sim
        try:
            end = self._run_primitive(node, start)
        except F.PlanFailure as exc:
            self._fail_time = exc.time if exc.time is not None else start
            self.res.done(self._fail_time, excl, shared)
            sim.rec.expect(None, [])
            raise
        except NoSolution as exc:
            self._fail_time = start
            raise F.DesignatorUnresolved(str(exc)) from None
        self.res.done(end, excl, shared)
        self._prim_start = start
        return end

    def _run_primitive(self, node: Primitive, t: float) -> float:
        sim, n = self.sim, node.id
        if isinstance(node, Navigate):
            sim.belief.placing = self._held_first()
            pose = self.resolve(node.to, "navigate: where to")
            sim.belief.placing = None
            if isinstance(pose, (tuple, list)) and len(pose) == 3:
                pose = BasePose(*(float(v) for v in pose))
            if not isinstance(pose, BasePose):
                raise F.DesignatorUnresolved(f"navigate: {node.to} is not a pose the base can go to ({pose!r})")
            return navigate(sim, pose.as_tuple(), n, t)
        if isinstance(node, Detect):
            obj = self._obj(node.obj, "perceive: what")
            ref = node.obj.ref if isinstance(node.obj, Designator) else None
            if obj in sim.belief.furniture:
                return perceive_furniture(sim, obj, n, t, ref)
            return perceive(sim, obj, n, t, ref)
        if isinstance(node, PickUp):
            obj = self._obj(node.obj, "pick-up: what")
            if obj in sim.belief.furniture:
                return grab(sim, obj, n, t, node.obj.ref if isinstance(node.obj, Designator) else None)
            return pick_up(sim, obj, _arm(node.arm), n, t, node.obj.ref if isinstance(node.obj, Designator) else None)
        if isinstance(node, PutDown):
            obj = self._obj(node.obj, "put-down: what")
            sim.belief.placing = obj
            place = self.resolve(node.at, "put-down: where")
            sim.belief.placing = None
            if isinstance(place, (tuple, list)) and len(place) in (2, 3, 4):
                place = explicit_placement(sim, place)
            if not isinstance(place, Placement):
                raise F.DesignatorUnresolved(f"put-down: {node.at} is not a placement ({place!r})")
            if obj in sim.belief.furniture:
                return release(sim, obj, place, n, t)
            end = put_down(sim, obj, place, _arm(node.arm), n, t)
            sim.belief.placed.add(obj)
            return end
        if isinstance(node, (Open, Close)):
            return dev.set_open(sim, self._obj(node.obj, f"{node.verb}: what"), isinstance(node, Open), n, t)
        if isinstance(node, (TurnOn, TurnOff)):
            return dev.switch(sim, self._obj(node.obj, f"{node.verb}: what"), isinstance(node, TurnOn), n, t)
        if isinstance(node, Fill):
            return dev.fill(sim, self._obj(node.container, "fill: which container"), _substance(node.content),
                            node.amount, n, t)
        if isinstance(node, Pour):
            return dev.pour(sim, self._obj(node.source, "pour: from"), self._obj(node.target, "pour: into"),
                            node.amount, n, t)
        if isinstance(node, Stir):
            tool = None if node.instrument is None or isinstance(node.instrument, Missing) else \
                self._obj(node.instrument, "stir: with")
            return dev.stir(sim, self._obj(node.container, "stir: what"), tool, node.duration, n, t)
        if isinstance(node, Flip):
            tool = None if node.instrument is None or isinstance(node.instrument, Missing) else \
                self._obj(node.instrument, "flip: with")
            return dev.flip(sim, self._obj(node.obj, "flip: what"), tool, n, t)
        if isinstance(node, Wait):
            if isinstance(node.duration, (Missing, Var)):
                raise F.DesignatorUnresolved(f"wait: the duration is missing ({node.duration})")
            return dev.wait(sim, node.duration, n, t)
        raise PlanInputError(f"no process module for the action {node.verb!r} ({node.id})")


def explicit_placement(sim: Sim, pose) -> Placement:
    """A put-down pose given as numbers, (x, y[, z[, yaw]]): on whatever surface is under it."""
    from app.projection.shapes2d import contains_point

    x, y = float(pose[0]), float(pose[1])
    yaw = float(pose[3]) if len(pose) > 3 else 0.0
    under = [s for s in sim.layout.surfaces.values() if s.ceiling is None and contains_point(s.rect, x, y)]
    if under:
        surf = max(under, key=lambda s: s.z)
        return Placement(x, y, yaw, surf.id, surf.z)
    nearest = min(sim.layout.surfaces.values(), key=lambda s: math.dist((s.rect.cx, s.rect.cy), (x, y)))
    z = float(pose[2]) if len(pose) > 2 else nearest.z
    return Placement(x, y, yaw, nearest.id, z)


def _arm(arm) -> str | None:
    return arm if isinstance(arm, str) and arm in ("left", "right") else None


def _substance(d) -> str:
    if isinstance(d, Designator):
        return str(d.type if isinstance(d.type, str) else d.ref or "substance")
    return str(d)


def iter_primitives(plan: Plan) -> Iterator[Primitive]:
    return (n for n in plan.nodes() if isinstance(n, Primitive))
