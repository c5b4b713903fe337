"""schema.org ``HowTo`` / ``Recipe`` steps from JSON-LD blocks.

Sites write every shape the vocabulary allows: a bare object, a list, an ``@graph``; ``step`` or
``recipeInstructions`` as one string, a list of strings, ``HowToStep``\\ s, ``HowToSection``\\ s
with ``itemListElement``, or an ``ItemList``.  All of them end up as ``ExtractedStep``\\ s; a
multi-line step text keeps its first line as the step and the other lines as details (wikiHow
writes its bold summary on the first line).
"""
from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

from selectolax.parser import HTMLParser

from app.importer.extractors.common import ExtractedStep, clean_text, has_letters

_HOWTO_TYPES = ("HowTo", "Recipe")


def _types(obj: dict) -> set[str]:
    raw = obj.get("@type", ())
    raw = [raw] if isinstance(raw, str) else raw if isinstance(raw, list) else []
    return {str(t).rsplit("/", 1)[-1] for t in raw}


def _walk(data: Any) -> Iterator[dict]:
    """Every dict in a JSON-LD value, depth first, in document order."""
    stack = [data]
    while stack:
        item = stack.pop()
        if isinstance(item, dict):
            yield item
            stack.extend(reversed(list(item.values())))
        elif isinstance(item, list):
            stack.extend(reversed(item))


def json_ld_objects(tree: HTMLParser) -> list[dict]:
    """All parsed JSON-LD objects of the page; malformed blocks are skipped, not fatal."""
    found: list[dict] = []
    for script in tree.css('script[type="application/ld+json"]'):
        try:
            data = json.loads(script.text() or "", strict=False)
        except (ValueError, RecursionError):
            continue
        found.extend(_walk(data))
    return found


def _text_of(value: Any) -> str:
    if isinstance(value, str):
        # step texts sometimes carry markup ("<p>Mix.</p>"); parse it out
        return HTMLParser(value).text(separator=" ") if "<" in value else value
    return ""


def _step_from_text(text: str, section: str | None) -> ExtractedStep | None:
    lines = [clean_text(line) for line in text.splitlines()]
    lines = [line for line in lines if has_letters(line)]
    if not lines:
        return None
    return ExtractedStep(text=lines[0], section=section, details=tuple(lines[1:]))


_MAX_DEPTH = 40   # real pages nest 3-4 levels; deeper is junk, and must not exhaust the stack


def _steps(value: Any, section: str | None, depth: int = 0) -> list[ExtractedStep]:
    """Flatten one ``step`` / ``recipeInstructions`` / ``itemListElement`` value."""
    if depth > _MAX_DEPTH:
        return []
    if isinstance(value, str):
        return [s for line in value.splitlines() if (s := _step_from_text(_text_of(line), section))]
    if isinstance(value, list):
        return [step for item in value for step in _steps(item, section, depth + 1)]
    if not isinstance(value, dict):
        return []
    types = _types(value)
    if "HowToTip" in types:
        return []
    if isinstance(value.get("item"), dict):     # ItemList > ListItem > item
        return _steps(value["item"], section, depth + 1)
    if "HowToSection" in types or ("itemListElement" in value and not value.get("text")):
        name = clean_text(_text_of(value.get("name"))) or None
        inner = _steps(value.get("itemListElement", ()), name if "HowToSection" in types else section, depth + 1)
        if "HowToStep" in types and inner:   # a step made of HowToDirections: one step
            return [ExtractedStep(text=inner[0].text, section=section,
                                  details=tuple(s.text for s in inner[1:]))]
        return inner
    text = _text_of(value.get("text")) or _text_of(value.get("name")) or _text_of(value.get("description"))
    step = _step_from_text(text, section)
    return [step] if step else []


def extract_jsonld(tree: HTMLParser) -> tuple[str | None, list[ExtractedStep]]:
    """(name, steps) of the first HowTo, else the first Recipe, that has steps."""
    objects = json_ld_objects(tree)
    for wanted in _HOWTO_TYPES:
        for obj in objects:
            if wanted not in _types(obj):
                continue
            value = obj.get("step") if wanted == "HowTo" else obj.get("recipeInstructions")
            steps = _steps(value, None)
            if steps:
                name = clean_text(_text_of(obj.get("name")) or _text_of(obj.get("headline"))) or None
                return name, steps
    return None, []


def jsonld_name(tree: HTMLParser) -> str | None:
    """A page name from any JSON-LD object (Article headline, WebPage name) for the title."""
    for obj in json_ld_objects(tree):
        if _types(obj) & {"HowTo", "Recipe", "Article", "NewsArticle", "BlogPosting"}:
            name = _text_of(obj.get("name")) or _text_of(obj.get("headline"))
            if name.strip():
                return clean_text(name)
    return None
