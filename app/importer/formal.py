"""Formal instructions (paper 001, section 3.3): ``Instr`` -> ``ActionInstance`` in the ontology.

Each instruction becomes an instance of its action concept (refined by what it acts on: putting
dishes into a dishwasher is ``LoadingADishwasher``) with ``objectActedOn``, ``purposeOf-Generic``
spatial relations from the ontology's preposition table, ``fromLocation``, ``deviceUsed``,
amounts and a duration.  The completeness check asks the ontology which required roles are still
unfilled; the failure check names why an instruction could not enter the knowledge base, with
the paper's causes (missing WordNet entry, missing concept mapping).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Callable

from app.importer.complements import CONTINUING, LETTING
from app.importer.types import (ActionInstance, ImportFailure, Instr, Obj, ObjectInstance,
                                SpatialRelation)

GENERIC_TASK = "Event"      # the ontology's root of actions: a how-to whose title names no action


@dataclass
class InstanceRegistry:
    """One instance per thing in a how-to: "the pot" in step 4 and step 5 is the same ``pot1``."""

    objects: dict[tuple[str, str | None], ObjectInstance] = field(default_factory=dict)
    counters: dict[str, int] = field(default_factory=dict)

    def new_id(self, lemma: str) -> str:
        base = re.sub(r"[^a-z0-9]", "", lemma.lower()) or "x"
        self.counters[base] = self.counters.get(base, 0) + 1
        return f"{base}{self.counters[base]}"

    def instance(self, o: Obj) -> ObjectInstance:
        part_of = None
        for p in o.preps:
            if p.word == "of" and p.objects:
                part_of = self.instance(p.objects[0])
        key = (o.noun.lemma, part_of.id if part_of else None)
        if key not in self.objects:
            self.objects[key] = ObjectInstance(
                id=self.new_id(o.noun.lemma), concept=o.noun.concept, lemma=o.noun.lemma,
                synset=o.noun.synset, properties=o.adjectives, part_of=part_of)
        found = self.objects[key]
        if o.coref:
            return ObjectInstance(found.id, found.concept, found.lemma, found.synset, found.properties,
                                  found.part_of, coref=True)
        return found


class FormalBuilder:
    """Builds the ``actionSequence`` of a how-to against the ontology."""

    def __init__(self, ontology) -> None:
        self.onto = ontology
        self.registry = InstanceRegistry()
        self._action_counts: dict[str, int] = {}

    def action_concept(self, ins: Instr) -> str | None:
        """The instruction's (already refined) action concept, if the ontology knows it."""
        return ins.action if ins.action is not None and self.onto.has_class(ins.action) else None

    def action(self, ins: Instr, step_index: int, text: str) -> ActionInstance | None:
        concept = self.action_concept(ins)
        if concept is None:
            return None
        base = ins.verb.lemma.split("_")[0]
        self._action_counts[base] = self._action_counts.get(base, 0) + 1
        objects = tuple(self.registry.instance(o) for o in ins.objects)
        figure = objects[0] if objects else None
        purpose, source, instrument = [], [], []
        for p in ins.preps:
            spec = self.onto.preposition(p.word)
            grounds = [self.registry.instance(o) for o in p.objects]
            if spec is None or spec.kind in ("time",):
                continue
            if spec.kind == "source":
                source += grounds
            elif spec.kind == "instrument":
                instrument += grounds
            elif spec.relation is not None:
                purpose += [SpatialRelation(spec.relation, p.word, figure, g) for g in grounds]
        filled = {
            "object": [o.concept for o in objects],
            "goal": [r.ground.concept for r in purpose],
            "source": [o.concept for o in source],
            "instrument": [o.concept for o in instrument],
            "amount": [None for _ in ins.quantities],
            "duration": [None] if ins.time else [],
            "condition": [None] if ins.condition else [],
        }
        return ActionInstance(
            id=f"{base}{self._action_counts[base]}", concept=concept, verb=ins.verb,
            object_acted_on=objects, purpose=tuple(purpose), from_location=tuple(source),
            instrument=tuple(instrument), amounts=ins.quantities, duration=ins.time,
            negated=ins.negated, condition=ins.condition,
            missing_roles=self.onto.missing_roles(concept, filled), step_index=step_index, text=text)


_NOT_GOALS = frozenset({"source", "instrument", "time", "part"})
_REMOVING = "RemovingSomething"
_PUTTING = "PuttingSomethingSomewhere"
_ADDING = "AddingSth"
_TIPPING_IN = ("TiltingAnObject", "ThrowingAnObject")
_MOVING_SOMETHING = ("PuttingSomethingSomewhere", "PullingAnObject", "Moving", "LiftingAnObject", "PouringSomethingInto",
                     "PouringSomethingOnto")
LEFT_ALONE = "LeavingAsIs"


def refined_action(ontology, ins: Instr, noun_concept: Callable[[str], str | None]) -> str | None:
    """The action concept the objects and goals call for: putting dishes into a dishwasher is
    ``LoadingADishwasher``; turning on a kettle (or the top of a stove) ``TurningOnHeatingDevice``.
    Noun modifiers count as the whole they name ("stove" of "stove top")."""
    concept = ins.action if ins.action is not None and ontology.has_class(ins.action) else None
    if ins.complement is not None and (concept is None or ins.complement.pos == "VERB"):
        named = complement_action(ontology, ins)    # "let the potatoes cool": cooling
        if named is None and ins.complement.pos == "VERB" and ins.verb.lemma in LETTING and ontology.has_class(LEFT_ALONE):
            named = LEFT_ALONE      # "allow to stand", "let the dough rest": the thing is only left alone
        concept = named or concept
    if concept is None:
        return None
    if ins.particle in ("out", "off") and ontology.has_class(_REMOVING) and not any(
            getattr(ontology.preposition(p.word), "kind", "goal") in ("goal", "destination") for p in ins.preps) \
            and concept in _MOVING_SOMETHING:       # (not "hang the rag out", a way of putting)
        concept = _REMOVING     # "slide the plant out", "pour off the fat": moved out of where it was
    if ins.particle == "in" and concept in _TIPPING_IN and ontology.has_class(_ADDING) and not any(
            p.word in ("in", "into", "to") for p in ins.preps):
        concept = _ADDING       # "tip in the rice", "throw in the noodles": added to what is there
    objects = [o.noun.concept for o in ins.objects]
    objects += [noun_concept(a) for o in ins.objects for a in o.adjectives]
    objects += [p.noun.concept for o in ins.objects for q in o.preps if q.word == "of" for p in q.objects]
    # only where the thing ends up is a goal: "wipe the crumbs from the table with a sponge" has none
    places = [p for p in ins.preps if getattr(ontology.preposition(p.word), "kind", "goal") not in _NOT_GOALS]
    goals = [o.noun.concept for p in places for o in p.objects]
    goals += [noun_concept(a) for p in places for o in p.objects for a in o.adjectives]
    # ("on the bottom shelf of the fridge": the shelf is the fridge's, and so the goal is in the fridge)
    goals += [w.noun.concept for p in places for o in p.objects for q in o.preps if q.word == "of" for w in q.objects]
    tools = [o.noun.concept for p in ins.preps if getattr(ontology.preposition(p.word), "kind", None) == "instrument"
             for o in p.objects]
    return ontology.refine_action(concept, objects, goals, [p.word for p in places], tools, [p.word for p in ins.preps])


def complement_action(ontology, ins: Instr) -> str | None:
    """The action a complement names: the first of the word's three most frequent WordNet verb
    senses that is a change of state, a making or a contact (``verb.change``, ``verb.creation``,
    ``verb.contact``: "let the fish cook", "let the oil soak in") and maps to an action concept
    other than staying put.  The verb of a
    causative's small clause names the action whatever the causative's sense ("let the syrup cool"
    is cooling: "let" only lets it happen); a resulting state only where the verb names none ("pat
    the potatoes dry" is drying, "wipe it dry" wiping).  A complement that is no change ("let the
    dough rest", "let it sit") names no action: the thing is only left alone."""
    if ins.complement is None or ins.complement.pos not in ("VERB", "ADJ"):
        return None     # an embedded question names what is found out, not the action
    from app.kb.mapping import load_mapping
    from app.kb.wordnet import get_wordnet

    mapping = load_mapping()
    # ("keep whisking": keeping on is the gerund's action, whatever kind of verb it is)
    kept = ins.verb.lemma in CONTINUING and ins.complement.pos == "VERB"
    # ("let the glue set": what is let happen happens to the thing, nobody puts it anywhere)
    let = ins.verb.lemma in LETTING and ins.complement.pos == "VERB"
    for sense in get_wordnet().synsets(ins.complement.lemma, "v")[:3]:
        if sense.lexname() not in _COMPLEMENT_LEXNAMES and not kept:
            continue
        for concept in mapping.concepts_for_synset(sense.name()):
            if ontology.has_class(concept) and ontology.is_action(concept) and concept not in _KEEPING_STILL \
                    and not (let and ontology.is_a(concept, _PUTTING)):
                return concept
    return None


# verbs of change and making name what happens; so does a verb of contact ("let the oil soak in"),
# unless all it says is that the thing stays where it is ("let it sit", "let the dough rest")
_COMPLEMENT_LEXNAMES = frozenset({"verb.change", "verb.creation", "verb.contact"})
_KEEPING_STILL = frozenset({"Waiting", "Sitting", "Standing", "LyingDown", "Resting"})


def failures_of(ins: Instr, step_index: int, text: str, has_concept: bool) -> list[ImportFailure]:
    """Why ``ins`` cannot enter the knowledge base (empty when it can), as the paper counts.
    (A disambiguation error needs the right answer to be seen: ``evaluate.py`` counts those.)"""
    words = [ins.verb] + [o.noun for o in ins.objects] + [o.noun for p in ins.preps for o in p.objects]
    no_entry = [w.lemma for w in words if not w.candidates]
    if no_entry:
        return [ImportFailure("missing_wordnet_entry", step_index, text, ", ".join(no_entry))]
    unmapped = [w.lemma for w in words[1:] if w.concept is None]
    if not has_concept:
        unmapped.insert(0, ins.verb.lemma)
    if unmapped:
        return [ImportFailure("missing_concept_mapping", step_index, text, ", ".join(unmapped))]
    return []


def task_of(title_instructions: list[Instr], builder: FormalBuilder) -> tuple[str, tuple[ObjectInstance, ...]]:
    """``methodForAction`` head from the title ("Set a Table" -> the concept of setting with table1)."""
    for ins in title_instructions:
        concept = builder.action_concept(ins)
        if concept is not None:
            return concept, tuple(builder.registry.instance(o) for o in ins.objects)
    return GENERIC_TASK, ()
