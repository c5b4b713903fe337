"""Property: whatever text or HTML comes in, the importer answers or raises its own errors."""
from __future__ import annotations

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from app.importer.errors import ImporterError
from app.importer.service import get_importer, import_html, import_text

WORDS = st.sampled_from(["put", "the", "cup", "on", "table", "and", "it", "(", ")", "3/4", "full", "of",
                         "400ml", "degrees", "F", "don't", "stir", "for", "10", "minutes", "to", "left",
                         "of", "in", "front", ",", ".", "\n", "1.", "when", "is", "done", "!", "é", "\x00"])
SENTENCES = st.lists(WORDS, max_size=25).map(" ".join)
TAGS = st.sampled_from(["<ol>", "</ol>", "<li>", "</li>", "<p>", "<b>", "</b>", "<script>", "<div class='step'>",
                        "<h1>", "</h1>", '<script type="application/ld+json">{"@type":"HowTo"', "</script>"])
HTML = st.lists(st.one_of(TAGS, SENTENCES), max_size=12).map("".join)

_settings = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _only_own_errors(call, arg):
    get_importer()
    try:
        result = call(arg)
    except ImporterError as err:
        assert str(err)          # a message that names the cause
        return
    assert any(s.instructions for s in result.steps)


@_settings
@given(st.one_of(SENTENCES, st.text(max_size=200)))
@example("put is put F ( the")     # a subject whose parse runs past its verb (found by this test in CI)
def test_text_import_raises_only_importer_errors(text):
    _only_own_errors(import_text, text)


@_settings
@given(st.one_of(HTML, st.text(max_size=200)))
def test_html_import_raises_only_importer_errors(html):
    _only_own_errors(import_html, html)


def test_a_huge_single_line_is_handled():
    text = "Put the cup on the table. " + "la " * 400_000      # beyond spaCy's max_length if parsed whole
    formal = import_text(text)
    assert [a.concept for a in formal.actions] == ["PuttingSomethingSomewhere"]
