"""Typed values the importer hands to the rest of cogito.

Two layers, as in the paper (001, sections 3.1 and 3.3):

* the *semantic parse* of a step -- ``Instr``, ``Obj``, ``Prep``, ``Quant``, built bottom-up
  from the dependency parse, recursive so "to the left of the top left corner of the place mat"
  nests (``Prep('to_the_left_of', [Obj('corner', adjectives=('top','left'), preps=(Prep('of',
  [Obj('place_mat')]),))])``);
* the *formal instructions* -- ``FormalHowTo`` = ``methodForAction(task args)`` with an
  ``actionSequence`` of ``ActionInstance``\\ s, each an instance of an ontology action concept
  with its roles (``objectActedOn``, ``purposeOf-Generic`` spatial relations, amounts,
  durations) and the required roles that are still missing.

The plan library (``app/planlib``) reads only these types.  Everything is frozen so a value
can be shared between stages without anyone changing it under another's feet.  Fields may be
added (with defaults); renaming one is a contract change.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Word:
    """A content word with its chosen WordNet 3.0 sense and ontology concept (either may be None)."""

    lemma: str                      # lower case, WordNet compound with '_' ("place_mat", "turn_on")
    pos: str = ""                   # spaCy coarse tag of the head token (VERB, NOUN, ...)
    synset: str | None = None       # NLTK-style name, "put.v.01"
    concept: str | None = None      # KnowRob/Cyc class name, "DrinkingMug"
    candidates: tuple[str, ...] = ()  # all synsets WordNet offered, best first
    plural: bool = False            # a noun written in the plural ("glasses": no mass of glass)


@dataclass(frozen=True)
class Quant:
    """An amount, a count, a fill level, a temperature or a duration.

    ``value`` .. ``upper`` is a range ("1 to 2 teaspoons"); fractions are decimals.  Units are
    singular English names as in the gold format: milliliter, teaspoon, cup, piece, full,
    celsius, fahrenheit, minute, second, hour.
    """

    value: float
    unit: str
    upper: float | None = None
    of: str | None = None           # the substance/object counted, if stated ("milk")


@dataclass(frozen=True)
class Mention:
    """A thing a step named, as a pronoun of the next step may take it up: its number (None:
    unknown), its role (object, member of a group, landmark), how many instructions from the
    step's end it was named, whether it is stuff put into something, and whether it is a seasoning
    added to something (it is part of that thing now)."""

    objs: tuple["Obj", ...]
    plural: bool | None
    role: str
    age: int
    content: bool = False
    absorbed: bool = False


@dataclass(frozen=True)
class Obj:
    """``Obj(noun, adjectives, preps, quantity)``; ``coref`` marks a resolved pronoun.  ``group``
    and ``mentions`` are set only on a step's antecedent: the coordinated objects it was the first
    of, so "them" in the next step can name them all ("Wash the apples and the pears. Dry them."),
    and everything the step named, so "them" can skip a singular named last ("Rinse the seeds in a
    colander and shake the colander. Spread them out")."""

    noun: Word
    adjectives: tuple[str, ...] = ()
    preps: tuple["Prep", ...] = ()
    quantity: Quant | None = None
    coref: bool = False
    group: tuple["Obj", ...] = ()
    mentions: tuple[Mention, ...] = ()


@dataclass(frozen=True)
class Prep:
    """``Prep(word, objects)``; ``word`` is the (multiword) preposition joined with '_'."""

    word: str
    objects: tuple[Obj, ...] = ()


@dataclass(frozen=True)
class Instr:
    """``Instr(verb, objects, preps, time, negated)`` -- one imperative verb phrase."""

    verb: Word
    objects: tuple[Obj, ...] = ()
    preps: tuple[Prep, ...] = ()
    time: Quant | None = None
    negated: bool = False
    quantities: tuple[Quant, ...] = ()
    condition: str | None = None    # "when the pasta is done" kept as text
    action: str | None = None       # the action concept the verb sense maps to
    # what the clause behind the object says of it: the verb of a small clause ("let the potatoes
    # cool": Word("cool", "VERB")), a resulting state ("pat them dry": Word("dry", "ADJ")) or the
    # predicate of an embedded question ("check if they are done": Word("done", "SCONJ")); formal.py
    # lets a verb or a state name the action (complements.py)
    complement: Word | None = None
    particle: str | None = None     # a particle WordNet has no phrasal verb with ("stir in the butter")
    posture: str | None = None      # the side the thing is turned to: "upside_down", "inside_out", "right_side_up"


# --- formal instructions ---------------------------------------------------------------


@dataclass(frozen=True)
class ObjectInstance:
    """``(isa cup1 DrinkingMug)``: an ontology instance the action talks about.

    ``part_of`` carries nesting such as "the center of the place mat" (``center1`` part_of
    ``placemat1``); ``properties`` keeps adjectives ("top", "left", "cold").
    """

    id: str                         # "cup1", "placemat1"
    concept: str | None             # None when no concept mapping was found
    lemma: str
    synset: str | None = None
    properties: tuple[str, ...] = ()
    part_of: "ObjectInstance | None" = None
    coref: bool = False


@dataclass(frozen=True)
class SpatialRelation:
    """``(on-UnderspecifiedSurface cup1 table1)``: a post-condition of an action."""

    relation: str                   # ontology relation, "on-UnderspecifiedSurface", "toTheLeftOf"
    preposition: str                # the surface preposition, "on", "to_the_left_of"
    figure: ObjectInstance | None   # the thing placed (None when implicit)
    ground: ObjectInstance          # the landmark


@dataclass(frozen=True)
class ActionInstance:
    """``(isa put1 PuttingSomethingSomewhere)`` with its roles.

    ``missing_roles`` names the required roles of the concept (from the knowledge base) that the
    text did not fill, e.g. ``("purposeOf-Generic",)``: probcog or defaults fill them later, the
    planner never guesses silently.
    """

    id: str                                             # "put1"
    concept: str                                        # "PuttingSomethingSomewhere"
    verb: Word
    object_acted_on: tuple[ObjectInstance, ...] = ()
    purpose: tuple[SpatialRelation, ...] = ()           # purposeOf-Generic
    from_location: tuple[ObjectInstance, ...] = ()      # fromLocation ("take the cup from the cupboard")
    instrument: tuple[ObjectInstance, ...] = ()         # "with a spoon"
    amounts: tuple[Quant, ...] = ()
    duration: Quant | None = None
    negated: bool = False
    condition: str | None = None
    missing_roles: tuple[str, ...] = ()
    step_index: int = 0                                 # which step of the how-to it came from
    text: str = ""                                      # the sentence it came from


@dataclass(frozen=True)
class ImportFailure:
    """Why a step (or part of it) did not make it into the knowledge base, as the paper counts."""

    kind: str       # "not_recognized" | "missing_wordnet_entry" | "missing_concept_mapping" | "disambiguation_error"
    step_index: int
    text: str
    detail: str = ""


@dataclass(frozen=True)
class ImportedStep:
    """One step of the how-to: its text and the instructions parsed from it."""

    index: int
    text: str
    instructions: tuple[Instr, ...] = ()
    section: str | None = None      # wikiHow method/part title, if any
    missing_roles: tuple[tuple[str, ...], ...] = ()   # per instruction: required roles still unfilled


@dataclass(frozen=True)
class FormalHowTo:
    """``(methodForAction (task args) (actionSequence (TheList action1 ... actionN)))``."""

    title: str
    task: str                                   # task concept, e.g. "SettingATable" / "ArrangingObjects"
    task_args: tuple[ObjectInstance, ...] = ()  # e.g. (table1,)
    actions: tuple[ActionInstance, ...] = ()
    steps: tuple[ImportedStep, ...] = ()
    failures: tuple[ImportFailure, ...] = ()
    source: str | None = None                   # URL, file path or "text:<sha256>"

    @property
    def missing(self) -> dict[str, tuple[str, ...]]:
        """Action id -> required roles still missing (the completeness check's answer)."""
        return {a.id: a.missing_roles for a in self.actions if a.missing_roles}
