"""The interpreter on simulated time: seq, par, try-in-order, with-failure-handling."""
from __future__ import annotations

from app.importer.types import Quant
from app.planlib.designators import an_object, to_reach
from app.planlib.plan import Detect, Navigate, Par, PickUp, Seq, TryInOrder, Wait, WithFailureHandling
from app.planlib.tree import Plan
from app.projection.runner import project


def _wait(seconds: float, nid: str) -> Wait:
    return Wait(Quant(seconds, "second"), id=nid)


def test_seq_adds_durations_and_par_overlaps_them():
    seq = project(Plan(Seq((_wait(5, "a"), _wait(3, "b")), id="s")), "kitchen")
    par = project(Plan(Par((_wait(5, "a"), _wait(3, "b")), id="p")), "kitchen")
    assert seq.duration == 8.0 and par.duration == 5.0
    assert [(t.node_id, t.start, t.end) for t in par.trace.tasks if t.kind == "wait"] == [("a", 0.0, 5.0),
                                                                                            ("b", 0.0, 3.0)]


def test_par_shares_the_base_but_not_an_arm():
    fork, knife = an_object("DinnerFork", ref="fork"), an_object("TableKnife", ref="knife")
    sink = an_object("Sink", ref="sink")
    both = Par((PickUp(fork, "left", id="l"), PickUp(knife, "right", id="r")), id="p")
    one = Par((PickUp(fork, "left", id="l"), PickUp(knife, "left", id="r")), id="p")
    runs = [project(Plan(Seq((Navigate(to_reach(sink), id="n"), body), id="s")), "kitchen",
                    robot_start=(2.7, 5.0, 1.5708)) for body in (both, one)]
    two_arms = [t for t in runs[0].trace.tasks if t.kind == "pick-up"]
    assert runs[0].succeeded and two_arms[0].start == two_arms[1].start          # at the same time
    assert runs[1].failure.startswith("GripperOccupied")          # the left gripper holds the fork already


def test_try_in_order_takes_the_first_alternative_that_works():
    cup_in_cupboard = an_object("DrinkingMug", ("in", an_object("Cupboard")), ref="c1")
    cup_on_sink = an_object("DrinkingMug", ("on", an_object("Sink")), ref="c2")
    plan = Plan(TryInOrder((Detect(cup_in_cupboard, id="a"), Detect(cup_on_sink, id="b")), id="t"))
    run = project(plan, "kitchen", robot_start=(2.9, 4.4, 1.5708))
    assert run.succeeded
    assert [(t.node_id, t.outcome) for t in run.trace.tasks if t.kind == "perceive"] == [("a", "failed"),
                                                                                          ("b", "succeeded")]


def test_with_failure_handling_retries_with_the_next_designator_solution():
    cup = an_object("DrinkingMug", ref="cup")
    plan = Plan(WithFailureHandling(Detect(cup, id="d"), retries=2, advance=("cup",), id="w"))
    run = project(plan, "kitchen", robot_start=(2.9, 4.3, -1.5708))     # facing away from everything
    attempts = run.trace.task("d")
    assert len(attempts) == 3 and all(a.failure == "ObjectNotFound" for a in attempts)
    seen = [a.message.split(":")[0] for a in attempts]
    assert len(set(seen)) == 3                                     # three different mugs were tried
    assert run.failure.startswith("ObjectNotFound")


def test_for_each_over_all_matching_objects():
    from app.planlib.designators import ObjectDesig, Var
    from app.planlib.plan import ForEach

    mugs_on_sink = ObjectDesig((("type", "DrinkingMug"), ("on", an_object("Sink"))), quantifier="all")
    loop = ForEach(("?m",), mugs_on_sink, Detect(Var("?m"), id="d"), id="f")
    run = project(Plan(loop), "kitchen", robot_start=(2.9, 4.4, 1.5708))
    assert run.succeeded, run.failure
    assert [m["?c"] for m in run.trace.occurs("ObjectPerceived(?c)", domain="B")] == ["cup-4"]
