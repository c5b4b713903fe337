"""Devices and materials: symbolic effects with durations, the drawer's contents move with it."""
from __future__ import annotations

import pytest

from app.importer.types import Quant
from app.planlib.designators import an_object, to_reach
from app.planlib.plan import Fill, Navigate, Open, PickUp, Pour, Seq, Stir, TurnOn, Wait
from app.planlib.tree import Plan
from app.projection.layout import load_layout
from app.projection.robot import load_robot
from app.projection.runner import project


def test_turn_on_fill_pour_stir_wait():
    d = load_robot().durations
    stove, mug = an_object("CookingRange", ref="stove"), an_object("DrinkingMug", ref="mug")
    pot, water = an_object("StoveTopCookingPot", ref="pot"), an_object("Water", ref="water")
    plan = Plan(Seq((
        Navigate(to_reach(mug), id="n1"), PickUp(mug, id="p1"),
        Fill(mug, water, Quant(0.2, "liter"), id="f1"),
        Navigate(to_reach(stove), id="n2"), TurnOn(stove, id="t1"),
        Pour(mug, pot, Quant(0.1, "liter"), id="o1"),
        Stir(pot, None, Quant(2, "minute"), id="s1"),
        Wait(Quant(30, "second"), id="w1")), id="seq"))
    run = project(plan, "kitchen")
    assert run.succeeded, run.failure
    tr = run.trace
    (fill,) = tr.task("f1")
    assert fill.end - fill.start == pytest.approx(d.fill_overhead + 0.2 / d.tap_flow)
    (pour,) = tr.task("o1")
    assert pour.end - pour.start == pytest.approx(d.pour_overhead + 0.1 / d.pour_flow)
    assert tr.task("s1")[0].end - tr.task("s1")[0].start == pytest.approx(120.0)
    assert tr.task("w1")[0].end - tr.task("w1")[0].start == pytest.approx(30.0)
    assert tr.holds("SwitchedOn(stove)", at=run.duration)
    assert tr.holds("Contains(pot-0, Water)", at=run.duration)
    assert tr.holds("Contains(cup-4, Water)", at=run.duration)      # 0.1 l of the 0.2 l are left


def test_switching_something_that_is_no_device_fails():
    counter = an_object("CounterTop", ref="counter")
    run = project(Plan(Seq((Navigate(to_reach(counter), id="n"), TurnOn(counter, id="t")), id="s")), "kitchen")
    assert run.failure.startswith("DeviceFailure") and "counter" in run.failure


def test_opening_the_drawer_brings_the_cutlery_out():
    drawer = an_object("Drawer", ref="drawer")
    run = project(Plan(Seq((Navigate(to_reach(drawer), id="n"), Open(drawer, id="o")), id="s")), "kitchen")
    assert run.succeeded, run.failure
    layout = load_layout("kitchen")
    travel = layout.spec.furniture_by_id("drawer-unit").drawer_travel
    for item in ("fork-0", "fork-3", "knife-1", "spoon-2"):
        assert run.trace.occurs(f"LocChange({item})")
        x0, y0, z0, _ = layout.objects[item].pose
        assert run.final_poses[item][:3] == pytest.approx((x0, y0 - travel, z0), abs=1e-3)   # 0.4 m south
    assert run.trace.holds("IsOpen(drawer-unit)", at=run.duration)
    assert run.open_state["drawer-unit"] is True
