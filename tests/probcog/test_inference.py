"""Grounding and inference: exact answers, the sampler against them, hard constraints, Fig. 14."""
from __future__ import annotations

import pytest

from app.probcog.database import Database
from app.probcog.errors import DatabaseError, QueryError, UnsatisfiableEvidenceError
from app.probcog.ground import components, ground, relevant
from app.probcog.infer import ExactEngine
from app.probcog.service import query, sample_marginals
from tests.probcog.conftest import QUERY1, QUERY1_EXACT

TINY_QUERIES = ["sitsAtIn(?p,?s,M)", "usesAnyIn(?p,?u,M)"]
# Hand computation on the tiny model: the constraints leave two seatings,
# Ann@A,Bob@B: 0.8*0.7*0.4*0.5 = 0.112 and Ann@B,Bob@A: 0.2*0.3*0.6*0.5 = 0.018.
ANN_AT_A = 0.112 / 0.130
# Ann's mug: tea (0.9) always with a mug, soup (0.2) with a mug 0.1: 1 - 0.1 * 0.98; bowl: 0.2 * 0.95.
ANN_MUG, ANN_BOWL = 1 - 0.1 * 0.98, 0.2 * 0.95


def test_tiny_exact_matches_hand_computation(tiny, tiny_evidence):
    r = query(tiny, tiny_evidence, TINY_QUERIES, method="exact")
    assert r.method == "exact" and r.ess is None
    assert r.results["sitsAtIn(P1,SeatA,M)"] == pytest.approx(ANN_AT_A, abs=1e-9)
    assert r.results["sitsAtIn(P2,SeatA,M)"] == pytest.approx(1 - ANN_AT_A, abs=1e-9)
    assert r.results["usesAnyIn(P1,Mug,M)"] == pytest.approx(ANN_MUG, abs=1e-9)
    assert r.results["usesAnyIn(P1,Bowl,M)"] == pytest.approx(ANN_BOWL, abs=1e-9)


def test_tiny_sampler_within_001_of_exact(tiny, tiny_evidence):
    exact = query(tiny, tiny_evidence, TINY_QUERIES, method="exact").results
    samp = query(tiny, tiny_evidence, TINY_QUERIES, method="sampling", samples=20000, seed=3)
    assert samp.method == "sampling" and "SampleSearch" in samp.algorithm and samp.ess > 10000
    assert max(abs(exact[k] - samp.results[k]) for k in exact) < 0.01
    again = query(tiny, tiny_evidence, TINY_QUERIES, method="sampling", samples=20000, seed=3)
    assert again.results == samp.results  # seeded: deterministic


def test_query1_exact_marginals(meals, query1):
    r = query(meals, query1, QUERY1, method="exact")
    assert len(r.results) == 3 * 4 + 3 * 9
    for atom, expected in QUERY1_EXACT.items():
        assert r.results[atom] == pytest.approx(expected, abs=0.005), atom


def test_query1_sampler_within_001_of_exact(meals, query1):
    exact = query(meals, query1, QUERY1, method="exact").results
    samp = query(meals, query1, QUERY1, method="sampling", samples=20000, seed=0)
    assert max(abs(exact[k] - samp.results[k]) for k in exact) < 0.01
    assert samp.ess > 0.5 * 20000


def test_fig14_effect_names_change_the_answers(meals, query1, tiny, tiny_evidence):
    anonymous = Database(tuple(a for a in query1.atoms if a.predicate != "name"))
    with_names = query(meals, query1, QUERY1, method="exact").results
    without = query(meals, anonymous, QUERY1, method="exact").results
    assert with_names["sitsAtIn(P1,Seat1,M)"] == pytest.approx(1.0, abs=1e-6)
    assert without["sitsAtIn(P1,Seat1,M)"] < 0.6  # anyone may sit anywhere the others may
    assert abs(without["usesAnyIn(P1,Bowl,M)"] - with_names["usesAnyIn(P1,Bowl,M)"]) > 0.1
    # without identities the three persons are exchangeable
    assert without["usesAnyIn(P1,Cup,M)"] == pytest.approx(without["usesAnyIn(P3,Cup,M)"], abs=1e-9)
    tiny_anon = Database(tuple(a for a in tiny_evidence.atoms if a.predicate != "name"))
    assert query(tiny, tiny_anon, ["sitsAtIn(P1,SeatA,M)"]).results["sitsAtIn(P1,SeatA,M)"] == pytest.approx(0.5)


def test_three_persons_on_two_seats_is_unsatisfiable(tiny):
    ev = ["takesPartIn(P1,M)", "takesPartIn(P2,M)", "takesPartIn(P3,M)"]
    for method in ("exact", "sampling"):
        with pytest.raises(UnsatisfiableEvidenceError, match="probability zero|no assignment satisfies"):
            query(tiny, ev, ["sitsAtIn(?p,?s,M)"], method=method)


def test_evidence_against_a_constraint_is_reported_at_grounding(tiny):
    ev = ["takesPartIn(P1,M)", "takesPartIn(P2,M)", "sitsAtIn(P1,SeatA,M)", "sitsAtIn(P2,SeatA,M)"]
    with pytest.raises(UnsatisfiableEvidenceError, match="sitsAtIn\\(p,pl,m\\) \\^ sitsAtIn\\(p2,pl,m\\)"):
        query(tiny, ev, ["usesAnyIn(P1,Mug,M)"])


def test_six_persons_on_four_seats_fail_and_on_six_seats_answer(meals):
    names = ["Frank", "Charly", "Emily", "Anna", "Dorothy", "Bert"]
    ev = ["mealT(M)=Breakfast"] + [x for k, n in enumerate(names, 1)
                                   for x in (f"takesPartIn(P{k},M)", f"name(P{k})={n}")]
    with pytest.raises(UnsatisfiableEvidenceError):
        query(meals, ev, ["sitsAtIn(?p,?pl,M)"], method="exact")
    six = meals.with_domain("objType_pl", meals.domain_map["objType_pl"].values + ("Seat4", "Seat5"))
    r = query(six, ev, ["sitsAtIn(?p,?pl,M)"], method="sampling", samples=2000)
    for k in range(1, 7):  # each person sits somewhere, exactly once
        assert sum(v for a, v in r.results.items() if a.startswith(f"sitsAtIn(P{k},")) == pytest.approx(1.0)
    for seat in six.domain_map["objType_pl"].values:  # no seat holds two
        assert sum(v for a, v in r.results.items() if f",{seat}," in a) <= 1.0 + 1e-9


def test_samplesearch_keeps_its_samples_where_likelihood_weighting_collapses(meals):
    names = ["Frank", "Charly", "Emily", "Anna", "Dorothy"]
    six = meals.with_domain("objType_pl", meals.domain_map["objType_pl"].values + ("Seat4", "Seat5"))
    ev = ["mealT(M)=Breakfast"] + [x for k, n in enumerate(names, 1)
                                   for x in (f"takesPartIn(P{k},M)", f"name(P{k})={n}")]
    net = ground(six, Database.from_strings(ev))
    ids = [i for name, i in net.index.items() if name.startswith("sitsAtIn(")]
    _, ess_search, algorithm = sample_marginals(net, ids, 3000, 0, respect=True)
    assert algorithm == "SampleSearch" and ess_search > 1000
    try:  # likelihood weighting: (almost) every sample violates a constraint and weighs zero
        ess_lw = sample_marginals(net, ids, 3000, 0, respect=False)[1]
    except UnsatisfiableEvidenceError:
        ess_lw = 0.0
    assert ess_lw < 0.01 * ess_search


def test_evidence_splits_utensil_atoms_into_small_components(meals, query1):
    net = ground(meals, query1)
    comps = components(net, relevant(net, [i for n, i in net.index.items() if n.startswith("anyUsedByAllIn")]))
    trivial = [c for c in comps if len(c.variables) == 1]
    assert len(trivial) >= 9  # every anyUsedByAllIn(u,M) stands alone once mealT(M) is known
    seating = next(c for c in comps if c.has_constraints)
    assert {net.nodes[v].name.split("(")[0] for v in seating.variables} == {"sitsAtIn"}


def test_map_gives_a_consistent_seating(meals, query1):
    net = ground(meals, query1)
    ids = [i for n, i in net.index.items() if n.startswith("sitsAtIn(")]
    mpe = ExactEngine(net).mpe(ids)
    seats = {}
    for i in ids:
        if mpe[i] == 0:  # True
            person, seat = net.nodes[i].name[len("sitsAtIn("):-1].split(",")[:2]
            assert person not in seats
            seats[person] = seat
    assert seats["P1"] == "Seat1" and len(set(seats.values())) == 3 == len(seats)


def test_bad_queries_and_evidence_get_clear_errors(tiny, tiny_evidence):
    with pytest.raises(QueryError, match="not a random predicate"):
        query(tiny, tiny_evidence, ["likes(P1,?x)"])
    with pytest.raises(QueryError, match="not a constant of type seatT"):
        query(tiny, tiny_evidence, ["sitsAtIn(P1,SeatZ,M)"])
    with pytest.raises(QueryError, match="method"):
        query(tiny, tiny_evidence, ["sitsAtIn(P1,SeatA,M)"], method="magic")
    with pytest.raises(DatabaseError, match="not a value of name"):
        query(tiny, ["name(P1)=Zed"], ["sitsAtIn(P1,SeatA,M)"])
    with pytest.raises(DatabaseError, match="unknown predicate"):
        query(tiny, ["likes(P1,P2)"], ["sitsAtIn(P1,SeatA,M)"])


def _seated(count: int) -> list[str]:
    return [f"takesPartIn(P{i},M)" for i in range(1, count + 1)]


def test_tiny_more_seats_answer_and_likelihood_weighting_collapses(tiny):
    five = tiny.with_domain("seatT", ("SeatA", "SeatB", "SeatC", "SeatD", "SeatE"))
    assert five.fragments_for("sitsAtIn")[0].table[4] == (0.5, 0.5)  # new seat: unseen -> uniform
    ev = _seated(5)
    r = query(five, ev, ["sitsAtIn(?p,?s,M)"], method="auto")
    for k in range(1, 6):
        assert sum(v for a, v in r.results.items() if a.startswith(f"sitsAtIn(P{k},")) == pytest.approx(1.0)
    exact = query(five, ev, ["sitsAtIn(?p,?s,M)"], method="exact").results
    samp = query(five, ev, ["sitsAtIn(?p,?s,M)"], method="sampling", samples=20000, seed=1)
    # a crowded table makes the weights uneven (ESS about 6 % here): the error bound follows the ESS
    assert samp.ess > 500 and max(abs(exact[k] - samp.results[k]) for k in exact) < 0.04
    net = ground(five, Database.from_strings(ev))
    ids = [i for name, i in net.index.items() if name.startswith("sitsAtIn(")]
    ess_search = sample_marginals(net, ids, 3000, 0, respect=True)[1]
    try:
        ess_lw = sample_marginals(net, ids, 3000, 0, respect=False)[1]
    except UnsatisfiableEvidenceError:
        ess_lw = 0.0
    assert ess_search > 100 and ess_lw < 0.05 * ess_search  # measured: about 240 against 0


def test_tiny_components_and_map(tiny, tiny_evidence):
    net = ground(tiny, tiny_evidence)
    ids = {n: i for n, i in net.index.items()}
    comps = components(net, relevant(net, [ids["usesAnyIn(P1,Mug,M)"], ids["usesAnyIn(P2,Mug,M)"]]))
    owner = {net.nodes[v].name: k for k, c in enumerate(comps) for v in c.variables}
    assert owner["usesAnyIn(P1,Mug,M)"] != owner["usesAnyIn(P2,Mug,M)"]  # persons are independent here
    assert owner["usesAnyIn(P1,Mug,M)"] != owner["sitsAtIn(P1,SeatA,M)"]  # utensils apart from seating
    seating = [i for n, i in ids.items() if n.startswith("sitsAtIn(")]
    mpe = ExactEngine(net).mpe(seating)
    true = sorted(net.nodes[i].name for i in seating if mpe[i] == 0)
    assert true == ["sitsAtIn(P1,SeatA,M)", "sitsAtIn(P2,SeatB,M)"]  # 0.112 beats 0.018
