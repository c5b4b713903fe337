"""The plan library's own (symbolic) reasoning rules; geometric ones come from the projection.

* an object designator already anchored to a percept resolves to that object first;
* an object designator resolves to the known objects whose class is subsumed by its ``type``
  and whose symbolic properties agree with the designator's plain-value properties;
* an action designator with a missing or variable ``arm`` is grounded once per free arm (paper
  003's ``free_arms`` rule), so a failed grasp retries with the other arm;
* a location designator carrying an explicit ``pose`` resolves to it.
"""
from __future__ import annotations

from collections.abc import Iterator

from app.planlib.designators import Designator, Missing, Var
from app.planlib.resolution import Belief, RuleRegistry, Solution

#: designator keys that are not symbolic properties an object is checked against
_NOT_PROPERTIES = frozenset({"type", "lemma", "property", "part-of", "for", "in", "on", "at"})


def anchored_object(d: Designator, belief: Belief) -> Iterator[object]:
    """The object this designator's ``ref`` was bound to by an earlier perception."""
    if d.ref is not None:
        hit = belief.anchored(d.ref)
        if hit is not None:
            yield hit


def objects_by_type(d: Designator, belief: Belief) -> Iterator[str]:
    """Known objects of the designator's class (or a subclass) with matching properties."""
    wanted = d.type
    if not isinstance(wanted, str):
        return
    checks = [(k, v) for k, v in d.props if k not in _NOT_PROPERTIES
              and isinstance(v, (str, int, float, bool))]
    for obj in belief.objects():
        cls = belief.object_type(obj)
        if cls is None or not belief.is_a(cls, wanted):
            continue
        props = belief.object_properties(obj)
        if all(props.get(k) == v for k, v in checks):
            yield obj


def _arm_open(d: Designator) -> bool:
    arm = d.get("arm")
    return isinstance(arm, (Missing, Var)) or (d.has("object") and not d.has("arm"))


def free_arm(d: Designator, belief: Belief) -> Iterator[Designator]:
    """The action, grounded with each free arm in turn."""
    for arm in belief.free_arms():
        yield d.with_prop("arm", arm)


def explicit_pose(d: Designator, belief: Belief) -> Iterator[object]:  # noqa: ARG001 - rule signature
    yield d.get("pose")


def builtin_registry() -> RuleRegistry:
    """A fresh registry with the symbolic rules; callers add their own (it is theirs to change)."""
    reg = RuleRegistry()
    reg.rule("object", priority=100, name="anchored-object")(anchored_object)
    reg.rule("object", requires=("type",), name="objects-by-type")(objects_by_type)
    reg.rule("action", requires=("type",), when=_arm_open, name="free-arm")(free_arm)
    reg.rule("location", requires=("pose",), priority=100, name="explicit-pose")(explicit_pose)
    return reg


def resolve(designator: Designator, belief: Belief, registry: RuleRegistry | None = None) -> Iterator[Solution]:
    """Solutions of ``designator``, from ``registry`` or the built-in rules."""
    return (registry if registry is not None else builtin_registry()).resolve(designator, belief)


__all__ = ["builtin_registry", "resolve", "anchored_object", "objects_by_type", "free_arm",
           "explicit_pose"]
