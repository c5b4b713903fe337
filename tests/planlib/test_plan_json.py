"""Designators and plans: construction rules and exact JSON round-trips."""
from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.importer.types import Quant
from app.planlib import (PLAN_SCHEMA_VERSION, Achieve, ActionDesig, DesignatorError, Goal, LocationDesig, Loc,
                         Missing, Navigate, ObjectDesig, Perceive, PickUp, Plan, PlanJSONError, PlanStructureError,
                         Seq, Var, Wait, a_location, an_object, default_table_setting_plan, from_json,
                         plan_from_howto, region_of, to_json, to_reach)
from app.planlib.serialize import dumps, loads

names = st.text(alphabet=st.characters(min_codepoint=33, max_codepoint=0x2FF, blacklist_characters="?"),
                min_size=1, max_size=8)
scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**9, 10**9),
                    st.floats(allow_nan=False, allow_infinity=False), names,
                    st.builds(Missing, names, names), st.builds(lambda n: Var("?" + n), names),
                    st.builds(Quant, st.floats(0, 1000), st.sampled_from(["cup", "minute", "teaspoon"])))


def designators(values):
    props = st.lists(st.tuples(names, values), max_size=4).map(tuple)
    return st.one_of(
        st.builds(ObjectDesig, props, st.sampled_from(["a", "the", "all"]), st.one_of(st.none(), names)),
        st.builds(LocationDesig, props, st.just("a"), st.one_of(st.none(), names)),
        st.builds(ActionDesig, props))


values = st.recursive(scalars, lambda inner: st.one_of(designators(inner), st.lists(inner, max_size=3).map(tuple)),
                      max_leaves=12)


@settings(max_examples=150, deadline=None)
@given(designators(values))
def test_any_designator_round_trips_exactly(d):
    text = dumps(d)
    back = loads(text)
    assert back == d and type(back) is type(d)
    assert dumps(back) == text


@settings(max_examples=40, deadline=None)
@given(st.lists(designators(values), min_size=1, max_size=4))
def test_any_plan_of_navigations_round_trips(targets):
    plan = Plan(Seq(tuple(Navigate(to_reach(t)) for t in targets)), task="Testing")
    text = to_json(plan)
    assert from_json(text) == plan
    assert to_json(from_json(text)) == text


def test_generated_and_default_plans_round_trip(set_a_table_howto):
    for plan in (plan_from_howto(set_a_table_howto), default_table_setting_plan([("Anna", "Seat1"), ("Bert", "Seat2")])):
        text = to_json(plan)
        back = from_json(text)
        assert back == plan
        assert to_json(back) == text
        assert [n.id for n in back.nodes()] == [n.id for n in plan.nodes()]


def test_json_is_canonical_and_versioned():
    plan = Plan(Goal(Perceive(an_object("Cup", ref="cup1")), Wait(Quant(2.0, "minute"), id="w"), id="g"), task="T")
    data = json.loads(to_json(plan))
    assert data["$"] == "Plan" and data["schema_version"] == PLAN_SCHEMA_VERSION
    assert to_json(plan) == json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def test_other_schema_versions_and_foreign_types_are_refused():
    plan = Plan(Wait(Quant(1.0, "second"), id="w"), task="T")
    data = json.loads(to_json(plan))
    with pytest.raises(PlanJSONError, match="version 99"):
        from_json(json.dumps({**data, "schema_version": 99}))
    data["root"]["$"] = "os.system"
    with pytest.raises(PlanJSONError, match="unknown plan-language type 'os.system'"):
        from_json(json.dumps(data))
    with pytest.raises(PlanJSONError, match="not JSON"):
        from_json("{plan")
    with pytest.raises(PlanJSONError, match="no field"):
        from_json(to_json(plan).replace('"label"', '"colour"', 1))


def test_decoding_checks_node_contents():
    text = to_json(Plan(Seq((Wait(Quant(1.0, "second"), id="a"),), id="s"), task="T"))
    with pytest.raises(PlanJSONError, match="occurs twice"):
        from_json(text.replace('"id":"s"', '"id":"a"'))


def test_designator_rendering_and_description():
    mat = an_object("PlaceMat", ref="placemat1")
    loc = a_location(("toTheLeftOf", region_of("center", mat)))
    assert str(loc) == "(a location (toTheLeftOf (a location (region center) (of (an object (type PlaceMat))))))"
    assert loc.describe() == "left of the center of the place mat"
    assert to_reach(an_object("Cup", lemma="cup")).describe() == "where the robot can reach the cup"


def test_designator_validation():
    with pytest.raises(DesignatorError, match="cannot be a dict"):
        an_object("Cup", color={"r": 1})
    with pytest.raises(DesignatorError, match="quantifier"):
        ObjectDesig((("type", "Cup"),), quantifier="some")
    with pytest.raises(DesignatorError, match="'\\?name'"):
        Var("cup")
    with pytest.raises(DesignatorError, match="Loc.loc must be"):
        Loc(an_object("Cup"), an_object("Table"))
    with pytest.raises(PlanStructureError, match="pick-up.arm"):
        PickUp(an_object("Cup"), arm=3)  # type: ignore[arg-type]


def test_designator_changes_are_new_values_and_find_missing_markers():
    cup = an_object("Cup", ("color", "blue"), ref="cup1")
    red = cup.with_prop("color", "red")
    assert cup.get("color") == "blue" and red.get("color") == "red" and red.ref == "cup1"
    two = a_location(("toTheLeftOf", cup)).adding("toTheLeftOf", an_object("Plate"))
    assert len(two.all("toTheLeftOf")) == 2
    gap = Achieve(Loc(cup, a_location(("on-Physical", an_object(Missing("type", "unknown"))))))
    assert gap.occasion.loc.missing() == (Missing("type", "unknown"),)
    bound = a_location(("nextTo", Var("?x"))).substitute({"?x": cup})
    assert bound.get("nextTo") is cup
