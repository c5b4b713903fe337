"""``cogito bench probcog``: Bayesian logic network inference and learning figures.

With the ProbCog meals fixture (``../shared/data/probcog/meals``, GPL-3.0, read only): query1 (the
paper's breakfast query for Anna, Bert and Dorothy, all 39 sitsAtIn/usesAnyIn atoms) with exact
elimination (target <= 0.1 s) and sampling (target <= 1 s), medians of several fresh runs (grounding
included); learning ``train.blogdb`` by counting; 6 persons on 4 seats (must fail: unsatisfiable) vs
6 persons on 6 seats (answers); and the effective sample size of plain likelihood weighting against
SampleSearch as the table fills up. Without the fixture the shipped default model is used instead, and
the output says so.
"""
from __future__ import annotations

import statistics
import time
from pathlib import Path

FIXTURE = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "probcog" / "meals"
QUERIES = ["sitsAtIn(?p,?pl,M)", "usesAnyIn(?p,?u,M)"]
FIG14 = ["usesAnyIn(P1,Plate,M)", "usesAnyIn(P1,Cup,M)", "usesAnyIn(P1,Bowl,M)", "sitsAtIn(P1,Seat1,M)",
         "sitsAtIn(P2,Seat2,M)"]
RUNS = 5


def _median_time(fn, runs: int = RUNS):
    times, out = [], None
    for _ in range(runs):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def _persons_evidence(names: list[str], meal: str) -> list[str]:
    ev = [f"mealT(M)={meal}"]
    for k, n in enumerate(names, 1):
        ev += [f"takesPartIn(P{k},M)", f"name(P{k})={n}"]
    return ev


def run(as_json: bool = False) -> dict:
    from app.probcog.database import Database
    from app.probcog.errors import ProbcogError
    from app.probcog.ground import ground
    from app.probcog.learn import learn
    from app.probcog.service import load_default_model, load_model, load_observations, query, sample_marginals

    fixture = (FIXTURE / "meals_any_for_functional.blnd").exists()
    if fixture:
        model = load_model(FIXTURE / "meals_any_for_functional.blnd")
        evidence = Database.from_file(FIXTURE / "query1.blogdb")
        names = ["Frank", "Charly", "Emily", "Anna", "Dorothy", "Bert"]
        seat_type = "objType_pl"
        source = f"ProbCog meals fixture ({FIXTURE})"
    else:
        model = load_default_model()
        evidence = Database.from_strings(_persons_evidence(["Anna", "Bert", "Dorothy"], "Breakfast"))
        names = ["Anna", "Bert", "Charly", "Dorothy", "Emily", "Frank"]
        seat_type = "seat"
        source = "shipped default model app/probcog/models/table_setting.yaml (/work/shared absent)"
    query(model, evidence, QUERIES[:1], method="exact")  # warm imports (pgmpy) once
    out: dict = {"source": source}
    t_exact, exact = _median_time(lambda: query(model, evidence, QUERIES, method="exact"))
    t_samp, samp = _median_time(lambda: query(model, evidence, QUERIES, method="sampling"))
    t_five, _ = _median_time(lambda: query(model, evidence, FIG14, method="exact"))
    out["query1"] = {
        "atoms": len(exact.results), "exact_median_s": round(t_exact, 4), "exact_target_s": 0.1,
        "exact_fig14_atoms_median_s": round(t_five, 4),
        "sampling_median_s": round(t_samp, 4), "sampling_target_s": 1.0, "samples": samp.samples,
        "sampling_algorithm": samp.algorithm, "sampling_ess": round(samp.ess, 1),
        "max_abs_sampling_error": round(max(abs(exact.results[k] - samp.results[k]) for k in exact.results), 4),
        "fig14": {k: round(exact.results[k], 4) for k in FIG14 if k in exact.results},
    }
    if fixture:
        t_read, db = _median_time(lambda: Database.from_file(FIXTURE / "train.blogdb"), 3)
        t_learn, learned = _median_time(lambda: learn(model, db), 3)
        diff = max(max(abs(a - b) for ra, rb in zip(f.table, g.table) for a, b in zip(ra, rb))
                   for f, g in zip(model.fragments, learned.fragments))
        out["learning"] = {"database": "train.blogdb", "atoms": len(db), "read_median_s": round(t_read, 4),
                           "learn_median_s": round(t_learn, 4), "max_abs_diff_to_xml_tables": diff}
    else:
        t_learn, _ = _median_time(lambda: learn(model, load_observations()), 3)
        out["learning"] = {"database": "table_setting_observations.yaml", "learn_median_s": round(t_learn, 4)}
    six = _persons_evidence(names, "Breakfast")
    try:
        query(model, six, ["sitsAtIn(?p,?pl,M)"], method="exact")
        out["six_on_four"] = {"error": None, "note": "UNEXPECTED: answered"}
    except ProbcogError as exc:
        out["six_on_four"] = {"error": type(exc).__name__, "message": str(exc)}
    big = model.with_domain(seat_type, model.domain_map[seat_type].values
                            + tuple(f"Seat{k}" for k in range(4, 6)))
    try:
        t6, r6 = _median_time(lambda: query(big, six, ["sitsAtIn(?p,?pl,M)"], method="auto"), 3)
        out["six_on_six"] = {"method": r6.method, "algorithm": r6.algorithm, "median_s": round(t6, 4),
                             "ess": r6.ess, "P1_seat_argmax": max((k for k in r6.results if k.startswith("sitsAtIn(P1,")),
                                                                    key=r6.results.get)}
    except ProbcogError as exc:
        out["six_on_six"] = {"error": type(exc).__name__, "message": str(exc)}
    collapse = []
    for n in range(2, 7):
        m = big if n > 4 else model
        net = ground(m, Database.from_strings(_persons_evidence(names[:n], "Breakfast")))
        ids = [i for k, i in net.index.items() if k.startswith("sitsAtIn(")]
        row = {"persons": n, "seats": len(m.domain_map[seat_type].values)}
        for label, respect in (("lw_ess", False), ("samplesearch_ess", True)):
            try:
                row[label] = round(sample_marginals(net, ids, 5000, 0, respect)[1], 1)
            except ProbcogError as exc:  # LW: every sample weighs 0; SampleSearch: provably no seating
                row[label] = 0.0
                row.setdefault("note", "unsatisfiable" if respect else "all likelihood-weighting samples weigh 0")
                if respect:
                    row["note"] = f"unsatisfiable: {exc}"
        collapse.append(row)
    out["ess_of_5000_samples"] = collapse
    if not as_json:
        _print(out)
    return out


def _print(out: dict) -> None:
    q = out["query1"]
    print(f"source: {out['source']}")
    print(f"query1 ({q['atoms']} atoms): exact {q['exact_median_s']:.4f} s (target {q['exact_target_s']} s; "
          f"5 Fig. 14 atoms {q['exact_fig14_atoms_median_s']:.4f} s), sampling {q['sampling_median_s']:.4f} s "
          f"(target {q['sampling_target_s']} s, {q['samples']} samples, {q['sampling_algorithm']}, "
          f"ESS {q['sampling_ess']}, max |error| {q['max_abs_sampling_error']})")
    print("  " + ", ".join(f"{k}={v}" for k, v in q["fig14"].items()))
    print(f"learning: {out['learning']}")
    print(f"6 persons on 4 seats: {out['six_on_four']}")
    print(f"6 persons on 6 seats: {out['six_on_six']}")
    for row in out["ess_of_5000_samples"]:
        note = f" ({row['note']})" if "note" in row else ""
        print(f"  {row['persons']} persons / {row['seats']} seats: ESS of 5000 samples: likelihood weighting "
              f"{row['lw_ess']}, SampleSearch {row['samplesearch_ess']}{note}")
