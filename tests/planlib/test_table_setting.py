"""The default table-setting plan (paper §6.2) for 1-6 persons."""
from __future__ import annotations

import pytest

from app.planlib import (Close, IsOpen, LibraryError, Loc, Navigate, Not, ObjectInHand, Open, PickUp, Primitive,
                         PutDown, an_object, default_table_setting_plan, seat_designator)

PERSONS = ["Anna", "Bert", "Clara", "Dorothy", "Emil", "Frieda"]
ITEMS = {"plate": "cupboard", "cup": "cupboard", "knife": "drawer", "fork": "drawer", "spoon": "drawer"}


@pytest.mark.parametrize("n", range(1, 7))
def test_every_person_gets_a_plate_a_cup_and_cutlery(n):
    seats = [(p, f"Seat{i + 1}") for i, p in enumerate(PERSONS[:n])]
    plan = default_table_setting_plan(seats)
    places = plan.goals(Loc)
    assert len(places) == 5 * n
    got = {(g.goal.occasion.obj.get("for"), g.goal.occasion.obj.type) for g in places}
    assert got == {(p, t) for p in PERSONS[:n] for t in
                   ("DinnerPlate", "Cup", "TableKnife", "Fork-SilverwarePiece", "Spoon-SilverwarePiece")}
    assert len(plan.goals(IsOpen)) == 5 * n and len(plan.goals(Not)) == 5 * n
    assert len(plan.goals(ObjectInHand)) == 5 * n
    seat_of = dict(seats)
    for g in places:  # each item is put at its own person's seat
        person = g.goal.occasion.obj.get("for")
        assert g.goal.occasion.loc.get("frame") == seat_designator(seat_of[person])


@pytest.mark.parametrize("n", [1, 3, 6])
def test_one_object_per_trip_and_every_opened_door_is_closed_again(n):
    plan = default_table_setting_plan([(p, f"Seat{i + 1}") for i, p in enumerate(PERSONS[:n])])
    holding, open_doors, trips = None, set(), 0
    for step in plan.find_type(Primitive):
        if isinstance(step, Open):
            assert holding is None
            open_doors.add(step.obj.ref)
        elif isinstance(step, Close):
            assert step.obj.ref in open_doors
            open_doors.discard(step.obj.ref)
        elif isinstance(step, PickUp):
            assert holding is None, "two objects carried at once"
            assert open_doors == {ITEMS[step.obj.ref.split("-")[0]]}  # taken from its open storage
            holding = step.obj.ref
        elif isinstance(step, PutDown):
            assert step.obj.ref == holding and not open_doors  # the door was closed before leaving
            holding, trips = None, trips + 1
    assert trips == 5 * n and holding is None and not open_doors


def test_the_plate_is_placed_before_what_is_placed_relative_to_it():
    plan = default_table_setting_plan([("Anna", "Seat1")])
    order = [g.goal.occasion.obj.ref for g in plan.goals(Loc)]
    assert order == ["plate-Anna", "cup-Anna", "knife-Anna", "fork-Anna", "spoon-Anna"]
    fork = plan.goals(Loc)[3].goal.occasion.loc
    assert fork.describe() == "on the table and left of the dinner plate"
    assert fork.get("toTheLeftOf").ref == "plate-Anna"


def test_storage_is_a_parameter_and_the_plan_can_stay_a_loop():
    pantry = an_object("Cupboard", ("name", "pantry"), ref="pantry", quantifier="the")
    box = an_object("Drawer", ("name", "box"), ref="box", quantifier="the")
    plan = default_table_setting_plan([("Anna", "Seat1"), ("Bert", seat_designator("Seat3"))],
                                      storage={"cupboard": pantry, "drawer": box})
    assert {n.obj.ref for n in plan.find_type(Open)} == {"pantry", "box"}
    looped = default_table_setting_plan([("Anna", "Seat1"), ("Bert", "Seat2")], unrolled=False)
    assert len(looped.goals(Loc)) == 5 and len(looped.find_type(Navigate)) < len(plan.find_type(Navigate))


@pytest.mark.parametrize("seats, message", [
    ([], "at least one person"),
    ([("Anna", "Seat1"), ("Anna", "Seat2")], "each person may appear only once"),
    ([("Anna", "Seat1"), ("Bert", "Seat1")], "each seat may appear only once"),
    ([("Anna",)], "is \\(person, seat\\)"),
    ([("Anna", 3)], "seat name or an object designator"),
])
def test_bad_seat_assignments_are_refused(seats, message):
    with pytest.raises(LibraryError, match=message):
        default_table_setting_plan(seats)


def test_missing_storage_is_refused():
    with pytest.raises(LibraryError, match="no storage designator for drawer"):
        default_table_setting_plan([("Anna", "Seat1")], storage={"cupboard": an_object("Cupboard")})


def test_failure_handlers_name_designators_that_exist_in_their_body():
    from app.planlib import WithFailureHandling
    from app.planlib.designators import Designator, iter_values
    plan = default_table_setting_plan([("Anna", "Seat1"), ("Bert", "Seat2")])
    handlers = plan.find_type(WithFailureHandling)
    assert handlers
    for h in handlers:
        refs = set()
        for node in plan.nodes():
            if isinstance(node, Primitive) and h in plan.ancestors(node.id):
                refs |= {d.ref for d in iter_values(node.action_designator()) if isinstance(d, Designator)}
        assert set(h.advance) <= refs, (h.id, h.advance)
