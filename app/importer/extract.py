"""Ordered how-to steps from a saved or fetched page (or plain text).

The readers are tried from the most to the least explicit markup, and the first that finds at
least one step wins (``HowToDocument.method`` says which):

1. ``wikihow`` -- wikiHow's own layout, when present: it separates each step's bold summary
   from its advice, which wikiHow's JSON-LD flattens into one string;
2. ``jsonld`` -- schema.org ``HowTo`` / ``Recipe`` in JSON-LD;
3. ``microdata`` -- the same vocabulary as ``itemprop`` attributes;
4. ``generic`` -- step blocks, ordered lists, then main-content paragraphs;
5. ``text`` -- input with no markup at all is read as plain text.

Bad input raises ``EmptyDocumentError``, ``NotTextError`` or ``NoStepsError`` (all
``ExtractionError``), never anything else.
"""
from __future__ import annotations

import re

from selectolax.parser import HTMLParser

from app.importer.errors import EmptyDocumentError, NoStepsError
from app.importer.extractors.common import (
    NOISE_TAGS,
    ExtractedStep,
    HowToDocument,
    check_is_text,
    clean_title,
    has_letters,
    node_text,
)
from app.importer.extractors.generic import extract_generic
from app.importer.extractors.jsonld import extract_jsonld, jsonld_name
from app.importer.extractors.microdata import extract_microdata
from app.importer.extractors.text import DEFAULT_TITLE, steps_from_text
from app.importer.extractors.wikihow import extract_wikihow, is_wikihow

__all__ = ["ExtractedStep", "HowToDocument", "extract_steps", "steps_from_text"]

_TAG = re.compile(r"<\s*/?\s*[a-zA-Z!][^>]*>")


def _title(tree: HTMLParser, structured_name: str | None) -> str:
    candidates = [structured_name, jsonld_name(tree)]
    og = tree.css_first('meta[property="og:title"]')
    if og is not None:
        candidates.append(og.attributes.get("content"))
    for selector in ("title", "h1"):
        node = tree.css_first(selector)
        if node is not None:
            candidates.append(node_text(node))
    for raw in candidates:
        if raw and has_letters(title := clean_title(raw)):
            return title
    return DEFAULT_TITLE


def extract_steps(html: str, url: str | None = None) -> HowToDocument:
    """Read the steps of a how-to page; ``url`` is only recorded as the document's source."""
    check_is_text(html, "page")
    if not html.strip():
        raise EmptyDocumentError(f"the page{' ' + url if url else ''} is empty")
    if not _TAG.search(html):
        doc = steps_from_text(html)
        return HowToDocument(doc.title, doc.steps, url, doc.method)
    tree = HTMLParser(html)
    if tree.root is None:
        raise EmptyDocumentError(f"the page{' ' + url if url else ''} has no content")
    if is_wikihow(tree):
        title = _title(tree, None)
        steps = extract_wikihow(tree)
        if steps:
            return HowToDocument(title, tuple(steps), url, "wikihow")
    for method, reader in (("jsonld", extract_jsonld), ("microdata", extract_microdata)):
        name, steps = reader(tree)
        if steps:
            return HowToDocument(_title(tree, name), tuple(steps), url, method)
    title = _title(tree, None)
    tree.strip_tags(list(NOISE_TAGS))
    body = tree.body
    if body is None or not has_letters(node_text(body)):
        raise EmptyDocumentError(f"the page{' ' + url if url else ''} has no visible text")
    steps = extract_generic(tree)
    if not steps:
        raise NoStepsError(
            f"found no steps in the page{' ' + url if url else ''} ({title!r}): no HowTo/Recipe data, "
            "no step blocks, no ordered list and no main-content paragraphs"
        )
    return HowToDocument(title, tuple(steps), url, "generic")
