"""Plan exports: canonical JSON, RPL/CRAM-like s-expressions, py_trees behaviour trees, VirtualHome.

:func:`export` is what ``GET /plans/{id}/export?format=...`` calls.
"""
from __future__ import annotations

from app.planlib.errors import ExportError
from app.planlib.export.bt import ActionLeaf, leaves, render_bt, to_behaviour_tree
from app.planlib.export.sexpr import to_sexpr
from app.planlib.export.virtualhome import VirtualHomeProgram, parse_line, to_virtualhome
from app.planlib.serialize import to_json
from app.planlib.tree import Plan

FORMATS = ("json", "sexpr", "bt", "virtualhome")
MEDIA_TYPES = {"json": "application/json", "sexpr": "text/plain", "bt": "text/plain", "virtualhome": "text/plain"}


def export(plan: Plan, fmt: str) -> str:
    """The plan as text in ``fmt`` (one of :data:`FORMATS`)."""
    if fmt == "json":
        return to_json(plan)
    if fmt == "sexpr":
        return to_sexpr(plan)
    if fmt == "bt":
        return render_bt(plan)
    if fmt == "virtualhome":
        return str(to_virtualhome(plan))
    raise ExportError(f"unknown export format {fmt!r} (one of {', '.join(FORMATS)})")


__all__ = ["FORMATS", "MEDIA_TYPES", "export", "to_json", "to_sexpr", "to_behaviour_tree", "render_bt",
           "leaves", "ActionLeaf", "to_virtualhome", "VirtualHomeProgram", "parse_line"]
