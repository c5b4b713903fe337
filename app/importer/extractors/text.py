"""Steps from plain text: one step per line, or a numbered list whose items may wrap.

``1. Put ...`` / ``2) Take ...`` / ``Step 3: ...`` start a step; when the text is numbered, an
unnumbered line continues the step before it (kept as a detail).  Bullets (``-``, ``*``, ``•``)
and blank lines are dropped; a first line "How to ..." without a full stop is the title.
"""
from __future__ import annotations

import re

from app.importer.errors import EmptyDocumentError, NoStepsError
from app.importer.extractors.common import (
    ExtractedStep,
    HowToDocument,
    check_is_text,
    clean_text,
    has_letters,
)

_NUMBERED = re.compile(r"^\s*(?:step\s*)?(\d{1,3})\s*[.):\-–]\s+(.*)$", re.I)
_BULLET = re.compile(r"^\s*(?:[-*•·‣◦▪–—+]|\(?[a-z]\))\s+", re.I)
_TITLE = re.compile(r"^\s*how\s+to\b[^.!?]*$", re.I)
DEFAULT_TITLE = "Untitled how-to"


def steps_from_text(text: str, title: str | None = None) -> HowToDocument:
    """Read a plain-text how-to; raise ``EmptyDocumentError``/``NoStepsError``/``NotTextError``."""
    check_is_text(text, "text")
    lines = [line for line in text.replace("\r\n", "\n").replace("\r", "\n").split("\n") if line.strip()]
    if not lines:
        raise EmptyDocumentError("the text is empty")
    if title is None and lines and _TITLE.match(lines[0]) and not _NUMBERED.match(lines[0]):
        title = clean_text(lines.pop(0))
    lines = [_BULLET.sub("", line) for line in lines]
    numbered = sum(1 for line in lines if _NUMBERED.match(line))
    steps: list[ExtractedStep] = []
    for line in lines:
        match = _NUMBERED.match(line)
        body = clean_text(match.group(2) if match else line)
        if not has_letters(body):
            continue
        if numbered >= 2 and not match and steps:
            last = steps[-1]
            steps[-1] = ExtractedStep(text=last.text, section=last.section, details=last.details + (body,))
        else:
            steps.append(ExtractedStep(text=body))
    if not steps:
        raise NoStepsError("the text has no lines that could be steps")
    return HowToDocument(title=clean_text(title or "") or DEFAULT_TITLE, steps=tuple(steps), source=None, method="text")
