"""Which sense of a noun the surrounding words call for (a Lesk-style overlap model).

A noun's senses are told apart by the other words of the instruction and of the how-to: a *pot*
with soil, a plant and watering is a flowerpot, a pot on the stove a cooking pot; *soil* next to a
plant is earth, not dirtiness; *coffee* that is ground and scooped is the bean.  Each sense has a
**signature** -- the word stems of

* WordNet: its lemmas, gloss and examples (its hypernyms' and hyponyms' words were tried too:
  they drown the gloss in words like "container" and "object" and measured worse);
* the ontology: the label and the ``context_words`` of the concept it maps to ("flowerpot, plant
  pot", "plant houseplant soil potting water ...", ``tools/household_additions.yaml``);
* annotated how-tos: words seen around it in gold instructions at least ``LEARNED_MIN`` times
  (``SenseCounts.noun_context``), at ``LEARNED_WEIGHT``,

and its fit is the overlap of the signature with the instruction's own words (weight 1) and with
the how-to's title and other steps (weight ``HOWTO_WEIGHT``, together at most ``HOWTO_CAP``: a
how-to about coffee speaks of the beans and of the drink, "scoop the ground coffee" of one).  A
word found in several senses' signatures counts for each a share (1/n), so what the senses have
in common decides nothing.
"""
from __future__ import annotations

import re
from collections import Counter
from pathlib import Path
from typing import Iterable, Mapping

from nltk.stem import PorterStemmer

from app.importer.lexicon import read_words

STOPWORDS_PATH = Path(__file__).with_name("data") / "context_stopwords.txt"
HOWTO_WEIGHT = 0.4      # a word elsewhere in the how-to, against one in the instruction itself ...
HOWTO_CAP = 1.0         # ... and at most this much for all of them (the title and other steps
                        # speak of a topic; the instruction itself of this thing)
LEARNED_MIN = 2         # a learned context word counts once it was seen this often ...
LEARNED_WEIGHT = 0.5    # ... and then half as much as WordNet's or the ontology's words
_WORD = re.compile(r"[a-z]+")


def stopwords() -> frozenset[str]:
    return read_words(STOPWORDS_PATH)


class ContextModel:
    """Signatures of noun senses and their overlap with an instruction's and a how-to's words."""

    def __init__(self, wordnet, mapping, ontology, learned: Mapping[str, Mapping[str, Mapping[str, int]]] | None = None):
        self.wn, self.mapping, self.onto = wordnet, mapping, ontology
        self.learned = learned or {}
        self._stem = PorterStemmer().stem
        self._stop = stopwords()
        self._signatures: dict[tuple[str, str], dict[str, float]] = {}
        self._stems: dict[str, str] = {}
        self.howto: frozenset[str] = frozenset()

    # --- words ----------------------------------------------------------------------------
    def stems(self, text: str) -> set[str]:
        """Content-word stems of a text ("Cooking pots" -> {"cook", "pot"})."""
        out = set()
        for word in _WORD.findall(text.lower().replace("_", " ")):
            if len(word) < 3 or word in self._stop:
                continue
            if word not in self._stems:
                self._stems[word] = self._stem(word)
            out.add(self._stems[word])
        return out

    def set_howto(self, texts: Iterable[str]) -> None:
        """The words of the how-to being imported (its title and steps)."""
        self.howto = frozenset(self.stems(" ".join(texts)))

    # --- signatures -----------------------------------------------------------------------
    def signature(self, lemma: str, synset: str) -> dict[str, float]:
        """Stem -> weight: 1 for WordNet's and the ontology's words, ``LEARNED_WEIGHT`` for words
        seen around the sense in annotated how-tos at least ``LEARNED_MIN`` times."""
        key = (lemma, synset)
        if key not in self._signatures:
            s = self.wn.synset(synset)
            texts = [" ".join(s.lemma_names()), s.definition(), *s.examples()]
            concepts = [c for c in self.mapping.concepts_for_synset(synset) if self.onto.has_class(c)]
            if concepts:     # the sense's own concept, not its fallbacks
                texts += [self.onto.label(concepts[0]), self.onto.context_words(concepts[0])]
            own = self.stems(lemma)
            sig = {w: LEARNED_WEIGHT for w, n in self.learned.get(lemma, {}).get(synset, {}).items()
                   if n >= LEARNED_MIN for w in self.stems(w)}
            sig.update(dict.fromkeys(self.stems(" ".join(texts)), 1.0))
            self._signatures[key] = {w: v for w, v in sig.items() if w not in own}
        return self._signatures[key]

    # --- fit ------------------------------------------------------------------------------
    def fits(self, lemma: str, candidates: Iterable[str], local: Iterable[str]) -> dict[str, float]:
        """Each candidate sense's overlap with the context (local words weigh 1, the how-to's
        ``HOWTO_WEIGHT`` up to ``HOWTO_CAP``), a word shared by n candidates counting 1/n for each."""
        own = self.stems(lemma)
        local_stems = set().union(*(self.stems(w) for w in local)) - own if local else set()
        howto = self.howto - own - local_stems
        sigs = {c: self.signature(lemma, c) for c in candidates}
        spread = Counter(w for sig in sigs.values() for w in sig.keys() & (local_stems | howto))
        fits = {}
        for c, sig in sigs.items():
            near = sum(v / spread[w] for w, v in sig.items() if w in local_stems)
            far = sum(v * HOWTO_WEIGHT / spread[w] for w, v in sig.items() if w in howto)
            fits[c] = near + min(far, HOWTO_CAP)
        return fits


def context_words(ins) -> list[str]:
    """The instruction's own words: its verb, its objects and landmarks and all their modifiers
    ("ground" of "ground coffee" counts for "coffee"; a noun's own stems are left out by ``fits``)."""
    words = [ins.verb.lemma]
    stack = list(ins.objects) + [o for p in ins.preps for o in p.objects]
    while stack:
        o = stack.pop()
        words += [o.noun.lemma, *o.adjectives]
        stack += [x for p in o.preps for x in p.objects]
    return words
