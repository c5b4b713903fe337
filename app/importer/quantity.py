"""Amounts, counts, fill levels, temperatures and durations read off a dependency parse.

The vocabulary (unit names, number words) lives in ``data/units.tsv`` and ``data/numbers.tsv`` so a
new unit is a data edit.  Everything here works on spaCy tokens and returns :class:`Quant` values in
the gold format's units (``milliliter``, ``teaspoon``, ``piece``, ``full``, ``celsius``, ``minute``).
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from pathlib import Path

from spacy.tokens import Token

from app.importer.types import Quant

_DATA = Path(__file__).with_name("data")
_NUMBER = re.compile(r"^(\d+(?:[.,]\d+)?)$")
_FRACTION = re.compile(r"^(\d+)/(\d+)(?:st|nd|rd|th|ths|rds|nds|s)?$")
_RANGE = re.compile(r"^(\d+(?:\.\d+)?)[-–](\d+(?:\.\d+)?)$")
_FREQUENCY = {"every", "each", "once", "twice", "thrice", "per"}
_GLUED = re.compile(r"^(\d+(?:\.\d+)?)([a-z]+)$")   # "400ml"
_TEMPERATURE = re.compile(
    r"(\d+(?:\.\d+)?)\s*(?:°|º|degrees?|deg\.?)\s*(f|c|fahrenheit|celsius|centigrade)\b"
    r"|(\d+(?:\.\d+)?)\s*°?\s*(f|c)\b(?=[\s).,;]|$)"
    # no scale ("to 350 degrees", "at 400°", not "turn it 90 degrees"): how-tos that give none
    # are American, in Fahrenheit
    r"|(?<=\bto |\bat )(\d+(?:\.\d+)?)\s*(?:°|degrees?\b)(?!\s*(?:f|c|fahrenheit|celsius|centigrade)\b)",
    re.IGNORECASE,
)


@dataclass(frozen=True)
class Unit:
    name: str       # gold-format unit name, "-" for indefinite-amount words
    kind: str       # amount | time | indefinite | measured (indefinite behind "a" or a number)


def _rows(name: str) -> list[list[str]]:
    rows = []
    for line in (_DATA / name).read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            rows.append(line.split("\t"))
    return rows


@functools.lru_cache(maxsize=1)
def units() -> dict[str, Unit]:
    return {r[0]: Unit(r[1], r[2]) for r in _rows("units.tsv")}


@functools.lru_cache(maxsize=1)
def number_words() -> dict[str, float]:
    return {r[0]: float(r[1]) for r in _rows("numbers.tsv")}


def unit_of(tok: Token) -> Unit | None:
    """The unit a noun token names ("cups" -> cup, "ml" -> milliliter), else None."""
    low = tok.lower_
    for form in (low, tok.lemma_.lower(), low.rstrip("s"), low[:-2] if low.endswith("es") else low):   # "pinches"
        if form in units():
            unit = units()[form]
            if unit.kind == "measured":
                # "a sheet of foil", "two strips of tape", "between sheets of parchment" measure the
                # stuff; "the strips of flesh" are the pieces themselves
                counted = any(c.dep_ in ("det", "nummod") and (c.lower_ in ("a", "an", "another") or c.like_num)
                              for c in tok.children) or tok.tag_ == "NNS" and not any(
                    c.dep_ in ("det", "poss", "nummod", "amod") for c in tok.children)
                return Unit(unit.name, "indefinite") if counted else None
            if unit.kind == "length":
                # "3 feet of rope", "about 2 m": a length counted by a number (not "the foot of the bed")
                counted = any(c.dep_ in ("nummod", "quantmod") or c.like_num for c in tok.children)
                return Unit(unit.name, "amount") if counted else None
            return unit
    return None


def number_value(tok: Token, *, allow_article: bool = False) -> float | None:
    """The value of a number token: digits, fractions ("3/4", "3/5ths"), number words."""
    text = tok.lower_
    if m := _NUMBER.match(text):
        return float(m.group(1).replace(",", "."))
    if m := _FRACTION.match(text):
        den = int(m.group(2))
        return round(int(m.group(1)) / den, 4) if den else None
    if text in ("a", "an", "another") and not allow_article:
        return None
    return number_words().get(text)


def glued(tok: Token) -> Quant | None:
    """A number glued to its unit in one token: "400ml", "2l"."""
    m = _GLUED.match(tok.lower_)
    if m and m.group(2) in units() and units()[m.group(2)].kind not in ("indefinite", "measured"):
        return Quant(float(m.group(1)), units()[m.group(2)].name)
    return None


def count_of(noun: Token, allow_article: bool = False) -> tuple[float, float | None] | None:
    """The number (or range) modifying a noun: "3 tea bags", "1 to 2 teaspoons", "3 or 4", "10-15"."""
    children = sorted(noun.children, key=lambda c: c.dep_ == "det")   # "a few drops": "few" first
    if vague(noun):
        return None     # "a few drops", "several minutes": no number (but "a couple of hours" is 2)
    for child in children:
        if child.dep_ not in ("nummod", "quantmod", "det", "amod", "compound", "predet") or child.i > noun.i:
            continue
        if m := _RANGE.match(child.lower_):
            return float(m.group(1)), float(m.group(2))
        value = number_value(child, allow_article=allow_article and child.dep_ in ("det", "nummod"))   # "at least an hour"
        if value is None:
            continue
        whole = _whole_before(child) if "/" in child.text and value < 1 else None
        if whole is not None:
            return whole + value, None      # "2 1/4 cups"
        lower = [number_value(q) for q in child.children if q.dep_ == "quantmod" and q.i < child.i]
        lower += [number_value(q) for q in noun.children if q.dep_ == "quantmod" and q.i < child.i]
        lower = [v for v in lower if v is not None]
        if lower:
            return lower[0], value
        # "3 or 4" (conj), "3-4" (the parser hangs the 4 below the 3)
        upper = [number_value(c) for c in child.children if c.dep_ == "conj" or (c.pos_ == "NUM" and c.i > child.i)]
        upper = [v for v in upper if v is not None]
        if upper:
            return value, upper[0]
        return value, None
    return None


_VAGUE = frozenset({"few", "several", "some", "many", "more", "any"})


def vague(noun: Token) -> bool:
    """The noun is counted with no number: "a few drops", "several minutes", "some cups"."""
    return any(c.lower_ in _VAGUE and c.i < noun.i for c in noun.children) and not any(
        c.like_num and c.i < noun.i for c in noun.children)      # "10 more minutes" has its number


def _whole_before(fraction: Token) -> float | None:
    """The whole number of a mixed number, right before its fraction: "2" of "2 1/4"."""
    if fraction.i == 0:
        return None
    before = fraction.doc[fraction.i - 1]
    value = number_value(before) if before.like_num and before.text.isdigit() else None
    return value if value is not None and before.head.i in (fraction.i, fraction.head.i) else None


def quant(value: float, upper: float | None, unit: str, of: str | None = None) -> Quant:
    return Quant(value=value, unit=unit, upper=upper, of=of)


def fill_level(tokens: list[Token]) -> Quant | None:
    """"3/4 full", "half full", "3/5ths full of cereal": a fill level (unit ``full``)."""
    for i, tok in enumerate(tokens):
        if tok.lower_ != "full":
            continue
        before = tokens[max(0, i - 3):i]
        for k in range(len(before) - 1, -1, -1):
            value = number_value(before[k])
            if value is None:
                continue
            # "three-quarters full", "two thirds full": the count of the parts named right behind it
            parts = next((_PARTS[t.lower_] for t in before[k + 1:] if t.lower_ in _PARTS), None)
            return Quant(value / parts if parts and value >= 1 else value, "full")
    return None


_PARTS = {"halves": 2, "thirds": 3, "quarters": 4, "fourths": 4, "fifths": 5}


def fill_part(tok: Token) -> bool:
    """"keep the tank a quarter/dobj full/amod": the part of a fill level, no thing acted on."""
    return (tok.lower_ in _PARTS or tok.lower_ in ("half", "third", "quarter", "fourth", "fifth")) and any(
        c.dep_ == "amod" and c.lower_ == "full" for c in tok.children)
_FRACTION_WORDS = {"half": 0.5, "one half": 0.5, "a third": 1 / 3, "one third": 1 / 3, "two thirds": 2 / 3,
                   "a quarter": 0.25, "one quarter": 0.25, "three quarters": 0.75, "three fourths": 0.75}
_FILL_LEVEL = re.compile(
    r"(?i)\b(?:(?:about|approximately|around|roughly|nearly|almost)\s+)?"
    r"(?:(?P<num>\d+)\s*/\s*(?P<den>\d+)(?:ths|rds|nds|s)?|(?P<pct>\d+)\s*%|(?P<words>"
    + "|".join(w.replace(" ", "[- ]") for w in sorted(_FRACTION_WORDS, key=len, reverse=True)) + r"))\s+full\b"
    r"|\bhalfway\b(?!\s+(?:through|down|up|in|into|around|between|across|to|along|point))")
_FILLING = re.compile(r"(?i)\b(?:fill|refill)\b")     # (a command: not "..., filling each one 3/4 full")


def blank_fill_levels(text: str) -> tuple[str, list[tuple[int, Quant]]]:
    """Replace each fill level of a filling ("about three-quarters full", "3/4 full", "halfway") by
    spaces; return the levels with their offsets.  Left in, "about three-quarters full with water"
    derails the parse: "about" becomes a preposition and the water the level's."""
    found = []
    for m in _FILL_LEVEL.finditer(text):
        if not _FILLING.search(text[:m.start()]):
            continue        # "a bathtub full of hot water", "turn the tray halfway through": no filling
        if m.group("num"):
            den = int(m.group("den"))
            value = round(int(m.group("num")) / den, 4) if den else None
        elif m.group("pct"):
            value = int(m.group("pct")) / 100
        elif m.group("words"):
            value = round(_FRACTION_WORDS[re.sub(r"[- ]+", " ", m.group("words").lower())], 4)
        else:
            value = 0.5     # "halfway"
        if value:
            found.append((m.start(), m.end(), Quant(value, "full")))
    chars = list(text)
    for start, end, _ in found:
        chars[start:end] = " " * (end - start)
    return "".join(chars), [(start, q) for start, _, q in found]


def blank_temperatures(text: str) -> tuple[str, list[tuple[int, Quant]]]:
    """Replace each temperature (with a leading "to"/"at") by spaces; return the temperatures
    with their offsets -- "Preheat the oven to 350 degrees F (175 degrees C)" gives two."""
    found = []
    for m in _TEMPERATURE.finditer(text):
        value, scale = next((m.group(k), m.group(k + 1) if k < 5 else "f") for k in (1, 3, 5) if m.group(k))
        unit = "fahrenheit" if scale.lower().startswith("f") else "celsius"
        found.append((m.start(), m.end(), Quant(float(value), unit)))
    if not found:
        return text, []
    chars = list(text)
    for start, end, _ in found:
        lead = re.search(r"\b(?:to|at)\s+(?:about\s+|around\s+|approximately\s+)?$", text[:start])
        for i in range(lead.start() if lead else start, end):
            chars[i] = " "
    return "".join(chars), [(start, q) for start, _, q in found]


def frequency(noun: Token) -> bool:
    """ "every few minutes", "once a week", "twice a day": how often, which is no duration."""
    marks = [c for c in noun.children if c.dep_ in ("det", "advmod", "predet", "quantmod", "amod", "nummod")]
    # "every/quantmod few/amod seconds": the mark may hang on the number word
    marks += [g for c in marks for g in c.children if g.dep_ in ("quantmod", "advmod", "det")]
    return any(c.lower_ in _FREQUENCY for c in marks)


def duration(noun: Token) -> Quant | None:
    """A duration headed by a time unit ("10 minutes", "a couple of hours", "10 to 15 minutes")."""
    if frequency(noun):
        return None
    unit = unit_of(noun)
    if unit is not None and unit.kind == "time":
        counted = count_of(noun, allow_article=True)      # "for an hour"
        if counted is None:
            return None
        return Quant(counted[0], unit.name, counted[1])
    # "a couple of hours": the number word heads, the unit hangs below "of"
    value = number_value(noun)
    for child in noun.children:
        if child.dep_ == "prep" and child.lower_ == "of":
            for obj in child.children:
                u = unit_of(obj)
                if obj.dep_ == "pobj" and u is not None and u.kind == "time" and value is not None:
                    return Quant(value, u.name)
    return None


def measure(tok: Token) -> list[Quant]:
    """"2 inches (5 cm)": the amount a measure token gives, and the same amount in the other unit
    the parser hung on it."""
    out = []
    for t in [tok, *(c for c in tok.children if c.dep_ == "appos")]:
        unit, counted = unit_of(t), count_of(t)
        if unit is not None and unit.kind == "amount" and counted is not None:
            out.append(quant(counted[0], counted[1], unit.name))
    return out
