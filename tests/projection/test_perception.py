"""Perception: in view, not occluded, not behind a closed door; it updates the belief."""
from __future__ import annotations

from app.planlib.designators import an_object, to_reach, to_see
from app.planlib.plan import Detect, Navigate, Open, Seq
from app.planlib.tree import Plan
from app.projection.runner import project

CUPBOARD = an_object("Cupboard", ref="cupboard")


def _cup_in_cupboard():
    return an_object("DrinkingMug", ("in", CUPBOARD), ref="cup")


def test_perceiving_a_cup_inside_the_closed_cupboard_fails():
    cup = _cup_in_cupboard()
    run = project(Plan(Seq((Navigate(to_see(cup), id="n1"), Detect(cup, id="n2")), id="s")), "kitchen")
    assert run.failure.startswith("ObjectNotFound")
    assert "cupboard.door" in run.failure                     # the door is what the rays hit
    detect = run.trace.task("n2")[0]
    assert detect.outcome == "failed" and detect.failure == "ObjectNotFound"
    assert not run.trace.occurs("ObjectPerceived(?x)", domain="B")


def test_after_opening_the_door_the_cup_is_perceived_and_believed_where_it_is():
    cup = _cup_in_cupboard()
    plan = Plan(Seq((Navigate(to_reach(CUPBOARD), id="n0"), Open(CUPBOARD, id="n1"),
                     Navigate(to_see(cup), id="n2"), Detect(cup, id="n3")), id="s"))
    run = project(plan, "kitchen")
    assert run.succeeded, run.failure
    seen = run.trace.occurs("ObjectPerceived(?c)", domain="B")
    assert len(seen) == 1
    cup_id = seen[0]["?c"]
    assert cup_id.startswith("cup-")
    t = seen[0].item.time
    assert run.trace.holds(f"ObjectVisible({cup_id})", during=(t - 1.0, t))
    assert run.trace.holds(f"Loc({cup_id}, cupboard)", at=t, domain="B")
    assert run.trace.holds("IsOpen(cupboard)", at=t)


def test_an_object_behind_the_robot_is_not_seen():
    cup = an_object("DrinkingMug", ref="cup")               # the mug on the sink, north of the robot
    run = project(Plan(Seq((Detect(cup, id="n1"),), id="s")), "kitchen", robot_start=(2.9, 4.3, -1.5708))
    assert run.failure.startswith("ObjectNotFound") and "field of view" in run.failure
