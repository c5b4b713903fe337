"""The household ontology (``data/household.ttl``): classes, roles, prepositions, sizes.

The Turtle file is parsed once with rdflib and turned into plain dictionaries (parents,
ancestor sets, role lists, preposition table, physical properties), so every query afterwards
is a dictionary lookup.  Class and relation names are the IRIs' local names (``DrinkingMug``,
``on-UnderspecifiedSurface``); KnowRob's and cogito's namespaces never share a local name.

Two facts are *inherited* the way a reader of the ontology expects: an action concept without
its own role declaration takes the declaration of its nearest superclass that has one, and an
object class without its own size takes the size of its nearest superclass that has one
(nearest = fewest subclass steps; ties broken by class name, so answers are deterministic).
"""
from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import rdflib
from rdflib.collection import Collection
from rdflib.namespace import OWL, RDF, RDFS

from app.kb.errors import KBError, OntologyDataError, UnknownClassError

KR = rdflib.Namespace("http://knowrob.org/kb/knowrob.owl#")
CG = rdflib.Namespace("urn:cogito:household#")
HOUSEHOLD_MARKER = "HouseholdConcept"
ACTION_ROOT = "Event"


@dataclass(frozen=True)
class PhysicalProperties:
    """Real-world extent of an object class: ``size`` = (x length, y width, z height) in metres."""

    size: tuple[float, float, float]
    mass: float                       # kg
    shape: str                        # collision primitive: "box" | "cylinder" | "sphere"
    declared_on: str                  # the class the values were given for (itself or an ancestor)


@dataclass(frozen=True)
class RoleSpec:
    """A role of action concepts and the formal-instruction slots that can fill it."""

    name: str                         # "objectActedOn", "purposeOf-Generic"
    label: str
    slots: tuple[str, ...]            # object | goal | source | instrument | amount | duration | condition
    range: tuple[str, ...] = ()       # a filler must be an instance of one of these (empty: any)


@dataclass(frozen=True)
class PrepositionSpec:
    """What a (multiword) preposition expresses: a spatial relation, a source, an instrument..."""

    words: str                        # "in_front_of"
    relation: str | None              # "inFrontOf-Generally"; None for "for", "of", ...
    kind: str                         # goal | destination | source | instrument | level | time | part


@dataclass(frozen=True)
class Refinement:
    """``sources`` becomes ``target`` when an object / goal landmark is an instance of a listed class."""

    sources: tuple[str, ...]
    target: str
    object_is_a: tuple[str, ...]
    goal_is_a: tuple[str, ...]
    priority: int
    exact: bool = False   # only the sources themselves: a verb naming a narrower action keeps it
    goal_prepositions: tuple[str, ...] = ()   # one of the goal phrases is headed by one of these
    instrument_is_a: tuple[str, ...] = ()     # what the action is done with, if anything, is one of these
    prepositions: tuple[str, ...] = ()        # some phrase of the instruction is headed by one of these


def _name(node: rdflib.term.Node) -> str | None:
    if isinstance(node, rdflib.URIRef):
        text = str(node)
        for ns in (KR, CG):
            if text.startswith(str(ns)):
                return text[len(str(ns)):]
    return None


def _words_of(name: str) -> str:
    """``Fork-SilverwarePiece`` -> "fork", ``DrinkingMug`` -> "drinking mug" (fallback label)."""
    head = name.split("-")[0]
    spaced = "".join(" " + c.lower() if c.isupper() and i else c.lower() for i, c in enumerate(head))
    return spaced.strip()


class Ontology:
    """Queries over the household ontology; build it with :func:`load_ontology`."""

    def __init__(self, graph: rdflib.Graph) -> None:
        self._parents: dict[str, frozenset[str]] = {}
        self._labels: dict[str, str] = {}
        self._read_classes(graph)
        self._ancestors = {c: self._closure(c) for c in self._parents}
        self._children: dict[str, set[str]] = {c: set() for c in self._parents}
        for cls, parents in self._parents.items():
            for parent in parents:
                self._children[parent].add(cls)
        self._relations: dict[str, frozenset[str]] = {}
        self._roles: dict[str, RoleSpec] = {}
        self._role_decl: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {}
        self._preps: dict[str, PrepositionSpec] = {}
        self._refinements: list[Refinement] = []
        self._physical: dict[str, PhysicalProperties] = {}
        self._read_relations(graph)
        self._read_roles(graph)
        self._read_prepositions(graph)
        self._prefs: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {}
        self._read_refinements(graph)
        self._read_preferences(graph)
        self._context_words = {self._known(_name(n), "context words"): str(w)
                               for n, w in graph.subject_objects(CG.contextWords)}
        self._read_physical(graph)

    # --- loading ------------------------------------------------------------------------------
    def _read_classes(self, g: rdflib.Graph) -> None:
        iris: dict[str, str] = {}
        for node in g.subjects(RDF.type, OWL.Class):
            name = _name(node)
            if name is None:
                continue
            if name in iris and iris[name] != str(node):
                raise OntologyDataError(f"class name {name!r} is defined in two namespaces")
            iris[name] = str(node)
        for name, iri in iris.items():
            node = rdflib.URIRef(iri)
            parents = {p for o in g.objects(node, RDFS.subClassOf) if (p := _name(o)) in iris}
            self._parents[name] = frozenset(parents)
            label = g.value(node, RDFS.label)
            self._labels[name] = str(label) if label is not None else _words_of(name)

    def _closure(self, cls: str) -> frozenset[str]:
        seen: set[str] = set()
        stack = list(self._parents[cls])
        while stack:
            c = stack.pop()
            if c not in seen:
                seen.add(c)
                stack.extend(self._parents[c])
        return frozenset(seen)

    def _read_relations(self, g: rdflib.Graph) -> None:
        direct: dict[str, set[str]] = {}
        for node in g.subjects(RDF.type, OWL.ObjectProperty):
            if name := _name(node):
                direct[name] = {p for o in g.objects(node, RDFS.subPropertyOf) if (p := _name(o))}
        for name in direct:
            seen: set[str] = set()
            stack = list(direct[name])
            while stack:
                p = stack.pop()
                if p not in seen:
                    seen.add(p)
                    stack.extend(direct.get(p, ()))
            self._relations[name] = frozenset(seen)

    def _read_roles(self, g: rdflib.Graph) -> None:
        for node in g.subjects(RDF.type, CG.Role):
            name = _name(node)
            slots = tuple(str(s) for s in Collection(g, g.value(node, CG.fillSlots)))
            ranges = tuple(sorted(r for o in g.objects(node, CG.roleRange) if (r := _name(o))))
            self._roles[name] = RoleSpec(name, str(g.value(node, RDFS.label) or name), slots, ranges)
        for node, req in g.subject_objects(CG.requiredRoles):
            action = self._known(_name(node), "role declaration")
            required = tuple(_name(r) for r in Collection(g, req))
            optional = tuple(_name(r) for r in Collection(g, g.value(node, CG.optionalRoles)))
            for role in required + optional:
                if role not in self._roles:
                    raise OntologyDataError(f"{action} names undeclared role {role!r}")
            self._role_decl[action] = (required, optional)

    def _read_prepositions(self, g: rdflib.Graph) -> None:
        for node in g.subjects(RDF.type, CG.Preposition):
            words = str(g.value(node, CG.words))
            relation = g.value(node, CG.expresses)
            self._preps[words] = PrepositionSpec(words, _name(relation) if relation else None,
                                                 str(g.value(node, CG.prepositionKind)))

    def _read_refinements(self, g: rdflib.Graph) -> None:
        def names(node: rdflib.term.Node, pred: rdflib.URIRef) -> tuple[str, ...]:
            return tuple(sorted(self._known(_name(o), "refinement") for o in g.objects(node, pred)))

        for node in g.subjects(RDF.type, CG.ActionRefinement):
            self._refinements.append(Refinement(
                names(node, CG.refinesFrom), self._known(_name(g.value(node, CG.refinesTo)), "refinement"),
                names(node, CG.whenObjectIsA), names(node, CG.whenGoalIsA), int(g.value(node, CG.priority)),
                str(g.value(node, CG.refinesOnlyExactly)) == "true",
                tuple(sorted(str(o) for o in g.objects(node, CG.whenGoalPreposition))),
                names(node, CG.whenInstrumentIsA),
                tuple(sorted(str(o) for o in g.objects(node, CG.whenPreposition)))))
        self._refinements.sort(key=lambda r: r.priority)

    def _read_preferences(self, g: rdflib.Graph) -> None:
        for node in g.subjects(RDF.type, CG.SelectionalPreference):
            action = self._known(_name(g.value(node, CG.preferenceOf)), "preference")
            self._prefs[action] = tuple(
                tuple(sorted(self._known(_name(o), "preference") for o in g.objects(node, pred)))
                for pred in (CG.prefersObject, CG.prefersGoal))

    def _read_physical(self, g: rdflib.Graph) -> None:
        for node, x in g.subject_objects(CG.sizeX):
            cls = self._known(_name(node), "physical properties")
            size = (float(x), float(g.value(node, CG.sizeY)), float(g.value(node, CG.sizeZ)))
            self._physical[cls] = PhysicalProperties(size, float(g.value(node, CG.massKg)),
                                                     str(g.value(node, CG.shape)), cls)

    def _known(self, name: str | None, where: str) -> str:
        if name not in self._parents:
            raise OntologyDataError(f"{where} names unknown class {name!r}")
        return name

    # --- classes and hierarchy ------------------------------------------------------------------
    def _require(self, cls: str) -> str:
        if cls not in self._parents:
            raise UnknownClassError(cls)
        return cls

    @property
    def classes(self) -> frozenset[str]:
        return frozenset(self._parents)

    def has_class(self, name: str) -> bool:
        return name in self._parents

    def label(self, cls: str) -> str:
        return self._labels[self._require(cls)]

    def parents(self, cls: str) -> tuple[str, ...]:
        """Direct superclasses, sorted."""
        return tuple(sorted(self._parents[self._require(cls)]))

    def superclasses(self, cls: str, transitive: bool = True) -> tuple[str, ...]:
        """Superclasses nearest first (breadth first, ties by name); direct ones only if not transitive."""
        if not transitive:
            return self.parents(cls)
        return tuple(c for c in self._nearest_first(cls) if c != cls)

    def subclasses(self, cls: str, transitive: bool = True) -> tuple[str, ...]:
        """Subclasses sorted by name (all descendants, or only direct ones)."""
        self._require(cls)
        if not transitive:
            return tuple(sorted(self._children[cls]))
        return tuple(sorted(c for c, anc in self._ancestors.items() if cls in anc))

    def is_a(self, cls: str, ancestor: str) -> bool:
        """``cls`` equals ``ancestor`` or is a (transitive) subclass of it."""
        self._require(ancestor)
        return cls == ancestor or ancestor in self._ancestors[self._require(cls)]

    def is_household(self, cls: str) -> bool:
        """Below one of the household markers (objects, regions, quantities, actions)."""
        return self.is_a(cls, HOUSEHOLD_MARKER)

    def is_action(self, cls: str) -> bool:
        return self.is_a(cls, ACTION_ROOT)

    def instances_of(self, cls: str, individuals: Mapping[str, str]) -> list[str]:
        """Individuals (name -> class) that are instances of ``cls`` or of a subclass, in input order.

        The paper's ``owl_query(?O, type, Table-PieceOfFurniture)`` over a scene's objects.
        """
        self._require(cls)
        return [ind for ind, ind_cls in individuals.items() if self.is_a(ind_cls, cls)]

    def _nearest_first(self, cls: str) -> list[str]:
        order, frontier, seen = [cls], [cls], {cls}
        while frontier:
            nxt = sorted({p for c in frontier for p in self._parents[c]} - seen)
            seen.update(nxt)
            order.extend(nxt)
            frontier = nxt
        return order

    # --- action concepts --------------------------------------------------------------------------
    def _declaration(self, action: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
        self._require(action)
        for cls in self._nearest_first(action):
            if cls in self._role_decl:
                return self._role_decl[cls]
        return ((), ())

    def required_roles(self, action_concept: str) -> tuple[str, ...]:
        """Roles an instance must have to be executable (``PuttingSomethingSomewhere``:
        ``objectActedOn``, ``purposeOf-Generic``)."""
        return self._declaration(action_concept)[0]

    def optional_roles(self, action_concept: str) -> tuple[str, ...]:
        return self._declaration(action_concept)[1]

    def role(self, name: str) -> RoleSpec:
        try:
            return self._roles[name]
        except KeyError:
            raise KBError(f"unknown role {name!r}; known: {', '.join(sorted(self._roles))}") from None

    def missing_roles(self, action_concept: str, filled: Mapping[str, Iterable[str | None]]) -> tuple[str, ...]:
        """Required roles of ``action_concept`` that no filler covers.

        ``filled`` maps slot names (object, goal, source, instrument, amount, duration, condition)
        to the concepts of their fillers (None: a filler whose concept is unknown).  A role with a
        range needs a filler that is an instance of one of its range classes; an unknown filler
        does not satisfy a range.
        """
        missing = []
        for name in self.required_roles(action_concept):
            spec = self._roles[name]
            fillers = [c for slot in spec.slots for c in filled.get(slot, ())]
            if spec.range:
                ok = any(c is not None and c in self._parents and any(self.is_a(c, r) for r in spec.range)
                         for c in fillers)
            else:
                ok = bool(fillers)
            if not ok:
                missing.append(name)
        return tuple(missing)

    def context_words(self, cls: str) -> str:
        """Words a how-to uses around the class's things ("plant soil water ..." for Flowerpot)."""
        return self._context_words.get(self._require(cls), "")

    def preferences(self, action_concept: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """(object classes, goal classes) the action's fillers usually belong to, from the nearest
        class that declares a preference (empty tuples: no preference)."""
        for cls in self._nearest_first(self._require(action_concept)):
            if cls in self._prefs:
                return self._prefs[cls]
        return ((), ())

    def preference_fit(self, action_concept: str, object_classes: Iterable[str | None] = (),
                       goal_classes: Iterable[str | None] = ()) -> float:
        """How badly the fillers miss the action's preferences: -1 for each slot with a preference
        whose known fillers are none of a preferred class, averaged over the slots that can be
        judged (0: nothing against it).  Only misfits count, since most actions declare no
        preference: "bring the cup to the table" is not causing a state."""
        scores = []
        for preferred, fillers in zip(self.preferences(action_concept), (object_classes, goal_classes)):
            known = [c for c in fillers if c in self._parents]
            if preferred and known:
                scores.append(0.0 if any(self.is_a(c, p) for c in known for p in preferred) else -1.0)
        return sum(scores) / len(scores) if scores else 0.0

    def refine_action(self, action_concept: str, object_classes: Iterable[str | None] = (),
                      goal_classes: Iterable[str | None] = (), goal_prepositions: Iterable[str] = (),
                      instrument_classes: Iterable[str | None] = (), prepositions: Iterable[str] = ()) -> str:
        """The more specific action concept the objects / goal landmarks call for, else the input.

        "put the dishes into the dishwasher": PuttingSomethingSomewhere -> LoadingADishwasher.
        Pass the classes of the direct objects (and of the wholes or noun modifiers they belong
        to: "stove" of "stove top") and of the goal landmarks, and the prepositions of the goal
        phrases ("pour over" is pouring onto, "pour into" stays pouring into), and of what it is done
        with ("cover the pot" and "cover it with a lid" close it, "cover it with foil" covers it), and
        of all its phrases ("pull the bag out of the bin" removes it).  A rule applies when the action is a
        subclass of one of its sources (an ``exact`` rule: one of the sources itself, so "rinse the
        plates" stays Rinsing while "wash the plates" becomes WashingDishes) and every condition it
        states (object, goal) is met by at least one known class.
        """
        self._require(action_concept)
        objs = [c for c in object_classes if c in self._parents]
        goals = [c for c in goal_classes if c in self._parents]
        preps = set(goal_prepositions)
        tools = [c for c in instrument_classes if c in self._parents]
        words = set(prepositions)
        for rule in self._refinements:
            if rule.exact and action_concept not in rule.sources:
                continue
            if not any(self.is_a(action_concept, s) for s in rule.sources):
                continue
            if self.is_a(action_concept, rule.target):
                continue
            if rule.object_is_a and not any(self.is_a(o, c) for o in objs for c in rule.object_is_a):
                continue
            if rule.goal_is_a and not any(self.is_a(g, c) for g in goals for c in rule.goal_is_a):
                continue
            if rule.goal_prepositions and not preps & set(rule.goal_prepositions):
                continue
            if rule.instrument_is_a and tools and not any(self.is_a(t, c) for t in tools for c in rule.instrument_is_a):
                continue
            if rule.prepositions and not words & set(rule.prepositions):
                continue
            return rule.target
        return action_concept

    def refinable_to(self, action_concept: str, target: str) -> bool:
        """Some refinement rule leads from this action to ``target``: where the instruction's
        objects and goals met none of its conditions, they chose the broader action ("melt the wax"
        is Melting, only melting food is MeltingFood)."""
        return any(rule.target == target and (action_concept in rule.sources if rule.exact else
                                              any(self.is_a(action_concept, s) for s in rule.sources))
                   for rule in self._refinements)

    # --- relations and prepositions -------------------------------------------------------------
    def has_relation(self, name: str) -> bool:
        return name in self._relations

    def superrelations(self, relation: str) -> frozenset[str]:
        if relation not in self._relations:
            raise KBError(f"unknown relation {relation!r}")
        return self._relations[relation]

    def preposition(self, prep: str) -> PrepositionSpec | None:
        return self._preps.get(prep.strip().lower().replace(" ", "_"))

    def relation_for_preposition(self, prep: str) -> str | None:
        """``"in_front_of"`` -> ``"inFrontOf-Generally"``; None for unknown or non-spatial words."""
        spec = self.preposition(prep)
        return spec.relation if spec else None

    @property
    def prepositions(self) -> tuple[str, ...]:
        return tuple(sorted(self._preps))

    # --- physical properties --------------------------------------------------------------------
    def physical(self, cls: str) -> PhysicalProperties | None:
        """Size, mass and shape of ``cls``, inherited from the nearest ancestor that declares them."""
        for c in self._nearest_first(self._require(cls)):
            if c in self._physical:
                return self._physical[c]
        return None


def default_path() -> Path:
    return Path(str(resources.files("app.kb").joinpath("data", "household.ttl")))


@functools.lru_cache(maxsize=4)
def _load(path: Path) -> Ontology:
    graph = rdflib.Graph()
    try:
        graph.parse(path, format="turtle")
    except FileNotFoundError:
        raise OntologyDataError(f"ontology file not found: {path}") from None
    except Exception as exc:  # rdflib raises several parser-specific types
        raise OntologyDataError(f"cannot parse ontology {path}: {exc}") from exc
    return Ontology(graph)


def load_ontology(path: Path | str | None = None) -> Ontology:
    """The ontology at ``path`` (default: the shipped ``household.ttl``), parsed once per path."""
    return _load(Path(path).resolve() if path is not None else default_path())
