"""Entry points: :func:`project` in-process, :class:`ProjectionPool` in worker processes.

Each projection builds its own ``BulletClient(DIRECT)`` and disconnects it at the end, so nothing
physical is shared between projections; the pool uses the *spawn* start method, so a worker never
inherits a client (or a lock) from a forked parent.  Same plan + scene + seed -> the same trace.
The seed perturbs only what the robot does not know: where the chairs stand (within a few cm).
"""
from __future__ import annotations

import json
import math
import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Iterator

from app.planlib.plan import Node
from app.planlib.serialize import from_json, to_json
from app.planlib.tree import Plan
from app.projection.errors import PlanInputError, ProjectionError, WorkerError
from app.projection.interpreter import Interpreter
from app.projection.layout import Layout, load_layout
from app.projection.locations import projection_registry
from app.projection.robot import load_robot
from app.projection.sim import Sim
from app.projection.trace import Trace

CHAIR_JITTER = (0.03, math.radians(3.0))   # m and rad the seed may move a chair


@dataclass
class ProjectionResult:
    scene: str
    seed: int
    trace: Trace
    duration: float                        # projected (simulated) seconds
    outcome: str                           # "succeeded" | "failed"
    failure: str | None
    wall_s: float
    final_poses: dict[str, tuple[float, float, float, float]] = field(default_factory=dict)  # x, y, z, yaw
    robot_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)
    furniture_poses: dict[str, tuple[float, float, float]] = field(default_factory=dict)   # movable: x, y, yaw
    open_state: dict[str, bool] = field(default_factory=dict)

    @property
    def succeeded(self) -> bool:
        return self.outcome == "succeeded"

    def summary(self) -> dict:
        return {"scene": self.scene, "seed": self.seed, "duration_s": round(self.duration, 3),
                "outcome": self.outcome, "failure": self.failure, "wall_s": round(self.wall_s, 4),
                "events": len(self.trace.events), "unexpected_events": len(self.trace.unexpected_events()),
                "tasks": len(self.trace.tasks)}


def _as_plan(plan: Plan | Node) -> Plan:
    if isinstance(plan, Plan):
        return plan
    if isinstance(plan, Node):
        return Plan(plan)
    raise PlanInputError(f"project() needs a planlib Plan or plan node, got {type(plan).__name__}")


def _named(value: object) -> Iterator[str]:
    """Every literal ``(name X)`` of an object designator anywhere in a serialized plan."""
    if isinstance(value, dict):
        if value.get("$") == "ObjectDesig":
            for key, v in value.get("props", ()):
                if key == "name" and isinstance(v, str):
                    yield v
        for v in value.values():
            yield from _named(v)
    elif isinstance(value, list):
        for v in value:
            yield from _named(v)


def _check_names(plan: Plan, layout: Layout) -> None:
    """A plan that names a seat or thing the scene lacks is bad input, not a plan failure:
    "Seat5" at a four-seat table cannot be fixed by transforming the plan."""
    spec = layout.spec
    known = {s.name for s in spec.seats} | {f.id for f in spec.furniture} | set(layout.objects)
    missing = sorted(set(_named(json.loads(to_json(plan)))) - known)
    if missing:
        seats = ", ".join(s.name for s in spec.seats_of()) or "none"
        raise PlanInputError(f"the plan names {', '.join(missing)}, which scene {spec.name!r} does not have "
                             f"(its seats: {seats})")


def _jitter_chairs(sim: Sim, seed: int) -> None:
    if not seed:
        return
    for f in sim.spec.furniture:
        if f.kind == "chair":
            (x, y, z), yaw = sim.world.pose(f.id)
            dx = sim.rng.uniform(-1, 1) * CHAIR_JITTER[0]
            dy = sim.rng.uniform(-1, 1) * CHAIR_JITTER[0]
            sim.world.set_pose(f.id, (x + dx, y + dy, z), yaw + sim.rng.uniform(-1, 1) * CHAIR_JITTER[1])


def project(plan: Plan | Node, scene: str = "kitchen", seed: int = 0,
            robot_start: tuple[float, float, float] | None = None) -> ProjectionResult:
    """Run ``plan`` in ``scene`` (the robot at ``robot_start`` = x, y, yaw in radians, default the
    scene's); raises :class:`ProjectionError` only for bad input."""
    t_wall = time.perf_counter()
    plan = _as_plan(plan)
    layout = load_layout(scene)
    _check_names(plan, layout)
    robot = load_robot()
    sim = Sim(layout, robot, projection_registry(robot), seed)
    try:
        if robot_start is not None:
            sim.start_at(tuple(float(v) for v in robot_start))
        _jitter_chairs(sim, seed)
        end, failure = Interpreter(sim, plan).run()
        trace = sim.rec.finish(end)
        poses = {o: tuple(round(v, 4) for v in (*sim.world.pose(o)[0], sim.world.pose(o)[1]))
                 for o in sorted(layout.objects)}
        moved = {f.id: tuple(round(v, 4) for v in (*sim.world.pose(f.id)[0][:2], sim.world.pose(f.id)[1]))
                 for f in layout.spec.furniture if f.movable}
    finally:
        sim.world.close()
    return ProjectionResult(scene=layout.name, seed=seed, trace=trace, duration=end,
                            outcome="failed" if failure else "succeeded", failure=failure,
                            wall_s=time.perf_counter() - t_wall, final_poses=poses,
                            robot_pose=tuple(round(v, 4) for v in sim.pose), furniture_poses=moved,
                            open_state=dict(sim.is_open))


def _warm() -> None:
    """Worker initializer: load the ontology, scenes and rules once per process."""
    from app.projection.scene import scene_names

    for name in scene_names():
        load_layout(name)
    projection_registry(load_robot())


def _project_json(plan_json: str, scene: str, seed: int) -> ProjectionResult:
    return project(from_json(plan_json), scene, seed)


class ProjectionPool:
    """Projections in worker processes (spawn); ``map`` keeps the order of its inputs."""

    def __init__(self, workers: int = 2) -> None:
        ctx = multiprocessing.get_context("spawn")
        self._pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_warm)

    def submit(self, plan: Plan | Node, scene: str = "kitchen", seed: int = 0):
        return self._pool.submit(_project_json, to_json(_as_plan(plan)), scene, seed)

    def map(self, jobs: list[tuple[Plan | Node, str, int]]) -> list[ProjectionResult]:
        futures = [self.submit(p, s, k) for p, s, k in jobs]
        out = []
        for fut in futures:
            try:
                out.append(fut.result())
            except Exception as exc:  # a worker's error crosses the process boundary as text
                if isinstance(exc, ProjectionError):
                    raise
                raise WorkerError(f"projection worker failed: {type(exc).__name__}: {exc}") from exc
        return out

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)

    def __enter__(self) -> "ProjectionPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
