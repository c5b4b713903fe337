"""Placements of the relations the importer produces: a bare ``side`` of a thing is its free
half, and a direction from a landmark is the nearest free spot of that half-plane."""
from __future__ import annotations

import math

import pytest

from app.planlib.designators import a_location, an_object, region_of
from app.planlib.methods import goal_node
from app.planlib.occasions import Achieve, Loc
from app.planlib.plan import IdGen, Seq
from app.planlib.table_setting import seat_designator
from app.planlib.tree import Plan
from app.projection.layout import load_layout
from app.projection.runner import project

MAT, NAPKIN = an_object("PlaceMat", ref="mat"), an_object("Napkin", ref="napkin")
PLATE, FORK, KNIFE = an_object("DinnerPlate", ref="plate"), an_object("Fork-SilverwarePiece", ref="fork"), \
    an_object("Knife", ref="knife")


def _plan(*placements) -> Plan:
    ids = IdGen("t")
    goals = tuple(goal_node(Achieve(Loc(obj, a_location(*rels, ref=f"{obj.ref}-spot"))), ids) for obj, rels in placements)
    return Plan(Seq(goals, id=ids()), task="ArrangingObjects")


SETTING = (
    (MAT, (("inFrontOf-Generally", seat_designator("Seat0")),)),
    (NAPKIN, (("toTheLeftOf", region_of("center", MAT)),)),
    (PLATE, (("in-UnderspecifiedContainer", region_of("center", MAT)),)),
)


def _placed(run) -> dict[str, str]:
    return {e.item.args[0].split("-")[0]: e.item.args[0] for e in run.trace.occurs("PutDown(?o)")}


def _left_of_plate(run, scene: str) -> dict[str, float]:
    spec = load_layout(scene).spec
    chair = spec.furniture_by_id(next(s.chair for s in spec.seats_of() if s.name == "Seat0"))
    fwd = (math.sin(chair.yaw), -math.cos(chair.yaw))
    left = (-fwd[1], fwd[0])
    pos = {k: run.final_poses[v] for k, v in _placed(run).items()}
    return {k: (p[0] - pos["plate"][0]) * left[0] + (p[1] - pos["plate"][1]) * left[1] for k, p in pos.items()}


@pytest.fixture(scope="module")
def fork_on_side_run():
    return project(_plan(*SETTING, (FORK, (("on-UnderspecifiedSurface", region_of("side", NAPKIN)),))), "kitchen")


def test_the_side_taken_by_something_else_comes_last():
    """A napkin right of the mat's centre has its left half under the plate: the fork goes right."""
    setting = (SETTING[0], (NAPKIN, (("toTheRightOf", region_of("center", MAT)),)), SETTING[2],
               (FORK, (("on-UnderspecifiedSurface", region_of("side", NAPKIN)),)))
    run = project(_plan(*setting), "kitchen")
    assert run.succeeded, run.failure
    side = _left_of_plate(run, "kitchen")
    assert side["fork"] < side["napkin"] < 0


def test_a_bare_side_is_the_free_half_of_the_thing(fork_on_side_run):
    run = fork_on_side_run
    assert run.succeeded, run.failure
    side = _left_of_plate(run, "kitchen")
    # the plate covers the napkin's right half, so the fork goes on its left half, on the napkin
    assert side["fork"] > side["napkin"] > 0
    placed = _placed(run)
    assert run.trace.holds(f"Supporting({placed['napkin']}, {placed['fork']})", at=run.duration)


@pytest.mark.parametrize("scene", ["kitchen", "living-room"])
def test_a_direction_steps_past_what_already_stands_there(scene):
    """"Right of the fork" when the plate stands right of the fork: right of the plate, not on it."""
    run = project(_plan(*SETTING, (FORK, (("on-UnderspecifiedSurface", region_of("side", NAPKIN)),)),
                        (KNIFE, (("toTheRightOf", FORK),))), scene)
    assert run.succeeded, run.failure
    placed = _placed(run)
    side = _left_of_plate(run, scene)
    assert side["knife"] < -0.1                                   # beyond the plate's right rim
    assert not run.trace.holds(f"Supporting({placed['plate']}, {placed['knife']})", at=run.duration)
