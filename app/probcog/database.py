"""Databases of ground atoms: evidence for a query, observations for learning.

A :class:`Database` is a tuple of :class:`GroundAtom` ``(predicate, args, value)``; the service
builds one from stored rows with :meth:`Database.from_rows` and stores it with :meth:`to_dict`.
Text form, one atom per line (ProbCog's ``.blogdb``): ``name(P1)=Anna``, ``takesPartIn(P1,M)``
(= True), ``!takesPartIn(P4,M)`` (= False); a trailing ``;`` and ``//`` comments are allowed.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

from app.probcog.errors import DatabaseError, ModelSyntaxError

_ATOM = re.compile(r"^\s*(!)?\s*([A-Za-z_][\w\-]*)\s*\(([^()]*)\)\s*(?:=\s*([^\s;]+))?\s*;?\s*$")


@dataclass(frozen=True)
class GroundAtom:
    predicate: str
    args: tuple[str, ...]
    value: str = "True"

    @property
    def key(self) -> tuple[str, tuple[str, ...]]:
        return (self.predicate, self.args)

    @property
    def name(self) -> str:
        return f"{self.predicate}({','.join(self.args)})"

    def __str__(self) -> str:
        return self.name if self.value == "True" else f"{self.name}={self.value}"


def parse_atom(text: str, path=None, line: int | None = None, allow_variables: bool = False) -> GroundAtom:
    """Parse ``pred(a,b)``, ``!pred(a,b)`` or ``pred(a,b)=V``; errors name ``path`` and ``line``."""
    m = _ATOM.match(text)
    if not m:
        raise ModelSyntaxError(f"not a ground atom: {text.strip()!r} (expected pred(A,B) or pred(A)=Value)",
                               path, line)
    neg, pred, args_text, value = m.groups()
    args = tuple(a.strip().strip("\"'") for a in args_text.split(",")) if args_text.strip() else ()
    if any(not a for a in args):
        raise ModelSyntaxError(f"empty argument in {text.strip()!r}", path, line)
    if not allow_variables and any(a.startswith("?") for a in args):
        raise ModelSyntaxError(f"variables are not allowed in evidence: {text.strip()!r}", path, line)
    if neg and value is not None:
        raise ModelSyntaxError(f"'!' and '=' together in {text.strip()!r}", path, line)
    value = "False" if neg else (value.strip("\"'") if value is not None else "True")
    return GroundAtom(pred, args, value)


@dataclass(frozen=True)
class Database:
    atoms: tuple[GroundAtom, ...] = ()

    @classmethod
    def from_rows(cls, rows: Iterable[tuple[str, Iterable[str], str]]) -> "Database":
        """Build from ``(predicate, args, value)`` rows (e.g. from the service database)."""
        atoms = []
        for row in rows:
            try:
                pred, args, value = row
            except (TypeError, ValueError):
                raise DatabaseError(f"a row must be (predicate, args, value), got {row!r}") from None
            atoms.append(GroundAtom(str(pred), tuple(str(a) for a in args), str(value)))
        return cls(tuple(atoms)).checked()

    @classmethod
    def from_strings(cls, lines: Iterable[str], path=None) -> "Database":
        atoms = []
        for no, raw in enumerate(lines, 1):
            text = raw.split("//", 1)[0].strip()
            if text:
                atoms.append(parse_atom(text, path, no))
        return cls(tuple(atoms)).checked(path)

    @classmethod
    def from_file(cls, path: str | Path) -> "Database":
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except OSError as exc:
            raise DatabaseError(f"cannot read evidence file {p}: {exc.strerror}") from None
        return cls.from_strings(text.splitlines(), p)

    @classmethod
    def from_dict(cls, data: dict) -> "Database":
        try:
            return cls.from_rows((a["predicate"], a["args"], a.get("value", "True")) for a in data["atoms"])
        except (KeyError, TypeError):
            raise DatabaseError("a database dict is {'atoms': [{'predicate', 'args', 'value'}, ...]}") from None

    def to_dict(self) -> dict:
        return {"atoms": [{"predicate": a.predicate, "args": list(a.args), "value": a.value} for a in self.atoms]}

    def to_text(self) -> str:
        return "".join(f"{a}\n" for a in self.atoms)

    def checked(self, path=None) -> "Database":
        """Reject an atom given two different values."""
        seen: dict[tuple, str] = {}
        for a in self.atoms:
            if seen.setdefault(a.key, a.value) != a.value:
                raise DatabaseError(f"{str(path) + ': ' if path else ''}{a.name} given both "
                                    f"{seen[a.key]} and {a.value}")
        return self

    def __add__(self, other: "Database") -> "Database":
        return Database(self.atoms + other.atoms).checked()

    def __len__(self) -> int:
        return len(self.atoms)

    def as_map(self) -> dict[tuple[str, tuple[str, ...]], str]:
        return {a.key: a.value for a in self.atoms}
