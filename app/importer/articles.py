"""Restoring the articles of telegraphic commands, so the small spaCy model sees noun phrases.

Terse how-tos and crowd-sourced steps drop articles ("Place used bulb in trash can", "Pour body
wash onto wash cloth").  The small model then reads the verb as a noun and the participle as the
verb.  With "the" restored before each bare noun phrase -- behind the command's verb, behind a
preposition, behind the verb of a command that follows a connector -- it parses them as it parses
"Place the used bulb in the trash can".  The added words carry no meaning of their own: the
instruction's lemmas are those of the original text; only character offsets move, and
:func:`original_offset` maps them back.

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
    text: str
    inserted: tuple[int, ...]     # positions in ``text`` where an article was added, ascending

    def original_offset(self, offset: int) -> int:
        """The offset in the text before the articles were added."""
        ends = [i + len(ARTICLE) for i in self.inserted]
        return offset - len(ARTICLE) * bisect.bisect_right(ends, offset)


def articled(nlp: Language, lex: Lexicon, text: str) -> Articled:
    """``text`` with "the" before each bare noun phrase of a command (none added: the same text)."""
    words = _lists()
    tokens = list(nlp.tokenizer(text))
    parts: list[str] = []
    inserted: list[int] = []
    length = 0
    for k, tok in enumerate(tokens):
        if k > 0 and _slot(tokens, k, words, lex) and _bare_noun(tokens, k, words, lex):
            inserted.append(length)
            parts.append(ARTICLE)
            length += len(ARTICLE)
        parts.append(tok.text_with_ws)
        length += len(tok.text_with_ws)
    return Articled("".join(parts), tuple(inserted))


def _slot(tokens, k: int, words, lex: Lexicon) -> bool:
    """Where a noun phrase may start: behind the first word (the command's verb), behind a
    preposition, or behind a verb that follows a connector ("..., close dish washer")."""
    prev = tokens[k - 1].lower_
    if k == 1 and lex.is_base_verb(prev) or prev in words["preposition"]:
        return True
    if prev == "to":
        # "to right of"; "to bowl" where the word is mostly a noun and no object follows it (not the
        # infinitive of "to remove stubborn dirt", "allow it to rest")
        if k + 1 < len(tokens) and tokens[k + 1].lower_ == "of":
            return True
        after = tokens[k + 1] if k + 1 < len(tokens) else None
        return lex.mostly_noun(tokens[k].lower_) and (after is None or not after.is_alpha or after.lower_ in words["preposition"]
                                                      or after.lower_ in words["connector"])
    if prev == "of" and k >= 3:     # the landmark of a complex preposition: "to the left of plate"
        before = [t.lower_ for t in tokens[max(0, k - 4):k]]
        return any(lex.complex_preposition(" ".join(before[i:])) for i in range(len(before) - 2))
    return k >= 2 and tokens[k - 2].lower_ in words["connector"] and lex.is_base_verb(prev)


def _bare_noun(tokens, k: int, words, lex: Lexicon) -> bool:
    tok = tokens[k]
    low = tok.lower_
    if k + 1 < len(tokens) and tokens[k + 1].lower_ == "of":
        # complex prepositions: "on top of" stays, "to right of" is "to the right of"
        prev = tokens[k - 1].lower_
        if lex.complex_preposition(f"{prev} {low} of"):
            return False
        if lex.complex_preposition(f"{prev} the {low} of"):
            return True
    if not tok.is_alpha or any(low in words[k] for k in ("opener", "preposition", "particle", "connector")):
        return False
    if lex.has_adverb(low):
        return False    # "stir well", "bring home": an adverb, no noun phrase
    # a participle opens a noun phrase too: "in preheated oven", "add melted butter"
    return lex.has_noun(low) or lex.has_adjective(low) or low.endswith("ed") and lex.inflected_verb(low)
