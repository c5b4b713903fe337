"""Scenes as data: ``scenes/<name>.yaml`` parsed into frozen, validated specs.

A scene file says what stands where (furniture with its own sizes; objects by ontology class on a
support); :mod:`app.projection.layout` turns a spec into world geometry and checks that every
object fits.  ``extends: other`` reuses another scene file and overrides its top-level keys, so the
living-room scene is the kitchen scene with another table to set.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from app.projection.errors import SceneFormatError, UnknownSceneError

FURNITURE_KINDS = ("block", "table", "chair", "cupboard", "drawer")


@dataclass(frozen=True)
class Wall:
    id: str
    start: tuple[float, float]
    end: tuple[float, float]
    thickness: float = 0.1
    height: float = 2.2


@dataclass(frozen=True)
class FurnitureSpec:
    """A piece of furniture; ``in_map`` says whether the robot's semantic map (belief) has it."""

    id: str
    cls: str
    kind: str
    center: tuple[float, float]
    size: tuple[float, float, float]
    yaw: float = 0.0                      # radians
    movable: bool = False
    in_map: bool = True
    device: bool = False
    shelves: tuple[float, ...] = ()       # cupboard: interior bottom heights
    door_hinge: str = "west"              # cupboard: hinge side (local frame)
    drawer_bottom: float = 0.0            # drawer: interior bottom height
    drawer_height: float = 0.0
    drawer_travel: float = 0.0


@dataclass(frozen=True)
class ObjectSpec:
    id: str
    cls: str
    support: str
    at: tuple[float, float] = (0.0, 0.0)
    yaw: float = 0.0                      # radians, relative to the support


@dataclass(frozen=True)
class Seat:
    table: str
    name: str
    chair: str


@dataclass(frozen=True)
class SceneSpec:
    name: str
    bounds: tuple[float, float, float, float]
    dining_table: str
    robot_start: tuple[float, float, float]   # x, y, yaw (radians)
    walls: tuple[Wall, ...]
    furniture: tuple[FurnitureSpec, ...]
    objects: tuple[ObjectSpec, ...]
    seats: tuple[Seat, ...] = field(default=())
    rooms: tuple[tuple[str, tuple[float, float, float, float]], ...] = ()

    def room_at(self, x: float, y: float) -> str | None:
        for rid, (x0, y0, x1, y1) in self.rooms:
            if x0 <= x <= x1 and y0 <= y <= y1:
                return rid
        return None

    def furniture_by_id(self, fid: str) -> FurnitureSpec:
        for f in self.furniture:
            if f.id == fid:
                return f
        raise KeyError(fid)

    def seats_of(self, table: str | None = None) -> tuple[Seat, ...]:
        table = table or self.dining_table
        return tuple(s for s in self.seats if s.table == table)


def scene_names() -> list[str]:
    """Names of the shipped scenes (file stem with ``_`` read as ``-``)."""
    root = resources.files("app.projection").joinpath("scenes")
    return sorted(p.name[:-5].replace("_", "-") for p in root.iterdir() if p.name.endswith(".yaml"))


def _raw(name: str, seen: tuple[str, ...] = ()) -> dict[str, Any]:
    if name in seen:
        raise SceneFormatError(f"scene {name!r}: 'extends' forms a cycle ({' -> '.join(seen + (name,))})")
    known = scene_names()
    if name not in known:
        raise UnknownSceneError(name, known)
    path = resources.files("app.projection").joinpath("scenes").joinpath(name.replace("-", "_") + ".yaml")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise SceneFormatError(f"scene {name!r}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise SceneFormatError(f"scene {name!r}: the file must hold a mapping")
    if "extends" in data:
        base = dict(_raw(str(data.pop("extends")), seen + (name,)))
        base.update(data)
        data = base
    return data


class _Reader:
    """Typed field access with error messages that name the scene, the entry and the field."""

    def __init__(self, scene: str, where: str, data: Any) -> None:
        if not isinstance(data, dict):
            raise SceneFormatError(f"scene {scene!r}: {where} must be a mapping, got {data!r}")
        self.scene, self.where, self.data = scene, where, data

    def _err(self, key: str, msg: str) -> SceneFormatError:
        return SceneFormatError(f"scene {self.scene!r}: {self.where}: field {key!r} {msg}")

    def get(self, key: str, default: Any = ...) -> Any:
        if key not in self.data:
            if default is ...:
                raise self._err(key, "is missing")
            return default
        return self.data[key]

    def str(self, key: str, default: Any = ...) -> str:
        v = self.get(key, default)
        if not isinstance(v, str) or not v:
            raise self._err(key, f"must be a non-empty string, got {v!r}")
        return v

    def num(self, key: str, default: Any = ...) -> float:
        v = self.get(key, default)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self._err(key, f"must be a number, got {v!r}")
        return float(v)

    def vec(self, key: str, n: int, default: Any = ..., positive: bool = False) -> tuple[float, ...]:
        v = self.get(key, default)
        if (not isinstance(v, (list, tuple)) or len(v) != n
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)):
            raise self._err(key, f"must be a list of {n} numbers, got {v!r}")
        if positive and any(x <= 0 for x in v):
            raise self._err(key, f"must be positive, got {v!r}")
        return tuple(float(x) for x in v)

    def bool(self, key: str, default: bool) -> bool:
        v = self.get(key, default)
        if not isinstance(v, bool):
            raise self._err(key, f"must be true or false, got {v!r}")
        return v

    def list(self, key: str, default: Any = ...) -> list:
        v = self.get(key, default)
        if not isinstance(v, list):
            raise self._err(key, f"must be a list, got {v!r}")
        return v


def _furniture(scene: str, i: int, d: Any) -> FurnitureSpec:
    r = _Reader(scene, f"furniture[{i}]", d)
    fid, kind = r.str("id"), r.str("kind")
    r.where = f"furniture {fid!r}"
    if kind not in FURNITURE_KINDS:
        raise SceneFormatError(f"scene {scene!r}: furniture {fid!r}: kind {kind!r} is not one of {FURNITURE_KINDS}")
    size = r.vec("size", 3, positive=True)
    extra: dict[str, Any] = {}
    if kind == "cupboard":
        shelves = tuple(sorted(float(x) for x in r.list("shelves")))
        if not shelves or shelves[0] <= 0 or shelves[-1] >= size[2]:
            raise SceneFormatError(f"scene {scene!r}: furniture {fid!r}: shelves {shelves} must lie in (0, {size[2]})")
        door = _Reader(scene, f"furniture {fid!r} door", r.get("door"))
        hinge = door.str("hinge")
        if hinge not in ("west", "east"):
            raise SceneFormatError(f"scene {scene!r}: furniture {fid!r}: door hinge must be west or east, got {hinge!r}")
        extra = {"shelves": shelves, "door_hinge": hinge}
    elif kind == "drawer":
        dr = _Reader(scene, f"furniture {fid!r} drawer", r.get("drawer"))
        extra = {"drawer_bottom": dr.num("bottom"), "drawer_height": dr.num("height"), "drawer_travel": dr.num("travel")}
        if not 0.05 < extra["drawer_bottom"] < size[2] - extra["drawer_height"]:
            raise SceneFormatError(f"scene {scene!r}: furniture {fid!r}: the drawer does not fit the unit's height")
    movable = r.bool("movable", False)
    return FurnitureSpec(id=fid, cls=r.str("class"), kind=kind, center=r.vec("center", 2), size=size,
                         yaw=math.radians(r.num("yaw", 0.0)), movable=movable,
                         in_map=r.bool("in_map", not movable), device=r.bool("device", False), **extra)


def _object(scene: str, i: int, d: Any) -> ObjectSpec:
    r = _Reader(scene, f"objects[{i}]", d)
    oid = r.str("id")
    r.where = f"object {oid!r}"
    return ObjectSpec(id=oid, cls=r.str("class"), support=r.str("support"), at=r.vec("at", 2, (0.0, 0.0)),
                      yaw=math.radians(r.num("yaw", 0.0)))


def normalize_name(name: str) -> str:
    """``living_room`` and ``Living-Room`` name the scene ``living-room``."""
    return str(name).strip().lower().replace("_", "-")


def load_scene_spec(name: str) -> SceneSpec:
    """The validated spec of scene ``name`` (cached: specs are immutable)."""
    return _load_spec(normalize_name(name))


@cache
def _load_spec(name: str) -> SceneSpec:
    return _parse(name, _raw(name))


def load_scene_file(path: str | Path) -> SceneSpec:
    """A scene from any YAML file (``extends`` names a shipped scene); for tests and new scenes."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise SceneFormatError(f"cannot read scene file {path}: {exc}") from exc
    except yaml.YAMLError as exc:
        raise SceneFormatError(f"scene file {path}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise SceneFormatError(f"scene file {path}: the file must hold a mapping")
    if "extends" in data:
        base = dict(_raw(normalize_name(data.pop("extends"))))
        base.update(data)
        data = base
    return _parse(str(data.get("name", path.stem)), data)


def _parse(name: str, data: dict) -> SceneSpec:
    top = _Reader(name, "top level", data)
    walls = []
    for i, w in enumerate(top.list("walls", [])):
        wr = _Reader(name, f"walls[{i}]", w)
        walls.append(Wall(wr.str("id"), wr.vec("from", 2), wr.vec("to", 2),
                          wr.num("thickness", 0.1), wr.num("height", 2.2)))
    furniture = tuple(_furniture(name, i, d) for i, d in enumerate(top.list("furniture")))
    objects = tuple(_object(name, i, d) for i, d in enumerate(top.list("objects")))
    ids = [w.id for w in walls] + [f.id for f in furniture] + [o.id for o in objects]
    dupes = sorted({x for x in ids if ids.count(x) > 1})
    if dupes:
        raise SceneFormatError(f"scene {name!r}: duplicate ids {dupes}")
    fids = {f.id: f for f in furniture}
    seats = []
    seat_map = top.get("seats", {})
    if not isinstance(seat_map, dict):
        raise SceneFormatError(f"scene {name!r}: 'seats' must map a table id to a list of seats")
    for table, entries in seat_map.items():
        if table not in fids or fids[table].kind != "table":
            raise SceneFormatError(f"scene {name!r}: seats are given for {table!r}, which is not a table of the scene")
        for j, e in enumerate(entries or []):
            sr = _Reader(name, f"seats of {table!r}[{j}]", e)
            chair = sr.str("chair")
            if chair not in fids or fids[chair].kind != "chair":
                raise SceneFormatError(f"scene {name!r}: seat {sr.str('name')} of {table!r}: {chair!r} is not a chair")
            seats.append(Seat(table, sr.str("name"), chair))
    dining = top.str("dining_table")
    if dining not in fids or fids[dining].kind != "table":
        raise SceneFormatError(f"scene {name!r}: dining_table {dining!r} is not a table of the scene")
    rooms = []
    for i, rm in enumerate(top.list("rooms", [])):
        rr = _Reader(name, f"rooms[{i}]", rm)
        rooms.append((rr.str("id"), rr.vec("rect", 4)))
    start = _Reader(name, "robot_start", top.get("robot_start"))
    return SceneSpec(name=top.str("name"), bounds=top.vec("bounds", 4), dining_table=dining,
                     robot_start=(start.num("x"), start.num("y"), math.radians(start.num("yaw", 0.0))),
                     walls=tuple(walls), furniture=furniture, objects=objects, seats=tuple(seats),
                     rooms=tuple(rooms))
