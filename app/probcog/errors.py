"""Errors of the PROBCOG package: every bad input ends in one of these, never a bare traceback."""
from __future__ import annotations

from pathlib import Path


class ProbcogError(Exception):
    """Base class of every error raised by :mod:`app.probcog`."""


class ModelSyntaxError(ProbcogError):
    """A model, constraint or database file that cannot be parsed; names the file and the line."""

    def __init__(self, message: str, path: str | Path | None = None, line: int | None = None):
        self.path = str(path) if path is not None else None
        self.line = line
        where = ""
        if self.path is not None:
            where = f"{self.path}:{line}: " if line is not None else f"{self.path}: "
        elif line is not None:
            where = f"line {line}: "
        super().__init__(f"{where}{message}")
        self.reason = message


class ModelError(ProbcogError):
    """A model that parses but is inconsistent (unknown type, wrong table size, ...)."""


class DatabaseError(ProbcogError):
    """Evidence or training atoms that do not fit the model (unknown predicate, value, arity)."""


class QueryError(ProbcogError):
    """A query pattern that is malformed or matches no ground atom."""


class UnsatisfiableEvidenceError(ProbcogError):
    """The evidence has probability zero: it contradicts a hard constraint or a deterministic CPT."""


class InferenceError(ProbcogError):
    """Inference could not be carried out (e.g. exact inference asked for a component too wide)."""
