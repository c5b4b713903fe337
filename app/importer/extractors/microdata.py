"""schema.org ``HowTo`` / ``Recipe`` steps written as HTML microdata (``itemscope``/``itemprop``).

Older recipe plugins and some how-to sites mark steps up in the DOM instead of JSON-LD:
``<div itemscope itemtype="https://schema.org/HowTo">`` with ``itemprop="step"`` elements
(``HowToStep`` with an ``itemprop="text"`` child, or ``HowToSection`` with a name and its own
``itemListElement``/``step`` children), or ``itemprop="recipeInstructions"`` on a list or block.
"""
from __future__ import annotations

from selectolax.parser import HTMLParser, Node

from app.importer.extractors.common import ExtractedStep, has_letters, node_text

_STEP_PROPS = ("step", "recipeInstructions", "itemListElement")


def _props(node: Node) -> set[str]:
    return set((node.attributes.get("itemprop") or "").split())


def _itemtype(node: Node) -> str:
    return (node.attributes.get("itemtype") or "").rstrip("/").rsplit("/", 1)[-1]


def _own_props(scope: Node, names: tuple[str, ...]) -> list[Node]:
    """Descendants with one of ``names`` whose nearest enclosing itemscope is ``scope``."""
    found = []
    for node in scope.css("[itemprop]"):
        if not _props(node) & set(names):
            continue
        parent = node.parent
        while parent is not None and "itemscope" not in parent.attributes:
            parent = parent.parent
        if parent is not None and parent.mem_id == scope.mem_id:
            found.append(node)
    return found


def _step_nodes(node: Node, section: str | None, depth: int = 0) -> list[ExtractedStep]:
    if depth > 20:      # sections within sections beyond this are junk markup
        return []
    kind = _itemtype(node)
    if "itemscope" in node.attributes and kind in ("HowToSection", "ItemList"):
        names = _own_props(node, ("name",))
        title = node_text(names[0]) if names else None
        steps = [s for child in _own_props(node, _STEP_PROPS) for s in _step_nodes(child, title or section, depth + 1)]
        return steps
    if "itemscope" in node.attributes:
        if kind == "HowToTip":
            return []
        texts = _own_props(node, ("text",)) or _own_props(node, ("name",))
        text = " ".join(node_text(t) for t in texts) if texts else node_text(node)
        return [ExtractedStep(text=text, section=section)] if has_letters(text) else []
    items = node.css("li")
    if items:   # recipeInstructions on an <ol>/<ul>
        return [ExtractedStep(text=t, section=section) for li in items if has_letters(t := node_text(li))]
    paragraphs = node.css("p")
    blocks = [node_text(p) for p in paragraphs] if paragraphs else [node_text(node)]
    return [ExtractedStep(text=t, section=section) for t in blocks if has_letters(t)]


def extract_microdata(tree: HTMLParser) -> tuple[str | None, list[ExtractedStep]]:
    """(name, steps) of the first HowTo/Recipe item scope that has steps."""
    for wanted in ("HowTo", "Recipe"):
        for scope in tree.css("[itemscope][itemtype]"):
            if _itemtype(scope) != wanted:
                continue
            prop = ("step",) if wanted == "HowTo" else ("recipeInstructions",)
            steps = [s for node in _own_props(scope, prop) for s in _step_nodes(node, None)]
            if steps:
                names = _own_props(scope, ("name",))
                return (node_text(names[0]) if names else None), steps
    return None, []
