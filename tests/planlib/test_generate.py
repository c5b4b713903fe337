"""Plan generation from formal instructions (paper Fig. 11) and the goal methods."""
from __future__ import annotations

import pytest

from app.importer.types import ActionInstance, FormalHowTo, ObjectInstance, Quant, SpatialRelation, Word
from app.planlib import (Achieve, Contains, Detect, Fill, GenerationError, IsOpen, Loc, LocationDesig, Missing,
                         Navigate, Not, ObjectInHand, Perform, Pour, Primitive, Stir, SwitchedOn, TurnOn, Wait,
                         plan_from_howto)

EXPECTED = [
    ("placemat1", "in front of the chair"),
    ("napkin1", "left of the center of the place mat"),
    ("plate1", "in the center of the place mat and on the right side of the napkin"),
    ("fork1", "left of the napkin"),
    ("knife1", "right of the plate"),
    ("spoon1", "next to the knife"),
    ("cup1", "to the top right corner of the place mat"),
]


def test_set_a_table_gives_seven_placement_goals_with_their_relations(set_a_table_howto):
    plan = plan_from_howto(set_a_table_howto)
    assert plan.task == "SettingATable" and plan.root.goal.action.type == "SettingATable"
    goals = plan.root.body.nodes
    assert len(goals) == 7 and all(isinstance(g.goal, Achieve) and isinstance(g.goal.occasion, Loc) for g in goals)
    assert [(g.goal.occasion.obj.ref, g.goal.occasion.loc.describe()) for g in goals] == EXPECTED
    napkin_loc = goals[1].goal.occasion.loc
    assert napkin_loc.get("toTheLeftOf").get("region") == "center"
    assert napkin_loc.get("toTheLeftOf").get("of") is goals[0].goal.occasion.obj  # the same placemat
    assert [g.doc for g in goals][0] == "Place the placemat in front of the chair."
    assert goals[6].tags == ("action:put7", "concept:PuttingSomethingSomewhere", "method:transport", "step:7")


def test_each_placement_expands_to_perceive_reach_pick_reach_put(set_a_table_howto):
    plan = plan_from_howto(set_a_table_howto)
    cup_goal = plan.root.body.nodes[6]
    prims = [n for n in plan.nodes() if isinstance(n, Primitive) and cup_goal in plan.ancestors(n.id)]
    assert [p.verb for p in prims] == ["navigate", "perceive", "navigate", "pick-up", "navigate", "put-down"]
    see, _, reach, pick, reach_loc, put = prims
    assert see.to.get("to") == "see" and reach.to.get("to") == "reach" and reach.to.get("object").ref == "cup1"
    assert isinstance(pick.arm, Missing) and pick.arm.role == "arm"  # a free arm, chosen at run time
    assert reach_loc.to.get("object") == put.at == cup_goal.goal.occasion.loc
    assert isinstance(plan.intention(reach.id)[0].goal.occasion, ObjectInHand)


def test_missing_parameters_are_explicit_markers_and_gaps_are_tagged(underspecified_howto):
    plan = plan_from_howto(underspecified_howto)
    put, wait, sing = plan.root.body.nodes
    assert put.goal.occasion.loc == Missing("purposeOf-Generic", "the instruction does not say where")
    assert "missing:purposeOf-Generic" in put.tags
    assert plan.find_type(Wait)[0].duration.role == "duration"
    assert sing.body is None and "no-method" in sing.tags and sing.goal.action.type == "Singing"
    assert ("negated-actions", ("stir1",)) in plan.meta  # "do not stir" is no plan step


def _obj(i, concept, lemma):
    return ObjectInstance(i, concept, lemma)


def _act(i, concept, **roles):
    return ActionInstance(id=i, concept=concept, verb=Word(concept.lower()), **roles)


def test_other_action_concepts_get_their_methods():
    pot, water, bowl, milk, spoon = (_obj("pot1", "Pot-CookingVessel", "pot"), _obj("water1", "Water", "water"),
                                     _obj("bowl1", "Bowl-Eating", "bowl"), _obj("milk1", "Milk", "milk"),
                                     _obj("spoon1", "Spoon", "spoon"))
    stove = _obj("stove1", "Stove", "stove")
    howto = FormalHowTo("Cook", "Cooking", actions=(
        _act("fill1", "FillingProcess", object_acted_on=(pot,), instrument=(water,), amounts=(Quant(1.0, "liter"),)),
        _act("on1", "TurningOnHeatingDevice", object_acted_on=(stove,)),
        _act("pour1", "PouringSomethingInto", object_acted_on=(milk,),
             purpose=(SpatialRelation("in-UnderspecifiedContainer", "into", milk, bowl),)),
        _act("stir1", "Stirring", object_acted_on=(pot,), instrument=(spoon,), duration=Quant(2.0, "minute")),
        _act("wait1", "Waiting", duration=Quant(10.0, "minute")),
        _act("open1", "OpeningSomething", object_acted_on=(_obj("fridge1", "Refrigerator", "fridge"),)),
        _act("close1", "ClosingSomething", object_acted_on=(_obj("fridge1", "Refrigerator", "fridge"),)),
    ))
    plan = plan_from_howto(howto)
    fill, on, pour, stir, wait, open_, close = plan.root.body.nodes
    assert fill.goal.occasion == Contains(fill.goal.occasion.container, fill.goal.occasion.content, Quant(1.0, "liter"))
    assert fill.goal.occasion.content.ref == "water1"
    f = plan.find_type(Fill)[0]
    assert f.container.ref == "pot1" and f.source.get("source-of").ref == "water1"
    assert isinstance(on.goal.occasion, SwitchedOn) and plan.find_type(TurnOn)[0].obj.ref == "stove1"
    p = plan.find_type(Pour)[0]
    assert (p.source.ref, p.target.ref) == ("milk1", "bowl1")
    assert plan.intention(p.id)[0] is pour
    s = plan.find_type(Stir)[0]
    assert (s.container.ref, s.instrument.ref, s.duration) == ("pot1", "spoon1", Quant(2.0, "minute"))
    tool = [g for g in plan.goals(ObjectInHand) if stir in plan.ancestors(g.id)]
    assert tool[0].goal.occasion.obj.ref == "spoon1"  # the spoon is taken before stirring
    assert plan.find_type(Wait)[0].duration == Quant(10.0, "minute") and isinstance(wait.goal, Perform)
    assert isinstance(open_.goal.occasion, IsOpen)
    assert close.goal == Achieve(Not(IsOpen(open_.goal.occasion.obj)))


def test_concepts_missing_from_the_table_use_their_ontology_superclass(ontology):
    sub = "OpeningACupboardDrawer"
    assert ontology.is_a(sub, "OpeningSomething")
    howto = FormalHowTo("x", "Task", actions=(_act("a1", sub, object_acted_on=(_obj("drawer1", "Drawer", "drawer"),)),))
    plan = plan_from_howto(howto)
    assert plan.root.body.nodes[0].goal == Achieve(IsOpen(plan.find_type(Navigate)[0].to.get("object")))
    assert plan.root.body.nodes[0].goal.occasion.obj.ref == "drawer1"
    lonely = plan_from_howto(howto, superclasses=lambda c: ())
    assert "no-method" in lonely.root.body.nodes[0].tags


def test_regions_nest_and_unknown_concepts_stay_marked():
    corner = ObjectInstance("corner1", None, "corner", properties=("top", "left"),
                            part_of=ObjectInstance("mat1", "PlaceMat", "place_mat"))
    howto = FormalHowTo("x", "Task", actions=(_act("put1", "PuttingSomethingSomewhere",
                                                   object_acted_on=(_obj("thing1", None, "gizmo"),),
                                                   purpose=(SpatialRelation("toTheLeftOf", "left_of", None, corner),)),))
    plan = plan_from_howto(howto)
    occ = plan.root.body.nodes[0].goal.occasion
    assert occ.loc.describe() == "left of the top left corner of the place mat"
    assert isinstance(occ.loc.get("toTheLeftOf"), LocationDesig)
    assert occ.obj.type == Missing("type", "no ontology concept for 'gizmo'")
    assert plan.find_type(Detect)[0].obj.missing() == (Missing("type", "no ontology concept for 'gizmo'"),)


def test_bad_input_is_refused_clearly():
    with pytest.raises(GenerationError, match="wants a FormalHowTo"):
        plan_from_howto({"title": "x"})  # type: ignore[arg-type]
    with pytest.raises(GenerationError, match="no task concept"):
        plan_from_howto(FormalHowTo("Untitled", ""))


def test_every_action_concept_of_the_gold_corpus_becomes_a_goal():
    import json

    from tests.conftest import shared_path
    gold = shared_path("data", "howtos", "comp_ehow", "gold.jsonl")
    concepts = sorted({i["action"] for line in gold.read_text().splitlines()
                       for i in json.loads(line)["instructions"] if i.get("action")})
    thing = _obj("thing1", "Artifact", "thing")
    howto = FormalHowTo("all", "Task", actions=tuple(_act(f"a{i}", c, object_acted_on=(thing,))
                                                     for i, c in enumerate(concepts)))
    plan = plan_from_howto(howto)
    assert len(plan.root.body.nodes) == len(concepts)
    gaps = sorted(g.goal.action.type for g in plan.root.body.nodes if "no-method" in g.tags)
    assert gaps == ["Cleaning", "CuttingInPieces", "FollowingInstructions", "PullingAnObject", "PushingAnObject",
                    "Tasting", "UsingAnObject"]
    assert all(g.body is not None for g in plan.root.body.nodes if "no-method" not in g.tags)
