"""The defaults stage of plan completion: discourse-context rules fill region landmarks and bare
directions, record every fill, and leave complete plans alone."""
from __future__ import annotations

import pytest

from app.importer.types import ActionInstance, FormalHowTo, ObjectInstance, SpatialRelation, Word
from app.planlib import (LocationDesig, Missing, Navigate, ObjectDesig, PutDown, default_table_setting_plan,
                         from_json, plan_from_howto, to_json)
from app.planlib.complete import (CompletionError, complete_plan, default_rules, placement_goals,
                                  still_missing)
from app.planlib.designators import iter_values

REGION_RULE, DIRECTION_RULE = "region-landmark-from-discourse", "bare-direction-landmark"


def _obj(id_: str, concept: str | None, lemma: str, *props: str, part_of: ObjectInstance | None = None,
         coref: bool = False) -> ObjectInstance:
    return ObjectInstance(id_, concept, lemma, properties=props, part_of=part_of, coref=coref)


def _put(i: int, obj: ObjectInstance, *relations: tuple[str, ObjectInstance], text: str = "") -> ActionInstance:
    return ActionInstance(id=f"put{i}", concept="PuttingSomethingSomewhere", verb=Word("place"),
                          object_acted_on=(obj,), step_index=i, text=text or f"step {i}",
                          purpose=tuple(SpatialRelation(rel, "prep", obj, ground) for rel, ground in relations))


def _howto(*actions: ActionInstance, args: tuple[ObjectInstance, ...] = ()) -> FormalHowTo:
    return FormalHowTo(title="t", task="ArrangingObjects", task_args=args, actions=actions)


MAT, CHAIR = _obj("mat1", "PlaceMat", "place_mat"), _obj("chair1", "Chair-PieceOfFurniture", "chair")
NAPKIN, PLATE = _obj("napkin1", "Napkin", "napkin"), _obj("plate1", "DinnerPlate", "plate")
KNIFE, TABLE = _obj("knife1", "Knife", "knife"), _obj("table1", "Table-PieceOfFurniture", "table")
MAT_AGAIN = _obj("mat1", "PlaceMat", "place_mat", coref=True)


def _set_a_table_like() -> FormalHowTo:
    """The shape the importer gives Fig. 11: "in the center" and "to the right" without landmarks."""
    return _howto(
        _put(1, MAT, ("inFrontOf-Generally", CHAIR)),
        _put(2, NAPKIN, ("toTheLeftOf", _obj("center1", None, "center", part_of=MAT_AGAIN))),
        _put(3, PLATE, ("in-UnderspecifiedContainer", _obj("center2", None, "center"))),
        _put(4, KNIFE, ("to-UnderspecifiedLocation", _obj("right1", "RightSide", "right"))),
        args=(TABLE,))


def _loc(plan, i: int) -> LocationDesig:
    return placement_goals(plan)[i].goal.occasion.loc


def _no_missing_below(plan, goal_id: str, role: str) -> bool:
    goal = plan.get(goal_id)
    values = [goal.goal.occasion.loc]
    for n in plan.nodes():
        if goal in plan.ancestors(n.id) and isinstance(n, (Navigate, PutDown)):
            values.append(n.to if isinstance(n, Navigate) else n.at)
    return not any(isinstance(v, Missing) and v.role == role for x in values for v in iter_values(x))


def test_the_rules_are_declared_in_order_with_explanations():
    rules = default_rules()
    assert [r.name for r in rules] == [REGION_RULE, DIRECTION_RULE]
    assert rules[0].sources == ("preceding-region-landmark", "task-argument")
    assert all(r.explanation for r in rules)


def test_a_region_without_landmark_takes_the_preceding_region_landmark_everywhere_in_its_goal():
    plan = plan_from_howto(_set_a_table_like())
    assert isinstance(_loc(plan, 2).get("in-UnderspecifiedContainer").get("of"), Missing)
    done = complete_plan(plan)
    center = _loc(done.plan, 2).get("in-UnderspecifiedContainer")
    assert center.get("region") == "center" and center.get("of") == _loc(plan, 1).get("toTheLeftOf").get("of")
    assert center.get("of").ref == "mat1"
    plate_goal = placement_goals(done.plan)[2]
    # the reach location and the put-down location under the goal are filled too, not only the goal
    assert _no_missing_below(done.plan, plate_goal.id, "of")
    fill = next(a for a in done.applied if a.rule == REGION_RULE)
    assert (fill.node_id, fill.role, fill.value.ref) == (plate_goal.id, "of", "mat1")
    assert "center of the place mat" in fill.explanation and placement_goals(plan)[1].id in fill.explanation
    assert f"default:{REGION_RULE}" in plate_goal.tags


def test_a_bare_direction_becomes_a_relation_to_the_object_placed_before():
    done = complete_plan(plan_from_howto(_set_a_table_like()))
    knife_loc = _loc(done.plan, 3)
    assert knife_loc.keys() == ("toTheRightOf",)
    assert knife_loc.get("toTheRightOf").ref == "plate1"
    assert knife_loc.describe() == "right of the plate"
    fill = next(a for a in done.applied if a.rule == DIRECTION_RULE)
    assert fill.role == "landmark" and "the object placed just before" in fill.explanation
    assert done.still_missing == ()


def test_a_direction_prefers_the_landmark_named_in_the_same_instruction():
    fork = _obj("fork1", "Fork-SilverwarePiece", "fork")
    howto = _howto(_put(1, PLATE, ("on-Physical", TABLE)), _put(2, NAPKIN, ("on-Physical", TABLE)),
                   _put(3, fork, ("to-UnderspecifiedLocation", _obj("left1", "LeftSide", "left")),
                        ("near", _obj("plate1", "DinnerPlate", "plate", coref=True))))
    loc = _loc(complete_plan(plan_from_howto(howto)).plan, 2)
    assert loc.keys() == ("toTheLeftOf", "near")
    assert loc.get("toTheLeftOf").ref == "plate1"          # not the napkin placed just before


def test_a_direction_concept_is_found_through_its_superclasses():
    howto = _howto(_put(1, PLATE, ("on-Physical", TABLE)),
                   _put(2, KNIFE, ("to-UnderspecifiedLocation", _obj("s1", "StarboardSide", "starboard"))))
    plan = plan_from_howto(howto, superclasses=lambda c: ())
    sup = {"StarboardSide": ("RightSide", "Side")}
    assert complete_plan(plan, superclasses=lambda c: ()).applied == ()
    done = complete_plan(plan, superclasses=lambda c: sup.get(c, ()))
    assert _loc(done.plan, 1).keys() == ("toTheRightOf",)


def test_a_region_prefers_a_preceding_region_of_the_same_name():
    howto = _howto(_put(1, NAPKIN, ("toTheLeftOf", _obj("c1", None, "center", part_of=MAT))),
                   _put(2, PLATE, ("on-Physical", _obj("s1", None, "side", part_of=_obj("napkin1", "Napkin", "napkin",
                                                                                       coref=True)))),
                   _put(3, KNIFE, ("in-UnderspecifiedContainer", _obj("c2", None, "center"))))
    loc = _loc(complete_plan(plan_from_howto(howto)).plan, 2)
    assert loc.get("in-UnderspecifiedContainer").get("of").ref == "mat1"   # not the nearer napkin's side


def test_without_a_preceding_region_the_task_argument_is_the_landmark():
    howto = _howto(_put(1, PLATE, ("in-UnderspecifiedContainer", _obj("c1", None, "center"))), args=(TABLE,))
    done = complete_plan(plan_from_howto(howto))
    assert _loc(done.plan, 0).get("in-UnderspecifiedContainer").get("of").ref == "table1"
    assert "argument of the task ArrangingObjects" in done.applied[0].explanation


def test_what_no_rule_can_fill_stays_missing_and_is_reported():
    howto = _howto(_put(1, PLATE, ("in-UnderspecifiedContainer", _obj("c1", None, "center"))),
                   _put(2, KNIFE, text="Put the knife down."))
    done = complete_plan(plan_from_howto(howto))
    assert done.applied == () and done.plan is not None
    gaps = {(m.role, placement_goals(done.plan).index(done.plan.get(m.node_id))) for m in done.still_missing}
    assert gaps == {("of", 0), ("purposeOf-Generic", 1)}
    assert still_missing(done.plan) == done.still_missing


def test_a_complete_plan_is_left_untouched():
    plan = default_table_setting_plan([("Anna", "Seat0"), ("Bert", "Seat1")])
    done = complete_plan(plan)
    assert done.plan is plan and done.applied == () and done.still_missing == ()
    again = complete_plan(complete_plan(plan_from_howto(_set_a_table_like())).plan)
    assert again.applied == ()


def test_fills_share_structure_and_are_recorded_in_the_plan():
    plan = plan_from_howto(_set_a_table_like())
    done = complete_plan(plan)
    before, after = placement_goals(plan), placement_goals(done.plan)
    filled = {a.node_id for a in done.applied}
    assert filled == {before[2].id, before[3].id}
    for old, new in zip(before, after):
        assert (old is new) == (old.id not in filled)
        assert old.id == new.id
    mat_goal_put = [n for n in plan.nodes() if isinstance(n, PutDown)][0]
    assert done.plan.get(mat_goal_put.id) is mat_goal_put
    record = dict(done.plan.meta)["defaults"]
    assert [(r[0], r[1], r[2]) for r in record] == [(a.rule, a.node_id, a.role) for a in done.applied]
    assert from_json(to_json(done.plan)) == done.plan


def test_bad_input_is_a_completion_error():
    with pytest.raises(CompletionError, match="wants a planlib Plan"):
        complete_plan("(a plan)")  # type: ignore[arg-type]


def test_object_designators_of_directions_are_not_landmarks_of_themselves():
    howto = _howto(_put(1, KNIFE, ("to-UnderspecifiedLocation", _obj("r1", "RightSide", "right"))))
    done = complete_plan(plan_from_howto(howto))
    assert done.applied == ()
    assert isinstance(_loc(done.plan, 0).get("to-UnderspecifiedLocation"), ObjectDesig)
    assert [(m.role, m.reason) for m in done.still_missing] == [("landmark", "the right gives a direction but no landmark")]
