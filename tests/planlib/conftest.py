"""Fixtures of the plan library tests: the Set-a-Table formal instructions, an in-memory plan
store (a real PlanStore, the tests' own), and a small belief state for designator resolution."""
from __future__ import annotations

import importlib.util
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pytest

from app.planlib.library import StoredPlan

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "planlib"


def _load_fixture_module(name: str):
    spec = importlib.util.spec_from_file_location(f"planlib_fixture_{name}", FIXTURES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    spec.loader.exec_module(module)
    return module


set_a_table = _load_fixture_module("set_a_table")


@pytest.fixture(scope="session")
def set_a_table_howto():
    return set_a_table.set_a_table_howto()


@pytest.fixture(scope="session")
def underspecified_howto():
    return set_a_table.underspecified_howto()


class MemoryPlanStore:
    """PlanStore over a list: versions numbered per plan key, latest wins."""

    def __init__(self) -> None:
        self.rows: list[StoredPlan] = []
        self._ids: dict[tuple[str, str, str], int] = {}

    def find_plan(self, task_concept: str, signature: str, scene: str) -> StoredPlan | None:
        pid = self._ids.get((task_concept, signature, scene))
        return None if pid is None else self.latest_version(pid)

    def save_version(self, task_concept: str, signature: str, scene: str, plan_json: str, status: str,
                     parent_version: int | None, projected_duration: float | None,
                     flaws: Sequence[Mapping[str, Any]], transformations: Sequence[Mapping[str, Any]]) -> tuple[int, int]:
        key = (task_concept, signature, scene)
        pid = self._ids.setdefault(key, len(self._ids) + 1)
        version = 1 + sum(1 for r in self.rows if r.plan_id == pid)
        self.rows.append(StoredPlan(pid, version, task_concept, signature, scene, plan_json, status,
                                    parent_version, projected_duration, tuple(flaws), tuple(transformations)))
        return pid, version

    def latest_version(self, plan_id: int) -> StoredPlan | None:
        rows = [r for r in self.rows if r.plan_id == plan_id]
        return max(rows, key=lambda r: r.version) if rows else None


@pytest.fixture
def store() -> MemoryPlanStore:
    return MemoryPlanStore()


class WorldBelief:
    """A belief state over a dict of objects: id -> (class, properties); subsumption from the kb."""

    def __init__(self, objects: Mapping[str, tuple[str, Mapping[str, object]]], arms: Sequence[str] = ("right", "left"),
                 is_a=None) -> None:
        self._objects = dict(objects)
        self._arms = list(arms)
        self._is_a = is_a or (lambda c, s: c == s)
        self.anchors: dict[str, object] = {}

    def objects(self) -> Iterable[str]:
        return list(self._objects)

    def object_type(self, obj: str) -> str | None:
        return self._objects[obj][0] if obj in self._objects else None

    def object_properties(self, obj: str) -> Mapping[str, object]:
        return self._objects[obj][1]

    def is_a(self, cls: str, superclass: str) -> bool:
        return self._is_a(cls, superclass)

    def free_arms(self) -> Sequence[str]:
        return list(self._arms)

    def anchored(self, ref: str) -> object | None:
        return self.anchors.get(ref)


@pytest.fixture(scope="session")
def ontology():
    from app.kb.ontology import load_ontology
    return load_ontology()
