"""Output types of step extraction and the text clean-up every extractor shares."""
from __future__ import annotations

import re
from dataclasses import dataclass

from selectolax.parser import Node

from app.importer.errors import NotTextError


@dataclass(frozen=True)
class ExtractedStep:
    """One step.  For wikiHow ``text`` is the bold summary and ``details`` the sentences after it."""

    text: str
    section: str | None = None
    details: tuple[str, ...] = ()


@dataclass(frozen=True)
class HowToDocument:
    """The ordered steps of a how-to; ``method`` names the extractor that found them."""

    title: str
    steps: tuple[ExtractedStep, ...]
    source: str | None
    method: str     # "jsonld" | "microdata" | "wikihow" | "generic" | "text"


_FOOTNOTE = re.compile(r"\[\s*(?:\d{1,3}|[a-z]|citation needed|note \d+)\s*\]", re.I)
_SPACE_BEFORE_PUNCT = re.compile(r"\s+([.,;:!?)\]%])")
_SPACE_AFTER_OPEN = re.compile(r"([(\[])\s+")
_WS = re.compile(r"\s+")
_ADVERT = re.compile(r"^(?:advertisement\s*)+|(?:\s*advertisement)+$", re.I)
# control characters other than tab/newline/carriage return/form feed, and U+FFFD (bad decoding)
_JUNK = re.compile("[\x00-\x08\x0b\x0e-\x1f\x7f\ufffd]")
_SENTENCE_END = re.compile(r"(?<=[.!?])[\"')\]]*\s+(?=[\"'(\[]?[A-Z0-9])")
_ABBREVIATIONS = ("e.g.", "i.e.", "etc.", "approx.", "tbsp.", "tsp.", "oz.", "lb.", "min.", "no.", "vs.", "ca.")

NOISE_TAGS = ("script", "style", "noscript", "template", "svg", "iframe", "object", "embed", "img",
              "picture", "video", "audio", "canvas", "figure", "figcaption", "button", "select", "input")


def clean_text(text: str) -> str:
    """Collapse whitespace, drop footnote markers like ``[1]`` and stray "Advertisement" labels."""
    text = _FOOTNOTE.sub("", text.replace("\u00a0", " ").replace("\u200b", ""))
    text = _WS.sub(" ", text).strip()
    text = _SPACE_BEFORE_PUNCT.sub(r"\1", text)
    text = _SPACE_AFTER_OPEN.sub(r"\1", text)
    return _ADVERT.sub("", text).strip()


def node_text(node: Node) -> str:
    """The visible text of ``node``, cleaned (tags become spaces, so words never glue together)."""
    return clean_text(node.text(separator=" "))


def has_letters(text: str) -> bool:
    return any(ch.isalpha() for ch in text)


def split_sentences(text: str) -> list[str]:
    """Split prose into sentences at ``. ! ?`` followed by a capital, sparing common abbreviations."""
    parts: list[str] = []
    for piece in _SENTENCE_END.split(clean_text(text)):
        if parts and parts[-1].lower().endswith(_ABBREVIATIONS):
            parts[-1] = f"{parts[-1]} {piece}"
        elif piece:
            parts.append(piece)
    return [p for p in parts if has_letters(p)]


def check_is_text(text: str, what: str = "document") -> None:
    """Refuse binary data: NUL bytes, or more than 2 % control/undecodable characters."""
    if not isinstance(text, str):
        raise NotTextError(f"the {what} is {type(text).__name__}, not text")
    if "\x00" in text:
        raise NotTextError(f"the {what} contains NUL bytes: it is binary data, not text or HTML")
    sample = text[:200_000]
    junk = len(_JUNK.findall(sample))
    if sample and junk / len(sample) > 0.02:
        raise NotTextError(
            f"the {what} looks like binary data, not text or HTML "
            f"({junk} of {len(sample)} characters are control or undecodable characters)"
        )


_TITLE_SUFFIX = re.compile(r"\s*[:\-–|]\s*\d+\s+(?:easy\s+|simple\s+)?steps?\b.*$", re.I)
_WITH_PICTURES = re.compile(r"\s*\((?:with\s+)?(?:pictures|video|photos)[^)]*\)\s*", re.I)
_WAYS_TO = re.compile(r"^\d+\s+(?:easy\s+|simple\s+|quick\s+|best\s+|great\s+)?ways\s+to\s+", re.I)
_SITE_SEPARATOR = re.compile(r"\s+[|\-–—]\s+")


def clean_title(title: str) -> str:
    """``"How to Marinate Pork: 13 Steps (with Pictures) - wikiHow"`` -> ``"How to Marinate Pork"``."""
    title = clean_text(title)
    parts = _SITE_SEPARATOR.split(title)
    if len(parts) > 1:
        title = max(parts[:-1], key=len) if len(parts) > 2 else parts[0]
    title = _WITH_PICTURES.sub(" ", title)
    title = _TITLE_SUFFIX.sub("", title)
    title = _WAYS_TO.sub("How to ", title)
    return clean_text(title)
