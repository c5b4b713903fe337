"""likely-let on the shipped default model: "set the table for Anna, Bert and Dorothy, breakfast"."""
from __future__ import annotations

import pytest

from app.probcog.errors import QueryError
from app.probcog.likely_let import LetSpec, likely_let, meal_evidence, table_setting_bindings

FAMILY = ["Anna", "Bert", "Dorothy"]


@pytest.mark.parametrize("method", ["exact", "sampling"])
def test_breakfast_for_anna_bert_dorothy(default_model, method):
    ev = meal_evidence(FAMILY, "Breakfast", default_model)
    got = likely_let(default_model, ev, table_setting_bindings(threshold=0.5), method=method)
    assert got.method == method
    seats = dict(zip([b.get("?person") for b in got["places"]], got.values("places", "?seat")))
    assert sorted(seats) == ["P1", "P2", "P3"] and len(set(seats.values())) == 3  # a distinct seat each
    assert all(b.probability > 0.5 for b in got["places"])
    utensils = {p: {b.get("?utensil") for b in bs} for p, bs in got.grouped("utensils", "?person").items()}
    for person, used in utensils.items():
        assert "Cup" in used  # coffee or tea for everyone at breakfast
        assert "PlaceMat" not in used and "Glass" not in used
    assert {"Bowl", "Spoon"} <= utensils["P1"]  # Anna's cereals
    assert {"Plate", "Knife"} <= utensils["P2"]  # Bert's bread
    assert all(b.probability >= 0.5 for b in got["utensils"])


def test_threshold_keeps_exactly_the_atoms_above_it(default_model):
    ev = meal_evidence(FAMILY, "Breakfast", default_model)
    low = likely_let(default_model, ev, [LetSpec("u", "usesAnyIn(P1,?u,M)", threshold=0.05)])
    everything = likely_let(default_model, ev, [LetSpec("u", "usesAnyIn(P1,?u,M)")])
    assert len(everything["u"]) == 9
    assert {b.atom for b in low["u"]} == {b.atom for b in everything["u"] if b.probability >= 0.05}


def test_argmax_follows_the_evidence_and_a_guest_gets_a_seat(default_model):
    ev = meal_evidence(["Anna", "Bert", "Visitor"], "Dinner", default_model)
    assert not any(e.startswith("name(P3)") for e in ev)  # unknown name: no identity evidence
    got = likely_let(default_model, ev + ["sitsAtIn(P1,Seat3,M)"],
                     {"places": {"query": "sitsAtIn(?p,?s,M)", "argmax": "?p"}})
    seats = dict((b.get("?p"), b.get("?s")) for b in got["places"])
    assert seats["P1"] == "Seat3" and len(set(seats.values())) == 3


def test_bad_specs_are_rejected(default_model):
    ev = meal_evidence(FAMILY, "Breakfast")
    with pytest.raises(QueryError, match="not both"):
        likely_let(default_model, ev, [LetSpec("x", "sitsAtIn(?p,?s,M)", argmax="?p", threshold=0.1)])
    with pytest.raises(QueryError, match="argmax variable"):
        likely_let(default_model, ev, [LetSpec("x", "sitsAtIn(?p,?s,M)", argmax="?q")])


def test_paper_likely_let_on_the_probcog_meals_model(meals, query1):
    """Fig. 14b: argmax seats, utensils above 0.05 -- Anna gets cup, knife and plate."""
    spec = [LetSpec("places", "sitsAtIn(?person,?seat,M)", argmax="?person"),
            LetSpec("utensils", "usesAnyIn(?person,?utensil,M)", threshold=0.05)]
    got = likely_let(meals, query1, spec)
    assert got.values("places", "?seat")[0] == "Seat1" and len(set(got.values("places", "?seat"))) == 3
    utensils = {p: {b.get("?utensil") for b in bs} for p, bs in got.grouped("utensils", "?person").items()}
    assert utensils["P1"] == {"Cup", "Knife", "Plate"}
    assert utensils["P2"] >= {"Cup", "Knife", "Plate", "Glass", "Spoon", "Bowl"}
