"""Word senses (paper 001, section 3.2): a WordNet 3.0 synset and an ontology concept per word.

The disambiguator follows the paper's observation that a verb's sense is tied to its
prepositions ("take ... from" is TakingSomething, "take ... to" is PuttingSomethingSomewhere) and
to its objects.  A candidate sense is scored by

* learned counts (``data/sense_counts.json``, made by :func:`train` from annotated how-tos,
  ``sense_counts.py``): how often the lemma had this sense, and for verbs with each preposition
  and kind of landmark ("to" a setting, "to" a thing);
* whether WordNet's sense maps to a household concept at all (``app.kb.mapping``): nouns that name
  household things and verbs that name actions the robot knows are preferred;
* for nouns with several household senses, the context (``sense_context.py``): the instruction's
  and the how-to's words reweight the learned counts, so a pot among plants is a flowerpot; and
  the chosen verb's selectional preference ("drink the coffee": a beverage);
* for verbs, the original importer's statistics (``app.kb.disambiguation_data``): how often the
  sense's action concept occurred with these prepositions; the ontology's completeness check
  (a sense whose action has all its required roles filled is preferred: "set the table" without a
  goal is arranging, not putting) and its selectional preferences ("bring the cup to the table"
  is no change of state); WordNet's sentence frames (a sense without a direct object in any frame
  does not fit "move the chair");
* WordNet's sense order (its frequency ranking) as the prior.

The action concept of a sense is its synset's first concept, or the one the verb names ("thaw"
is Thawing though WordNet files it with "melt").
"""
from __future__ import annotations

import functools
import math
import re
from dataclasses import replace

from app.importer.complements import CONTINUING
from app.importer.lexicon import DIRECTIONS, PHYSICAL, phrase_words, verb_stem, visible_mark
from app.importer.sense_context import ContextModel, context_words
from app.importer.sense_counts import COUNTS_PATH, STUFF, SenseCounts, concept_kind, prep_key, train
from app.importer.types import Instr, Obj, Prep, Word

__all__ = ["COUNTS_PATH", "SenseCounts", "SenseDisambiguator", "train"]

_MENTAL = {"verb.emotion", "verb.cognition", "verb.perception", "verb.stative", "verb.communication", "verb.social"}
_CHECKING = "CheckingWhetherConditionObtains"    # the one thinking a robot does: finding out whether something holds
_SUPPORT_VERBS = frozenset({"have", "take", "give", "get", "make", "spend"})    # "have fun", "give it a try"
_ABSTRACT = {"noun.act", "noun.event", "noun.feeling", "noun.cognition", "noun.time",
             "noun.motive"}    # what no robot can act on
# a landmark of one of these kinds that names nothing of the household is no place: "check for
# doneness", "move the chairs out of the way", "sprinkle with salt for a tangy option"
_NO_PLACE = _ABSTRACT | {"noun.attribute", "noun.state", "noun.communication", "noun.relation", "noun.process",
                         "noun.quantity", "noun.shape"}
# what a "with" phrase names when it is a tool and no part of a thing: utensils, cleaning things, cloths, hands
_INSTRUMENTS = ("HandTool", "CleaningDevice", "Cloth", "Appendage-AnimalBodyPart")
_W_LEARNED, _W_MAPPED, _W_PREP, _W_COMPLETE = 3.0, 1.5, 1.0, 0.8
_ALPHA = 2.0    # weight of the base rate in the smoothed preposition evidence
_W_FRAME = 1.0  # a sense without a transitive sentence frame, used with a direct object
_W_INCORPORATE, _ADDING = 4.0, "AddingSth"   # "stir in the butter" (a particle "in", no place): adding
_MIXING = ("Mixing", "Stirring")                # ... by a way of mixing ("whisk in", "beat in", "fold in")
_W_EXAMPLE = 1.0    # the object is a word of the sense's WordNet examples
_W_FLIP, _FLIPPING = 2.0, "FlippingAnObject"     # "turn the stool upside down": the sense that turns it over
_W_PREF = 1.5   # a misfit of the ontology's selectional preferences (the action's usual objects, goals)
_W_SEL = 1.0    # a noun sense that fits what the chosen verb sense usually acts on
_W_MASS = 2.0   # a substance sense of a noun written in the plural
_NOUN_ALPHA = 1.0   # pseudo-annotations of each household sense of a noun ...
_GAMMA = 2.0        # ... reweighted by exp(_GAMMA * context fit) (1.5 until dev34: a neti pot tipped a
                    # pot among plants into a cooking pot; 2.0 scores the same on all 35 dev sets)
_QUALITY_ENDINGS = ("ness", "ity")
_KIND = 0.5         # a sense whose nearest hypernym is a household thing counts half as one linked itself


@functools.lru_cache(maxsize=8192)
def _example_words(wn, synset: str) -> frozenset[str]:
    return frozenset(re.findall(r"[a-z]+", " ".join(wn.synset(synset).examples()).lower()))


def _gerunds(verb: str) -> set[str]:
    """The -ing forms English spelling allows: store -> storing, mop -> mopping, lie -> lying."""
    forms = {verb + "ing"}
    if verb.endswith("ie"):
        forms.add(verb[:-2] + "ying")
    elif verb.endswith("e") and not verb.endswith("ee"):
        forms.add(verb[:-1] + "ing")
    if len(verb) > 2 and verb[-1] not in "aeiouwxy" and verb[-2] in "aeiou" and verb[-3] not in "aeiou":
        forms.add(verb + verb[-1] + "ing")
    return forms


_VERB_HYPERNYM_STEPS = 2


class SenseDisambiguator:
    """Chooses synsets and concepts for the words of an ``Instr``."""

    def __init__(self, wordnet, mapping, ontology, stats, counts: SenseCounts | None = None) -> None:
        self.wn, self.mapping, self.onto, self.stats = wordnet, mapping, ontology, stats
        self.counts = counts if counts is not None else SenseCounts.load()
        self.context = ContextModel(wordnet, mapping, ontology, self.counts.noun_context)
        self._noun_cache: dict[tuple, Word] = {}
        self._frames: dict[str, bool] = {}

    def use_counts(self, counts: SenseCounts) -> None:
        """Switch to other learned counts (cross-validation); cached noun senses are dropped."""
        self.counts = counts
        self.context = ContextModel(self.wn, self.mapping, self.onto, counts.noun_context)
        self._noun_cache.clear()

    def begin_howto(self, texts) -> None:
        """The title and steps of the how-to about to be annotated: context for noun senses."""
        self.context.set_howto(texts)
        self._noun_cache.clear()

    # --- nouns ----------------------------------------------------------------------------

    def concept(self, synset: str | None) -> str | None:
        if synset is None:
            return None
        concept = self.mapping.concept_for_synset(synset, wordnet=self.wn)
        return concept if concept and self.onto.has_class(concept) else None

    def _household(self, synset: str) -> bool:
        direct = self.mapping.concepts_for_synset(synset)
        return bool(direct) and self.onto.has_class(direct[0]) and self.onto.is_household(direct[0])

    def noun(self, lemma: str, local: tuple[str, ...] = (), prefer: tuple[str, ...] = (), plural: bool = False) -> Word:
        """The noun's sense: learned counts, household concepts, WordNet's order.  Each household
        sense gets ``_NOUN_ALPHA`` pseudo-annotations (half for a sense right under a household
        class: "doormat" the mat), so one how-to's baster bulb doesn't make every later bulb one;
        when several senses name household things, these smoothed counts are reweighted by how
        well each fits the instruction's words ``local`` and the how-to's (``sense_context.py``),
        so a pot among soil and plants is a flowerpot even if the training how-tos only ever
        cooked in pots.  ``prefer``: classes the verb's action usually acts on ("drink the
        coffee" is the beverage).  A noun written in the plural is no mass: "dry the glasses" are
        drinking glasses, not the material."""
        key = (lemma, local, prefer, plural)
        if key in self._noun_cache:
            return self._noun_cache[key]
        cands = [s.name() for s in self.wn.synsets(lemma, "n")]
        household = {name: 1.0 if self._household(name) else _KIND * self._household_kind(name) for name in cands}
        homes = [name for name in cands if household[name]]
        fits = self.context.fits(lemma, homes, local) if len(homes) >= 2 else {}
        row = self.counts.noun.get(lemma, {})
        # (no context makes a mass of a plural: "dry the glasses with a towel" are no glass panes)
        weights = {n: (row.get(n, 0) + _NOUN_ALPHA * household[n]) * math.exp(_GAMMA * (
            0.0 if plural and self.wn.synset(n).lexname() == "noun.substance" else fits.get(n, 0.0))) for n in cands}
        total = sum(weights.values())
        learned = {n: w / total if total else 0.0 for n, w in weights.items()}
        scored = []
        for rank, name in enumerate(cands):
            score = _W_LEARNED * learned[name] + _W_MAPPED * household[name] + 1.0 / (rank + 1)
            if plural and self.wn.synset(name).lexname() == "noun.substance":
                score -= _W_MASS
            if prefer and household[name]:
                concept = self.concept(name)
                score += _W_SEL * (concept is not None and any(self.onto.is_a(concept, c) for c in prefer))
            scored.append((score, -rank, name))
        scored.sort(reverse=True)
        ranked = tuple(n for _, _, n in scored)
        best = ranked[0] if ranked else None
        word = Word(lemma, "NOUN", best, self.concept(best), ranked, plural)
        self._noun_cache[key] = word
        return word

    def obj(self, o: Obj, local: tuple[str, ...] = (), prefer: tuple[str, ...] = ()) -> Obj:
        o = self._decompose(o, local)
        noun = self.noun(o.noun.lemma, local, prefer, o.noun.plural)
        if noun.synset:
            noun = replace(noun, concept=self._concept_for_modifiers(noun, o.adjectives))
        return replace(o, noun=noun, preps=tuple(self.prep(p, local) for p in o.preps))

    def _decompose(self, o: Obj, local: tuple[str, ...] = ()) -> Obj:
        """ "fresh water": a compound of a mere adjective (no noun sense) and a noun, whose sense is a
        kind of the noun's with the same concept, names nothing the robot tells apart -- the thing
        is the noun with an adjective ("wooden spoon" is a WoodenSpoon and stays one)."""
        modifier, _, head = o.noun.lemma.rpartition("_")
        if not modifier or "_" in modifier or self.wn.synsets(modifier, "n") or not self.wn.synsets(modifier, "a"):
            return o
        whole, part = self.noun(o.noun.lemma, local), self.noun(head, local)
        if whole.concept is None or whole.concept != part.concept or part.synset is None:
            return o
        kinds = {h.name() for s in self.wn.synsets(o.noun.lemma, "n") for h in s.closure(lambda x: x.hypernyms())}
        if part.synset not in kinds:
            return o
        return replace(o, noun=Word(head, "NOUN"), adjectives=(modifier, *o.adjectives))

    def _concept_for_modifiers(self, noun: Word, modifiers: tuple[str, ...]) -> str | None:
        """Among the concepts of a synset, the one the modifiers ask for: a "dishwasher rack" is a
        RackOfDishwasher, an "oven rack" or a "drying rack" is not (it names another whole); a
        bare "rack" is the dishwasher's in a how-to about the dishwasher."""
        concepts = [c for c in self.mapping.concepts_for_synset(noun.synset) if self.onto.has_class(c)]
        if len(concepts) < 2:
            return noun.concept
        words = {c: [w.lower() for w in re.findall(r"[A-Z][a-z]+", c)] for c in concepts}
        wanted = {m for mod in modifiers for m in mod.split("_")}
        for c in concepts:
            if wanted & set(words[c]):
                return c
        if not modifiers:   # no modifier says which: the how-to may ("the rack" of loading a dishwasher)
            head = set(noun.lemma.split("_"))
            for c in concepts:
                if any(w not in head and self.context.stems(w) & self.context.howto for w in words[c]):
                    return c
        head = set(noun.lemma.split("_"))
        for c in concepts:
            if not any(w not in head and self.onto.has_class(w.capitalize()) for w in words[c]):
                return c
        return noun.concept

    def prep(self, p: Prep, local: tuple[str, ...] = (), prefer: tuple[str, ...] = ()) -> Prep:
        return replace(p, objects=tuple(self.obj(o, local, prefer) for o in p.objects))

    # --- verbs ----------------------------------------------------------------------------

    def verb(self, ins: Instr, objects: tuple[Obj, ...], annotated_preps: tuple[Prep, ...] = ()) -> Word:
        lemma = ins.verb.lemma
        # ("take the bed outside": a direction is where the thing goes, as "to the yard" says)
        preps = [p.word for p in ins.preps] + (["to"] if ins.particle in DIRECTIONS else []) or [""]
        by_word = {p.word: p for p in annotated_preps}
        keys = [prep_key(p, concept_kind(self.onto, by_word[p].objects[0].noun.concept)
                         if p in by_word and by_word[p].objects else None) for p in preps]
        filled = self._filled_slots(ins, objects, annotated_preps)
        # a particle "in" with no place where the thing goes: it is worked into what is there
        incorporated = ins.particle == "in" and bool(objects) and not any(p.word in ("in", "into") for p in ins.preps)
        cands = [s.name() for s in self.wn.synsets(verb_stem(self.wn, lemma), "v")]
        # ("whisk in the sugar", "fold in the chocolate": no sense adds, so the one that mixes does)
        working_in = [n for n in cands if self._incorporates(n, (_ADDING,))] or [
            n for n in cands if self._incorporates(n, _MIXING)] if incorporated else []
        # a preposition with its landmark's kind; one with no landmark ("take it outside": a "to"
        # with none) backs off to the preposition's own counts where the bare one was never seen
        by_kind, by_prep = self.counts.verb_prep_kind.get(lemma), self.counts.verb_prep.get(lemma, {})
        # (and, where no preposition speaks, the kind of the first thing acted on: "make the bed" tidies)
        by_object = self.counts.verb_object_kind.get(lemma)
        object_kind = concept_kind(self.onto, objects[0].noun.concept) if objects and by_object else None
        # (stuff is a kind of thing: a "with" or "to" stuff never seen with the verb counts as a thing,
        # "take the coats to the cleaner/Stuff" as "take ... to a thing")
        keys = [prep_key(p, "HouseholdObject") if by_kind is not None and k not in by_kind
                and k == prep_key(p, STUFF) else k for k, p in zip(keys, preps)]
        scored = []
        for rank, name in enumerate(cands):
            concept = self._action_concept(name, lemma)
            learned = self.counts.share(self.counts.verb, lemma, name)
            evidence = [self._given(by_prep, p, name, learned) if by_kind is None or k == p and k not in by_kind
                        else self._given(by_kind, k, name, learned) for k, p in zip(keys, preps)]
            if object_kind is not None and object_kind in by_object and preps == [""]:
                evidence.append(self._given(by_object, object_kind, name, learned))
            learned_prep = sum(evidence) / len(evidence)
            score = _W_LEARNED * learned_prep + 1.0 / (rank + 1)
            if concept is not None:
                score += _W_MAPPED + _W_PREP * self._prep_fit(concept, preps)
                # the ontology's completeness check as evidence: "set the table" (no goal) is not
                # putting something somewhere but arranging it
                score += _W_COMPLETE * (not self.onto.missing_roles(concept, filled))
                # what the action usually acts on: "bring the cup to the table" is no change of state
                score += _W_PREF * self.onto.preference_fit(concept, filled["object"], filled.get("goal", ()))
            if objects and not self._transitive(name):
                score -= _W_FRAME    # "move the chair" is not travelling: that sense takes no object
            if name in working_in:
                score += _W_INCORPORATE     # "stir in the butter": adding it by stirring
            if objects and self._exemplified(name, objects[0].noun.lemma):
                score += _W_EXAMPLE         # WordNet's own example: "make the bed" is make.v.27
            if ins.posture is not None and concept is not None and self.onto.has_class(_FLIPPING) \
                    and self.onto.is_a(concept, _FLIPPING):
                score += _W_FLIP            # "turn the jeans inside out": over, not round
            scored.append((score, -rank, name))
        scored.sort(reverse=True)
        ranked = tuple(n for _, _, n in scored)
        best = ranked[0] if ranked else None
        concept = self._verb_concept(best, lemma, ins.complement is None) if best else None
        if incorporated and best and self._incorporates(best, (_ADDING, *_MIXING)):
            concept = next((c for c in self._action_concepts(best) if self.onto.is_a(c, _ADDING)), _ADDING)
        return Word(lemma, "VERB", best, concept, ranked)

    def _exemplified(self, synset: str, noun: str) -> bool:
        """The sense's WordNet examples use the noun ("make the bed", "set the table")."""
        head = noun.rsplit("_", 1)[-1]
        return bool({head, f"{head}s", f"{head}es"} & _example_words(self.wn, synset))

    @staticmethod
    def _given(table: dict, key: str, synset: str, prior: float) -> float:
        """The sense's share among the verb's annotations with this preposition key, smoothed
        towards its share among all the verb's annotations (the prior) by one pseudo-count: a key
        seen twice with a sense outweighs a prior learned from other keys ("set the timer" with no
        place is setting a device, though most settings are puttings).  The verb sense is tied to
        its prepositions, as paper 001's disambiguator has it."""
        row = table.get(key) or {}
        if not row:
            return prior / 2    # (a key never seen says nothing: the prior, at half weight)
        return (row.get(synset, 0) + prior) / (sum(row.values()) + 1)

    def _incorporates(self, synset: str, kinds: tuple[str, ...]) -> bool:
        return any(self.onto.is_a(c, k) for c in self._action_concepts(synset) for k in kinds)

    def _action_concepts(self, synset: str) -> list[str]:
        return [c for c in self.mapping.concepts_for_synset(synset) if self.onto.has_class(c) and self.onto.is_action(c)]

    def _verb_concept(self, synset: str, lemma: str, fallback: bool = True) -> str | None:
        """The sense's action concept, or its closest hypernym's (at most ``_VERB_HYPERNYM_STEPS``
        up): "buff" (polish and make shiny) is a way of polishing, "tap" (strike lightly) of
        touching.  Only the chosen sense falls back; the ranking above counts direct links alone.
        No fallback where a complement names the action ("pat the potatoes dry" is drying)."""
        concept = self._action_concept(synset, lemma)
        frontier, seen = [self.wn.synset(synset)], set()
        for _ in range(_VERB_HYPERNYM_STEPS if fallback else 0):
            if concept is not None:
                break
            frontier = sorted({h for s in frontier for h in s.hypernyms()} - seen, key=lambda s: s.name())
            seen.update(frontier)
            for hyper in frontier:
                concept = concept or self._action_concept(hyper.name(), hyper.lemmas()[0].name())
        return concept

    def _filled_slots(self, ins: Instr, objects: tuple[Obj, ...], preps: tuple[Prep, ...]) -> dict[str, list]:
        slots: dict[str, list] = {"object": [o.noun.concept for o in objects]}
        for p in preps:
            spec = self.onto.preposition(p.word)
            kind = spec.kind if spec is not None else None
            slot = {"source": "source", "instrument": "instrument"}.get(kind, "goal" if kind in ("goal", "destination", "level") else None)
            if slot:
                slots.setdefault(slot, []).extend(o.noun.concept for o in p.objects)
        if ins.particle in DIRECTIONS:
            slots.setdefault("goal", []).append(None)     # "take the bed outside": it goes somewhere
        slots["amount"] = [None for _ in ins.quantities]
        slots["duration"] = [None] if ins.time else []
        slots["condition"] = [None] if ins.condition else []
        return slots

    def _action_concept(self, synset: str, lemma: str | None = None) -> str | None:
        """The synset's first action concept -- or, among its concepts, the one the verb itself
        names, unless that is broader: "thaw" is Thawing and "melt" Melting though WordNet files
        both under one synset, "mop" is MoppingAFloor, "store" Storing; "take up" (a way to
        scoop) stays Scooping rather than the broader TakingSomething."""
        concepts = self._action_concepts(synset)
        if not concepts:
            return None
        if lemma:
            forms = _gerunds(verb_stem(self.wn, lemma.split("_")[0]))    # ("rehang": hanging)
            for c in concepts:
                words = {w.lower() for w in re.findall(r"[A-Z][a-z]+", c)}
                if words & forms and (c == concepts[0] or not self.onto.is_a(concepts[0], c)):
                    return c
        return concepts[0]

    def _transitive(self, synset: str) -> bool:
        """Whether one of WordNet's sentence frames of the sense has a direct object
        ("Somebody ----s something"): "travel" has none, "move" (cause to move) has."""
        if synset not in self._frames:
            lemma = self.wn.synset(synset).lemmas()[0]
            self._frames[synset] = any({"something", "somebody"} & set(f.split()[2:])
                                       for f in lemma.frame_strings())
        return self._frames[synset]

    def _prep_fit(self, concept: str, preps: list[str]) -> float:
        # P(preposition | action), smoothed towards the overall P(preposition): an action the
        # statistics never saw gets the base rate, a seen one its own evidence
        counts = self.stats.preposition_counts(concept)
        total = sum(counts.values())
        return sum((counts.get(p, 0) + _ALPHA * self._base_rate(p)) / (total + _ALPHA) for p in preps) / len(preps)

    def _base_rate(self, prep: str) -> float:
        totals, n = self.stats.preposition_totals, max(self.stats.instructions, 1)
        if prep == "":
            return max(n - sum(totals.values()), 1) / n
        return max(totals.get(prep, 0), 0.5) / n

    # --- instructions ---------------------------------------------------------------------

    def _abstract(self, synset: str | None) -> bool:
        return synset is not None and self.wn.synset(synset).lexname() in _ABSTRACT

    def annotate(self, ins: Instr) -> Instr:
        """Senses of the nouns (in their context), the verb, then once more the nouns the verb's
        action has a preference for, and the verb again with them."""
        local = tuple(sorted(set(context_words(ins))))
        objects = tuple(self.obj(o, local) for o in ins.objects)
        preps = tuple(self.prep(p, local) for p in ins.preps)
        verb = self.verb(ins, objects, preps)
        if verb.concept is not None:
            want_object, want_goal = self.onto.preferences(verb.concept)
            if want_object or want_goal:
                objects = tuple(self.obj(o, local, want_object) for o in ins.objects)
                preps = tuple(self.prep(p, local, want_goal if self._is_goal(p) else ()) for p in ins.preps)
                verb = self.verb(ins, objects, preps)
        preps = self._lift_instruments(tuple(p for p in preps if not self._no_place(p)))
        if ins.verb.lemma in CONTINUING and ins.complement is not None and ins.complement.pos == "VERB":
            # "keep whisking": the sense of keeping on (the one "keep" and "continue" share), the
            # action of the whisking
            acting = self.verb(replace(ins, verb=Word(ins.complement.lemma, "VERB")), objects, preps)
            on = next((s.name() for s in self.wn.synsets(ins.verb.lemma, "v")
                       if CONTINUING <= set(s.lemma_names())), verb.synset)
            verb = replace(verb, synset=on, concept=acting.concept)
        return replace(ins, verb=verb, objects=objects, preps=preps, action=verb.concept)

    def _lift_instruments(self, preps: tuple[Prep, ...]) -> tuple[Prep, ...]:
        """"Scoop the flesh into a bowl with a large spoon": the parser hung the tool on the
        landmark, but a bowl has no spoon -- a tool, a cloth or a hand is what the action uses.
        And the other way round: "put it in a container with a lid" -- a part, right behind the
        goal, is the container's."""
        for k in range(1, len(preps)):
            goal, part = preps[k - 1], preps[k]
            if part.word == "with" and self._is_goal(goal) and goal.objects and part.objects and all(
                    self._part(o.noun.concept) and not self._instrument(o.noun.concept) for o in part.objects):
                last = goal.objects[-1]
                goal = replace(goal, objects=goal.objects[:-1] + (replace(last, preps=last.preps + (part,)),))
                return preps[:k - 1] + (goal,) + preps[k + 1:]
        if any(p.word in ("with", "using") for p in preps):
            return preps
        for k, p in enumerate(preps):
            for j, o in enumerate(p.objects):
                tool = next((q for q in o.preps if q.word == "with" and q.objects
                             and all(self._instrument(x.noun.concept) for x in q.objects)), None)
                if tool is not None:    # the first tool found is the action's, the landmark keeps the rest
                    held = replace(o, preps=tuple(q for q in o.preps if q is not tool))
                    p = replace(p, objects=p.objects[:j] + (held,) + p.objects[j + 1:])
                    return preps[:k] + (p,) + preps[k + 1:] + (tool,)
        return preps

    def _part(self, concept: str | None) -> bool:
        return concept is not None and self.onto.has_class(concept) and self.onto.is_a(concept, "PhysicalPartOfObject")

    def _instrument(self, concept: str | None) -> bool:
        return concept is not None and self.onto.has_class(concept) and any(
            self.onto.is_a(concept, c) for c in _INSTRUMENTS if self.onto.has_class(c))

    def _no_place(self, p: Prep) -> bool:
        """Every landmark is abstract, and no sense of its word names a household thing (directly or
        through a hypernym: "the gaps between the cheeses" are spaces)."""
        # ("check for doneness": a word WordNet lacks that is built as a quality -- "-ness" -- names none)
        return bool(p.objects) and all(
            not visible_mark(self.wn, o.noun.lemma) and (
            o.noun.synset is None and o.noun.lemma.endswith(_QUALITY_ENDINGS) or
            o.noun.synset is not None and self.wn.synset(o.noun.synset).lexname() in _NO_PLACE
            and not any(self._household(c) or self._household_kind(c) or self.wn.synset(c).lexname() in ("noun.artifact", "noun.object")
                        for c in o.noun.candidates[:3])) for o in p.objects)

    def _household_kind(self, synset: str) -> bool:
        """A kind of a household thing right above it ("opening" under "space")."""
        link = self.mapping.link(synset, wordnet=self.wn)
        return link is not None and link.steps <= 1 and self.onto.has_class(link.concept) and self.onto.is_household(link.concept)

    def _is_goal(self, p: Prep) -> bool:
        spec = self.onto.preposition(p.word)
        return spec is not None and spec.kind in ("goal", "destination", "level")

    def _touchable(self, lemma: str) -> bool:
        return any(s.lexname() in PHYSICAL for s in self.wn.synsets(lemma, "n"))

    def _household_thing(self, concept: str | None) -> bool:
        return concept is not None and self.onto.has_class(concept) and self.onto.is_a(concept, "HouseholdObject")

    def is_command(self, ins: Instr) -> bool:
        """An instruction names an action: a verb WordNet knows that is not a bare verb of feeling or
        thinking ("Enjoy!", "Remember that ...", "Reflect."), nor a verb of feeling with an object
        ("Enjoy your work") unless its sense maps to an action concept."""
        if not ins.verb.candidates:
            return False
        lexname = self.wn.synset(ins.verb.candidates[0]).lexname()
        mapped = any(self._action_concept(c, ins.verb.lemma) for c in ins.verb.candidates[:3])
        bare = not (ins.objects or ins.preps or ins.time or ins.quantities)
        if ins.objects and not ins.preps and ins.verb.lemma in _SUPPORT_VERBS and all(
                self._abstract(o.noun.synset) and not self._household_thing(o.noun.concept)
                                                 and not self._touchable(o.noun.lemma) for o in ins.objects):
            # "have fun cooking", "take your time": a support verb whose noun names no thing is no
            # action (a receipt is one, and so is a centerpiece, whose first sense is "the most
            # important feature"); other verbs act on what they name ("pick a calm moment", "repeat
            # the treatment", "adjust the flavor", as the golds annotate them)
            return False
        if bare and ins.complement is not None and mapped:
            return True     # "check if the potatoes are done": what is checked is the clause
        if lexname == "verb.body" and not mapped:
            return False    # the reader's own body ("relax", "sit back", "stretch your legs"): advice, no robot action
        if ins.verb.lemma in phrase_words()["reader_body"] and ins.objects and not ins.preps and all(
                [s.lexname() for s in self.wn.synsets(o.noun.lemma, "n")[:1]] == ["noun.body"] for o in ins.objects):
            return False    # "stretch your legs", whatever sense of "stretch" the annotations favour (a
            #                 hand rested on a thing is placed: "rest your hand on top of the lid")
        if bare and lexname == "verb.cognition":
            # ("lift the lid and check", "then check for doneness": a check the robot can make;
            # "remember", "reflect" are the reader's)
            return any(self.onto.is_a(c, _CHECKING) for s in ins.verb.candidates[:1] for c in self._action_concepts(s))
        if bare:
            return lexname != "verb.emotion" and (mapped or lexname not in _MENTAL)
        return mapped or lexname != "verb.emotion"


def is_blind(gold_path: str) -> bool:
    """The gold file's folder is a blind test set: its README's title says BLIND."""
    from pathlib import Path

    readme = Path(gold_path).resolve().parent / "README.md"
    if not readme.is_file():
        return False
    first = readme.read_text(encoding="utf-8").split("\n", 1)[0]
    return "BLIND" in first


def main(argv: list[str] | None = None) -> None:
    """``python -m app.importer.senses GOLD.jsonl [...]``: rebuild ``data/sense_counts.json``.  The
    shipped file is learned from the development gold: ``../shared/data/howtos/comp_ehow``,
    ``tests/fixtures/importer/heldout``, ``dev2`` to ``dev21`` and ``dev23`` to ``dev38`` -- never from a blind set
    (``heldout2`` and later: refused, by the first line of the README beside the gold file)."""
    import sys

    from app.importer.evaluate import read_gold

    paths = argv if argv is not None else sys.argv[1:]
    blind = [p for p in paths if is_blind(p)]
    if blind:
        raise SystemExit(f"{', '.join(blind)}: blind test set(s) (README says BLIND): never train on them")
    counts = SenseCounts()
    for path in paths:
        counts = train(read_gold(path), counts)
    counts.save()
    print(f"{COUNTS_PATH}: {len(counts.verb)} verbs, {len(counts.noun)} nouns")


if __name__ == "__main__":
    main()
