"""Plan trees: stable ids, paths, intentions, structure-sharing edits, variables."""
from __future__ import annotations

from dataclasses import replace

import pytest

from app.planlib import (Achieve, ForEach, Goal, IsOpen, LibraryError, LikelyLet, LikelyLetSpec, Loc, Missing,
                         Navigate,
                         NodeNotFound, ObjectInHand, Par, Perceive, PickUp, Plan, PlanStructureError, PutDown, Seq,
                         Var, Wait, WithFailureHandling, an_object, bind_likely_lets, default_table_setting_plan,
                         plan_from_howto, seat_designator, table_setting_schema, unroll_for_each)
from app.importer.types import Quant


@pytest.fixture(scope="module")
def plan(set_a_table_howto) -> Plan:
    return plan_from_howto(set_a_table_howto)


def test_why_is_the_robot_going_to_the_cupboard():
    plan = default_table_setting_plan([("Anna", "Seat1")])
    go = next(n for n in plan.find_type(Navigate)
              if n.to.get("to") == "reach" and n.to.get("object").type == "DinnerPlate")
    why = [g.goal for g in plan.intention(go.id)]
    assert isinstance(why[0].occasion, ObjectInHand) and why[0].occasion.obj.ref == "plate-Anna"
    assert isinstance(why[1].occasion, Loc) and why[1].occasion.obj.ref == "plate-Anna"
    assert why[-1].action.type == "SettingATable"
    door = next(n for n in plan.find_type(Navigate) if n.to.get("object").type == "Cupboard")
    assert isinstance(plan.intention(door.id)[0].goal.occasion, IsOpen)


def test_paths_are_readable_and_unique(plan):
    paths = [plan.path(n.id) for n in plan.nodes()]
    assert len(set(paths)) == len(paths)
    pick = plan.find_type(PickUp)[0]
    assert plan.path(pick.id) == ("/methodForAction SettingATable/actionSequence/transport(placemat1)/seq/"
                                  "fetch(placemat1)/seq/with-failure-handling/seq/pick-up")


def test_a_change_makes_a_new_plan_sharing_untouched_subtrees(plan):
    pick = plan.find_type(PickUp)[3]
    new = plan.update(pick.id, arm="left")
    assert new is not plan and plan.get(pick.id).arm != "left" and new.get(pick.id).arm == "left"
    assert new.get(pick.id).id == pick.id
    changed = {a.id for a in new.ancestors(pick.id)} | {pick.id}
    for node in plan.nodes():
        if node.id not in changed:
            assert new.get(node.id) is node, plan.path(node.id)
        else:
            assert new.get(node.id) is not node
    steps_old, steps_new = plan.root.body.nodes, new.root.body.nodes
    assert sum(a is b for a, b in zip(steps_old, steps_new)) == len(steps_old) - 1


def test_find_by_tag_and_predicate_remove_and_insert(plan):
    step5 = plan.find_tag("action:put5")
    assert len(step5) == 1 and step5[0].goal.occasion.obj.ref == "knife1"
    assert len(plan.goals(Loc)) == 7 and len(plan.goals(goal_type=Perceive)) == 7
    fewer = plan.remove(step5[0].id)
    assert len(fewer.goals(Loc)) == 6 and step5[0].id not in fewer and step5[0].id in plan
    wait = Wait(Quant(5.0, "second"), id="pause")
    more = plan.insert(plan.root.body.id, 0, wait)
    assert more.root.body.nodes[0] is wait and more.parent("pause") is more.root.body
    with pytest.raises(NodeNotFound, match="'nope'"):
        plan.get("nope")
    with pytest.raises(PlanStructureError, match="root"):
        plan.remove(plan.root.id)


def test_duplicate_ids_and_bad_children_are_refused():
    w = Wait(Quant(1.0, "second"), id="x")
    with pytest.raises(PlanStructureError, match="'x' occurs twice"):
        Plan(Seq((w, replace(w))))
    with pytest.raises(PlanStructureError, match="must hold plan nodes"):
        Seq(("navigate",))  # type: ignore[arg-type]
    with pytest.raises(PlanStructureError, match="retries"):
        WithFailureHandling(w, retries=-1)


def test_for_each_unrolls_with_bound_variables_and_stable_ids():
    obj = an_object("Cup", ("for", Var("?p")), ref="cup-?p")
    body = Goal(Achieve(ObjectInHand(obj)), Seq((PickUp(obj, id="pick"),), id="seq"), id="goal",
                label="hold(cup-?p)", tags=("person:?p",))
    plan = Plan(ForEach(("?p",), ("Anna", "Bert"), body, id="loop"), task="T")
    flat = unroll_for_each(plan)
    assert isinstance(flat.root, Seq) and flat.root.id == "loop"
    assert [n.id for n in flat.find_type(PickUp)] == ["pick.0", "pick.1"]
    assert [n.obj.ref for n in flat.find_type(PickUp)] == ["cup-Anna", "cup-Bert"]
    assert [n.obj.get("for") for n in flat.find_type(PickUp)] == ["Anna", "Bert"]
    assert flat.get("goal.1").label == "hold(cup-Bert)" and flat.get("goal.1").tags == ("person:Bert",)


def test_likely_let_is_filled_by_the_binder_before_projection():
    schema = table_setting_schema()
    plan = schema.instantiate({"persons": ("Anna", "Bert", "Dorothy"), "meal": "breakfast"})
    asked = []

    def binder(spec: LikelyLetSpec):
        asked.append(dict(spec.args))
        return {"?seats": tuple((p, seat_designator(f"Seat{i + 1}")) for i, p in enumerate(dict(spec.args)["persons"]))}

    bound = bind_likely_lets(plan, binder)
    assert asked == [{"persons": ("Anna", "Bert", "Dorothy"), "meal": "breakfast"}]
    let = bound.find_type(LikelyLet)[0]
    assert let.bindings[0][0] == "?seats" and let.bindings[0][1][2][0] == "Dorothy"
    flat = unroll_for_each(bound)
    assert len(flat.goals(Loc)) == 15
    assert {g.goal.occasion.obj.ref for g in flat.goals(Loc)} >= {"plate-Dorothy", "spoon-Anna"}
    with pytest.raises(LibraryError, match="no value for \\?seats"):
        bind_likely_lets(plan, lambda spec: {})


def test_par_and_goal_nodes_validate_their_parts():
    with pytest.raises(PlanStructureError, match="goal statement"):
        Goal("achieve the cup")  # type: ignore[arg-type]
    par = Par((Navigate(id="a"), Navigate(id="b")), id="p")
    assert Plan(par).path("b") == "/par/navigate[1]"
    assert PutDown().at == Missing("at", "no location")  # unset parameters are explicit markers
