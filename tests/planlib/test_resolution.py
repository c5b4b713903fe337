"""Designator resolution: several rules per query, tried in order, next solution on failure."""
from __future__ import annotations

import pytest

from app.planlib import (NoSolution, PickUp, RuleRegistry, a_location, an_object, builtin_registry, resolve,
                         to_reach)
from app.planlib.errors import DesignatorError
from tests.planlib.conftest import WorldBelief


@pytest.fixture
def kitchen(ontology):
    return WorldBelief({
        "mug1": ("DrinkingMug", {"color": "blue"}),
        "mug2": ("DrinkingMug", {"color": "red"}),
        "plate1": ("DinnerPlate", {}),
        "chair1": ("Chair-PieceOfFurniture", {"name": "Seat1"}),
        "chair2": ("Chair-PieceOfFurniture", {"name": "Seat2"}),
    }, is_a=ontology.is_a)


def test_object_designators_resolve_through_the_class_hierarchy(kitchen):
    assert [s.value for s in resolve(an_object("Cup"), kitchen)] == ["mug1", "mug2"]
    assert [s.value for s in resolve(an_object("Cup", color="red"), kitchen)] == ["mug2"]
    assert [s.value for s in resolve(an_object("Tableware"), kitchen)] == ["mug1", "mug2", "plate1"]
    assert [s.value for s in resolve(an_object("Chair-PieceOfFurniture", name="Seat2"), kitchen)] == ["chair2"]
    assert list(resolve(an_object("Cup", color="green"), kitchen)) == []


def test_an_anchored_designator_prefers_its_percept(kitchen):
    kitchen.anchors["cup1"] = "mug2"
    sols = list(resolve(an_object("Cup", ref="cup1"), kitchen))
    assert [(s.value, s.rule) for s in sols] == [("mug2", "anchored-object"), ("mug1", "objects-by-type"),
                                                 ("mug2", "objects-by-type")]
    cursor = builtin_registry().reference(an_object("Cup", ref="cup1"), kitchen)
    assert [s.value for s in cursor] == ["mug2", "mug1"]  # a value already tried is not offered again


def test_rules_are_tried_by_priority_and_next_solution_moves_on(kitchen):
    reg = RuleRegistry()
    calls = []

    @reg.rule("location", values={"to": "reach"}, name="near-side")
    def near_side(d, belief):
        calls.append("near")
        yield (0.5, 0.0)
        yield (0.5, 0.4)

    @reg.rule("location", values={"to": "reach"}, priority=10, name="from-experience")
    def from_experience(d, belief):
        calls.append("experience")
        yield (0.6, 0.1)

    @reg.rule("location", values={"to": "see"}, priority=99, name="to-see-only")
    def to_see_only(d, belief):
        yield "never for reach"

    desig = to_reach(an_object("Cup"))
    assert [r.name for r in reg.rules_for(desig)] == ["from-experience", "near-side"]
    cursor = reg.reference(desig, kitchen)
    assert calls == []  # lazy: nothing is computed before it is asked for
    assert cursor.current.value == (0.6, 0.1) and cursor.current.rule == "from-experience"
    assert calls == ["experience"]
    # the action with (0.6, 0.1) failed: ask for the next solution
    assert cursor.next_solution().value == (0.5, 0.0)
    assert cursor.next_solution().rule == "near-side"
    with pytest.raises(NoSolution, match=r"no more solution .* \(after 3 solutions\)"):
        cursor.next_solution()
    with pytest.raises(NoSolution):
        _ = cursor.current


def test_free_arm_rule_grounds_picking_up_once_per_free_arm(kitchen):
    action = PickUp(an_object("Cup")).action_designator()
    grounded = [s.value.get("arm") for s in resolve(action, kitchen)]
    assert grounded == ["right", "left"]
    one_arm_busy = WorldBelief({}, arms=("left",))
    assert [s.value.get("arm") for s in resolve(action, one_arm_busy)] == ["left"]
    assert list(resolve(action.with_prop("arm", "left"), kitchen)) == []  # already ground


def test_registry_rejects_bad_rules():
    reg = RuleRegistry()
    reg.rule("object", name="r")(lambda d, b: iter(()))
    with pytest.raises(DesignatorError, match="already registered"):
        reg.rule("object", name="r")(lambda d, b: iter(()))
    with pytest.raises(DesignatorError, match="unknown designator kind 'motion'"):
        reg.rule("motion", name="m")(lambda d, b: iter(()))


def test_explicit_pose_and_no_rule_means_no_solution(kitchen):
    assert [s.value for s in resolve(a_location(pose=(1.0, 2.0, 0.0)), kitchen)] == [(1.0, 2.0, 0.0)]
    with pytest.raises(NoSolution, match="no solution for \\(a location \\(toTheLeftOf"):
        builtin_registry().reference(a_location(("toTheLeftOf", an_object("Plate"))), kitchen).current
