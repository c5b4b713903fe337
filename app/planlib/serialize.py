"""Canonical JSON of plans (and of any plan-language value): the form plans are stored in.

Every value is encoded generically from its dataclass fields, objects as ``{"$": TypeName, ...}``
with *all* fields (defaults included), tuples as lists, keys sorted, no whitespace.  Decoding
accepts only the registered plan-language types, so a stored document cannot make the reader
build anything else.  ``from_json(to_json(p)) == p`` and ``to_json(from_json(s)) == s`` for a
canonical ``s``.  The document carries the plan schema version; other versions are refused.
"""
from __future__ import annotations

import json
from dataclasses import fields, is_dataclass
from typing import Any

from app.importer.types import Quant
from app.planlib.designators import DESIGNATOR_TYPES, Missing, Var
from app.planlib.errors import PlanJSONError, PlanLibError
from app.planlib.occasions import GOAL_TYPES, OCCASION_TYPES
from app.planlib.plan import NODE_TYPES, LikelyLetSpec
from app.planlib.tree import PLAN_SCHEMA_VERSION, Param, Plan

TYPES: dict[str, type] = {c.__name__: c for c in (
    *DESIGNATOR_TYPES.values(), Missing, Var, Quant, *OCCASION_TYPES.values(), *GOAL_TYPES.values(),
    *NODE_TYPES.values(), LikelyLetSpec, Param, Plan)}


def encode(value: Any) -> Any:
    """A JSON-ready structure for a plan-language value."""
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        if value != value or value in (float("inf"), float("-inf")):
            raise PlanJSONError(f"cannot store the non-finite number {value}")
        return value
    if isinstance(value, tuple):
        return [encode(v) for v in value]
    if is_dataclass(value) and type(value).__name__ in TYPES:
        out: dict[str, Any] = {"$": type(value).__name__}
        for f in fields(value):
            if f.init:
                out[f.name] = encode(getattr(value, f.name))
        return out
    raise PlanJSONError(f"cannot encode a {type(value).__name__} in a plan: {value!r}")


def decode(data: Any, where: str = "$") -> Any:
    """The value :func:`encode` produced ``data`` from."""
    if data is None or isinstance(data, (bool, int, float, str)):
        return data
    if isinstance(data, list):
        return tuple(decode(v, f"{where}[{i}]") for i, v in enumerate(data))
    if not isinstance(data, dict):
        raise PlanJSONError(f"{where}: unexpected JSON value {data!r}")
    name = data.get("$")
    cls = TYPES.get(name) if isinstance(name, str) else None
    if cls is None:
        raise PlanJSONError(f"{where}: unknown plan-language type {name!r}")
    known = {f.name for f in fields(cls) if f.init}
    extra = set(data) - known - {"$"}
    if extra:
        raise PlanJSONError(f"{where}: {name} has no field(s) {', '.join(sorted(extra))}")
    kwargs = {k: decode(v, f"{where}.{k}") for k, v in data.items() if k != "$"}
    try:
        return cls(**kwargs)
    except PlanLibError as exc:
        raise PlanJSONError(f"{where}: invalid {name}: {exc}") from exc
    except TypeError as exc:
        raise PlanJSONError(f"{where}: {name}: {exc}") from exc


def dumps(value: Any) -> str:
    return json.dumps(encode(value), sort_keys=True, separators=(",", ":"), ensure_ascii=False,
                      allow_nan=False)


def loads(text: str) -> Any:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PlanJSONError(f"not JSON: {exc}") from exc
    return decode(data)


def to_json(plan: Plan) -> str:
    """The canonical JSON text of a plan."""
    if not isinstance(plan, Plan):
        raise PlanJSONError(f"to_json wants a Plan, got {type(plan).__name__}")
    return dumps(plan)


def plan_to_dict(plan: Plan) -> dict:
    return encode(plan)


def plan_from_dict(data: Any) -> Plan:
    if not isinstance(data, dict) or data.get("$") != "Plan":
        raise PlanJSONError("the document is not a cogito plan (no {\"$\": \"Plan\"} at the top)")
    version = data.get("schema_version")
    if version != PLAN_SCHEMA_VERSION:
        raise PlanJSONError(f"plan schema version {version!r} is not supported (this code reads "
                            f"version {PLAN_SCHEMA_VERSION})")
    return decode(data)


def from_json(text: str) -> Plan:
    """The plan a canonical JSON text describes; :class:`PlanJSONError` says what is wrong."""
    try:
        data = json.loads(text)
    except (json.JSONDecodeError, TypeError) as exc:
        raise PlanJSONError(f"not JSON: {exc}") from exc
    return plan_from_dict(data)
