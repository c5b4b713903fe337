"""Observed meals -> ground atoms for learning the table-setting model.

File format (YAML): ``meals: [{id, meal, persons: [{name, seat, eats: {Food: [Utensil, ...]}}]}]``.
Each person gets one constant across meals (``P<name>``), as in ProbCog's training databases; the atoms
are ``name``, ``mealT``, ``takesPartIn``, ``sitsAtIn``, ``consumesAnyIn``, ``usesForIn`` and
``usesAnyIn``. Persons absent from a meal get no atoms: learning is closed-world, so they count as
not taking part.
"""
from __future__ import annotations

from pathlib import Path

import yaml

from app.probcog.database import Database, GroundAtom
from app.probcog.errors import DatabaseError, ModelSyntaxError


def observations_to_database(data: dict, source: str = "<observations>") -> Database:
    atoms: list[GroundAtom] = []
    names: dict[str, str] = {}
    if not isinstance(data, dict) or not isinstance(data.get("meals"), list):
        raise DatabaseError(f"{source}: expected a mapping with a list 'meals'")
    for k, meal in enumerate(data["meals"], 1):
        try:
            mid, mtype, persons = str(meal["id"]), str(meal["meal"]), meal["persons"]
            atoms.append(GroundAtom("mealT", (mid,), mtype))
            for person in persons:
                name = str(person["name"])
                pid = names.setdefault(name, f"P{name}")
                atoms.append(GroundAtom("takesPartIn", (pid, mid)))
                atoms.append(GroundAtom("sitsAtIn", (pid, str(person["seat"]), mid)))
                used: set[str] = set()
                for food, utensils in (person.get("eats") or {}).items():
                    atoms.append(GroundAtom("consumesAnyIn", (pid, str(food), mid)))
                    for u in utensils:
                        atoms.append(GroundAtom("usesForIn", (pid, str(u), str(food), mid)))
                        used.add(str(u))
                atoms.extend(GroundAtom("usesAnyIn", (pid, u, mid)) for u in sorted(used))
        except (KeyError, TypeError, AttributeError):
            raise DatabaseError(f"{source}: meal #{k} needs id, meal and persons with name, seat, eats") from None
    atoms.extend(GroundAtom("name", (pid,), name) for name, pid in names.items())
    return Database(tuple(atoms)).checked(source)


def read_observations(path: str | Path) -> Database:
    p = Path(path)
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise DatabaseError(f"cannot read observations {p}: {exc.strerror}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise ModelSyntaxError(f"YAML: {getattr(exc, 'problem', exc)}", p, mark.line + 1 if mark else None) from None
    return observations_to_database(data, str(p))
