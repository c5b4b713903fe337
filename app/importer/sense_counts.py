"""What annotated how-tos teach the word-sense disambiguator (``data/sense_counts.json``).

From each gold instruction (``eval/GOLD_FORMAT.md``) :func:`train` counts

* ``verb``: lemma -> synset -> n; ``verb_prep``: lemma -> preposition -> synset -> n; and
  ``verb_prep_kind``, the same with the *kind* of the landmark added to the preposition
  (``to:HouseholdQuantity`` for "bring to a boil", ``to:HouseholdObject`` for "bring to the
  table"): the paper ties a verb's sense to its prepositions, the landmark says which use it is;
  ``verb_object_kind``: lemma -> kind of the first thing acted on -> synset -> n, from instructions
  with no preposition ("make the bed/HouseholdObject" is tidying, "make a sauce/Stuff" cooking, "set
  the timer" setting a device): the sense is tied to its objects too;
* ``phrasal``: how often a phrasal verb was annotated joined, or as the plain verb with its
  particle in the text (``SenseCounts.phrasal_apart``: "lift the eggs out" is lifting);
* ``action``: lemma -> synset -> action concept -> n, the concept annotators gave the verb in that
  sense (``SenseCounts.usual_action``, where the objects and goals call for none of the sense's own);
* ``noun``: lemma -> synset -> the number of how-tos that use the lemma in that sense (one sense
  per discourse: the pot of step 2 and of step 5 is one observation, not two), and
  ``noun_context``: lemma -> synset -> word -> n, the other content words (no stopwords) of the
  step and the how-to's name around each annotated noun (the learned part of a sense's signature,
  ``sense_context.py``).
"""
from __future__ import annotations

import json
import re
from collections import defaultdict
from pathlib import Path
from typing import Callable, Iterable, Mapping

COUNTS_PATH = Path(__file__).with_name("data") / "sense_counts.json"
KINDS = ("HouseholdQuantity", "HouseholdAgent", "HouseholdRegion", "HouseholdObject", "HouseholdAction")
# stuff, told apart from other things: "brush it with the egg/stuff" applies, "brush it with a brush" cleans
STUFF = "Stuff"
_STUFF_CLASSES = ("FoodOrDrinkOrIngredient", "FluidTangibleThing", "Granular", "CleaningSubstance")
_WORD = re.compile(r"[a-z]+")


def concept_kind(ontology, concept: str | None) -> str:
    """The household marker a concept falls under (a setting, a person, a place, a thing ...)."""
    if concept is not None and ontology.has_class(concept):
        if any(ontology.has_class(c) and ontology.is_a(concept, c) for c in _STUFF_CLASSES):
            return STUFF
        for kind in KINDS:
            if ontology.is_a(concept, kind):
                return kind
    return "Other"


def prep_key(prep: str, kind: str | None) -> str:
    return f"{prep}:{kind}" if prep and kind else prep


class SenseCounts:
    """Counts learned from annotated instructions (see the module doc)."""

    def __init__(self, data: Mapping | None = None) -> None:
        data = data or {}
        self.noun: dict[str, dict[str, int]] = defaultdict(dict, data.get("noun", {}))
        self.verb: dict[str, dict[str, int]] = defaultdict(dict, data.get("verb", {}))
        self.verb_prep: dict[str, dict[str, dict[str, int]]] = defaultdict(dict, data.get("verb_prep", {}))
        self.verb_prep_kind: dict[str, dict[str, dict[str, int]]] = defaultdict(dict, data.get("verb_prep_kind", {}))
        self.verb_object_kind: dict[str, dict[str, dict[str, int]]] = defaultdict(dict, data.get("verb_object_kind", {}))
        self.noun_context: dict[str, dict[str, dict[str, int]]] = defaultdict(dict, data.get("noun_context", {}))
        self.phrasal: dict[str, dict[str, int]] = defaultdict(dict, data.get("phrasal", {}))
        self.action: dict[str, dict[str, dict[str, int]]] = defaultdict(dict, data.get("action", {}))

    @classmethod
    def load(cls, path: Path = COUNTS_PATH) -> "SenseCounts":
        if not path.is_file():
            return cls()
        return cls(json.loads(path.read_text(encoding="utf-8")))

    def save(self, path: Path = COUNTS_PATH) -> None:
        data = {"noun": self.noun, "verb": self.verb, "verb_prep": self.verb_prep,
                "verb_prep_kind": self.verb_prep_kind, "verb_object_kind": self.verb_object_kind,
                "noun_context": self.noun_context, "phrasal": self.phrasal,
                "action": self.action}
        path.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n", encoding="utf-8")

    def add(self, table: dict, lemma: str, synset: str, n: int = 1) -> None:
        row = table.setdefault(lemma, {})
        row[synset] = row.get(synset, 0) + n

    def phrasal_apart(self, lemma: str, separated: bool = True) -> bool:
        """Annotators wrote the verb and its particle apart ("lift the eggs out" is lifting, not
        WordNet's lift_out, a scooping) at least twice, and twice as often as joined with the particle
        behind the object, for one there (``separated``); for one beside the verb, more often plain
        than joined with the particle there ("push down the button" is pushing down; "lift out the
        guard", as annotated, lifting)."""
        row = self.phrasal.get(lemma) or {}
        if not separated:
            beside, joined = row.get("plain_beside", 0), row.get("joined", 0)
            return beside >= 1 and beside > joined
        apart, joined = row.get("apart", 0), row.get("joined_apart", 0)
        return apart >= 2 and apart > 2 * joined

    def phrasal_joined(self, lemma: str) -> int:
        """How often annotators wrote the phrasal verb joined, wherever its particle stood."""
        row = self.phrasal.get(lemma) or {}
        return row.get("joined", 0) + row.get("joined_apart", 0)

    def usual_action(self, lemma: str, synset: str | None, at_least: int = 2, share: float = 0.5) -> str | None:
        """The action annotators gave the verb in this sense at least ``at_least`` times and in more
        than ``share`` of its annotations ("take out" the trash: RemovingSomething), else None; for
        a sense they never gave the verb, the action they gave it in all its senses ("clip" attaches,
        whether or not the disambiguator took the sense annotators use).  (Until session 24: three
        times and 0.6, senses apart.  "take out" was RemovingSomething 49 times of 82; over the 55
        development sets the majority scores +25 at the KB level, 0.7 -12; twice and the verb's
        other senses +36 more under leave-one-set-out.)"""
        by_sense = self.action.get(lemma) or {}
        row = by_sense.get(synset or "") or {}
        if not row and by_sense:
            # (a sense annotators never gave the verb: what they gave it in any sense)
            row = {}
            for r in by_sense.values():
                for a, n in r.items():
                    row[a] = row.get(a, 0) + n
        total = sum(row.values())
        best = max(row, key=row.get, default=None)
        return best if best is not None and row[best] >= at_least and row[best] > share * total else None

    def share(self, table: dict, lemma: str, synset: str) -> float:
        """The synset's share of the lemma's annotations (0 for a lemma never annotated)."""
        row = table.get(lemma) or {}
        total = sum(row.values())
        return row.get(synset, 0) / total if total else 0.0


def default_kind() -> Callable[[str | None], str]:
    """synset -> landmark kind with the shipped knowledge base."""
    from app.kb.mapping import load_mapping
    from app.kb.ontology import load_ontology
    from app.kb.wordnet import get_wordnet

    wordnet, ontology, mapping = get_wordnet(), load_ontology(), load_mapping()

    def kind(synset: str | None) -> str:
        return concept_kind(ontology, mapping.concept_for_synset(synset, wordnet=wordnet) if synset else None)

    return kind


def train(gold_records: Iterable[Mapping], counts: SenseCounts | None = None,
          kind: Callable[[str | None], str] | None = None) -> SenseCounts:
    """Count the annotated senses of gold records; ``kind`` (synset -> landmark kind, default:
    :func:`default_kind`) types the preposition keys of ``verb_prep_kind``."""
    from app.importer.sense_context import stopwords

    counts = counts or SenseCounts()
    kind = kind or default_kind()
    stop = stopwords()
    seen_in: set[tuple[str, str, str]] = set()
    for record in gold_records:
        text = f"{record.get('howto', '')} {record.get('text', '')}".lower().replace("_", " ")
        words = {w for w in _WORD.findall(text) if len(w) > 2} - stop
        for ins in record.get("instructions", []):
            verb = ins["verb"]
            _count_phrasal(counts, verb["lemma"], record.get("text", "").lower())
            if verb.get("synset"):
                counts.add(counts.verb, verb["lemma"], verb["synset"])
                if ins.get("action"):
                    counts.add(counts.action.setdefault(verb["lemma"], {}), verb["synset"], ins["action"])
                for p in ins.get("preps", []) or [{"prep": "", "objects": []}]:
                    landmark = p["objects"][0].get("synset") if p.get("objects") else None
                    for table, key in ((counts.verb_prep, p["prep"]),
                                       (counts.verb_prep_kind, prep_key(p["prep"], kind(landmark)))):
                        counts.add(table.setdefault(verb["lemma"], {}), key, verb["synset"])
                acted_on = ins.get("objects") or []
                # (only where no preposition says more: the disambiguator asks for it there alone)
                if acted_on and acted_on[0].get("synset") and not ins.get("preps"):
                    counts.add(counts.verb_object_kind.setdefault(verb["lemma"], {}), kind(acted_on[0]["synset"]),
                               verb["synset"])
            nouns = list(ins.get("objects", [])) + [o for p in ins.get("preps", []) for o in p["objects"]]
            for o in nouns:
                if o.get("synset"):
                    if (record.get("howto", ""), o["lemma"], o["synset"]) not in seen_in:
                        seen_in.add((record.get("howto", ""), o["lemma"], o["synset"]))
                        counts.add(counts.noun, o["lemma"], o["synset"])
                    seen = counts.noun_context.setdefault(o["lemma"], {}).setdefault(o["synset"], {})
                    for w in words - set(o["lemma"].split("_")):
                        seen[w] = seen.get(w, 0) + 1
    return counts


_PARTICLES = ("out", "up", "off", "down", "in", "on", "back", "away", "over")


def _count_phrasal(counts: SenseCounts, lemma: str, text: str) -> None:
    """``phrasal``: a phrasal verb lemma -> how often the gold joined it, and how often the gold
    kept the plain verb although the text has the particle close behind it ("lift the eggs out")."""
    from app.kb.wordnet import get_wordnet

    if "_" in lemma:
        # (joined with the particle behind the object, "pick the cup up", or next to the verb)
        verb, _, p = lemma.partition("_")
        row = counts.phrasal.setdefault(lemma, {})
        key = "joined_apart" if p in _PARTICLES and _particle_apart(verb, p, text) and not _particle_beside(verb, p, text) else "joined"
        row[key] = row.get(key, 0) + 1
        return
    wn = get_wordnet()
    for p in _PARTICLES:
        if not wn.lemmas(f"{lemma}_{p}", "v"):
            continue
        for key, found in (("apart", _particle_apart(lemma, p, text)), ("plain_beside", _particle_beside(lemma, p, text))):
            if found:
                row = counts.phrasal.setdefault(f"{lemma}_{p}", {})
                row[key] = row.get(key, 0) + 1


def _particle_beside(verb: str, particle: str, text: str) -> bool:
    """The particle stands right behind the verb, before its object: "lift out the guard"."""
    return re.search(rf"\b{re.escape(verb)}(?:s|es|d|ed|ing)?\s+{particle}\s+(?:the|a|an|your|its|their|all|any|some|each|every)\b",
                     text) is not None


def _particle_apart(verb: str, particle: str, text: str) -> bool:
    """The particle stands behind the verb's object, where no noun phrase follows it: "lift them
    out with a spoon", "push it up and down" -- not "put the cups in the cupboard", a preposition."""
    return re.search(rf"\b{re.escape(verb)}(?:s|es|d|ed|ing)?\b(?:\W+[a-z]+){{1,3}}?\W+{particle}\b"
                     rf"(?=\s*(?:[,.;:)]|$)|\s+(?:with|into|onto|to|from|and|then|so|until|for)\b)", text) is not None
