"""Designators: partial, symbolic descriptions of objects, locations and actions (paper 001 §4.1, 003).

A designator is a conjunction of ``(key value)`` properties, e.g.
``(an object (type Cup) (color blue) (on (an object (type Table))))`` or
``(a location (toTheLeftOf (a location (region center) (of (an object (type PlaceMat))))))``.
It is *not* resolved here: reasoning rules (:mod:`app.planlib.resolution`) ground it later against
a belief state.  Properties keep their order (the rendering and JSON are stable) and a key may
repeat (two spatial relations constrain one location).

Unknown parameters are explicit :class:`Missing` markers, never silent guesses; :class:`Var` is a
plan variable (``?seat``) bound by ``for-each``, ``likely-let`` or schema instantiation.
``ref`` names the entity a designator describes ("cup1"), so that several goals of one plan talk
about the same cup and a failure handler can ask for the next solution of a named designator.
"""
from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, replace
from typing import ClassVar, Union

from app.importer.types import Quant
from app.planlib.errors import DesignatorError
from app.planlib.vocab import camel_words, relation_phrase

QUANTIFIERS = ("a", "the", "all")


@dataclass(frozen=True)
class Missing:
    """A parameter the instructions did not give: ``role`` is the ontology role or property key."""

    role: str
    reason: str = ""

    def __str__(self) -> str:
        return f"?missing-{self.role}"


@dataclass(frozen=True)
class Var:
    """A plan variable, written with a leading ``?`` (``?person``), bound when the plan runs."""

    name: str

    def __post_init__(self) -> None:
        if not self.name.startswith("?") or len(self.name) < 2:
            raise DesignatorError(f"a plan variable is written '?name', got {self.name!r}")

    def __str__(self) -> str:
        return self.name


Value = Union[str, int, float, bool, None, "Designator", Missing, Var, Quant, tuple]
Props = tuple[tuple[str, Value], ...]


def check_value(value: object, where: str) -> Value:
    """Validate (and normalize lists to tuples in) a designator property value."""
    if isinstance(value, list):
        value = tuple(value)
    if isinstance(value, tuple):
        return tuple(check_value(v, where) for v in value)
    if value is None or isinstance(value, (str, int, float, bool, Designator, Missing, Var, Quant)):
        return value
    raise DesignatorError(f"{where}: a designator value cannot be a {type(value).__name__} ({value!r})")


@dataclass(frozen=True)
class Designator:
    """Base of the three designator kinds; subclasses only fix :attr:`kind`."""

    kind: ClassVar[str] = "designator"
    props: Props = ()
    quantifier: str = "a"
    ref: str | None = None

    def __post_init__(self) -> None:
        if isinstance(self.props, Mapping):
            object.__setattr__(self, "props", tuple(self.props.items()))
        pairs = []
        for pair in self.props:
            if not (isinstance(pair, (tuple, list)) and len(pair) == 2
                    and isinstance(pair[0], str) and pair[0]):
                raise DesignatorError(f"{self.kind} designator property must be (key, value), got {pair!r}")
            pairs.append((pair[0], check_value(pair[1], f"{self.kind} property {pair[0]!r}")))
        object.__setattr__(self, "props", tuple(pairs))
        if self.quantifier not in QUANTIFIERS:
            raise DesignatorError(f"quantifier must be one of {QUANTIFIERS}, got {self.quantifier!r}")

    # --- reading -------------------------------------------------------------------------
    def get(self, key: str, default: Value = None) -> Value:
        """The first value of ``key`` (``default`` when absent)."""
        return next((v for k, v in self.props if k == key), default)

    def all(self, key: str) -> tuple[Value, ...]:
        return tuple(v for k, v in self.props if k == key)

    def has(self, key: str) -> bool:
        return any(k == key for k, _ in self.props)

    def keys(self) -> tuple[str, ...]:
        return tuple(k for k, _ in self.props)

    @property
    def type(self) -> Value:
        return self.get("type")

    def missing(self) -> tuple[Missing, ...]:
        """Every :class:`Missing` marker in this designator, nested ones included."""
        return tuple(m for m in iter_values(self) if isinstance(m, Missing))

    def variables(self) -> tuple[Var, ...]:
        return tuple(dict.fromkeys(v for v in iter_values(self) if isinstance(v, Var)))

    # --- changing (always a new designator) ----------------------------------------------
    def with_prop(self, key: str, value: Value) -> "Designator":
        """Set ``key`` (replacing its first occurrence in place, else appending)."""
        value = check_value(value, f"{self.kind} property {key!r}")
        if self.has(key):
            done, out = False, []
            for k, v in self.props:
                if k == key and not done:
                    out.append((k, value))
                    done = True
                else:
                    out.append((k, v))
            return replace(self, props=tuple(out))
        return replace(self, props=self.props + ((key, value),))

    def adding(self, key: str, value: Value) -> "Designator":
        """Add one more ``(key value)`` even if ``key`` is present (a second relation)."""
        return replace(self, props=self.props + ((key, check_value(value, key)),))

    def without(self, key: str) -> "Designator":
        return replace(self, props=tuple((k, v) for k, v in self.props if k != key))

    def substitute(self, env: Mapping[str, Value]) -> "Designator":
        """Replace bound plan variables (by name) everywhere inside."""
        return substitute(self, env)

    # --- rendering -----------------------------------------------------------------------
    def __str__(self) -> str:
        head = {"a": "an" if self.kind[0] in "aeiou" else "a", "the": "the", "all": "all"}[self.quantifier]
        body = " ".join(f"({k} {render_value(v)})" for k, v in self.props)
        return f"({head} {self.kind}{' ' + body if body else ''})"

    def describe(self) -> str:
        """Plain English, e.g. "left of the center of the placemat"."""
        return describe(self)


@dataclass(frozen=True)
class ObjectDesig(Designator):
    """``(an object (type Cup) (color blue) (on (an object (type Table))))``."""

    kind: ClassVar[str] = "object"


@dataclass(frozen=True)
class LocationDesig(Designator):
    """``(a location (to reach) (object ?cup))`` or spatial relations to nested landmarks."""

    kind: ClassVar[str] = "location"

    def relations(self) -> tuple[tuple[str, Value], ...]:
        """The spatial-relation properties (every key that is not a structural one)."""
        return tuple((k, v) for k, v in self.props if k not in LOCATION_STRUCTURAL_KEYS)

    def landmarks(self) -> tuple[ObjectDesig, ...]:
        """Object designators this location is anchored to, outermost first."""
        return tuple(d for d in iter_values(self) if isinstance(d, ObjectDesig))


@dataclass(frozen=True)
class ActionDesig(Designator):
    """``(an action (type picking-up) (object ?cup) (arm left))``."""

    kind: ClassVar[str] = "action"


#: location keys that are not spatial relations to a landmark
LOCATION_STRUCTURAL_KEYS = frozenset({"to", "object", "region", "qualifiers", "of", "pose", "name", "for", "frame"})
DESIGNATOR_TYPES: dict[str, type[Designator]] = {c.kind: c for c in (ObjectDesig, LocationDesig, ActionDesig)}


# --- constructors ------------------------------------------------------------------------
def _pairs(pairs: tuple, props: Mapping[str, Value]) -> Props:
    return tuple(pairs) + tuple((k.replace("_", "-"), v) for k, v in props.items())


def an_object(type_: Value, *pairs: tuple[str, Value], ref: str | None = None,
              quantifier: str = "a", **props: Value) -> ObjectDesig:
    """``an_object("Cup", color="blue")``; keyword underscores become hyphens."""
    return ObjectDesig((("type", type_),) + _pairs(pairs, props), quantifier=quantifier, ref=ref)


def a_location(*pairs: tuple[str, Value], ref: str | None = None, **props: Value) -> LocationDesig:
    return LocationDesig(_pairs(pairs, props), ref=ref)


def an_action(type_: str, *pairs: tuple[str, Value], ref: str | None = None, **props: Value) -> ActionDesig:
    return ActionDesig((("type", type_),) + _pairs(pairs, props), ref=ref)


def to_reach(target: Value, ref: str | None = None) -> LocationDesig:
    """``(a location (to reach) (object target))``: where the robot can stand to reach ``target``."""
    return LocationDesig((("to", "reach"), ("object", target)), ref=ref)


def to_see(target: Value, ref: str | None = None) -> LocationDesig:
    """``(a location (to see) (object target))``: where the robot can stand to see ``target``."""
    return LocationDesig((("to", "see"), ("object", target)), ref=ref)


def region_of(region: str, of: Value, qualifiers: tuple[str, ...] = (), ref: str | None = None) -> LocationDesig:
    """``(a location (region corner) (qualifiers (top right)) (of placemat))``."""
    pairs: list[tuple[str, Value]] = [("region", region)]
    if qualifiers:
        pairs.append(("qualifiers", tuple(qualifiers)))
    pairs.append(("of", of))
    return LocationDesig(tuple(pairs), ref=ref)


# --- generic walks -----------------------------------------------------------------------
def iter_values(value: Value) -> Iterator[Value]:
    """Every value nested inside (designators before their properties), depth first."""
    if isinstance(value, Designator):
        yield value
        for _, v in value.props:
            yield from iter_values(v)
    elif isinstance(value, tuple):
        for v in value:
            yield from iter_values(v)
    else:
        yield value


def substitute(value: Value, env: Mapping[str, Value]) -> Value:
    """``value`` with every bound :class:`Var` replaced; untouched parts are returned as they are."""
    if isinstance(value, Var):
        return env.get(value.name, value)
    if isinstance(value, Designator):
        new = tuple((k, substitute(v, env)) for k, v in value.props)
        ref = substitute_ref(value.ref, env)
        if ref == value.ref and all(a[1] is b[1] for a, b in zip(new, value.props)):
            return value
        return replace(value, props=new, ref=ref)
    if isinstance(value, tuple):
        new_t = tuple(substitute(v, env) for v in value)
        return value if all(a is b for a, b in zip(new_t, value)) else new_t
    return value


def substitute_ref(ref: str | None, env: Mapping[str, Value]) -> str | None:
    """Refs may embed plan variables (``plate-?person``): bound ones are replaced by their text."""
    if ref is None or "?" not in ref:
        return ref
    for name in sorted(env, key=len, reverse=True):
        if name in ref and isinstance(env[name], (str, int)):
            ref = ref.replace(name, str(env[name]))
    return ref


def render_value(value: Value) -> str:
    """S-expression text of a property value."""
    if isinstance(value, tuple):
        return "(" + " ".join(render_value(v) for v in value) + ")"
    if isinstance(value, Quant):
        upper = f"-{value.upper:g}" if value.upper is not None else ""
        return f"(quantity {value.value:g}{upper} {value.unit}{' ' + value.of if value.of else ''})"
    if isinstance(value, bool):
        return "t" if value else "nil"
    if value is None:
        return "nil"
    if isinstance(value, str) and (not value or any(c in value for c in " ()\"")):
        return '"' + value.replace('"', '\\"') + '"'
    return str(value)


def describe(value: Value) -> str:
    """A plain English noun phrase or location phrase for a designator (for logs and explanations)."""
    if isinstance(value, ObjectDesig):
        name = value.get("name") or value.get("lemma")
        if name is None and isinstance(value.type, str):
            name = camel_words(value.type)
        quals = [str(v) for v in value.all("property")]
        words = " ".join(quals + [str(name).replace("_", " ")]) if name is not None else "something"
        return ("all " if value.quantifier == "all" else "the ") + words
    if isinstance(value, LocationDesig):
        parts = []
        if value.get("to") in ("reach", "see"):
            parts.append(f"where the robot can {value.get('to')} {describe(value.get('object'))}")
        if value.has("region"):
            quals = " ".join(str(q) for q in (value.get("qualifiers") or ()))
            region = f"{quals} {value.get('region')}".strip()
            parts.append(f"the {region} of {describe(value.get('of'))}" if value.has("of") else f"the {region}")
        parts.extend(f"{relation_phrase(k)} {describe(v)}" for k, v in value.relations())
        return " and ".join(parts) if parts else "somewhere"
    if isinstance(value, ActionDesig):
        args = [f"{k} {describe(v)}" for k, v in value.props if k != "type"]
        return f"{value.type}" + (f" ({', '.join(args)})" if args else "")
    if isinstance(value, Missing):
        return f"<missing {value.role}>"
    return str(value)

