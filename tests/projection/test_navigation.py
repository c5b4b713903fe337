"""Navigation plans on the belief map (chairs are not in it) and collides in the world."""
from __future__ import annotations

from app.projection.runner import project


def test_robot_collides_with_the_chair_when_the_placemat_goes_in_front_of_it(placemat_run):
    tr = placemat_run.trace
    assert placemat_run.succeeded
    hits = tr.occurs("Collision(robot, kitchen-chair-0)")
    assert hits, "the robot must bump Seat0's chair"
    first = hits[0].item
    task = tr.task_of(first)
    assert task is not None and task.kind == "navigate"
    # the navigation that bumped the chair is the one bringing the placemat to the table
    assert any(a.kind == "goal" and a.label.startswith("transport") for a in tr.ancestors(task))
    assert tr.holds("ObjectInHand(?o, _)", at=first.time)[0]["?o"].startswith("placemat-")
    # the chair was pushed (it moved); the robot still touches it while it puts the placemat down
    assert tr.occurs("LocChange(kitchen-chair-0)")
    put = tr.occurs("PutDown(?m)")[0].item
    assert tr.holds("Contact(robot, kitchen-chair-0)", throughout=(first.time, put.time))
    assert placemat_run.furniture_poses["kitchen-chair-0"][:2] != (2.4, 1.95)


def test_unexpected_events_find_the_collision(placemat_run):
    unexpected = placemat_run.trace.unexpected_events()
    assert any(e.name == "Collision" and e.args == ("robot", "kitchen-chair-0") for e in unexpected)
    # what the modules announced is not unexpected: the robot moving, the placemat picked up and put down
    for ev in placemat_run.trace.events:
        if ev.name in ("PickUp", "PutDown") or ev.args == ("robot",):
            assert ev.expected, ev


def test_robot_path_is_logged_and_stays_in_the_apartment(placemat_run):
    path = placemat_run.trace.robot_path
    assert len(path) > 10
    assert all(0.0 <= x <= 10.0 and 0.0 <= y <= 6.0 for _, x, y, _ in path)
    assert [p[0] for p in path] == sorted(p[0] for p in path)


def _move_chair_first(mat_first: bool):
    """Paper 001 §4.4's fix, remove-collision-threat-temporarily: drag the chair away, then place the
    mat (or, the flawed variant, fetch the mat first and then try to move the chair)."""
    from app.planlib.designators import a_location, an_object, to_reach
    from app.planlib.methods import goal_node
    from app.planlib.occasions import Achieve, Loc, ObjectInHand
    from app.planlib.plan import IdGen, Navigate, PickUp, PutDown, Seq
    from app.planlib.table_setting import seat_designator
    from app.planlib.tree import Plan

    ids = IdGen("c")
    chair, mat = seat_designator("Seat0"), an_object("PlaceMat", ref="mat")
    spot = a_location(("inFrontOf-Generally", seat_designator("Seat0")), ref="spot")
    away = Seq((Navigate(to_reach(chair), id=ids()), PickUp(chair, id=ids()),
                Navigate(a_location(pose=(2.4, 1.2, -1.5708)), id=ids()),
                PutDown(chair, a_location(pose=(2.4, 0.6)), id=ids())), id=ids())
    steps = (goal_node(Achieve(ObjectInHand(mat)), ids), away) if mat_first else \
        (away, goal_node(Achieve(Loc(mat, spot)), ids))
    return project(Plan(Seq(steps, id=ids())), "kitchen")


def test_moving_the_chair_away_first_removes_the_collision():
    run = _move_chair_first(mat_first=False)
    assert run.succeeded, run.failure
    assert not run.trace.occurs("Collision(robot, ?x)")
    assert run.trace.unexpected_events() == []
    assert run.furniture_poses["kitchen-chair-0"][:2] == (2.4, 0.6)
    assert run.trace.occurs("PutDown(?m)")[-1]["?m"].startswith("placemat-")


def test_dragging_the_chair_while_holding_the_mat_needs_a_free_gripper():
    run = _move_chair_first(mat_first=True)
    assert run.failure.startswith("GripperOccupied") and "kitchen-chair-0" in run.failure
