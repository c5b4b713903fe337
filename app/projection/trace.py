"""The execution trace in the paper's vocabulary (001 §4.3.2, Table 1) and its query API.

Events (``LocChange``, ``Collision``, ``CollisionEnd``, ``PickUp``, ``PutDown``, ``ObjectPerceived``)
happen at an instant; occasions (``Contact``, ``Supporting``, ``Attached``, ``Loc``, ``ObjectVisible``,
``ObjectInHand``, ``Moving``) hold over intervals.  Both live in the world (``W``) or the robot's
belief (``B``).  Every event carries the plan node of the process module that was active and
whether that module expected it, so ``UnexpectedEvent(ev, t) <=> Occurs(ev, t) and not
Member(ev, ExpectedEvents(t))`` is :meth:`Trace.unexpected_events`.

Patterns are written as in the paper: ``"Collision(robot, ?x)"``; ``?x`` binds, ``_`` matches anything.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

INF = math.inf
EVENT_NAMES = ("LocChange", "Collision", "CollisionEnd", "PickUp", "PutDown", "ObjectPerceived")
OCCASION_NAMES = ("Contact", "Supporting", "Attached", "Loc", "ObjectVisible", "ObjectInHand", "Moving",
                  "IsOpen", "SwitchedOn", "Contains")


@dataclass(frozen=True)
class Event:
    name: str
    args: tuple[str, ...]
    time: float
    domain: str = "W"
    task: str | None = None          # plan node id of the active process module
    expected: bool = True

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.args)})@{self.time:.2f}{self.domain}"


@dataclass(frozen=True)
class Interval:
    """An occasion holding over [start, end) (``end`` is the projection's end when still open)."""

    name: str
    args: tuple[str, ...]
    start: float
    end: float
    domain: str = "W"

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.args)})[{self.start:.2f}, {self.end:.2f}]{self.domain}"


@dataclass(frozen=True)
class TaskRecord:
    """One run of a plan node: when, how it ended, and why it failed."""

    node_id: str
    path: str
    kind: str                        # "navigate", "pick-up", "seq", "goal", ...
    label: str
    start: float
    end: float
    outcome: str                     # "succeeded" | "failed"
    failure: str | None = None       # failure class name
    message: str = ""
    parent: str | None = None        # node id of the enclosing task run
    order: int = 0                   # when the run started, in execution order (ties in time)


@dataclass(frozen=True)
class Match:
    item: Event | Interval
    bindings: tuple[tuple[str, str], ...] = ()

    def __getitem__(self, var: str) -> str:
        return dict(self.bindings)[var]


_PATTERN = re.compile(r"^\s*([A-Za-z][\w-]*)\s*(?:\((.*)\))?\s*$")


def parse_pattern(pattern: str | tuple) -> tuple[str, tuple[str, ...] | None]:
    """``"Collision(robot, ?x)"`` -> ("Collision", ("robot", "?x")); a bare name matches any args."""
    if isinstance(pattern, tuple):
        return pattern[0], tuple(pattern[1:])
    m = _PATTERN.match(pattern)
    if not m:
        raise ValueError(f"not an event/occasion pattern: {pattern!r}")
    args = None if m.group(2) is None else tuple(a.strip() for a in m.group(2).split(",") if a.strip())
    return m.group(1), args


def unify(pattern: tuple[str, tuple[str, ...] | None], name: str, args: tuple[str, ...]):
    """Bindings when (name, args) matches the pattern, else None."""
    pname, pargs = pattern
    if pname != name:
        return None
    if pargs is None:
        return ()
    if len(pargs) != len(args):
        return None
    env: dict[str, str] = {}
    for p, a in zip(pargs, args):
        if p == "_":
            continue
        if p.startswith("?"):
            if env.setdefault(p, a) != a:
                return None
        elif p != a:
            return None
    return tuple(env.items())


@dataclass
class Trace:
    """Everything a projection logged; immutable in use (the recorder fills it once)."""

    events: list[Event] = field(default_factory=list)
    intervals: list[Interval] = field(default_factory=list)
    tasks: list[TaskRecord] = field(default_factory=list)
    robot_path: list[tuple[float, float, float, float]] = field(default_factory=list)   # t, x, y, yaw
    object_paths: dict[str, list[tuple[float, float, float, float]]] = field(default_factory=dict)  # t, x, y, z
    duration: float = 0.0

    # --- the paper's predicates ---------------------------------------------------------
    def occurs(self, pattern: str | tuple, during: tuple[float, float] | None = None,
               domain: str = "W") -> list[Match]:
        """``Occurs_D(ev, t)`` for t in ``during`` (closed interval; all times when None)."""
        pat = parse_pattern(pattern)
        out = []
        for ev in self.events:
            if ev.domain != domain or (during and not during[0] <= ev.time <= during[1]):
                continue
            b = unify(pat, ev.name, ev.args)
            if b is not None:
                out.append(Match(ev, b))
        return out

    def holds(self, pattern: str | tuple, *, at: float | None = None, during: tuple[float, float] | None = None,
              throughout: tuple[float, float] | None = None, domain: str = "W") -> list[Match]:
        """``Holds_D(occ, t)`` with t an instant (``at``), ``During(t1, t2)`` (some sub-interval) or
        ``Throughout(t1, t2)`` (the whole interval); no time spec: ever."""
        if sum(x is not None for x in (at, during, throughout)) > 1:
            raise ValueError("give at most one of at=, during=, throughout=")
        pat = parse_pattern(pattern)
        out = []
        for iv in self.intervals:
            if iv.domain != domain:
                continue
            if at is not None and not (iv.start <= at < iv.end or (at == iv.end == self.duration)):
                continue
            if during is not None and not (iv.start <= during[1] and iv.end >= during[0]):
                continue
            if throughout is not None and not (iv.start <= throughout[0] and iv.end >= throughout[1]):
                continue
            b = unify(pat, iv.name, iv.args)
            if b is not None:
                out.append(Match(iv, b))
        return out

    # the paper's subscripted predicates
    def holds_w(self, pattern, **when) -> list[Match]:
        return self.holds(pattern, domain="W", **when)

    def holds_b(self, pattern, **when) -> list[Match]:
        return self.holds(pattern, domain="B", **when)

    def occurs_w(self, pattern, during=None) -> list[Match]:
        return self.occurs(pattern, during, "W")

    def occurs_b(self, pattern, during=None) -> list[Match]:
        return self.occurs(pattern, during, "B")

    def unexpected_events(self, domain: str = "W") -> list[Event]:
        """Events that occurred although no active process module expected them."""
        return [ev for ev in self.events if ev.domain == domain and not ev.expected]

    def task(self, node_id: str) -> list[TaskRecord]:
        """Every run of the plan node ``node_id`` (retries give several)."""
        return [t for t in self.tasks if t.node_id == node_id]

    def task_of(self, event: Event) -> TaskRecord | None:
        """The process-module task that was active when ``event`` occurred (CausesB->W)."""
        runs = [t for t in self.tasks if t.node_id == event.task and t.start <= event.time <= t.end]
        return runs[-1] if runs else None

    def ancestors(self, record: TaskRecord) -> list[TaskRecord]:
        """The enclosing task runs of ``record``, innermost first (its intention chain)."""
        by_key = {}
        for t in self.tasks:
            by_key.setdefault(t.node_id, []).append(t)
        out, cur = [], record
        while cur.parent is not None:
            cands = [t for t in by_key.get(cur.parent, []) if t.start <= cur.start and t.end >= cur.end]
            if not cands:
                break
            cur = cands[-1]
            out.append(cur)
        return out

    def failures(self) -> list[TaskRecord]:
        return [t for t in self.tasks if t.outcome == "failed"]

    def signature(self) -> tuple:
        """A hashable summary for determinism checks (rounded to 1e-6)."""
        r = lambda v: round(v, 6)  # noqa: E731
        return (tuple((e.name, e.args, r(e.time), e.domain, e.task, e.expected) for e in self.events),
                tuple((i.name, i.args, r(i.start), r(i.end), i.domain) for i in self.intervals),
                tuple((t.node_id, r(t.start), r(t.end), t.outcome, t.failure) for t in self.tasks),
                tuple(tuple(r(v) for v in p) for p in self.robot_path))

    def to_dict(self) -> dict:
        return {"duration": self.duration,
                "events": [e.__dict__ | {"args": list(e.args)} for e in self.events],
                "intervals": [i.__dict__ | {"args": list(i.args), "end": None if i.end == INF else i.end}
                              for i in self.intervals],
                "tasks": [t.__dict__ for t in self.tasks],
                "robot_path": [list(p) for p in self.robot_path]}


class Recorder:
    """Fills a :class:`Trace` while the interpreter runs; closes open occasions at the end."""

    def __init__(self) -> None:
        self.trace = Trace()
        self._open: dict[tuple[str, tuple[str, ...], str], float] = {}
        self.active_task: str | None = None
        self.expected: list[tuple[str, tuple[str, ...] | None]] = []

    def expect(self, task: str | None, patterns: list[str]) -> None:
        """A process module starts: the events it will generate (cleared by the next call)."""
        self.active_task = task
        self.expected = [parse_pattern(p) for p in patterns]

    def event(self, name: str, args: tuple[str, ...], t: float, domain: str = "W") -> Event:
        expected = any(unify(p, name, args) is not None for p in self.expected)
        ev = Event(name, tuple(args), t, domain, self.active_task, expected)
        self.trace.events.append(ev)
        return ev

    def begin(self, name: str, args: tuple[str, ...], t: float, domain: str = "W") -> None:
        self._open.setdefault((name, tuple(args), domain), t)

    def end(self, name: str, args: tuple[str, ...], t: float, domain: str = "W") -> None:
        start = self._open.pop((name, tuple(args), domain), None)
        if start is not None:
            self.trace.intervals.append(Interval(name, tuple(args), start, t, domain))

    def discard(self, name: str, args: tuple[str, ...], domain: str = "W") -> None:
        """Forget an open occasion without logging it (a start state that was replaced)."""
        self._open.pop((name, tuple(args), domain), None)

    def is_open(self, name: str, args: tuple[str, ...], domain: str = "W") -> bool:
        return (name, tuple(args), domain) in self._open

    def open_matching(self, name: str, first: str | None = None, domain: str = "W") -> list[tuple[str, ...]]:
        return [k[1] for k in self._open if k[0] == name and k[2] == domain and (first is None or k[1][0] == first)]

    def finish(self, t_end: float) -> Trace:
        for (name, args, domain), start in sorted(self._open.items(), key=lambda kv: (kv[1], kv[0])):
            self.trace.intervals.append(Interval(name, args, start, t_end, domain))
        self._open.clear()
        tr = self.trace
        tr.duration = t_end
        tr.events.sort(key=lambda e: e.time)
        tr.intervals.sort(key=lambda i: (i.start, i.name, i.args))
        tr.tasks.sort(key=lambda r: (r.start, r.order))
        return tr
