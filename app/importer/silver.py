"""Silver coverage figures on real unseen household text: VirtualHome task descriptions.

VirtualHome (Puig et al. 2018) collected crowd-sourced descriptions of household tasks, each with a
program a simulated agent runs (``[Grab] <cup> (1)``, ``[PutBack] <cup> (1) <table> (1)``).  The
descriptions are text nobody has tuned the importer on; the programs are *not* annotations of
our formal instructions, so these figures are SILVER -- coverage, not correctness:

* ``object_mapped``: share of imported objects and landmarks that map to an ontology concept;
* ``action_specific``: share of instructions whose action concept is neither missing nor one of the
  ontology's generic roots (``Event``, ``PurposefulAction``, ``ActionOnObject``);
* ``program_objects_found``: share of each program's distinct object names (``<kitchen_cabinet>``)
  found among the imported objects and landmarks -- same lemma, same head word ("cabinet"), or a
  WordNet noun sense in common ("garbage can" / "trash can");
* the most frequent unmapped object lemmas and the verbs of instructions without a specific action,
  which is what widening the knowledge base should look at first.

Each description is imported as a plain-text how-to whose steps are its sentences, the task title
as its title (how ``cogito import`` reads a text file).
"""
from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

from app.importer.errors import ImporterError
from app.importer.evaluate import read_json_lines

GENERIC_ACTIONS = frozenset({"Event", "PurposefulAction", "ActionOnObject"})
_PROGRAM_OBJECT = re.compile(r"<([^<>]+)>")
_SENTENCE_END = re.compile(r"(?<=[.!?;])\s+|\s*\n+\s*")


class SilverFormatError(ImporterError):
    """The VirtualHome file is not JSON Lines with ``title``, ``description`` and ``program``."""


@dataclass
class SilverReport:
    descriptions: int = 0
    sentences: int = 0
    instructions: int = 0
    words: int = 0                    # imported objects and landmarks
    words_mapped: int = 0
    with_action: int = 0
    specific_action: int = 0
    program_objects: int = 0
    program_objects_found: int = 0
    failed: int = 0                   # descriptions the importer refused (its own errors)
    unmapped_lemmas: Counter = field(default_factory=Counter)
    unmapped_verbs: Counter = field(default_factory=Counter)

    @staticmethod
    def _rate(n: int, d: int) -> float:
        return round(n / d, 4) if d else 0.0

    def to_json(self, top: int = 30) -> dict:
        return {
            "silver": True,
            "note": "silver coverage on VirtualHome descriptions, not gold correctness",
            "descriptions": self.descriptions, "sentences": self.sentences,
            "instructions": self.instructions, "failed": self.failed,
            "objects_and_landmarks": self.words,
            "object_mapped": self._rate(self.words_mapped, self.words),
            "action_any": self._rate(self.with_action, self.instructions),
            "action_specific": self._rate(self.specific_action, self.instructions),
            "program_objects": self.program_objects,
            "program_objects_found": self._rate(self.program_objects_found, self.program_objects),
            "top_unmapped_lemmas": self.unmapped_lemmas.most_common(top),
            "top_unmapped_verbs": self.unmapped_verbs.most_common(top),
        }


def _check_program(r: dict) -> None:
    if not isinstance(r["description"], str) or not isinstance(r["program"], list):
        raise TypeError("description must be text and program a list")


def read_programs(path: str | Path, limit: int | None = None) -> list[dict]:
    """The records of a VirtualHome JSON Lines file (at most ``limit``), in file order."""
    return read_json_lines(path, "VirtualHome", _check_program, SilverFormatError, limit)


def program_objects(program: Iterable[str]) -> list[str]:
    """Distinct object names of a program, in order: ``<kitchen_cabinet> (1)`` -> "kitchen_cabinet"."""
    names = (m.strip().lower().replace(" ", "_") for line in program for m in _PROGRAM_OBJECT.findall(line))
    return list(dict.fromkeys(names))


def sentences(description: str) -> list[str]:
    return [s.strip() for s in _SENTENCE_END.split(description) if s and s.strip()]


def _nouns(objs) -> Iterable:
    """Objects and landmarks, with the wholes they belong to ("the door of the fridge")."""
    for o in objs:
        yield o
        for p in o.preps:
            yield from _nouns(p.objects)


class _Matcher:
    """Does a program object name occur among the imported lemmas?"""

    def __init__(self, wordnet) -> None:
        self.wn = wordnet
        self._senses: dict[str, frozenset[str]] = {}

    def senses(self, lemma: str) -> frozenset[str]:
        if lemma not in self._senses:
            self._senses[lemma] = frozenset(s.name() for s in self.wn.synsets(lemma, "n"))
        return self._senses[lemma]

    def found(self, name: str, lemmas: set[str]) -> bool:
        head = name.rsplit("_", 1)[-1]
        forms = {name, name.replace("_", ""), head, *self.wn._morphy(head, "n")}   # "teeth", "tooth_paste"
        if forms & lemmas or any(lemma.rsplit("_", 1)[-1] in forms for lemma in lemmas):
            return True
        mine = self.senses(name) or self.senses(head)
        return any(mine & self.senses(lemma) for lemma in lemmas)


def evaluate_silver(path: str | Path, limit: int | None = None, importer=None) -> SilverReport:
    from app.importer.service import StepText, get_importer

    importer = importer or get_importer()
    matcher = _Matcher(importer.senses.wn)
    report = SilverReport()
    for record in read_programs(path, limit):
        report.descriptions += 1
        steps = sentences(record["description"])
        report.sentences += len(steps)
        try:
            formal = importer.import_steps(record.get("title") or "", [StepText(s) for s in steps],
                                           require_instructions=False)
        except ImporterError:
            report.failed += 1
            continue
        lemmas: set[str] = set()
        for step in formal.steps:
            for ins in step.instructions:
                report.instructions += 1
                report.with_action += ins.action is not None
                if ins.action is not None and ins.action not in GENERIC_ACTIONS:
                    report.specific_action += 1
                else:
                    report.unmapped_verbs[ins.verb.lemma] += 1
                for o in _nouns(list(ins.objects) + [o for p in ins.preps for o in p.objects]):
                    lemmas.add(o.noun.lemma)
                    report.words += 1
                    if o.noun.concept is not None:
                        report.words_mapped += 1
                    else:
                        report.unmapped_lemmas[o.noun.lemma] += 1
        wanted = program_objects(record["program"])
        report.program_objects += len(wanted)
        report.program_objects_found += sum(matcher.found(name, lemmas) for name in wanted)
    return report


def print_silver(report: SilverReport, top: int = 20) -> None:
    from rich.console import Console
    from rich.table import Table

    d = report.to_json(top)
    table = Table(title="SILVER coverage on VirtualHome descriptions (not gold correctness)")
    table.add_column("measure")
    table.add_column("value")
    for label, key in (("descriptions", "descriptions"), ("sentences", "sentences"),
                       ("instructions", "instructions"), ("importer refused", "failed"),
                       ("objects and landmarks", "objects_and_landmarks"),
                       ("  mapped to a concept", "object_mapped"), ("instructions with an action", "action_any"),
                       ("  with a specific action", "action_specific"), ("program objects", "program_objects"),
                       ("  found among imported objects", "program_objects_found")):
        value = d[key]
        table.add_row(label, f"{100 * value:.1f}%" if isinstance(value, float) else str(value))
    console = Console()
    console.print(table)
    for title, key in (("unmapped object lemmas", "top_unmapped_lemmas"),
                       ("verbs without a specific action", "top_unmapped_verbs")):
        console.print(f"{title}: " + ", ".join(f"{w} {n}" for w, n in d[key]))
