"""The default table-setting plan (paper 001 §6.2): general and robust, hence slow on purpose.

For every person it brings each item of a place setting (``data/table_setting.yaml``: plate,
cup, knife, fork, spoon) from its storage to the person's seat, *one object per trip*, opening
the storage (cupboard / drawer) before taking the item and closing it again right after: it
works in any kitchen, and the planner's transformation rules (carry two at once, leave the
door open, stand in one place) have something to gain.  It is the baseline of the
optimization experiment.  The scene (where the cupboard is, poses) is the projection's.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

from app.planlib.designators import LocationDesig, ObjectDesig, Value, Var, an_action, to_reach
from app.planlib.errors import LibraryError
from app.planlib.library import PlanSchema
from app.planlib.methods import RETRIES, goal_node
from app.planlib.occasions import Achieve, IsOpen, Loc, Not, ObjectInHand, Perform
from app.planlib.plan import (FREE_ARM, ForEach, Goal, IdGen, LikelyLet, LikelyLetSpec, Navigate, Node,
                              PutDown, Seq, WithFailureHandling)
from app.planlib.tree import Param, Plan, unroll_for_each
from app.planlib.vocab import load_data

TASK = "SettingATable"
SEAT_TYPE = "Chair-PieceOfFurniture"


def seat_designator(name: str) -> ObjectDesig:
    """The seat a person sits at (``Seat1`` in probcog's meals model) as the chair standing there."""
    return ObjectDesig((("type", SEAT_TYPE), ("name", name)), quantifier="the", ref=name.lower())


def default_storage() -> dict[str, ObjectDesig]:
    """``{"cupboard": (the object (type Cupboard)), "drawer": ...}`` from the data file."""
    data = load_data("table_setting.yaml")
    return {k: ObjectDesig((("type", v["type"]),), quantifier="the", ref=k) for k, v in data["storage"].items()}


def default_table() -> ObjectDesig:
    return ObjectDesig((("type", load_data("table_setting.yaml")["table"]["type"]),), quantifier="the", ref="table")


def _trip(item: Mapping, storage: ObjectDesig, table: ObjectDesig, ids: IdGen) -> Goal:
    """One trip: open the storage, take the item, close the storage, bring the item to its place."""
    person, seat = Var("?person"), Var("?seat")
    name = item["name"]
    obj = ObjectDesig((("type", item["type"]), ("in", storage), ("for", person)), ref=f"{name}-?person")
    anchors: dict[str, Value] = {"table": table, "seat": seat}
    for other in load_data("table_setting.yaml")["items"]:
        anchors[other["name"]] = ObjectDesig((("type", other["type"]), ("for", person)),
                                             ref=f"{other['name']}-?person")
    loc = LocationDesig(tuple((rel, anchors[anchor]) for rel, anchor in item["location"]) + (("frame", seat),),
                        ref=f"place-{name}-?person")
    reach = to_reach(loc, ref=f"reach-place-{name}-?person")
    body = Seq((
        goal_node(Achieve(IsOpen(storage)), ids, tags=("door",)),
        goal_node(Achieve(ObjectInHand(obj)), ids),
        goal_node(Achieve(Not(IsOpen(storage))), ids, tags=("door",)),
        WithFailureHandling(Seq((Navigate(reach, id=ids()), PutDown(obj, loc, FREE_ARM, id=ids())), id=ids()),
                            retries=RETRIES, advance=(reach.ref or "",), id=ids()),
    ), id=ids())
    return Goal(Achieve(Loc(obj, loc)), body, id=ids(), label=f"set({name}-?person)",
                tags=("trip", f"item:{name}", "person:?person"))


def _person_body(storage: Mapping[str, ObjectDesig], table: ObjectDesig, ids: IdGen) -> Node:
    items = load_data("table_setting.yaml")["items"]
    missing = sorted({i["storage"] for i in items} - set(storage))
    if missing:
        raise LibraryError(f"table setting: no storage designator for {', '.join(missing)}")
    return Seq(tuple(_trip(i, storage[i["storage"]], table, ids) for i in items), id=ids(),
               label="place-setting(?person)", tags=("person:?person",))


def _check_seats(seats: Sequence[tuple[str, ObjectDesig | str]]) -> tuple[tuple[str, ObjectDesig], ...]:
    out = []
    for pair in seats:
        if not (isinstance(pair, (tuple, list)) and len(pair) == 2 and isinstance(pair[0], str) and pair[0]):
            raise LibraryError(f"a seat assignment is (person, seat), got {pair!r}")
        person, seat = pair
        seat_d = seat_designator(seat) if isinstance(seat, str) else seat
        if not isinstance(seat_d, ObjectDesig):
            raise LibraryError(f"the seat of {person} must be a seat name or an object designator, got {seat!r}")
        out.append((person, seat_d))
    if not out:
        raise LibraryError("the table is to be set for at least one person")
    for what, values in (("person", [p for p, _ in out]), ("seat", [s for _, s in out])):
        if len(set(values)) != len(values):
            raise LibraryError(f"each {what} may appear only once in the seat assignment: {seats!r}")
    return tuple(out)


def default_table_setting_plan(seats: Sequence[tuple[str, ObjectDesig | str]],
                               storage: Mapping[str, ObjectDesig] | None = None,
                               table: ObjectDesig | None = None, *, unrolled: bool = True) -> Plan:
    """The default plan for ``seats`` = ((person, seat name or designator), ...), N >= 1.

    ``unrolled`` (default) writes out every trip (what transformation rules rewrite); otherwise
    the plan keeps one ``for-each`` over the persons."""
    pairs = _check_seats(seats)
    storage = dict(storage) if storage is not None else default_storage()
    table = table if table is not None else default_table()
    ids = IdGen("t")
    loop = ForEach(("?person", "?seat"), pairs, _person_body(storage, table, ids), id=ids(), label="for-each-person")
    top = Perform(an_action(TASK, ("persons", tuple(p for p, _ in pairs)), ("object", table)))
    plan = Plan(Goal(top, loop, id=ids(), label=f"methodForAction {TASK}", tags=("method-for-action", "default-plan")),
                task=TASK, meta=(("plan", "default-table-setting"),))
    return unroll_for_each(plan) if unrolled else plan


def table_setting_schema(storage: Mapping[str, ObjectDesig] | None = None,
                         table: ObjectDesig | None = None) -> PlanSchema:
    """``set-the-table(?persons, ?meal)``: who sits where is a likely-let probcog fills
    (``?seats`` = ((person, seat designator), ...)), then the default plan for those seats."""
    storage = dict(storage) if storage is not None else default_storage()
    table = table if table is not None else default_table()
    ids = IdGen("s")
    spec = LikelyLetSpec(vars=("?seats",), query=("sitsAtIn(?person, ?seat, ?meal)",),
                         evidence=("takesPartIn(?person, ?meal)", "mealT(?meal, ?meal-type)"),
                         model="meals", args=(("persons", Var("?persons")), ("meal", Var("?meal"))))
    loop = ForEach(("?person", "?seat"), Var("?seats"), _person_body(storage, table, ids), id=ids(),
                   label="for-each-person")
    body = LikelyLet(spec, loop, id=ids(), label="who-sits-where")
    top = Perform(an_action(TASK, ("persons", Var("?persons")), ("meal", Var("?meal")), ("object", table)))
    plan = Plan(Goal(top, body, id=ids(), label=f"methodForAction {TASK}", tags=("method-for-action",)),
                task=TASK, params=(Param("?persons", "strings", "who will eat"),
                                   Param("?meal", "string", "breakfast, lunch or dinner")))
    return PlanSchema("set-the-table", plan)
