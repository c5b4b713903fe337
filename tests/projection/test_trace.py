"""The trace's query API (paper 001 §4.3.2): Occurs, Holds at / During / Throughout, patterns."""
from __future__ import annotations

import pytest

from app.projection.trace import Event, Interval, TaskRecord, Trace, parse_pattern


@pytest.fixture()
def trace() -> Trace:
    return Trace(
        events=[Event("Collision", ("robot", "chair-0"), 12.0, task="nav1", expected=False),
                Event("PickUp", ("cup-0",), 5.0, task="pick1"),
                Event("ObjectPerceived", ("cup-0",), 3.0, domain="B", task="see1")],
        intervals=[Interval("Contact", ("robot", "chair-0"), 12.0, 15.0),
                   Interval("ObjectInHand", ("cup-0", "left"), 5.0, 20.0),
                   Interval("Loc", ("cup-0", "cupboard"), 0.0, 5.0, "B")],
        tasks=[TaskRecord("top", "/top", "seq", "top", 0.0, 20.0, "succeeded"),
               TaskRecord("pick1", "/top/pick", "pick-up", "pick-up", 1.5, 5.0, "succeeded", parent="top"),
               TaskRecord("nav1", "/top/nav", "navigate", "navigate", 5.0, 14.0, "succeeded", parent="top")],
        duration=20.0)


def test_occurs_with_variables_and_time_windows(trace):
    hits = trace.occurs("Collision(robot, ?x)")
    assert [m["?x"] for m in hits] == ["chair-0"]
    assert trace.occurs("Collision(robot, _)", during=(0.0, 11.9)) == []
    assert trace.occurs("Collision(?a, ?a)") == []                      # one variable, one value
    assert trace.occurs("ObjectPerceived(cup-0)") == []                 # a belief event, not a world one
    assert len(trace.occurs("ObjectPerceived(cup-0)", domain="B")) == 1


def test_holds_at_during_throughout(trace):
    assert trace.holds("Contact(robot, chair-0)", at=13.0)
    assert not trace.holds("Contact(robot, chair-0)", at=15.0)          # intervals are [start, end)
    assert trace.holds("Contact(robot, chair-0)", during=(14.0, 30.0))
    assert trace.holds("ObjectInHand(cup-0, ?arm)", throughout=(6.0, 19.0))[0]["?arm"] == "left"
    assert not trace.holds("ObjectInHand(cup-0, _)", throughout=(4.0, 19.0))
    assert trace.holds("Loc(cup-0, cupboard)", at=1.0, domain="B")
    with pytest.raises(ValueError):
        trace.holds("Loc(cup-0, _)", at=1.0, during=(0.0, 2.0))


def test_unexpected_events_and_task_of(trace):
    (ev,) = trace.unexpected_events()
    assert ev.name == "Collision"
    task = trace.task_of(ev)
    assert task.kind == "navigate"
    assert [a.node_id for a in trace.ancestors(task)] == ["top"]


def test_patterns():
    assert parse_pattern("Supporting(napkin-0, ?p)") == ("Supporting", ("napkin-0", "?p"))
    assert parse_pattern("Moving") == ("Moving", None)
    with pytest.raises(ValueError):
        parse_pattern("not a pattern!")
