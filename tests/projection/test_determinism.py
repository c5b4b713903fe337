"""Same plan, scene and seed -> the same trace, in-process and in a spawned worker process."""
from __future__ import annotations

from app.projection.runner import ProjectionPool, project


def test_two_runs_give_identical_traces(placemat_plan, placemat_run):
    again = project(placemat_plan, "kitchen")
    assert again.trace.signature() == placemat_run.trace.signature()
    assert again.final_poses == placemat_run.final_poses


def test_the_seed_moves_the_chairs_a_little_and_reproducibly(placemat_plan, placemat_run):
    a, b = project(placemat_plan, "kitchen", seed=3), project(placemat_plan, "kitchen", seed=3)
    assert a.trace.signature() == b.trace.signature()
    moved = [c for c, pose in a.furniture_poses.items() if c.startswith("living-chair")
             and pose != placemat_run.furniture_poses[c]]
    assert moved                                                  # untouched chairs stand elsewhere
    assert a.trace.signature() != placemat_run.trace.signature()


def test_worker_process_gives_the_same_trace(placemat_plan, placemat_run):
    with ProjectionPool(workers=1) as pool:
        (remote,) = pool.map([(placemat_plan, "kitchen", 0)])
    assert remote.trace.signature() == placemat_run.trace.signature()
