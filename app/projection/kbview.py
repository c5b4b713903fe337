"""What the projection needs from the knowledge base: class checks, subsumption, physical sizes.

One cached ontology per process (worker processes load their own).  Every KB failure becomes an
:class:`UnknownObjectClassError` naming the scene object, so a scene author sees what to fix.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cache, lru_cache

from app.projection.errors import UnknownObjectClassError

ROUND_SHAPES = ("cylinder", "disc", "disk", "round", "bowl", "cup", "sphere")


@dataclass(frozen=True)
class ObjectGeometry:
    """Size (x, y, z) in metres, mass in kg, and the primitive the world builds (box or cylinder)."""

    cls: str
    size: tuple[float, float, float]
    mass: float
    primitive: str  # "box" | "cylinder"


@cache
def ontology():
    from app.kb.ontology import load_ontology

    return load_ontology()


@lru_cache(maxsize=None)
def object_geometry(cls: str, who: str = "") -> ObjectGeometry:
    onto = ontology()
    where = f"object {who!r}: " if who else ""
    if not onto.has_class(cls):
        raise UnknownObjectClassError(f"{where}class {cls!r} is not in the ontology")
    try:
        phys = onto.physical(cls)
    except Exception as exc:  # the KB raises its own KBError subclasses
        raise UnknownObjectClassError(f"{where}class {cls!r} has no physical properties: {exc}") from exc
    if phys is None:
        raise UnknownObjectClassError(f"{where}class {cls!r} has no physical properties in the ontology")
    size = tuple(float(v) for v in phys.size)
    shape = str(getattr(phys, "shape", "box") or "box").lower()
    primitive = "cylinder" if any(s in shape for s in ROUND_SHAPES) else "box"
    return ObjectGeometry(cls=cls, size=size, mass=float(phys.mass), primitive=primitive)


@lru_cache(maxsize=4096)
def is_a(cls: str, ancestor: str) -> bool:
    """Subsumption, reflexive; a class the ontology does not know is only itself."""
    if cls == ancestor:
        return True
    onto = ontology()
    try:
        return bool(onto.is_a(cls, ancestor))
    except Exception:
        return False


def has_class(cls: str) -> bool:
    return bool(ontology().has_class(cls))
