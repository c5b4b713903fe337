"""Steps of pages without structured data: step blocks, ordered lists, then main-content prose.

After dropping the page furniture (navigation, headers, footers, sidebars, related links, ads)
it tries, in order of how clearly the markup says "these are steps":

1. repeated blocks whose class is ``step`` (Instructables ``section.step``, eHow ``div.mod.step``);
   when some are headed "Step N", only those count (intros, supply lists, and outros go);
2. headings "Step N: ..." with the paragraphs after each (a common blog layout);
3. the best-scoring ordered list (many items, each a sentence rather than a link);
4. readability-style scoring: the container holding the most paragraph text, its paragraphs
   as steps.
"""
from __future__ import annotations

import re

from selectolax.parser import HTMLParser, Node

from app.importer.extractors.common import ExtractedStep, clean_text, has_letters, node_text

_FURNITURE = ("nav, header, footer, aside, form, menu, dialog, [role=navigation], [role=banner], "
              "[role=contentinfo], [role=complementary], [hidden], [aria-hidden=true]")
_NEGATIVE = re.compile(
    r"comment|sidebar|related|share|social|promo|advert|(?:^|[\s_-])ads?(?:$|[\s_-])|sponsor|cookie|footer|"
    r"adsbygoogle|masthead|menu|breadcrumb|newsletter|subscribe|popup|modal|people-reading|author-promo", re.I)
_KEEP_TAGS = {"html", "body", "main", "article"}
_STEP_HEADING = re.compile(r"^\s*step\s*(\d+)\s*[:.\-–)]?\s*(.*)$", re.I)
_HEADINGS = "h1, h2, h3, h4, h5, h6, .step-title, .headline2, .headline, .step-heading"
_BLOCKS = "p, li, h3, h4, h5, h6, dd, blockquote, pre"


def prune(tree: HTMLParser) -> None:
    """Remove page furniture in place, keeping the main text."""
    for node in tree.css(_FURNITURE):
        if node.tag not in _KEEP_TAGS:
            node.decompose()
    for node in tree.css("[class], [id]"):
        marker = f"{node.attributes.get('class') or ''} {node.attributes.get('id') or ''}"
        if node.tag not in _KEEP_TAGS and _NEGATIVE.search(marker) and not _is_step_block(node):
            node.decompose()


def _is_step_block(node: Node) -> bool:
    return "step" in (node.attributes.get("class") or "").split()


def _link_density(node: Node, text: str) -> float:
    linked = sum(len(node_text(a)) for a in node.css("a"))
    return linked / max(len(text), 1)


def _joined(pieces: list[str]) -> str:
    """Join block texts into prose, ending each with a full stop so sentences stay apart."""
    out = []
    for piece in pieces:
        out.append(piece if piece[-1] in ".!?:;" else piece + ".")
    return " ".join(out)


def _body_text(node: Node, heading: Node | None) -> str:
    """The block's text without its heading, block by block."""
    skip = heading.mem_id if heading is not None else None
    leaves = [n for n in node.css(_BLOCKS) if len(n.css(_BLOCKS)) == 1 and n.mem_id != skip]  # css() includes n
    pieces = [t for n in leaves if has_letters(t := node_text(n))]
    if pieces:
        return _joined(pieces)
    whole, head = node_text(node), (node_text(heading) if heading is not None else "")
    return whole[len(head):].strip() if head and whole.startswith(head) else whole


def _outermost(nodes: list[Node]) -> list[Node]:
    ids = {n.mem_id for n in nodes}
    result = []
    for node in nodes:
        parent, nested = node.parent, False
        while parent is not None:
            if parent.mem_id in ids:
                nested = True
                break
            parent = parent.parent
        if not nested:
            result.append(node)
    return result


def from_step_blocks(tree: HTMLParser) -> list[ExtractedStep]:
    blocks = _outermost([n for n in tree.css("[class]") if _is_step_block(n)])
    if len(blocks) < 2:
        return []
    entries: list[tuple[re.Match[str] | None, ExtractedStep]] = []
    for block in blocks:
        heading = block.css_first(_HEADINGS)
        heading_text = node_text(heading) if heading is not None else ""
        numbered = _STEP_HEADING.match(heading_text)
        body = _body_text(block, heading)
        if not has_letters(body):
            continue
        title = numbered.group(2) if numbered else heading_text
        entries.append((numbered, ExtractedStep(text=body, section=title or None)))
    if any(numbered for numbered, _ in entries):
        entries = [(n, s) for n, s in entries if n]
    steps = [step for _, step in entries]
    return steps if len(steps) >= 2 else []


def from_step_headings(tree: HTMLParser) -> list[ExtractedStep]:
    """Blog layout: ``<h2>Step 1: Boil water</h2><p>...</p>`` -- a step is a heading and what follows it."""
    steps = []
    for heading in tree.css("h2, h3, h4, h5"):
        numbered = _STEP_HEADING.match(node_text(heading))
        if not numbered:
            continue
        pieces, sibling = [], heading.next
        while sibling is not None and sibling.tag not in ("h1", "h2", "h3", "h4", "h5", "h6"):
            if sibling.tag == "-text":
                text = clean_text(sibling.text())
            else:
                text = _body_text(sibling, None)
            if has_letters(text):
                pieces.append(text)
            sibling = sibling.next
        title = numbered.group(2).strip()
        if pieces:
            steps.append(ExtractedStep(text=_joined(pieces), section=title or None))
        elif has_letters(title):
            steps.append(ExtractedStep(text=title))
    return steps if len(steps) >= 2 else []


def _list_score(lst: Node) -> tuple[float, list[str]]:
    items = [n for n in lst.iter() if n.tag == "li"]
    texts, score = [], 0.0
    for item in items:
        text = node_text(item)
        words = len(text.split())
        if words >= 3 and has_letters(text) and _link_density(item, text) < 0.5:
            texts.append(text)
            score += min(words, 40)
    if len(texts) < 2 or len(texts) < 0.6 * len(items):
        return 0.0, []
    return score * (1.0 if lst.tag == "ol" else 0.5), texts


def from_lists(tree: HTMLParser) -> list[ExtractedStep]:
    best: tuple[float, list[str]] = (0.0, [])
    for lst in tree.css("ol, ul"):
        scored = _list_score(lst)
        if scored[0] > best[0]:
            best = scored
    return [ExtractedStep(text=t) for t in best[1]]


def from_main_paragraphs(tree: HTMLParser) -> list[ExtractedStep]:
    """Readability's idea in brief: paragraphs vote for their parent (and half for grandparent)."""
    scores: dict[int, float] = {}
    nodes: dict[int, Node] = {}
    for para in tree.css("p"):
        text = node_text(para)
        if len(text) < 25 or _link_density(para, text) > 0.5:
            continue
        vote = 1 + text.count(",") + min(len(text) / 100, 3)
        for weight, holder in ((1.0, para.parent), (0.5, para.parent.parent if para.parent else None)):
            if holder is not None:
                scores[holder.mem_id] = scores.get(holder.mem_id, 0.0) + vote * weight
                nodes[holder.mem_id] = holder
    if not scores:
        return []
    top = nodes[max(scores, key=scores.__getitem__)]
    texts = [t for p in top.css("p") if len((t := node_text(p)).split()) >= 3 and _link_density(p, t) < 0.5]
    return [ExtractedStep(text=t) for t in texts] if len(texts) >= 2 else []


def extract_generic(tree: HTMLParser) -> list[ExtractedStep]:
    prune(tree)
    return from_step_blocks(tree) or from_step_headings(tree) or from_lists(tree) or from_main_paragraphs(tree)
