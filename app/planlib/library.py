"""Plan schemas and the plan library (paper 001 §1.2: plans are stored, looked up, reused).

A :class:`PlanSchema` is a plan with open parameters (``set-the-table(?persons, ?meal)``).  The
library finds one by *command*: task concept + parameter signature + scene (a scene-specific
plan first, then one stored for any scene), and instantiates it by binding the parameters.

Storage goes through a :class:`PlanStore`, implemented by the service's repository layer over
SQLAlchemy (this package may not import it); every save is a new *version* with its status,
parent version, projected duration, flaws found and transformations applied, so the history of
a plan (imported -> debugged -> optimized) is kept.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any, Protocol

from app.planlib.designators import Designator, Value, check_value
from app.planlib.errors import DesignatorError, LibraryError, PlanJSONError
from app.planlib.serialize import from_json, to_json
from app.planlib.tree import Param, Plan, substitute_plan

#: the scene key of plans that do not depend on a scene
ANY_SCENE = "*"
#: the statuses a stored plan version can have (the service's PlanStatus has the same values)
STATUSES = ("schema", "imported", "debugged", "optimized", "flawed")


def signature_of(names: Sequence[str]) -> str:
    """The parameter signature of a schema or command: sorted names without ``?``: ``meal,persons``."""
    return ",".join(sorted(n.lstrip("?") for n in names))


@dataclass(frozen=True)
class StoredPlan:
    """One stored version of a plan, as the store hands it back."""

    plan_id: int
    version: int
    task_concept: str
    signature: str
    scene: str
    plan_json: str
    status: str
    parent_version: int | None = None
    projected_duration: float | None = None
    flaws: tuple[Mapping[str, Any], ...] = ()
    transformations: tuple[Mapping[str, Any], ...] = ()


class PlanStore(Protocol):
    """What the plan library needs from storage (the service implements it in app/repository.py)."""

    def find_plan(self, task_concept: str, signature: str, scene: str) -> StoredPlan | None:
        """The latest version of the plan stored under exactly this key, or ``None``."""
        ...

    def save_version(self, task_concept: str, signature: str, scene: str, plan_json: str, status: str,
                     parent_version: int | None, projected_duration: float | None,
                     flaws: Sequence[Mapping[str, Any]],
                     transformations: Sequence[Mapping[str, Any]]) -> tuple[int, int]:
        """Store a new version (creating the plan on its first save); returns ``(plan_id, version)``.
        Versions of one plan are numbered 1, 2, ... in the order they are saved."""
        ...

    def latest_version(self, plan_id: int) -> StoredPlan | None:
        """The newest version of a plan, or ``None`` for an unknown id."""
        ...


@dataclass(frozen=True)
class PlanSchema:
    """A plan whose ``params`` are still open; ``name`` is the human handle (``set-the-table``)."""

    name: str
    plan: Plan

    def __post_init__(self) -> None:
        if not self.plan.task:
            raise LibraryError(f"plan schema {self.name!r} needs a task concept")

    @property
    def task(self) -> str:
        return self.plan.task

    @property
    def params(self) -> tuple[Param, ...]:
        return self.plan.params

    @property
    def signature(self) -> str:
        return signature_of([p.name for p in self.params])

    def instantiate(self, args: Mapping[str, Value]) -> Plan:
        """The plan with every parameter bound; names may be given with or without ``?``."""
        given = {("?" + k.lstrip("?")): v for k, v in args.items()}
        names = {p.name for p in self.params}
        lacking = sorted(names - set(given))
        extra = sorted(set(given) - names)
        if lacking or extra:
            parts = ([f"missing {', '.join(lacking)}"] if lacking else []) + \
                    ([f"unknown {', '.join(extra)}"] if extra else [])
            raise LibraryError(f"{self.name}({', '.join(sorted(names))}): {'; '.join(parts)}")
        env = {}
        for p in self.params:
            env[p.name] = _check_kind(p, given[p.name], self.name)
        plan = substitute_plan(self.plan, env)
        return replace(plan, params=(), meta=plan.meta + (("schema", self.name),))


def _check_kind(param: Param, value: object, schema: str) -> Value:
    try:
        value = check_value(value, f"{schema} {param.name}")
    except DesignatorError as exc:
        raise LibraryError(str(exc)) from exc
    ok = {
        "string": lambda v: isinstance(v, str) and bool(v),
        "strings": lambda v: isinstance(v, tuple) and len(v) > 0 and all(isinstance(x, str) and x for x in v),
        "seats": lambda v: isinstance(v, tuple) and len(v) > 0 and all(
            isinstance(x, tuple) and len(x) == 2 and isinstance(x[0], str) for x in v),
        "designator": lambda v: isinstance(v, Designator),
    }.get(param.kind, lambda v: True)
    if not ok(value):
        raise LibraryError(f"{schema}: parameter {param.name} must be of kind {param.kind!r}, got {value!r}")
    return value  # type: ignore[return-value]


@dataclass(frozen=True)
class Command:
    """What the user asked for: ``set-the-table(persons=(Anna, Bert), meal=breakfast)`` in a scene."""

    task: str
    args: tuple[tuple[str, Value], ...] = ()
    scene: str = ANY_SCENE

    @classmethod
    def of(cls, task: str, scene: str = ANY_SCENE, **args: Value) -> "Command":
        return cls(task, tuple((k, check_value(v, k)) for k, v in args.items()), scene)

    @property
    def signature(self) -> str:
        return signature_of([k for k, _ in self.args])


@dataclass(frozen=True)
class LibraryEntry:
    """A schema found in the library, with the stored version it came from."""

    schema: PlanSchema
    plan_id: int
    version: int
    status: str
    scene: str


class PlanLibrary:
    """The plan library over a :class:`PlanStore`."""

    def __init__(self, store: PlanStore) -> None:
        self.store = store

    def store_schema(self, schema: PlanSchema, scene: str = ANY_SCENE, status: str = "schema",
                     parent_version: int | None = None) -> tuple[int, int]:
        """Save a schema (a new version when one is stored under the same key)."""
        return self.save_version(schema.plan, scene=scene, status=status, parent_version=parent_version,
                                 name=schema.name)

    def save_version(self, plan: Plan, *, scene: str = ANY_SCENE, status: str = "imported",
                     parent_version: int | None = None, projected_duration: float | None = None,
                     flaws: Sequence[Mapping[str, Any]] = (), transformations: Sequence[Mapping[str, Any]] = (),
                     name: str | None = None, signature: str | None = None) -> tuple[int, int]:
        """Save any plan (the planner stores its debugged/optimized versions through this).

        ``signature`` defaults to the plan's open parameters; give the command's signature to
        store an instantiated plan under the command it answers."""
        if status not in STATUSES:
            raise LibraryError(f"plan status must be one of {STATUSES}, got {status!r}")
        if not plan.task:
            raise LibraryError("a plan needs a task concept to be stored")
        if name is not None and not any(k == "schema-name" for k, _ in plan.meta):
            plan = replace(plan, meta=plan.meta + (("schema-name", name),))
        sig = signature if signature is not None else signature_of([p.name for p in plan.params])
        return self.store.save_version(plan.task, sig, scene,
                                       to_json(plan), status, parent_version, projected_duration,
                                       tuple(flaws), tuple(transformations))

    def lookup(self, command: Command) -> LibraryEntry | None:
        """The schema for a command: stored for its scene, else for any scene, else ``None``."""
        scenes = [command.scene] + ([ANY_SCENE] if command.scene != ANY_SCENE else [])
        for scene in scenes:
            stored = self.store.find_plan(command.task, command.signature, scene)
            if stored is not None:
                return self._entry(stored)
        return None

    def _entry(self, stored: StoredPlan) -> LibraryEntry:
        try:
            plan = from_json(stored.plan_json)
        except PlanJSONError as exc:
            raise LibraryError(f"stored plan {stored.plan_id} v{stored.version} is unreadable: {exc}") from exc
        name = next((str(v) for k, v in plan.meta if k == "schema-name"), plan.task)
        return LibraryEntry(PlanSchema(name, plan), stored.plan_id, stored.version, stored.status, stored.scene)

    def instantiate(self, schema: PlanSchema, args: Mapping[str, Value]) -> Plan:
        return schema.instantiate(args)

    def plan_for(self, command: Command) -> Plan:
        """Look the command up and instantiate it; :class:`LibraryError` if nothing fits."""
        entry = self.lookup(command)
        if entry is None:
            raise LibraryError(f"the plan library has no plan for {command.task}({command.signature}) "
                               f"in scene {command.scene!r}")
        return entry.schema.instantiate(dict(command.args))
