"""Fixtures of the projection tests: plans (the default table-setting plan from planlib, the plan
generated from the Set-a-Table formal instructions, small hand-built plans) and projections of
them, computed once per session because several tests ask different questions of one trace."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from app.planlib.designators import a_location, an_object
from app.planlib.generate import plan_from_howto
from app.planlib.methods import goal_node
from app.planlib.occasions import Achieve, Loc
from app.planlib.plan import IdGen
from app.planlib.table_setting import default_table_setting_plan, seat_designator
from app.planlib.tree import Plan
from app.projection.runner import project

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
SEATS = [("Anna", "Seat0"), ("Bert", "Seat1"), ("Carl", "Seat2"), ("Dora", "Seat3")]


def _set_a_table_howto():
    spec = importlib.util.spec_from_file_location("planlib_set_a_table", FIXTURES / "planlib" / "set_a_table.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.set_a_table_howto()


@pytest.fixture(scope="session")
def howto_plan() -> Plan:
    return plan_from_howto(_set_a_table_howto())


@pytest.fixture(scope="session")
def default_plan_4() -> Plan:
    return default_table_setting_plan(SEATS)


@pytest.fixture(scope="session")
def placemat_plan() -> Plan:
    """Paper 001 §4.4: "place the placemat in front of the chair" (Seat0's chair)."""
    loc = a_location(("inFrontOf-Generally", seat_designator("Seat0")), ref="place-mat-spot")
    goal = goal_node(Achieve(Loc(an_object("PlaceMat", ref="mat"), loc)), IdGen("p"))
    return Plan(goal, task="PlacingAPlaceMat")


@pytest.fixture(scope="session")
def placemat_run(placemat_plan):
    return project(placemat_plan, "kitchen")


@pytest.fixture(scope="session")
def howto_runs(howto_plan):
    return {scene: project(howto_plan, scene) for scene in ("kitchen", "living-room")}


@pytest.fixture(scope="session")
def default_runs(default_plan_4):
    return {scene: project(default_plan_4, scene) for scene in ("kitchen", "living-room")}
