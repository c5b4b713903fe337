"""Restoring the articles of telegraphic commands, so the small spaCy model sees noun phrases.

Terse how-tos and crowd-sourced steps drop articles ("Place used bulb in trash can", "Pour body
wash onto wash cloth").  The small model then reads the verb as a noun and the participle as the
verb.  With "the" restored before each bare noun phrase -- behind the command's verb, behind a
preposition, behind the verb of a command that follows a connector -- it parses them as it parses
"Place the used bulb in the trash can".  The same variant reads a possessive as an article and
leaves out manner adverbs ("gently", "neatly").  None of these words carries meaning an
instruction records: its lemmas are those of the original text; only character offsets move, and
``Articled.original_offset`` maps them back.  ``clauses.py`` parses the variant beside the text and
keeps the better-grounded reading.

Word lists are data (``data/telegraphic.txt``).
"""
from __future__ import annotations

import bisect
import functools
from dataclasses import dataclass
from pathlib import Path

from spacy.language import Language

from app.importer.lexicon import Lexicon

DATA_PATH = Path(__file__).with_name("data") / "telegraphic.txt"
ARTICLE = "the "


@functools.lru_cache(maxsize=1)
def _lists() -> dict[str, frozenset[str]]:
    found: dict[str, set[str]] = {}
    for line in DATA_PATH.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if ":" not in line:
            continue
        kind, words = line.split(":", 1)
        found.setdefault(kind.strip(), set()).update(words.split())
    return {k: frozenset(v) for k, v in found.items()}


@dataclass(frozen=True)
class Articled:
    """A variant of a text: ``anchors`` pair, for every original word kept, its offset in ``text``
    with its offset in the original."""

    text: str
    anchors: tuple[tuple[int, int], ...]
    changed: bool

    def original_offset(self, offset: int) -> int:
        """The offset in the original text of a character of the variant (an added article maps to
        the word it stands before)."""
        k = bisect.bisect_right([a for a, _ in self.anchors], offset) - 1
        if k < 0:
            return offset
        new, old = self.anchors[k]
        return old + (offset - new)


def articled(nlp: Language, lex: Lexicon, text: str) -> Articled:
    """``text`` as a full sentence: "the" before each bare noun phrase of a command, "the" for a
    possessive ("your pan"), and no manner adverbs ("gently", "neatly": they say nothing the
    instruction records, and they make the small model misread the verb or its object).  When
    nothing changes, ``changed`` is False and ``text`` is the original."""
    words = _lists()
    every = list(nlp.tokenizer(text))
    tokens = [t for t in every if not _manner_adverb(t, lex)]
    parts: list[str] = []
    anchors: list[tuple[int, int]] = []
    length = 0
    changed = len(tokens) < len(every)
    for k, tok in enumerate(tokens):
        if k > 0 and _slot(tokens, k, words, lex) and _bare_noun(tokens, k, words, lex):
            parts.append(ARTICLE)
            length += len(ARTICLE)
            changed = True
        anchors.append((length, tok.idx))
        word = tok.text
        if tok.lower_ in words["possessive"]:
            word, changed = ("The" if tok.text[0].isupper() else "the"), True
        parts.append(word + tok.whitespace_)
        length += len(word + tok.whitespace_)
    return Articled("".join(parts), tuple(anchors), changed)


def _manner_adverb(tok, lex: Lexicon) -> bool:
    """"gently", "neatly", "evenly": an adverb of manner, which no instruction records."""
    low = tok.lower_
    if not (low.endswith("ly") and len(low) > 4 and lex.has_adverb(low)) or lex.is_base_verb(low):
        return False
    # "daily" is a newspaper too, but far more often an adverb
    return not lex.has_noun(low) or lex.tagged_count(low, "r") > lex.tagged_count(low, "n")


def _slot(tokens, k: int, words, lex: Lexicon) -> bool:
    """Where a noun phrase may start: behind the first word (the command's verb), behind a
    preposition, or behind a verb that follows a connector ("..., close dish washer")."""
    prev = tokens[k - 1].lower_
    if k == 1 and lex.is_base_verb(prev) or prev in words["preposition"]:
        return True
    if k >= 2 and lex.complex_preposition(f"{tokens[k - 2].lower_} {prev}"):
        # "next to sink", "out of fridge"; but "push the lever up to lock it": an infinitive with
        # its own object, not "up to" a lock
        after = tokens[k + 1].lower_ if k + 1 < len(tokens) else ""
        return not (prev == "to" and lex.is_base_verb(tokens[k].lower_) and after in words["opener"])
    if prev == "to":
        # "to right of"; "to bowl" where the word is mostly a noun and no object follows it (not the
        # infinitive of "to remove stubborn dirt", "allow it to rest")
        if k + 1 < len(tokens) and tokens[k + 1].lower_ == "of":
            return True
        after = tokens[k + 1] if k + 1 < len(tokens) else None
        if after is not None and after.lower_ == "for" and lex.is_base_verb(tokens[k].lower_):
            return False    # "leave them out to air for an hour": an infinitive, how long it goes on
        return lex.mostly_noun(tokens[k].lower_) and (after is None or not after.is_alpha or after.lower_ in words["preposition"]
                                                      or after.lower_ in words["connector"])
    if prev == "of" and k >= 3:     # the landmark of a complex preposition: "to the left of plate"
        before = [t.lower_ for t in tokens[max(0, k - 4):k]]
        return any(lex.complex_preposition(" ".join(before[i:])) for i in range(len(before) - 2))
    # (not inside a compound: "the bottles and soap dishes" are no soaping of the dishes; nor
    # behind two positions joined: "the left and right corners" are no righting of corners)
    return k >= 2 and tokens[k - 2].lower_ in words["connector"] and lex.is_base_verb(prev) \
        and not lex.wn.synsets(f"{prev}_{tokens[k].lower_}", "n") \
        and not (prev in words["position"] and k >= 3 and tokens[k - 3].lower_ in words["position"])


def _bare_noun(tokens, k: int, words, lex: Lexicon) -> bool:
    tok = tokens[k]
    low = tok.lower_
    if _sweep(tokens, k, lex) or k > 0 and tokens[k - 1].lower_ == "by" and lex.by_body(low):
        return False    # "from top to bottom", "by hand": a manner, bare by nature
    if k >= 2 and tokens[k - 1].lower_ == "by" and tokens[k - 2].lower_ == low:
        return False    # "side by side", "section by section": so is a noun repeated around "by"
    if k > 0 and tokens[k - 1].lower_ == "between" and low.endswith("s") and (lex.wn.morphy(low, "n") or low) != low:
        return False    # "wait an hour between coats": a bare plural says when (lexicon.circumstantial)
    if k > 0 and lex.adverb_phrase(tokens[k - 1].lower_, low) and not (k + 1 < len(tokens) and tokens[k + 1].lower_ == "of"):
        return False    # "in place", "on top": an adverb of two words (WordNet's in_situ), no noun phrase
    if k + 1 < len(tokens) and tokens[k + 1].lower_ == "of":
        # complex prepositions: "on top of" stays, "to right of" is "to the right of"
        prev = tokens[k - 1].lower_
        if lex.complex_preposition(f"{prev} {low} of"):
            return False
        if lex.complex_preposition(f"{prev} the {low} of"):
            return True
    if not tok.is_alpha or any(low in words[kind] for kind in ("opener", "preposition", "particle", "connector")):
        return False
    if low.endswith("ing") and lex.inflected_verb(low) and k + 1 < len(tokens) and (
            tokens[k + 1].like_num or tokens[k + 1].lower_ in words["opener"]):
        return False    # "by folding three corners", "after removing the lid": a gerund with its object
    if lex.has_adverb(low):
        return False    # "stir well", "bring home": an adverb, no noun phrase
    # a participle opens a noun phrase too: "in preheated oven", "add melted butter"
    return lex.has_noun(low) or lex.has_adjective(low) or low.endswith("ed") and lex.inflected_verb(low)


def _sweep(tokens, k: int, lex: Lexicon) -> bool:
    """``tokens[k]`` is a noun of "from N to N" (both bare, nouns of position: syntax.bare_range)."""
    def at(i: int) -> str:
        return tokens[i].lower_ if 0 <= i < len(tokens) else ""
    if at(k - 1) == "from" and at(k + 1) == "to":
        return lex.sweep_nouns(at(k), at(k + 2))
    return at(k - 1) == "to" and at(k - 3) == "from" and lex.sweep_nouns(at(k - 2), at(k))

