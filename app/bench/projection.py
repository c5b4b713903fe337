"""``cogito bench projection``: how fast the projection runs plans, and how long the plans take.

Cases: the default table-setting plan (planlib, paper 001 §6.2) for 4 and 2 persons on the
kitchen table and the living-room table, and the Set-a-Table how-to (Fig. 11, one person) made by
the real chain: the seven steps' text (``data/set_a_table.yaml``) imported, the plan generated
and completed by the defaults stage.  Per case: projected plan duration, wall time (median of 5
warm runs), real-time factor (projected / wall), outcome.  Plus: peak memory of the process
(RSS), the Python-heap peak of one projection (tracemalloc), and the throughput of a 2-worker
:class:`ProjectionPool` (what the criticize-revise search uses).  Target: >= 500x real time.
"""
from __future__ import annotations

import resource
import statistics
import time
import tracemalloc

TARGET_FACTOR = 500.0
RUNS = 5
SEATS = [("Anna", "Seat0"), ("Bert", "Seat1"), ("Carl", "Seat2"), ("Dora", "Seat3")]
HOWTO_DATA = "set_a_table.yaml"     # app/bench/data: the seven steps of Fig. 11 (wikiHow, CC BY-NC-SA 3.0)


def _howto_plan():
    """The real chain on the Set-a-Table how-to text: import -> plan generation -> defaults.

    Returns ``(plan, note)``; the plan is None (and the note says why) when the importer cannot
    read the steps, so the benchmark still reports the other cases."""
    from importlib import resources

    import yaml

    from app.importer.errors import ImporterError
    from app.importer.service import import_text
    from app.planlib.complete import complete_plan
    from app.planlib.errors import PlanLibError
    from app.planlib.generate import plan_from_howto

    data = yaml.safe_load(resources.files("app.bench").joinpath("data", HOWTO_DATA).read_text(encoding="utf-8"))
    text = "\n".join(f"{i}. {step}" for i, step in enumerate(data["steps"], 1))
    try:
        t = time.perf_counter()
        formal = import_text(text, data["title"])
        import_s = time.perf_counter() - t
        done = complete_plan(plan_from_howto(formal))
    except (ImporterError, PlanLibError) as exc:
        return None, {"error": f"{type(exc).__name__}: {exc}"}
    note = {"steps": len(data["steps"]), "instructions": len(formal.actions), "import_s": round(import_s, 2),
            "defaults_applied": [f"{a.rule}@{a.node_id}" for a in done.applied],
            "still_missing": [f"{m.role}@{m.node_id}" for m in done.still_missing]}
    return done.plan, note


def _default_cases():
    from app.planlib.table_setting import default_table_setting_plan

    four, two = default_table_setting_plan(SEATS), default_table_setting_plan(SEATS[:2])
    return [("default-4p-kitchen", four, "kitchen"), ("default-4p-living-room", four, "living-room"),
            ("default-2p-kitchen", two, "kitchen"), ("default-2p-living-room", two, "living-room")]


def _howto_cases():
    howto, note = _howto_plan()
    if howto is None:
        return [], note
    return [("howto-1p-kitchen", howto, "kitchen"), ("howto-1p-living-room", howto, "living-room")], note


def _measure(plan, scene: str) -> dict:
    from app.projection.runner import project

    project(plan, scene)                                   # warm: ontology, scene, caches
    walls, result = [], None
    for _ in range(RUNS):
        t = time.perf_counter()
        result = project(plan, scene)
        walls.append(time.perf_counter() - t)
    wall = statistics.median(walls)
    return {"scene": scene, "projected_s": round(result.duration, 2), "wall_s": round(wall, 4),
            "realtime_factor": round(result.duration / wall, 1), "outcome": result.outcome,
            "actions": sum(1 for t in result.trace.tasks if t.kind in ("navigate", "perceive", "pick-up",
                                                                       "put-down", "open", "close")),
            "collisions": len(result.trace.occurs("Collision(robot, ?x)")),
            "unexpected_events": len(result.trace.unexpected_events())}


def _heap_peak(plan, scene: str) -> float:
    from app.projection.runner import project

    tracemalloc.start()
    project(plan, scene)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return round(peak / 2**20, 2)


def _pool_throughput(plan, n: int = 8) -> dict:
    from app.projection.runner import ProjectionPool

    with ProjectionPool(workers=2) as pool:
        pool.map([(plan, "kitchen", 0)] * 2)               # start and warm the workers
        t = time.perf_counter()
        results = pool.map([(plan, "kitchen", seed) for seed in range(n)])
        wall = time.perf_counter() - t
    return {"workers": 2, "projections": n, "wall_s": round(wall, 3),
            "projections_per_s": round(n / wall, 2), "all_succeeded": all(r.succeeded for r in results)}


def run(as_json: bool = False) -> dict:
    cases = {}
    plans = {}
    for name, plan, scene in _default_cases():
        cases[name] = _measure(plan, scene)
        plans[name] = (plan, scene)
    # Peak RSS of the projections alone: read before the how-to import loads spaCy and WordNet.
    peak_mb = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)
    howto_cases, howto_note = _howto_cases()
    for name, plan, scene in howto_cases:
        cases[name] = _measure(plan, scene)
    main = cases["default-4p-kitchen"]
    out = {"projected_s": main["projected_s"], "wall_s": main["wall_s"],
           "realtime_factor": main["realtime_factor"],
           "peak_mb": peak_mb,
           "heap_peak_mb": _heap_peak(*plans["default-4p-kitchen"]),
           "target_factor": TARGET_FACTOR, "meets_target": main["realtime_factor"] >= TARGET_FACTOR,
           "runs": RUNS, "cases": cases, "howto_chain": howto_note,
           "pool": _pool_throughput(plans["default-4p-kitchen"][0])}
    if not as_json:
        print(f"projection benchmark (median of {RUNS} warm runs; target >= {TARGET_FACTOR:.0f}x real time)")
        print(f"{'case':26} {'projected s':>11} {'wall s':>8} {'x real time':>12} {'collisions':>10}  outcome")
        for name, c in cases.items():
            print(f"{name:26} {c['projected_s']:11.1f} {c['wall_s']:8.3f} {c['realtime_factor']:12.0f} "
                  f"{c['collisions']:10d}  {c['outcome']}")
        if "error" in howto_note:
            print(f"how-to cases skipped: {howto_note['error']}")
        else:
            print(f"how-to chain: {howto_note['instructions']} of {howto_note['steps']} steps imported in "
                  f"{howto_note['import_s']} s; defaults {', '.join(howto_note['defaults_applied']) or 'none'}; "
                  f"still missing {', '.join(howto_note['still_missing']) or 'nothing'}")
        p = out["pool"]
        print(f"peak RSS {out['peak_mb']} MB; heap peak of one projection {out['heap_peak_mb']} MB; "
              f"pool: {p['projections']} projections in {p['wall_s']} s on {p['workers']} workers "
              f"({p['projections_per_s']}/s)")
    return out
