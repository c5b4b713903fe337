"""Errors of the plan library: every failure a caller can act on has its own class."""
from __future__ import annotations


class PlanLibError(Exception):
    """Base class of every error raised by :mod:`app.planlib`."""


class DesignatorError(PlanLibError):
    """A designator was built with malformed properties (bad key, bad value type)."""


class NoSolution(PlanLibError):
    """A designator has no (more) solution: no rule answered, or every answer was used up."""

    def __init__(self, designator: object, tried: int = 0) -> None:
        super().__init__(f"no {'more ' if tried else ''}solution for {designator} "
                         f"(after {tried} solution{'s' if tried != 1 else ''})")
        self.designator = designator
        self.tried = tried


class PlanStructureError(PlanLibError):
    """A plan tree is malformed: duplicate node ids, a child of the wrong type, ..."""


class NodeNotFound(PlanLibError, KeyError):
    """An edit or query named a node id that the plan does not contain."""

    def __init__(self, node_id: str) -> None:
        super().__init__(f"no plan node with id {node_id!r}")
        self.node_id = node_id

    def __str__(self) -> str:
        return self.args[0]


class PlanJSONError(PlanLibError):
    """A JSON document is not a plan of a schema version this code reads."""


class MethodError(PlanLibError):
    """No goal method or concept entry exists for a goal / action concept, or its data is bad."""


class GenerationError(PlanLibError):
    """Formal instructions cannot be turned into a plan (e.g. an action without any object)."""


class LibraryError(PlanLibError):
    """A plan schema cannot be stored, found or instantiated (e.g. a missing parameter)."""


class ExportError(PlanLibError):
    """A plan cannot be rendered in the requested export format."""


class CompletionError(PlanLibError):
    """Plan completion cannot run: not a plan, or a malformed default rule in ``data/defaults.yaml``."""
