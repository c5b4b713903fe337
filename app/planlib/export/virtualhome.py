"""The plan as a VirtualHome program, to compare with VirtualHome's crowd-sourced programs.

Each process-module action becomes one script line in VirtualHome's syntax,
``[Action] <object> (instance)`` with up to two objects: navigate -> ``[Walk]`` to the landmark
of its goal location, perceive -> ``[Find]``, pick-up -> ``[Grab]``, put-down -> ``[PutBack] <obj>
<surface>``, open/close -> ``[Open]``/``[Close]``, turn-on/off -> ``[SwitchOn]``/``[SwitchOff]``,
pour/fill -> ``[Pour] <from> <into>``, stir -> ``[Stir]``, wait -> ``[Wait]``.  Instance numbers
tell apart the entities (designator refs) of one class: the first cup is ``(1)``, the next ``(2)``.
Actions VirtualHome cannot express (flip) and lines whose object is unknown are reported in
``skipped``, not silently dropped.
"""
from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from app.planlib.designators import Designator, LocationDesig, ObjectDesig, Value, iter_values
from app.planlib.errors import ExportError
from app.planlib.plan import Fill, Navigate, Pour, Primitive, PutDown
from app.planlib.tree import Plan
from app.planlib.vocab import camel_words, load_data

#: a line of VirtualHome script
LINE = re.compile(r"^\[(?P<action>[A-Za-z]+)\](?P<args>(?: <[a-z0-9_-]+> \(\d+\)){0,2})$")


@dataclass(frozen=True)
class VirtualHomeProgram:
    lines: tuple[str, ...]
    skipped: tuple[tuple[str, str], ...] = ()   # (node id, why)

    def __str__(self) -> str:
        return "\n".join(self.lines)


def parse_line(line: str) -> tuple[str, tuple[tuple[str, int], ...]]:
    """``"[PutBack] <cup> (1) <table> (1)"`` -> ``("PutBack", (("cup", 1), ("table", 1)))``."""
    m = LINE.match(line)
    if m is None:
        raise ExportError(f"not a VirtualHome script line: {line!r}")
    args = tuple((o, int(n)) for o, n in re.findall(r"<([a-z0-9_-]+)> \((\d+)\)", m.group("args")))
    return m.group("action"), args


class _Names:
    def __init__(self, superclasses: Callable[[str], Iterable[str]] | None) -> None:
        self.table = load_data("virtualhome.yaml")["classes"]
        self.superclasses = superclasses
        self.instances: dict[str, dict[str, int]] = {}

    def cls(self, d: ObjectDesig) -> str | None:
        t = d.type
        if isinstance(t, str):
            if t in self.table:
                return self.table[t]
            for sup in (self.superclasses(t) if self.superclasses else ()):
                if sup in self.table:
                    return self.table[sup]
        lemma = d.get("lemma")
        if isinstance(lemma, str):
            return lemma.lower()
        return camel_words(t).replace(" ", "_") if isinstance(t, str) else None

    def arg(self, d: Value) -> str | None:
        if not isinstance(d, ObjectDesig):
            return None
        name = self.cls(d)
        if name is None:
            return None
        numbers = self.instances.setdefault(name, {})
        key = d.ref or str(d)
        number = numbers.setdefault(key, len(numbers) + 1)
        return f"<{name}> ({number})"


def _landmark(value: Value, surface: Value = None) -> Value:
    """The object a location is about: the ``to reach``/``to see`` object; else the surface it is
    on (an ``on-`` relation); else ``surface`` (the task's object, the table being set); else its
    first landmark.  VirtualHome's ``PutBack`` puts an object *on* another one."""
    if isinstance(value, ObjectDesig):
        return value
    if not isinstance(value, LocationDesig):
        return None
    if value.has("object"):
        return _landmark(value.get("object"), surface)
    for key, v in value.props:
        if key.startswith("on-") and isinstance(v, Designator):
            return _landmark(v)
    if isinstance(surface, ObjectDesig):
        return surface
    return next((d for d in iter_values(value) if isinstance(d, ObjectDesig)), None)


def _task_object(plan: Plan) -> Value:
    root = plan.root
    action = getattr(getattr(root, "goal", None), "action", None)
    return action.get("object") if isinstance(action, Designator) else None


def to_virtualhome(plan: Plan, superclasses: Callable[[str], Iterable[str]] | None = None) -> VirtualHomeProgram:
    """The VirtualHome program of a plan (its primitives in execution order)."""
    names = _Names(superclasses)
    actions = load_data("virtualhome.yaml")["actions"]
    surface = _task_object(plan)
    lines: list[str] = []
    skipped: list[tuple[str, str]] = []
    walked_to: str | None = None
    for node in plan.find_type(Primitive):
        assert isinstance(node, Primitive)
        vh = actions.get(node.verb)
        if vh is None:
            skipped.append((node.id, f"VirtualHome has no action for {node.verb}"))
            continue
        if isinstance(node, Navigate):
            objs = [_landmark(node.to, surface)]
        elif isinstance(node, PutDown):
            objs = [node.obj, _landmark(node.at, surface)]
        elif isinstance(node, Pour):
            objs = [node.source, node.target]
        elif isinstance(node, Fill):
            objs = [node.content, node.container]
        elif node.verb == "wait":
            objs = []
        else:
            objs = [dict(node.params()).get("obj", dict(node.params()).get("container"))]
        args = [names.arg(o) for o in objs]
        if any(a is None for a in args):
            skipped.append((node.id, f"{node.verb}: an object is not known ({', '.join(map(str, objs))})"))
            continue
        if vh == "Walk":  # the robot is already there
            if args[0] == walked_to:
                continue
            walked_to = args[0]
        lines.append(" ".join([f"[{vh}]", *args]))  # type: ignore[list-item]
    return VirtualHomeProgram(tuple(lines), tuple(skipped))
