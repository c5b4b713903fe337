"""Errors of the projection: bad input (scenes, plans) raises a :class:`ProjectionError`.

Failures *inside* a projected plan (an object not found, an unreachable pose) are not errors of the
projection; they are plan failures (:mod:`app.projection.failures`) recorded in the task log.
"""
from __future__ import annotations


class ProjectionError(Exception):
    """Base class of every error the projection raises to its caller."""


class SceneError(ProjectionError):
    """A scene cannot be loaded."""


class UnknownSceneError(SceneError, KeyError):
    """A scene name without a data file."""

    def __init__(self, name: str, known: list[str]) -> None:
        super().__init__(f"unknown scene {name!r}; known scenes: {', '.join(known)}")
        self.name = name
        self.known = known

    def __str__(self) -> str:
        return self.args[0]


class SceneFormatError(SceneError):
    """A scene file that is not valid YAML or misses / mistypes a field."""


class UnknownObjectClassError(SceneError):
    """A scene object whose class the ontology does not define (or has no physical size)."""


class ObjectDoesNotFitError(SceneError):
    """An object outside its support surface, or overlapping another object."""


class PlanInputError(ProjectionError):
    """A plan the interpreter cannot run (unknown node kind, unknown action, bad parameter)."""


class WorkerError(ProjectionError):
    """A projection failed inside a worker process; the message carries the worker's error."""
