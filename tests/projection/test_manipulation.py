"""Manipulation: put-down poses from designators, physics settling, stacks, hands and payload."""
from __future__ import annotations

from app.planlib.designators import a_location, an_object, to_reach
from app.planlib.plan import Navigate, Open, PickUp, PutDown, Seq
from app.planlib.tree import Plan
from app.projection.runner import project


def _ids():
    count = iter(range(1, 1000))
    return lambda: f"m{next(count)}"


def test_plate_put_onto_the_napkin_shows_supporting_napkin_plate(howto_runs):
    run = howto_runs["kitchen"]
    tr = run.trace
    assert run.succeeded
    napkin = next(o for o in run.final_poses if o.startswith("napkin") and tr.occurs(f"PutDown({o})"))
    plate = next(o for o in run.final_poses if o.startswith("plate") and tr.occurs(f"PutDown({o})"))
    put = tr.occurs(f"PutDown({plate})")[0].item
    support = tr.holds(f"Supporting({napkin}, {plate})", at=run.duration)
    assert support and support[0].item.start == put.time
    # the napkin (1 cm) and the place mat (4 mm) carry it together: it rests tilted on the napkin's edge
    assert tr.holds(f"Supporting(placemat-3, {plate})", at=run.duration)
    assert run.final_poses[plate][2] > run.final_poses[napkin][2]
    # the napkin had been put "just left of the centre of the place mat": right under the plate's rim
    assert run.final_poses[napkin][0] < run.final_poses[plate][0]


def test_cup_put_beyond_the_table_edge_falls_to_the_floor():
    ids = _ids()
    cup = an_object("DrinkingMug", ref="cup")
    edge = (2.85, 3.03, 0.75)                   # 3 cm beyond the kitchen table's north edge (y = 3.0)
    plan = Plan(Seq((Navigate(to_reach(cup), id=ids()), PickUp(cup, id=ids()),
                     Navigate(a_location(pose=(3.0, 3.6, -1.5708)), id=ids()),
                     PutDown(cup, a_location(pose=edge), id=ids())), id=ids()))
    run = project(plan, "kitchen")
    assert run.succeeded
    cup_id = run.trace.occurs("PutDown(?c)")[0]["?c"]
    assert run.final_poses[cup_id][2] < 0.2              # on the floor
    assert run.trace.holds(f"Supporting(floor, {cup_id})", at=run.duration)
    assert any(e.name == "Collision" and e.args == (cup_id, "floor") for e in run.trace.unexpected_events())


def test_stacking_plates_and_the_payload_limit():
    ids = _ids()
    plates = [an_object("DinnerPlate", ("in", an_object("Cupboard")), ref=f"p{i}") for i in range(4)]
    cupboard = an_object("Cupboard", ref="cupboard")
    steps = [Navigate(to_reach(cupboard), id=ids()), Open(cupboard, id=ids())]
    for p in plates:
        steps += [Navigate(to_reach(p), id=ids()), PickUp(p, "left", id=ids())]
    run = project(Plan(Seq(tuple(steps), id=ids())), "kitchen")
    tr = run.trace
    picked = [m["?p"] for m in tr.occurs("PickUp(?p)")]
    assert len(picked) == 3                                      # 3 x 0.55 kg fit 1.8 kg, a 4th does not
    assert tr.holds(f"Supporting({picked[0]}, {picked[1]})", at=run.duration)
    assert run.failure.startswith("PayloadExceeded")


def test_tray_needs_both_hands():
    ids = _ids()
    mug, tray = an_object("DrinkingMug", ref="mug"), an_object("Tray", ref="tray")
    plan = Plan(Seq((Navigate(to_reach(mug), id=ids()), PickUp(mug, id=ids()),
                     Navigate(to_reach(tray), id=ids()), PickUp(tray, id=ids())), id=ids()))
    run = project(plan, "kitchen")
    assert run.failure.startswith("GripperOccupied") and "both hands" in run.failure
    assert [t.kind for t in run.trace.failures() if t.kind != "seq"] == ["pick-up"]
    plan2 = Plan(Seq((Navigate(to_reach(tray), id=ids()), PickUp(tray, id=ids())), id=ids()))
    run2 = project(plan2, "kitchen")
    assert run2.succeeded
    assert run2.trace.holds("ObjectInHand(tray-0, both)", at=run2.duration)
