"""Word senses (paper 001, section 3.2): a WordNet 3.0 synset and an ontology concept per word.

The disambiguator follows the paper's observation that a verb's sense is tied to its
prepositions ("take ... from" is TakingSomething, "take ... to" is PuttingSomethingSomewhere) and
to its objects.  A candidate sense is scored by

* learned counts (``data/sense_counts.json``, made by :func:`train` from annotated how-tos):
  how often the lemma had this sense, overall and with each preposition;
* whether WordNet's sense maps to a household concept at all (``app.kb.mapping``): nouns that name
  household things and verbs that name actions the robot knows are preferred;
* for verbs, the original importer's statistics (``app.kb.disambiguation_data``): how often the
  sense's action concept occurred with these prepositions; and the ontology's completeness check:
  a sense whose action has all its required roles filled by the objects and landmarks (with the
  roles' ranges) is preferred ("set the table" without a goal is arranging, not putting);
* WordNet's sense order (its frequency ranking) as the prior.
"""
from __future__ import annotations

import json
import re
from collections import defaultdict
from dataclasses import replace
from pathlib import Path
from typing import Iterable, Mapping

from app.importer.types import Instr, Obj, Prep, Word

COUNTS_PATH = Path(__file__).with_name("data") / "sense_counts.json"
_MENTAL = {"verb.emotion", "verb.cognition", "verb.perception", "verb.stative", "verb.communication", "verb.social"}
_ABSTRACT = {"noun.act", "noun.event", "noun.feeling", "noun.cognition", "noun.communication", "noun.time",
             "noun.motive"}    # what no robot can act on
_W_LEARNED, _W_MAPPED, _W_PREP, _W_COMPLETE = 3.0, 1.5, 1.0, 0.8
_ALPHA = 2.0    # weight of the base rate in the smoothed preposition evidence


class SenseCounts:
    """Counts learned from annotated instructions: lemma -> synset (-> preposition) -> n."""

    def __init__(self, data: Mapping | None = None) -> None:
        data = data or {}
        self.noun: dict[str, dict[str, int]] = defaultdict(dict, data.get("noun", {}))
        self.verb: dict[str, dict[str, int]] = defaultdict(dict, data.get("verb", {}))
        self.verb_prep: dict[str, dict[str, dict[str, int]]] = defaultdict(dict, data.get("verb_prep", {}))

    @classmethod
    def load(cls, path: Path = COUNTS_PATH) -> "SenseCounts":
        if not path.is_file():
            return cls()
        return cls(json.loads(path.read_text(encoding="utf-8")))

    def save(self, path: Path = COUNTS_PATH) -> None:
        data = {"noun": self.noun, "verb": self.verb, "verb_prep": self.verb_prep}
        path.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n", encoding="utf-8")

    def add(self, table: dict, lemma: str, synset: str, n: int = 1) -> None:
        row = table.setdefault(lemma, {})
        row[synset] = row.get(synset, 0) + n

    def share(self, table: dict, lemma: str, synset: str) -> float:
        row = table.get(lemma) or {}
        total = sum(row.values())
        return row.get(synset, 0) / total if total else 0.0


def train(gold_records: Iterable[Mapping], counts: SenseCounts | None = None) -> SenseCounts:
    """Count the annotated senses of gold records (the format of ``eval/GOLD_FORMAT.md``)."""
    counts = counts or SenseCounts()
    for record in gold_records:
        for ins in record.get("instructions", []):
            verb = ins["verb"]
            if verb.get("synset"):
                counts.add(counts.verb, verb["lemma"], verb["synset"])
                for p in ins.get("preps", []) or [{"prep": ""}]:
                    counts.verb_prep.setdefault(verb["lemma"], {})
                    counts.add(counts.verb_prep[verb["lemma"]], p["prep"], verb["synset"])
            nouns = list(ins.get("objects", [])) + [o for p in ins.get("preps", []) for o in p["objects"]]
            for o in nouns:
                if o.get("synset"):
                    counts.add(counts.noun, o["lemma"], o["synset"])
    return counts


class SenseDisambiguator:
    """Chooses synsets and concepts for the words of an ``Instr``."""

    def __init__(self, wordnet, mapping, ontology, stats, counts: SenseCounts | None = None) -> None:
        self.wn, self.mapping, self.onto, self.stats = wordnet, mapping, ontology, stats
        self.counts = counts if counts is not None else SenseCounts.load()
        self._noun_cache: dict[str, Word] = {}

    def use_counts(self, counts: SenseCounts) -> None:
        """Switch to other learned counts (cross-validation); cached noun senses are dropped."""
        self.counts = counts
        self._noun_cache.clear()

    # --- nouns ----------------------------------------------------------------------------

    def concept(self, synset: str | None) -> str | None:
        if synset is None:
            return None
        concept = self.mapping.concept_for_synset(synset, wordnet=self.wn)
        return concept if concept and self.onto.has_class(concept) else None

    def noun(self, lemma: str) -> Word:
        if lemma in self._noun_cache:
            return self._noun_cache[lemma]
        cands = [s.name() for s in self.wn.synsets(lemma, "n")]
        scored = []
        for rank, name in enumerate(cands):
            direct = self.mapping.concepts_for_synset(name)
            household = bool(direct) and self.onto.has_class(direct[0]) and self.onto.is_household(direct[0])
            score = (_W_LEARNED * self.counts.share(self.counts.noun, lemma, name)
                     + _W_MAPPED * household + 1.0 / (rank + 1))
            scored.append((score, -rank, name))
        scored.sort(reverse=True)
        ranked = tuple(n for _, _, n in scored)
        best = ranked[0] if ranked else None
        word = Word(lemma, "NOUN", best, self.concept(best), ranked)
        self._noun_cache[lemma] = word
        return word

    def obj(self, o: Obj) -> Obj:
        o = self._decompose(o)
        noun = self.noun(o.noun.lemma)
        if o.adjectives and noun.synset:
            noun = replace(noun, concept=self._concept_for_modifiers(noun, o.adjectives))
        return replace(o, noun=noun, preps=tuple(self.prep(p) for p in o.preps))

    def _decompose(self, o: Obj) -> Obj:
        """ "fresh water": a compound of a mere adjective (no noun sense) and a noun, whose sense is a
        kind of the noun's with the same concept, names nothing the robot tells apart -- the thing
        is the noun with an adjective ("wooden spoon" is a WoodenSpoon and stays one)."""
        modifier, _, head = o.noun.lemma.rpartition("_")
        if not modifier or "_" in modifier or self.wn.synsets(modifier, "n") or not self.wn.synsets(modifier, "a"):
            return o
        whole, part = self.noun(o.noun.lemma), self.noun(head)
        if whole.concept is None or whole.concept != part.concept or part.synset is None:
            return o
        kinds = {h.name() for s in self.wn.synsets(o.noun.lemma, "n") for h in s.closure(lambda x: x.hypernyms())}
        if part.synset not in kinds:
            return o
        return replace(o, noun=Word(head, "NOUN"), adjectives=(modifier, *o.adjectives))

    def _concept_for_modifiers(self, noun: Word, modifiers: tuple[str, ...]) -> str | None:
        """Among the concepts of a synset, the one the modifiers ask for: a "dishwasher rack" is a
        RackOfDishwasher, an "oven rack" or a "drying rack" is not (it names another whole)."""
        concepts = [c for c in self.mapping.concepts_for_synset(noun.synset) if self.onto.has_class(c)]
        if len(concepts) < 2:
            return noun.concept
        words = {c: [w.lower() for w in re.findall(r"[A-Z][a-z]+", c)] for c in concepts}
        wanted = {m for mod in modifiers for m in mod.split("_")}
        for c in concepts:
            if wanted & set(words[c]):
                return c
        head = set(noun.lemma.split("_"))
        for c in concepts:
            if not any(w not in head and self.onto.has_class(w.capitalize()) for w in words[c]):
                return c
        return noun.concept

    def prep(self, p: Prep) -> Prep:
        return replace(p, objects=tuple(self.obj(o) for o in p.objects))

    # --- verbs ----------------------------------------------------------------------------

    def verb(self, ins: Instr, objects: tuple[Obj, ...], annotated_preps: tuple[Prep, ...] = ()) -> Word:
        lemma = ins.verb.lemma
        preps = [p.word for p in ins.preps] or [""]
        filled = self._filled_slots(ins, objects, annotated_preps)
        cands = [s.name() for s in self.wn.synsets(lemma, "v")]
        scored = []
        for rank, name in enumerate(cands):
            concept = self._action_concept(name)
            learned = self.counts.share(self.counts.verb, lemma, name)
            by_prep = self.counts.verb_prep.get(lemma, {})
            learned_prep = sum(self.counts.share(by_prep, p, name) for p in preps) / len(preps)
            score = _W_LEARNED * (learned + learned_prep) / 2 + 1.0 / (rank + 1)
            if concept is not None:
                score += _W_MAPPED + _W_PREP * self._prep_fit(concept, preps)
                # the ontology's completeness check as evidence: "set the table" (no goal) is not
                # putting something somewhere but arranging it
                score += _W_COMPLETE * (not self.onto.missing_roles(concept, filled))
            scored.append((score, -rank, name))
        scored.sort(reverse=True)
        ranked = tuple(n for _, _, n in scored)
        best = ranked[0] if ranked else None
        return Word(lemma, "VERB", best, self._action_concept(best) if best else None, ranked)

    def _filled_slots(self, ins: Instr, objects: tuple[Obj, ...], preps: tuple[Prep, ...]) -> dict[str, list]:
        slots: dict[str, list] = {"object": [o.noun.concept for o in objects]}
        for p in preps:
            spec = self.onto.preposition(p.word)
            kind = spec.kind if spec is not None else None
            slot = {"source": "source", "instrument": "instrument"}.get(kind, "goal" if kind in ("goal", "destination", "level") else None)
            if slot:
                slots.setdefault(slot, []).extend(o.noun.concept for o in p.objects)
        slots["amount"] = [None for _ in ins.quantities]
        slots["duration"] = [None] if ins.time else []
        slots["condition"] = [None] if ins.condition else []
        return slots

    def _action_concept(self, synset: str) -> str | None:
        for concept in self.mapping.concepts_for_synset(synset):
            if self.onto.has_class(concept) and self.onto.is_action(concept):
                return concept
        return None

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
        objects = tuple(self.obj(o) for o in ins.objects)
        preps = tuple(self.prep(p) for p in ins.preps)
        verb = self.verb(ins, objects, preps)
        return replace(ins, verb=verb, objects=objects, preps=preps, action=verb.concept)

    def is_command(self, ins: Instr) -> bool:
        """An instruction names an action: a verb WordNet knows that is not a bare verb of feeling or
        thinking ("Enjoy!", "Remember that ...", "Reflect."), nor a verb of feeling with an object
        ("Enjoy your work") unless its sense maps to an action concept."""
        if not ins.verb.candidates:
            return False
        lexname = self.wn.synset(ins.verb.candidates[0]).lexname()
        mapped = any(self._action_concept(c) for c in ins.verb.candidates[:3])
        bare = not (ins.objects or ins.preps or ins.time or ins.quantities)
        if ins.objects and not ins.preps and all(self._abstract(o.noun.synset) for o in ins.objects):
            return False    # "have fun cooking", "take your time": no action on no thing
        if bare:
            return lexname not in ("verb.emotion", "verb.cognition") and (mapped or lexname not in _MENTAL)
        return mapped or lexname != "verb.emotion"


def main(argv: list[str] | None = None) -> None:
    """``python -m app.importer.senses GOLD.jsonl [...]``: rebuild ``data/sense_counts.json``."""
    import sys

    from app.importer.evaluate import read_gold

    paths = argv if argv is not None else sys.argv[1:]
    counts = SenseCounts()
    for path in paths:
        counts = train(read_gold(path), counts)
    counts.save()
    print(f"{COUNTS_PATH}: {len(counts.verb)} verbs, {len(counts.noun)} nouns")


if __name__ == "__main__":
    main()
