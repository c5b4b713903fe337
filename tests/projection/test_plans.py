"""The default table-setting plan (planlib) and the plan generated from the Set-a-Table how-to
both project on both tables of Fig. 16, and the table ends up set the way the plan says."""
from __future__ import annotations

import math

import pytest

from app.projection.layout import load_layout
from app.projection.robot import load_robot

from .conftest import SEATS


def _placed(run) -> dict[str, str]:
    """item-person (from the trip's label) -> the object put down on that trip."""
    out = {}
    for t in run.trace.tasks:
        if t.kind == "goal" and t.label.startswith("set("):
            puts = run.trace.occurs("PutDown(?o)", during=(t.start, t.end))
            out[t.label[4:-1]] = puts[-1]["?o"]
    return out


def _frame(layout, chair: str):
    f = layout.spec.furniture_by_id(chair)
    fwd = (math.sin(f.yaw), -math.cos(f.yaw))
    return fwd, (-fwd[1], fwd[0])


@pytest.mark.parametrize("scene", ["kitchen", "living-room"])
def test_default_plan_sets_the_table_for_four(default_runs, scene):
    run = default_runs[scene]
    assert run.succeeded, run.failure
    layout = load_layout(scene)
    table = layout.spec.furniture_by_id(layout.spec.dining_table)
    placed = _placed(run)
    assert len(placed) == 20
    for person, seat in SEATS:
        chair = next(s.chair for s in layout.spec.seats_of() if s.name == seat)
        fwd, left = _frame(layout, chair)
        pos = {item: run.final_poses[placed[f"{item}-{person}"]] for item in ("plate", "cup", "knife", "fork", "spoon")}
        plate = pos["plate"]
        assert abs(plate[0] - table.center[0]) < table.size[0] / 2 and abs(plate[1] - table.center[1]) < table.size[1] / 2
        assert math.dist(plate[:2], layout.spec.furniture_by_id(chair).center) < 0.7       # at this person's seat
        side = {k: (p[0] - plate[0]) * left[0] + (p[1] - plate[1]) * left[1] for k, p in pos.items()}
        ahead = {k: (p[0] - plate[0]) * fwd[0] + (p[1] - plate[1]) * fwd[1] for k, p in pos.items()}
        assert side["fork"] > 0.1 > -0.1 > side["knife"] > side["spoon"]                   # fork left, knife right
        assert ahead["cup"] > 0.1 and side["cup"] < -0.1                                  # cup behind right
        assert all(abs(p[2] - (table.size[2] + 0.05)) < 0.06 for p in pos.values())       # all on the table top


def test_default_plan_takes_at_least_the_lower_bound_and_longer_in_the_living_room(default_runs):
    """DESIGN.md: unavoidable manipulation time plus, per trip, the storage-table distance there and back
    at top speed (less the arm's reach at both ends)."""
    d, reach = load_robot().durations, load_robot().reach
    for scene, run in default_runs.items():
        layout = load_layout(scene)
        bound = 0.0
        for obj in _placed(run).values():
            start, end = layout.objects[obj].pose[:2], run.final_poses[obj][:2]
            bound += d.pick_up + d.put_down + 2 * max(math.dist(start, end) - 2 * reach, 0.0) / d.forward_speed
        assert run.duration > bound
    assert default_runs["living-room"].duration > default_runs["kitchen"].duration


@pytest.mark.parametrize("scene", ["kitchen", "living-room"])
def test_howto_plan_projects_on_both_tables(howto_runs, scene):
    run = howto_runs[scene]
    assert run.succeeded, run.failure
    put = [m["?o"] for m in run.trace.occurs("PutDown(?o)")]
    assert [p.split("-")[0] for p in put] == ["placemat", "napkin", "plate", "fork", "knife", "spoon", "cup"]
    table = load_layout(scene).spec.dining_table
    for o in put:
        assert run.trace.holds(f"Loc({o}, {table})", at=run.duration), o
    # every placement trip bumped the Seat0 chair that the semantic map does not contain
    chair0 = next(s.chair for s in load_layout(scene).spec.seats_of() if s.name == "Seat0")
    assert len(run.trace.occurs(f"Collision(robot, {chair0})")) >= 3


def test_a_fifth_person_at_a_four_seat_table_is_refused_before_running():
    """Seat4 does not exist in the kitchen: a clear input error naming it and the seats there are."""
    from app.projection.errors import PlanInputError
    from app.projection.runner import project
    from app.planlib.table_setting import default_table_setting_plan

    plan = default_table_setting_plan(SEATS + [("Emil", "Seat4")])
    with pytest.raises(PlanInputError, match=r"Seat4.*kitchen.*Seat0, Seat1, Seat2, Seat3"):
        project(plan, "kitchen")


def test_a_named_chair_never_stands_in_for_another():
    """The designator "the chair named X" resolves to that chair or to nothing."""
    from app.planlib.table_setting import seat_designator
    from app.projection.belief import BeliefState
    from app.projection.locations import projection_registry

    layout = load_layout("kitchen")
    belief = BeliefState(layout)
    reg = projection_registry(load_robot())
    assert [s.value for s in reg.resolve(seat_designator("Seat4"), belief)] == []
    chair = next(s.chair for s in layout.spec.seats_of() if s.name == "Seat2")
    assert [s.value for s in reg.resolve(seat_designator("Seat2"), belief)][:1] == [chair]
