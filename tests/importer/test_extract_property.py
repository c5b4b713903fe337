"""Property: whatever text or HTML comes in, extraction returns well-formed steps or raises one of
its documented ``ExtractionError``\\ s -- never an ``AttributeError``, ``KeyError``, ``RecursionError``..."""
from __future__ import annotations

import json

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.importer.errors import ExtractionError
from app.importer.extract import HowToDocument, extract_steps, steps_from_text

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])

TAGS = ["div", "p", "ol", "ul", "li", "b", "section", "script", "style", "h2", "h3", "h4", "span", "a", "nav",
        "article", "main", "sup", "figure", "header", "footer", "noscript", "table", "td"]
CLASSES = ["step", "whb", "section steps", "steps_list_2", "mod step", "step-title", "headline2",
           "sidebar", "mw-headline", "step-body", "reference", "wh_ad_inner", ""]
ATTRS = st.sampled_from([
    "", ' itemscope itemtype="https://schema.org/HowTo"', ' itemscope itemtype="https://schema.org/HowToSection"',
    ' itemscope itemtype="https://schema.org/HowToStep"', ' itemprop="step"', ' itemprop="text"',
    ' itemprop="name"', ' itemprop="recipeInstructions"', ' itemprop="itemListElement"', ' hidden',
    ' role="navigation"', ' type="application/ld+json"',
])
WORDS = st.one_of(
    st.text(max_size=40),
    st.sampled_from(["Put the cup on the table.", "Step 2: Take the fork", "Step 3", "Advertisement", "[1]",
                     "How to Set a Table - wikiHow", "&amp; &lt;b&gt;", "<", "1. Stir.", "\u00a0", "e.g."]),
)


def _element(children: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    return st.builds(
        lambda tag, cls, attr, inner, close: (
            f"<{tag}{f' class={json.dumps(cls)}' if cls else ''}{attr}>{''.join(inner)}" + (f"</{tag}>" if close else "")
        ),
        st.sampled_from(TAGS), st.sampled_from(CLASSES), ATTRS, st.lists(children, max_size=4), st.booleans(),
    )


HTML_FRAGMENTS = st.recursive(WORDS, _element, max_leaves=30)

JSON_VALUES = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=False), WORDS,
              st.sampled_from(["HowTo", "Recipe", "HowToStep", "HowToSection", "HowToTip", "ItemList", "ListItem"])),
    lambda inner: st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(st.sampled_from(["@type", "step", "text", "name", "itemListElement", "recipeInstructions",
                                         "@graph", "item", "headline"]), inner, max_size=5),
    ),
    max_leaves=25,
)


# structured-data containers with random insides, so the HowTo/Recipe readers see junk too
JSON_LD = st.one_of(
    JSON_VALUES,
    st.builds(lambda kind, value: {"@type": kind, "step": value, "recipeInstructions": value, "name": value},
              st.sampled_from(["HowTo", "Recipe", ["Recipe", "Thing"]]), JSON_VALUES),
    st.builds(lambda value: {"@graph": [{"@type": "Recipe", "recipeInstructions": value}]}, JSON_VALUES),
)
WIKIHOW_STEPS = st.lists(HTML_FRAGMENTS, min_size=1, max_size=4).map(
    lambda steps: '<div class="section steps"><h3><span class="mw-headline">M</span></h3><ol class="steps_list_2">'
    + "".join(f'<li><div class="step">{s}</div></li>' for s in steps) + "</ol></div>"
)


def _check(make) -> None:
    try:
        doc = make()
    except ExtractionError as err:
        assert str(err)    # a message that names the cause
        return
    assert isinstance(doc, HowToDocument) and doc.title and doc.steps
    for step in doc.steps:
        assert step.text.strip() == step.text and any(ch.isalpha() for ch in step.text)


@SETTINGS
@given(st.text())
def test_random_text(text):
    _check(lambda: extract_steps(text))
    _check(lambda: steps_from_text(text))


@SETTINGS
@given(st.lists(st.one_of(HTML_FRAGMENTS, WIKIHOW_STEPS), max_size=5))
def test_random_html(fragments):
    _check(lambda: extract_steps("<html><body>" + "".join(fragments) + "</body></html>"))


@SETTINGS
@given(JSON_LD, st.booleans())
def test_random_json_ld(value, broken):
    payload = json.dumps(value)
    if broken:
        payload = payload[: len(payload) // 2]
    html = f'<html><head><script type="application/ld+json">{payload}</script></head><body><p>x</p></body></html>'
    _check(lambda: extract_steps(html))


@SETTINGS
@given(st.binary(max_size=2000), st.sampled_from(["latin-1", "utf-8"]))
def test_random_bytes(data, encoding):
    text = data.decode(encoding, errors="replace")
    _check(lambda: extract_steps(text))
    _check(lambda: steps_from_text(text))


def test_deeply_nested_json_ld_and_html_stay_documented_errors():
    deep_json = "[" * 5000 + "]" * 5000
    _check(lambda: extract_steps(f'<script type="application/ld+json">{{"@type": "HowTo", "step": {deep_json}}}</script>'))
    nested = {"@type": "HowToSection", "itemListElement": []}
    for _ in range(300):
        nested = {"@type": "HowToSection", "itemListElement": [nested]}
    _check(lambda: extract_steps(f'<script type="application/ld+json">{json.dumps({"@type": "HowTo", "step": nested})}</script>'))
    _check(lambda: extract_steps("<div>" * 3000 + "<ol><li>Put the cup on the table.</li><li>Take it.</li></ol>"))
