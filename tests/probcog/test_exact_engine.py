"""The exact engine's shortcuts give the answers of the plain way: atoms of one component answered by
one pgmpy query equal their one-by-one answers, the component walk equals the full split, the
heap-based elimination order equals the textbook greedy one, and the evidence check still fires
when the query's component does not hold the impossible evidence."""
from __future__ import annotations

import random

import numpy as np
import pytest

import app.probcog.infer as infer
from app.probcog.database import Database
from app.probcog.errors import UnsatisfiableEvidenceError
from app.probcog.ground import component_of, components, ground, relevant
from app.probcog.infer import ExactEngine, elimination_order
from app.probcog.service import prepare, query
from tests.probcog.conftest import QUERY1

TINY_QUERIES = ["sitsAtIn(?p,?s,M)", "usesAnyIn(?p,?u,M)"]


def _free_ids(net, atoms):
    return [i for _, i, _ in atoms if i not in net.evidence]


def _one_by_one(net, ids):
    """Every atom alone, each with a fresh engine: one pgmpy query per atom."""
    out = {}
    for i in ids:
        engine = ExactEngine(net)
        out[i] = engine.prepared([i]).marginals([i])[i]
    return out


def _assert_same(a: dict, b: dict, tol: float = 1e-12):
    assert a.keys() == b.keys()
    for i in a:
        np.testing.assert_allclose(a[i], b[i], rtol=0, atol=tol)


def test_tiny_atoms_of_one_component_at_once_equal_one_by_one(tiny, tiny_evidence):
    net, atoms = prepare(tiny, tiny_evidence, TINY_QUERIES)
    ids = _free_ids(net, atoms)
    engine = ExactEngine(net)
    seating = [i for i in ids if net.nodes[i].name.startswith("sitsAtIn(")]
    assert len({id(engine.prepared([i])) for i in seating}) == 1  # the four seats share a component
    _assert_same(engine.marginals(ids), _one_by_one(net, ids))


def test_query1_atoms_of_one_component_at_once_equal_one_by_one(meals, query1):
    net, atoms = prepare(meals, query1, QUERY1)
    ids = _free_ids(net, atoms)
    together = ExactEngine(net).marginals(ids)
    _assert_same(together, _one_by_one(net, ids))
    seat_p2 = net.index["sitsAtIn(P2,Seat2,M)"]
    assert together[seat_p2][0] == pytest.approx(0.7939, abs=0.005)


def test_small_joints_and_wide_orders_split_the_query(tiny, tiny_evidence, monkeypatch):
    net, atoms = prepare(tiny, tiny_evidence, ["sitsAtIn(?p,?s,M)"])
    ids = _free_ids(net, atoms)
    reference = ExactEngine(net).marginals(ids)
    prep = ExactEngine(net).prepared([ids[0]])
    assert [len(c) for c in prep._chunks(ids)] == [4]  # one query for the four seating atoms
    monkeypatch.setattr(infer, "JOINT_BITS", 2)  # joints of at most two Boolean atoms
    assert [len(c) for c in prep._chunks(ids)] == [2, 2]
    _assert_same(prep.marginals(ids), reference)
    monkeypatch.setattr(infer, "JOINT_BITS", 16)
    keep_all = elimination_order(prep.scopes + [ids], prep.variables, prep.cards, fill_ties=False)[1]
    assert keep_all > prep.width  # keeping the four to the end widens the order ...
    monkeypatch.setattr(infer, "MAX_WIDTH_BITS", prep.width)  # ... beyond this limit: one at a time
    assert [len(c) for c in prep._chunks(ids)] == [1, 1, 1, 1]
    _assert_same(prep.marginals(ids), reference)


@pytest.mark.parametrize("fixture", ["tiny", "meals"])
def test_component_walk_equals_the_full_split(fixture, request):
    model = request.getfixturevalue(fixture)
    evidence = request.getfixturevalue("tiny_evidence" if fixture == "tiny" else "query1")
    net = ground(model, evidence)
    checked = 0
    for i in range(len(net.nodes)):
        if i in net.evidence:
            continue
        keep = relevant(net, [i])
        full = next(c for c in components(net, keep) if i in c.variables)
        walk = component_of(net, keep, i)
        assert (walk.variables, walk.factors, walk.has_constraints) == \
               (full.variables, full.factors, full.has_constraints)
        checked += 1
    assert checked > 10


def _textbook_order(scopes, variables, cards):
    """Min-degree, ties by min-fill then id, recomputing every degree at every step."""
    adj = {v: set() for v in variables}
    for s in scopes:
        for a in s:
            adj[a] |= set(s) - {a}
    order, width = [], 0.0

    def fill(x):
        nb = sorted(adj[x])
        return sum(1 for k, a in enumerate(nb) for b in nb[k + 1:] if b not in adj[a])

    while adj:
        degree = min(len(n) for n in adj.values())
        candidates = [x for x in adj if len(adj[x]) == degree]
        v = min(candidates, key=lambda x: (fill(x), x)) if len(candidates) < 64 else min(candidates)
        nb = adj.pop(v)
        width = max(width, sum(np.log2(cards[x]) for x in nb | {v}))
        for a in nb:
            adj[a] |= nb - {a}
            adj[a].discard(v)
        order.append(v)
    return order, width


def test_elimination_order_equals_the_textbook_greedy_order():
    rng = random.Random(7)
    for _ in range(400):
        n = rng.randint(1, 30)
        variables = rng.sample(range(100), n)
        scopes = [rng.sample(variables, rng.randint(1, min(n, 4))) for _ in range(rng.randint(0, 2 * n))]
        cards = {v: rng.choice([2, 2, 3]) for v in variables}
        order, width = elimination_order(scopes, variables, cards)
        ref_order, ref_width = _textbook_order(scopes, variables, cards)
        assert order == ref_order and width == pytest.approx(ref_width)
        assert sorted(elimination_order(scopes, variables, cards, fill_ties=False)[0]) == sorted(variables)


def test_impossible_seating_fails_a_utensil_query_in_another_component(tiny, meals):
    three = ["takesPartIn(P1,M)", "takesPartIn(P2,M)", "takesPartIn(P3,M)",  # 3 persons, 2 seats
             "name(P1)=Ann", "name(P2)=Bob", "name(P3)=Ann"]  # known names cut utensils from seats
    net, atoms = prepare(tiny, three, ["usesAnyIn(P1,Mug,M)"])
    engine = ExactEngine(net)
    mug = atoms[0][1]
    assert not any(net.nodes[v].name.startswith("sitsAtIn(") for v in engine.prepared([mug]).variables)
    with pytest.raises(UnsatisfiableEvidenceError):
        query(tiny, three, ["usesAnyIn(P1,Mug,M)"], method="exact")
    names = ["Frank", "Charly", "Emily", "Anna", "Dorothy", "Bert"]
    six = ["mealT(M)=Breakfast"] + [x for k, n in enumerate(names, 1)
                                    for x in (f"takesPartIn(P{k},M)", f"name(P{k})={n}")]
    with pytest.raises(UnsatisfiableEvidenceError):
        query(meals, six, ["usesAnyIn(P1,Plate,M)"], method="exact")


def test_model_tables_are_converted_once_and_read_only(tiny, tiny_evidence):
    frag = tiny.fragments_for("sitsAtIn")[0]
    table = tiny.table_array(frag)
    assert tiny.table_array(frag) is table and not table.flags.writeable
    assert np.array_equal(table.reshape(-1, table.shape[-1]), np.asarray(frag.table))
    first, second = ground(tiny, tiny_evidence), ground(tiny, tiny_evidence)
    for a, b in zip(first.nodes, second.nodes):
        assert a.name == b.name and a.parents == b.parents and np.array_equal(a.cpt, b.cpt)
    assert query(tiny, Database.from_strings(["takesPartIn(P1,M)"]), ["sitsAtIn(P1,SeatA,M)"]).results
