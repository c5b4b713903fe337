"""Word senses (paper 001, section 3.2): a WordNet 3.0 synset and an ontology concept per word.

The disambiguator follows the paper's observation that a verb's sense is tied to its
prepositions ("take ... from" is TakingSomething, "take ... to" is PuttingSomethingSomewhere) and
to its objects.  A candidate sense is scored by

* learned counts (``data/sense_counts.json``, made by :func:`train` from annotated how-tos):
  how often the lemma had this sense, overall and with each preposition;
* whether WordNet's sense maps to a household concept at all (``app.kb.mapping``): nouns that name
  household things and verbs that name actions the robot knows are preferred;
* for verbs, the original importer's statistics (``app.kb.disambiguation_data``): how often the
  sense's action concept occurred with these prepositions, and whether the objects fit the range
  of the concept's ``objectActedOn`` role;
* WordNet's sense order (its frequency ranking) as the prior.
"""
from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import replace
from pathlib import Path
from typing import Iterable, Mapping

from app.importer.types import Instr, Obj, Prep, Word

COUNTS_PATH = Path(__file__).with_name("data") / "sense_counts.json"
_MENTAL = {"verb.emotion", "verb.cognition", "verb.perception", "verb.stative", "verb.communication", "verb.social"}
_W_LEARNED, _W_MAPPED, _W_PREP, _W_RANGE = 3.0, 1.5, 1.0, 0.6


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
        return replace(o, noun=self.noun(o.noun.lemma), preps=tuple(self.prep(p) for p in o.preps))

    def prep(self, p: Prep) -> Prep:
        return replace(p, objects=tuple(self.obj(o) for o in p.objects))

    # --- verbs ----------------------------------------------------------------------------

    def verb(self, ins: Instr, objects: tuple[Obj, ...]) -> Word:
        lemma = ins.verb.lemma
        preps = [p.word for p in ins.preps] or [""]
        object_concepts = [o.noun.concept for o in objects if o.noun.concept]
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
                score += _W_RANGE * self._range_fit(concept, object_concepts)
            scored.append((score, -rank, name))
        scored.sort(reverse=True)
        ranked = tuple(n for _, _, n in scored)
        best = ranked[0] if ranked else None
        return Word(lemma, "VERB", best, self._action_concept(best) if best else None, ranked)

    def _action_concept(self, synset: str) -> str | None:
        for concept in self.mapping.concepts_for_synset(synset):
            if self.onto.has_class(concept) and self.onto.is_action(concept):
                return concept
        return None

    def _prep_fit(self, concept: str, preps: list[str]) -> float:
        counts = self.stats.preposition_counts(concept)
        total = sum(counts.values())
        if not total:
            return 0.0
        return sum((counts.get(p, 0) + 0.1) / (total + 1.0) for p in preps) / len(preps)

    def _range_fit(self, concept: str, object_concepts: list[str]) -> float:
        if not object_concepts or "objectActedOn" not in self.onto.required_roles(concept):
            return 0.0
        missing = self.onto.missing_roles(concept, {"object": object_concepts})
        return 0.0 if "objectActedOn" in missing else 1.0

    # --- instructions ---------------------------------------------------------------------

    def annotate(self, ins: Instr) -> Instr:
        objects = tuple(self.obj(o) for o in ins.objects)
        preps = tuple(self.prep(p) for p in ins.preps)
        verb = self.verb(ins, objects)
        return replace(ins, verb=verb, objects=objects, preps=preps, action=verb.concept)

    def is_command(self, ins: Instr) -> bool:
        """An instruction names an action: a verb WordNet knows, and -- unless its sense maps to an
        action concept -- not a verb of feeling, thinking or being ("Enjoy!", "Reflect.",
        "Remember that ...")."""
        if not ins.verb.candidates:
            return False
        if any(self._action_concept(c) for c in ins.verb.candidates[:3]):
            return True
        top = self.wn.synset(ins.verb.candidates[0])
        return top.lexname() not in _MENTAL
