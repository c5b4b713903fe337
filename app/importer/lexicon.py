"""What the parser asks WordNet and the importer's word lists (``data/prepositions.tsv``).

One small facade so the parser's rules read as linguistics ("is this a verb in its base form?",
"does this compound name a physical thing?") rather than as WordNet calls.
"""
from __future__ import annotations

import functools
from pathlib import Path
from typing import Callable

from spacy.tokens import Token

from app.kb.nltk_import import WordNetCorpusReader  # NLTK without its optional SciPy stack

_DATA = Path(__file__).with_name("data")
# lexicographer files of things a robot can touch (compounds must name one of these)
PHYSICAL = frozenset({"noun.artifact", "noun.food", "noun.substance", "noun.object", "noun.plant",
                      "noun.animal", "noun.body"})
# the first senses of two-noun compounds the golds write joined, whatever the sense ("price tag", "weather
# forecast", "compost heap" (a group), "bubble bath" (an act), "cotton ball" (WordNet: a disease of
# cranberries), "body temperature")
_NAMED_KINDS = frozenset({"noun.communication", "noun.substance", "noun.food", "noun.group", "noun.act",
                          "noun.state", "noun.attribute"})
_MENTAL_NOUNS = frozenset({"noun.cognition", "noun.feeling", "noun.motive", "noun.communication"})
# a mark made on a surface, or a written symbol: a place one can point at ("onto the mark", "to the symbol")
_MARKS = ("mark.n.04", "symbol.n.01")
_MARK_PREPS = frozenset({"on", "onto", "at", "to", "into", "over", "above", "below", "under", "against", "with", "along"})


@functools.lru_cache(maxsize=4096)
def visible_mark(wn, lemma: str) -> bool:
    """Some of the word's first four noun senses is a mark made on a surface or a written symbol."""
    marks = {wn.synset(m) for m in _MARKS}
    return any(marks & ({s} | set(s.closure(lambda x: x.hypernyms()))) for s in wn.synsets(lemma, "n")[:4])
_PLACELESS_VERBS = frozenset({"verb.change", "verb.cognition", "verb.perception", "verb.consumption",
                              "verb.social", "verb.communication", "verb.emotion", "verb.competition"})
# verbs of seeking or perceiving, and of doing again: their "for" phrase names what is sought or
# done ("look for a ripe one", "check for steam", "repeat for the other plates"); any other verb's
# is a purpose ("for extra flavor", "for a fun twist")
_SEEKING = frozenset({"search.v.01", "search.v.02", "look.v.01", "look.v.02", "perceive.v.01", "check.v.01",
                      "examine.v.02", "feel.v.03", "smell.v.01", "listen.v.01", "watch.v.01",
                      "repeat.v.01", "duplicate.v.01"})
_CONTAINERS = frozenset({"container.n.01", "vessel.n.03"})
DIRECTIONS = frozenset({"outside", "outdoors", "indoors", "upstairs", "downstairs", "home"})   # "take it outside"
_MENTAL_VERBS = frozenset({"verb.cognition", "verb.perception", "verb.emotion", "verb.communication"})
_PHYSICAL_VERBS = frozenset({"verb.contact", "verb.motion", "verb.change", "verb.creation", "verb.body", "verb.possession"})
_LOCATIVE = PHYSICAL | {"noun.location", "noun.shape", "noun.quantity", "noun.state", "noun.attribute"}
# things with shelves and drawers of their own; choosing; openings and empty spaces (``Lexicon._under``)
_PART_PLACES = frozenset({"side", "end", "middle", "center", "centre", "top", "bottom", "edge", "corner", "front",
                          "back", "left", "right", "rim", "tip", "surface", "inside", "outside", "base", "point"})
_HOLDING_PLACES = frozenset({"home_appliance.n.01", "furniture.n.01", "storage_space.n.01", "room.n.01"})
_ROOMS = frozenset({"room.n.01", "building.n.01"})     # a room itself, any building (a shed, a garage)
_CHOOSING = frozenset({"choose.v.01"})
_REGIONS = frozenset({"opening.n.01", "space.n.02", "crevice.n.01"})


def verb_stem(wn: WordNetCorpusReader, lemma: str) -> str:
    """The verb WordNet knows for ``lemma``: itself, or for a doing again that WordNet lacks
    ("rehang", "reattach", "refold") the verb done again, whose senses it has."""
    if wn.lemmas(lemma, "v") or not lemma.startswith("re") or len(lemma) < 5 or not lemma.isalpha():
        return lemma
    return lemma[2:] if wn.lemmas(lemma[2:], "v") and wn.morphy(lemma[2:], "v") == lemma[2:] else lemma


def read_words(path: Path) -> frozenset[str]:
    """The words of a word-list data file: whitespace separated, '#' starts a comment."""
    words: set[str] = set()
    for line in path.read_text(encoding="utf-8").splitlines():
        words.update(line.split("#", 1)[0].split())
    return frozenset(words)


@functools.lru_cache(maxsize=1)
def phrase_words() -> dict[str, frozenset[str]]:
    """The word lists of ``data/phrase_words.txt`` by kind (bare_idioms, manner, levels, quantifiers,
    extents, conditions, fibres, on_idioms, positions, ...)."""
    found: dict[str, set[str]] = {}
    for line in (_DATA / "phrase_words.txt").read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0]
        if ":" in line:
            kind, words = line.split(":", 1)
            found.setdefault(kind.strip(), set()).update(words.split())
    return {k: frozenset(v) for k, v in found.items()}


@functools.lru_cache(maxsize=1)
def _prepositions() -> dict[str, str]:
    return {words: kind for words, (kind, _) in _preposition_rows().items()}


@functools.lru_cache(maxsize=1)
def _preposition_rows() -> dict[str, tuple[str, str]]:
    """words -> (kind, name): the name is the third column where one is given ("off of" is "off"),
    else the words joined with "_"."""
    table = {}
    for line in (_DATA / "prepositions.tsv").read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            words, kind, *name = line.split("\t")
            table[words] = (kind, name[0] if name else words.replace(" ", "_"))
    return table


@functools.lru_cache(maxsize=1)
def _fixed_things() -> frozenset[str]:
    lines = (_DATA / "fixed_things.txt").read_text(encoding="utf-8").splitlines()
    return frozenset(w.strip() for w in lines if w.strip() and not w.startswith("#"))


@functools.lru_cache(maxsize=1)
def _flow_sources() -> frozenset[str]:
    lines = (_DATA / "flow_sources.txt").read_text(encoding="utf-8").splitlines()
    return frozenset(w.strip() for w in lines if w.strip() and not w.startswith("#"))


_PLACE_KINDS = frozenset({"furniture.n.01", "home_appliance.n.01", "supporting_structure.n.01",
                          "surface.n.01", "room.n.01", "support.n.10"})


_EVERY_SIDE = frozenset({"side", "end", "edge"})


class Lexicon:
    """WordNet look-ups of the parser, cached (each is asked many times per how-to)."""

    def __init__(self, wordnet: WordNetCorpusReader) -> None:
        self.wn = wordnet
        # phrasal verb -> annotators keep it apart (set by the importer from its learned counts)
        self.apart: Callable[[str, bool], bool] | None = None
        self.joined: Callable[[str], int] = lambda lemma: 0     # learned joined annotations of a phrasal verb
        self.has_verb = functools.lru_cache(maxsize=8192)(self._has_verb)
        self.has_noun = functools.lru_cache(maxsize=8192)(self._has_noun)
        self.seeks = functools.lru_cache(maxsize=4096)(self._seeks)
        self.noun_lemma = functools.lru_cache(maxsize=8192)(self._noun_lemma)
        self.verb_lemma = functools.lru_cache(maxsize=8192)(self._verb_lemma)
        self.is_base_verb = functools.lru_cache(maxsize=8192)(self._is_base_verb)
        self.physical_compound = functools.lru_cache(maxsize=8192)(self._physical_compound)
        self.physical = functools.lru_cache(maxsize=8192)(self._physical)

    def phrasal(self, lemma: str, separated: bool = True, learned: bool = True) -> bool:
        """A phrasal verb WordNet has in some physical sense ("pick up", "turn on"); "hang out"
        (socialize), "lay down" (establish) and "sweep up" (embroil) are the verb and an adverb
        of direction.  ``separated``: the particle stands behind the object (or may); ``learned``:
        what annotators did with it counts."""
        if learned and self.apart is not None and self.apart(lemma, separated):
            return False    # annotated as the plain verb and a direction ("lift the eggs out")
        senses = self.wn.synsets(lemma, "v")
        if learned and senses and self.joined(lemma) >= 2:
            return True     # annotated joined ("cut out the scones"), whatever WordNet's first sense is
        # (or one whose usual sense is itself an action the robot knows: "shut down the computer")
        if not any(s.lexname() in _PHYSICAL_VERBS for s in senses) and not (
                senses and self._acts(senses[0], 0) and senses[0].lexname() not in _MENTAL_VERBS):
            return False
        # "wipe out the sink", "hand it down to a helper": the phrasal verb's usual sense is no action
        # the robot knows (nor a kind of one), the verb's is
        return self._acts(senses[0]) or any(self._acts(s, 0) for s in senses) \
            or not any(map(self._acts, self.wn.synsets(lemma.split("_")[0], "v")[:2]))

    def _acts(self, synset, steps: int = 2) -> bool:
        """The sense, or a hypernym at most ``steps`` up, is linked to an ontology concept."""
        from app.kb.mapping import load_mapping

        mapping = load_mapping()
        frontier = [synset]
        for _ in range(steps + 1):
            if any(mapping.concepts_for_synset(s.name()) for s in frontier):
                return True
            frontier = [h for s in frontier for h in s.hypernyms()]
        return False

    def _has_verb(self, lemma: str) -> bool:
        return bool(self.wn.lemmas(verb_stem(self.wn, lemma), "v"))

    def _has_noun(self, lemma: str) -> bool:
        return bool(self.wn.synsets(lemma, "n"))

    def _noun_lemma(self, lemma: str, surface: str = "") -> str:
        """WordNet's noun lemma: spaCy's lemma, else the word as written ("clothes", whose spaCy
        lemma is the verb "clothe"), else WordNet's own morphology."""
        plural = next((w for w in (surface, lemma) if w in phrase_words()["counted_plurals"]), None)
        if plural is not None:
            # "leftovers": a plural WordNet lists as a word of its own, whose singular the golds write
            return next((c for c in self.wn._morphy(plural, "n") if c != plural), plural)
        known = [f for f in (lemma, surface) if f and self.wn.lemmas(f, "n")]
        single = surface[:-1] if surface.endswith("ers") else surface
        if single.endswith("er") and single.startswith(lemma) and len(lemma) < len(single) - 1 and self.wn.lemmas(single, "n"):
            # "a vegetable peeler": a lemma the tagger took from a verb ("peel") is the doing; the noun
            # named after it is WordNet's
            return single
        if known and surface and not self.physical(known[0]):
            # "leaves": spaCy's lemma "leave" is a leave of absence; a plural that WordNet reads
            # as a physical thing ("leaf") is that thing
            physical = [c for c in self.wn._morphy(surface, "n") if self.physical(c)]
            if physical:
                return physical[0]
        if known and surface and known[0] != surface and surface in known and \
                self._first_lexname(known[0]) not in PHYSICAL and self._plural_tool(surface):
            return surface      # "shears": a tool of their own; a shear is first a deformation
        if known and surface and known[0] != surface:
            # "soles": spaCy's lemma "sol" (a colloid) is rarer than WordNet's other reading "sole"
            rival = max((c for c in self.wn._morphy(surface, "n") if c != known[0] and self.physical(c)),
                        key=lambda c: self.tagged_count(c, "n"), default=None)
            if rival is not None and self.tagged_count(rival, "n") > self.tagged_count(known[0], "n"):
                return rival
        if known:
            return known[0]
        found = self.wn.morphy(surface or lemma, "n") or self.wn.morphy(lemma, "n")
        if found:
            return found
        word = surface or lemma
        if word.endswith("ies") and self.wn.lemmas(word[:-2], "n"):
            return word[:-2]    # "chilies": a plural in -ies of a noun in -i, which WordNet's rules miss
        return self._split_compound(surface or lemma) or self._respelled(surface or lemma) or lemma

    def _first_lexname(self, word: str) -> str | None:
        """The lexicographer file of WordNet's first noun sense written as ``word`` itself."""
        return next((s.lexname() for s in self.wn.synsets(word, "n")
                     if word in {x.name().lower() for x in s.lemmas()}), None)

    def _plural_tool(self, word: str) -> bool:
        """WordNet's first sense written as ``word`` is a tool ("shears", "pliers"; not "quarters", a
        dwelling, nor "boards", a stage)."""
        first = next((s for s in self.wn.synsets(word, "n") if word in {x.name().lower() for x in s.lemmas()}), None)
        return first is not None and any(h.name() in ("tool.n.01", "implement.n.01")
                                         for h in first.closure(lambda x: x.hypernyms()))

    def _respelled(self, word: str) -> str | None:
        """A word WordNet knows in no part of speech that is a household noun (a sense with a
        concept link) with one letter left out -- crowd-written text drops letters ("debri",
        "dishwaher"); the commonest such noun wins.  (Only a dropped letter: any other edit turns words WordNet lacks, "quinoa",
        "Windex", into wrong ones.)"""
        if not word.isalpha() or len(word) < 5 or self.lexnames(word) or any(
                self.wn.synsets(word, pos) for pos in ("v", "a", "r")):
            return None
        letters = "abcdefghijklmnopqrstuvwxyz"
        near = {word[:i] + c + word[i:] for i in range(len(word) + 1) for c in letters}
        from app.kb.mapping import load_mapping

        mapping = load_mapping()
        # (the synset's own name, not a synonym: "quinora" is a trade name of a drug)
        found = [w for w in near if self.wn.lemmas(w, "n") and self.physical(w)
                 and any(x.lemma_names()[0].lower() == w and mapping.concept_for_synset(x.name(), wordnet=self.wn)
                         for x in self.wn.synsets(w, "n"))]
        return max(sorted(found), key=lambda w: self.tagged_count(w, "n"), default=None)

    def _split_compound(self, word: str) -> str | None:
        """A word WordNet does not know that is two words it knows as one thing, written together:
        "dishrack" is a dish rack, "bathmat" a bath mat."""
        if not word.isalpha() or len(word) < 6:
            return None
        for i in range(3, len(word) - 2):
            base = self.wn.morphy(word[i:], "n")
            if base is not None and self.wn.lemmas(f"{word[:i]}_{base}", "n"):
                return f"{word[:i]}_{base}"
        return None

    def _verb_lemma(self, lemma: str) -> str:
        if self.wn.lemmas(lemma, "v"):
            return lemma
        return self.wn.morphy(lemma, "v") or lemma

    def _is_base_verb(self, word: str) -> bool:
        """A verb in its base form (a sentence-initial one is then the imperative verb)."""
        stem = verb_stem(self.wn, word)
        return word.isalpha() and bool(self.wn.lemmas(stem, "v")) and self.wn.morphy(stem, "v") == stem

    def placeless(self, lemma: str) -> bool:
        """A verb that neither moves, touches nor heats its object (WordNet's first sense is one of
        change or of the mind: "empty", "dry", "check"), so "under the pot" behind its object tells
        which object ("empty the saucer under the pot"), while "put/rinse/broil ... under" is the
        action's place."""
        senses = self.wn.synsets(lemma, "v")
        if not senses or senses[0].lexname() not in _PLACELESS_VERBS:
            return False
        kinds = {n for s in senses[:2] for h in [s, *s.closure(lambda x: x.hypernyms())] for n in h.lemma_names()}
        return not kinds & {"heat", "cook"}

    def holds_places(self, lemma: str) -> bool:
        """The noun's first sense is an appliance, a piece of furniture, a storage space, a room or a
        building (a fridge, a wardrobe, a cupboard, a pantry, a shed): a thing with places of its own."""
        return self._under(lemma, "n", _HOLDING_PLACES, itself=False) or self.room(lemma)

    def creates(self, lemma: str) -> bool:
        """The verb makes its object ("make", "build", "knit", "cook"): WordNet's first sense is one of creation."""
        senses = self.wn.synsets(lemma, "v")
        return lemma == "make" or bool(senses) and senses[0].lexname() == "verb.creation"

    def shelf(self, lemma: str) -> bool:
        """The noun's first sense is a shelf (a part of the room or cupboard it is in)."""
        return self._under(lemma, "n", frozenset({"shelf.n.01"}))

    def open_place(self, lemma: str) -> bool:
        """The noun's first sense is a location that is no part of a thing: "a warm place", "a shady
        spot", "a dry area" (not "the side", "the edge", "the top" of something)."""
        first = self.wn.synsets(lemma, "n")[:1]
        return bool(first) and first[0].lexname() == "noun.location" and lemma not in _PART_PLACES

    def room(self, lemma: str) -> bool:
        """The noun's first sense is a room or a building (a kitchen, a shed, a garage)."""
        return self._under(lemma, "n", _ROOMS)

    def chooses(self, lemma: str) -> bool:
        """WordNet's first sense is a choosing ("choose", "select", "pick"): what its "with"
        phrase names is the chosen thing's feature ("choose cheeses with different textures")."""
        return self._under(lemma, "v", _CHOOSING)

    def region(self, lemma: str) -> bool:
        """One of the noun's first two senses is an opening or an empty space (hole, gap, crack):
        a thing that is always in or between other things, so "the hole in the pot" says which."""
        return self._under(lemma, "n", _REGIONS, senses=2)

    def _under(self, lemma: str, pos: str, marks: frozenset[str], senses: int = 1, itself: bool = True) -> bool:
        """One of the word's first ``senses`` senses is under one of the synsets ``marks`` (or, with
        ``itself``, is one)."""
        return any(h.name() in marks for s in self.wn.synsets(lemma, pos)[:senses]
                   for h in [*([s] if itself else []), *s.closure(lambda x: x.hypernyms())])

    def is_container(self, lemma: str) -> bool:
        """One of the word's first two senses is a container ("glass": the material, then the drinking glass)."""
        return self._under(lemma, "n", _CONTAINERS, senses=2)

    def takes_place(self, lemma: str) -> bool:
        """WordNet's first sense has a frame with a prepositional phrase ("Somebody ----s something
        PP": put, pour, hang): the verb takes its object, or its doer, to a place."""
        senses = self.wn.synsets(lemma, "v")
        return bool(senses) and bool(set(senses[0].frame_ids()) & {20, 21, 22})

    def fixed_in_place(self, lemma: str) -> bool:
        """WordNet's first noun sense is a kind of surface, structure or fixture of a building
        (``data/fixed_things.txt``: floor, wall, window, sink): a thing that stays where it is."""
        senses = self.wn.synsets(lemma, "n")
        return bool(senses) and any(h.name() in _fixed_things() for h in senses[0].closure(lambda s: s.hypernyms()))

    def flow_source(self, lemma: str) -> bool:
        """One of WordNet's first three noun senses is a thing water runs from, or a liquid
        (``data/flow_sources.txt``: a tap, a shower, running water)."""
        kinds = _flow_sources()
        return any(h.name() in kinds for s in self.wn.synsets(lemma, "n")[:3]
                   for h in [s, *s.closure(lambda x: x.hypernyms())])

    def same_kind(self, word: Token, partner: Token) -> bool:
        """Two coordinated words name the same kind of thing (some WordNet noun sense of both is a
        food: "salt and pepper"; "a spoon and discard", "the pan and cook" share none; of two
        abstract words, both attributes: "freshness and color"): then the first is a noun too,
        whatever else it could be."""
        mine = {s.lexname() for s in self.wn.synsets(word.lower_, "n")}
        theirs = {s.lexname() for s in self.wn.synsets(self.noun_lemma(partner.lemma_.lower(), partner.lower_), "n")}
        return bool(mine & theirs & PHYSICAL) if theirs & PHYSICAL else bool(mine & theirs)

    def takes_clause(self, lemma: str) -> bool:
        """Some WordNet sense has the frame "Somebody ----s that CLAUSE" ("check that it is off")."""
        return any(f in (26, 34) for s in self.wn.synsets(lemma, "v") for f in s.frame_ids())

    def moves_itself(self, lemma: str) -> bool:
        """WordNet's first sense is a motion ("walk down the hall", "pour down the drain")."""
        senses = self.wn.synsets(lemma, "v")
        return bool(senses) and senses[0].lexname() == "verb.motion"

    def only_noun(self, word: str) -> bool:
        """WordNet knows the word as a noun and as nothing else ("oven", not "well" or "back")."""
        return word.isalpha() and bool(self.wn.synsets(word, "n")) and not any(self.wn.synsets(word, pos) for pos in "vars")

    def _seeks(self, lemma: str) -> bool:
        """One of the verb's three first senses is (a kind of) seeking or perceiving."""
        return any({h.name() for h in [s, *s.closure(lambda x: x.hypernyms())]} & _SEEKING
                   for s in self.wn.synsets(lemma, "v")[:3])

    def tagged_count(self, word: str, pos: str) -> int:
        """How often WordNet's tagged corpus uses the word in that part of speech."""
        return sum(lemma.count() for s in self.wn.synsets(word, pos) for lemma in s.lemmas() if lemma.name().lower() == word)

    def mostly_noun(self, word: str) -> bool:
        """WordNet's tagged-corpus counts use the word at least twice as often as a noun as as a
        verb ("bowl", "table", "heat"; not "rest", "test", "place"), or it is no verb at all."""
        if not self.has_noun(word):
            return False
        if not self.is_base_verb(word):
            return True
        nouns = self.tagged_count(word, "n")
        return nouns > 0 and nouns >= 2 * self.tagged_count(word, "v")

    def inflected_verb(self, word: str) -> bool:
        """An inflected form of a verb ("collects", "gives")."""
        base = self.wn.morphy(word, "v")
        return base is not None and base != word

    def verb_taken_for_adverb(self, tok: Token) -> bool:
        """"sort/RB 1/3 cup of beans": a base verb WordNet knows no adverb for, tagged as an adverb."""
        return tok.pos_ == "ADV" and tok.is_alpha and self.is_base_verb(tok.lower_) and not self.has_adverb(tok.lower_)

    def has_adverb(self, word: str) -> bool:
        return bool(self.wn.synsets(word, "r"))

    def adverb_phrase(self, prep: str, noun: str) -> bool:
        """"in place", "by hand", "on top": a preposition and a bare noun that make an adverb
        (WordNet's in_situ, by_hand; "on top" it lacks), no place."""
        return self.has_adverb(f"{prep}_{noun}") or f"{prep}_{noun}" in phrase_words()["bare_idioms"]

    def has_adjective(self, word: str) -> bool:
        return bool(self.wn.synsets(word, "a") or self.wn.synsets(word, "s"))

    def _physical(self, lemma: str) -> bool:
        """Some noun sense of the word names a thing a robot can touch."""
        return any(s.lexname() in PHYSICAL for s in self.noun_senses(lemma))

    def noun_senses(self, lemma: str) -> list:
        """WordNet's noun senses of the word; of a counted plural's singular, the plural's ("a
        leftover" of the golds is what "leftovers" names: food)."""
        plural = f"{lemma}s"
        return self.wn.synsets(plural if plural in phrase_words()["counted_plurals"] else lemma, "n")

    def named_compound(self, lemma: str) -> bool:
        """A compound of two nouns that WordNet has, first in a sense the golds write joined
        (``_NAMED_KINDS``: "price tag", "compost heap", "body temperature"; a physical thing is
        ``physical_compound``'s)."""
        senses = self.wn.synsets(lemma, "n") if "_" in lemma else []
        return bool(senses) and senses[0].lexname() in _NAMED_KINDS

    def _physical_compound(self, lemma: str) -> bool:
        return "_" in lemma and any(s.lexname() in PHYSICAL for s in self.wn.synsets(lemma, "n"))

    def by_body(self, word: str) -> bool:
        """A singular word whose first WordNet sense is a body part: "by hand", "by eye"."""
        senses = self.wn.synsets(word, "n")
        return bool(senses) and senses[0].lexname() == "noun.body" and self.wn.morphy(word, "n") == word

    def place_noun(self, lemma: str) -> bool:
        """WordNet's first sense of the word is a thing other things are put on or in: furniture,
        an appliance, a support or a surface, a room (not a container: "put in the cups" of a
        dishwasher puts the cups in)."""
        senses = self.wn.synsets(lemma, "n")
        if not senses:
            return False
        kinds = {h.name() for h in senses[0].closure(lambda x: x.hypernyms())}
        return bool(kinds & _PLACE_KINDS)

    def artifact(self, lemma: str) -> bool:
        """WordNet's first noun sense of the word is a made thing (a teapot, a tablecloth)."""
        senses = self.wn.synsets(lemma, "n") if lemma.isalpha() else []
        return bool(senses) and senses[0].lexname() == "noun.artifact"

    def sweep_nouns(self, a: str, b: str) -> bool:
        """"from side to side", "from top to bottom", "from head to toe": the same word twice, or
        two words one of whose first two WordNet senses is a position or a body part ("from right
        to left": a right is first a title, then the side)."""
        def position(w: str) -> bool:
            return any(s.lexname() in ("noun.location", "noun.body") for s in self.wn.synsets(w, "n")[:2])
        return a.isalpha() and b.isalpha() and (a == b or position(a) and position(b))

    def resulting_state(self, tok: Token) -> bool:
        """A word the tagger took for a noun that is an adjective to WordNet and names no thing
        ("the counter dry": dry; not "the TV remote", a remote control)."""
        return self.adjective_like(tok, alone=False) and not self.physical(tok.lower_)

    def adjective_over_noun(self, word: str) -> int:
        """How much more often WordNet's tagged corpus uses the word as an adjective than as a noun
        (> 0: "flat", "snug"; < 0: "level", "top")."""
        return self.tagged_count(word, "a") - self.tagged_count(word, "n")

    def adjective_like(self, tok: Token, alone: bool = True) -> bool:
        """A bare word (or with ``alone=False`` any word) the tagger took for a noun that WordNet
        knows mostly as an adjective."""
        if alone and any(c.dep_ in ("det", "poss", "amod", "compound", "nummod") or c.lower_ == "of" for c in tok.children):
            return False    # "most of the fat" names the fat
        word = tok.lower_
        return len(self.wn.synsets(word, "a")) + len(self.wn.synsets(word, "s")) > len(self.wn.synsets(word, "n"))

    def quantifier_head(self, tok: Token) -> bool:
        """"most", "half", "some", "all" heading "X of it": a part, no thing of its own (the test of
        ``ObjectBuilder.build`` for "most of the fat")."""
        return tok.pos_ in ("ADJ", "DET", "PRON", "NUM") or tok.lower_ in ("half", "rest", "part", "bit") \
            or self.tagged_count(tok.lower_, "n") < self.tagged_count(tok.lower_, "a")

    def adverb_only(self, tok: Token) -> bool:
        """"store it indoors/NNS": a bare word the tagger took for a noun that WordNet knows as an
        adverb and in no noun sense (of the word or its singular)."""
        if tok.pos_ != "NOUN" or any(c.dep_ in ("det", "poss", "amod", "compound", "nummod") for c in tok.children):
            return False    # ("all of the toys", "any that are brown" name things)
        return self.has_adverb(tok.lower_) and not self.wn.synsets(tok.lower_, "n")

    def is_substance(self, lemma: str) -> bool:
        names = self.lexnames(self.noun_lemma(lemma), top=1)
        return bool(names) and names[0] in ("noun.substance", "noun.food")

    def edible_or_stuff(self, lemma: str, surface: str = "") -> bool:
        """One of WordNet's first two senses is a food or a substance ("dill", "black pepper": a
        plant first, a food next)."""
        return bool({"noun.food", "noun.substance"} & set(self.lexnames(self.noun_lemma(lemma, surface), top=2)))

    def lexnames(self, lemma: str, pos: str = "n", top: int = 3) -> list[str]:
        return [s.lexname() for s in self.wn.synsets(lemma, pos)[:top]]

    @staticmethod
    def complex_preposition(words: str) -> str | None:
        return _prepositions().get(words)

    @staticmethod
    def preposition_name(joined: str) -> str:
        """The gold-format name of a complex preposition joined with "_" ("off_of" is "off")."""
        row = _preposition_rows().get(joined.replace("_", " "))
        return row[1] if row else joined

    @staticmethod
    def discourse_marker(text: str) -> bool:
        low = text.lower()
        return any(low.startswith(w) for w, kind in _prepositions().items() if kind == "discourse")

    def mental(self, lemma: str) -> bool:
        """Every noun sense is of the mind ("mind", "taste", "liking")."""
        names = self.lexnames(lemma)
        return bool(names) and all(n in _MENTAL_NOUNS for n in names)

    @staticmethod
    def _held_by(landmark: Token) -> bool:
        """The landmark of "by" is a part (with its article) of what a verb of holding
        (``phrase_words.txt``: grips) holds: "handle the record/dobj by/prep<record the edges and the label"."""
        listed = landmark
        while listed.dep_ == "conj" and listed.head.i != listed.i:     # ("by the edges and the label")
            listed = listed.head
        verb = listed.head.head if listed.head.dep_ == "prep" else None
        verb = verb.head if verb is not None and verb.dep_ == "dobj" else verb
        return verb is not None and verb.pos_ == "VERB" and verb.lemma_.lower() in phrase_words()["grips"] \
            and any(c.dep_ in ("det", "poss") for c in listed.children)

    def circumstantial(self, prep: str, landmark: Token) -> bool:
        """A prepositional phrase that is no post-condition: "to your taste", "keep in mind", "for
        each person", "at the earliest time" (manner, beneficiary, time)."""
        lemma = self.noun_lemma(landmark.lemma_.lower(), landmark.lower_)
        names = self.lexnames(lemma)
        if prep == "on" and lemma in phrase_words()["on_idioms"]:
            return True     # "on your way out", "wash them on their own": when or how
        if not names or landmark.pos_ == "PRON":     # "over it" is about its antecedent
            return False
        if prep == "on" and lemma in _EVERY_SIDE and not any(c.dep_ == "prep" for c in landmark.children) \
                and any(c.dep_ in ("det", "predet") and c.lower_ in ("each", "both", "all", "every", "either") for c in landmark.children):
            return True     # "season the cutlets on both sides", "fry on each side": how, no place
        if prep == "from" and lemma in phrase_words()["directions"] and not any(
                c.dep_ in ("prep", "poss") for c in landmark.children) and not any(
                c.dep_ == "prep" and c.lower_ in ("to", "toward", "towards") for c in landmark.head.head.children):
            return True     # "wipe it from the top down", "from the inside": which way, no source (but
            # "scrape the bits from its underside", "from the top of the ear" name the whole)
        if prep in ("on", "at") and any(c.dep_ == "amod" and c.lower_ in phrase_words()["levels"] for c in landmark.children):
            return False    # "on low speed", "at medium power": a setting of the device, kept
        if prep == "between" and landmark.tag_ == "NNS" and landmark.dep_ == "pobj" and not any(
                c.dep_ in ("det", "poss", "nummod", "amod", "compound", "conj") or c.dep_ == "prep" and c.lower_ == "of"
                for c in landmark.children):
            # (a list is a place: "tuck socks between towels and sheets"; so are sheets of a stuff:
            # "stack them between sheets of parchment")
            return True     # "wait an hour between coats", "spray the brushes between washes": when, not where
        owned = any(c.dep_ == "poss" for c in landmark.children)
        if owned and prep in ("in", "into", "inside") and self.physical(lemma):
            return False    # a thing of one's own holds things, whatever WordNet's first senses: "keep it in its case"
        if owned and (names[0] not in _LOCATIVE and not set(names[:3]) & PHYSICAL
                      # (one's person is where a thing is taken: "take it to your doctor")
                      and not (prep == "to" and names[0] == "noun.person") or prep == "for"):
            # ("check the forecast for your destination": whose, not what is sought)
            return True
        if all(n in _MENTAL_NOUNS for n in names) and not (prep in _MARK_PREPS and visible_mark(self.wn, lemma)):
            return True     # "keep in mind", "to taste", "to your liking" (but "press it onto the mark")
        if prep in ("for", "per") and (names[0] in ("noun.person",) or lemma == "person"):
            return True
        if prep in ("in", "at") and (names[0] == "noun.shape" or lemma in phrase_words()["manner"]) \
                and not any(c.dep_ == "poss" or lemma in ("part", "sheet") and c.dep_ == "prep" and c.lower_ == "of"
                            for c in landmark.children):
            # ("soak them in equal parts of vinegar and water": a mixture, the stuff of its parts;
            # "roll it in a sheet of parchment": the stuff wrapped round)
            return True     # "in rows", "in a circle", "at an angle", "in a thin stream": an arrangement, a manner
        if prep == "in" and lemma in phrase_words()["conditions"]:
            return True     # "more often in hot weather": when, not where
        if prep in ("across", "against", "with", "along") and lemma in phrase_words()["fibres"]:
            return True     # "slice it across the grain": which way, no place
        if prep in ("in", "before", "after"):     # "in the evening", "before dinner" (but "in the pot")
            # ... and "in a circular motion": a way of acting, nothing physical
            # (not "in thirds": a result, a quantity first)
            return names[0] == "noun.time" or prep == "in" and bool({"noun.act", "noun.event"} & set(names)) \
                and not set(names) & PHYSICAL and names[0] != "noun.quantity"
        if prep == "at" and names[0] == "noun.attribute":
            return True     # "at room temperature", "at full power": a condition, no place
        if prep in ("out_of", "in", "by") and names[0] == "noun.attribute" and not set(names[:3]) & PHYSICAL:
            return True     # "move the chairs out of the way", "in the same way": a manner
        if prep == "with" and names[0] in ("noun.act", "noun.event") and not set(names[:3]) & PHYSICAL \
                and not any(c.dep_ == "prep" and c.lower_ == "of" for c in landmark.children):
            return True     # "pull it out with a gentle twist", "with a quick flick": a manner (not "a splash of milk")
        if prep == "by" and names[0] in ("noun.cognition", "noun.attribute"):
            return True     # "sort the toys by type", "by size", "by colour": how, not where
        if prep == "by" and self._held_by(landmark):
            return True     # "hold the glass by the edges", "hang it by its hem": the part held, no place
        if prep == "by" and self.by_body(landmark.lower_) and not any(c.dep_ in ("det", "poss", "amod") for c in landmark.children):
            return True     # "wash it by hand", "by eye": a bare body part behind "by" is the means
        if prep == "at" and lemma in phrase_words()["positions"] and names[0] != "noun.time" and any(
                c.dep_ in ("amod", "det", "nummod") and c.lower_ != "the" for c in landmark.children):
            return False    # "hang one at each end", "at the warm end": a place (but "at the end, add salt")
        # ("on the other end" is a place: a time only when that is the word's first sense)
        return prep in ("at", "during", "for") and "noun.time" in names or prep == "on" and names[0] == "noun.time"
