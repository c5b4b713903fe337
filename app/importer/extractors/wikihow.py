"""wikiHow's article markup (2020 layout), which says more than its JSON-LD.

``div.section.steps`` is one method/part, titled by ``h3 span.mw-headline``; inside,
``ol.steps_list_2 > li`` are the steps, each ``div.step`` starting with the bold summary
``b.whb`` followed by detail sentences and bullet lists.  The JSON-LD merges summary and details
into one string, so for wikiHow pages this adapter runs before the structured-data readers.
"""
from __future__ import annotations

from selectolax.parser import HTMLParser, Node

from app.importer.extractors.common import ExtractedStep, has_letters, node_text, split_sentences

_REMOVE = "script, style, noscript, sup.reference, .ts_popup, .reference-tooltip, .step_num, .wh_ad_inner, .mwimg, .m-video, video"


def is_wikihow(tree: HTMLParser) -> bool:
    return tree.css_first("div.section.steps ol > li div.step b.whb, div.section.steps ol.steps_list_2 > li div.step") is not None


def _items(section: Node) -> list[Node]:
    """The step items; layouts without ``steps_list_2`` still put each step in ``ol > li``."""
    return section.css("ol.steps_list_2 > li") or [li for li in section.css("ol > li") if li.css_first("div.step")]


def _section_title(section: Node) -> str | None:
    headline = section.css_first("h3 .mw-headline") or section.css_first("h2 .mw-headline")
    if headline is None:
        return None
    title = node_text(headline)
    return title if title.lower() != "steps" else None


def _list_item_texts(step: Node) -> list[str]:
    """Each bullet of the step's lists as its own text (nested bullets separately), in order."""
    texts = []
    for item in step.css("li"):
        own = node_text(item)
        for sub in item.css("ul, ol"):
            own = own.replace(node_text(sub), " ")
        texts.extend(split_sentences(own))
    return texts


def _step(div: Node, section: str | None) -> ExtractedStep | None:
    for junk in div.css(_REMOVE):
        junk.decompose()
    bold = div.css_first("b.whb")
    summary = node_text(bold) if bold is not None else ""
    if bold is not None:
        bold.decompose()
    bullets = _list_item_texts(div)
    for lst in div.css("ul, ol"):
        if lst.parent is not None and lst.parent.mem_id == div.mem_id:
            lst.decompose()
    inline = split_sentences(node_text(div))
    if not has_letters(summary):    # a step without bold text: its first sentence is the summary
        if not inline:
            return None
        summary, inline = inline[0], inline[1:]
    return ExtractedStep(text=summary, section=section, details=tuple(inline + bullets))


def extract_wikihow(tree: HTMLParser) -> list[ExtractedStep]:
    steps: list[ExtractedStep] = []
    sections = tree.css("div.section.steps")
    for section in sections:
        title = _section_title(section) if len(sections) > 1 else None
        for item in _items(section):
            div = item.css_first("div.step")
            if div is not None and (step := _step(div, title)):
                steps.append(step)
    return steps
