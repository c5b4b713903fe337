"""The original COGITO importer's word-sense statistics, as cogito concepts and synsets.

``data/disambiguator_stats.json`` (built by ``tools/build_disambiguation_stats.py`` from
knowrob_addons' ``disambiguator.xml``, BSD) counts over 97 instructions how often an action
occurred with each set of prepositions ("take ... from" vs "take ... to", paper 001 sec. 3.2)
and how often an object occurred with each action.  This module only serves those counts; the
importer's disambiguator decides how to weigh them.
"""
from __future__ import annotations

import functools
import json
from collections import Counter
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from app.kb.errors import OntologyDataError

NO_PREPOSITION = ""   # the key under which instructions without a preposition are counted


@dataclass(frozen=True)
class ActionStats:
    cyc: str                                        # name in the original data, "FluidFlow-Translation"
    concept: str | None                             # cogito concept, None for non-household senses
    count: int                                      # instructions with this action
    synsets: tuple[str, ...]                        # WordNet 3.0 synsets the original linked to ``cyc``
    evidence: tuple[tuple[tuple[str, ...], int], ...]  # (prepositions of an instruction, count)

    def preposition_counts(self) -> dict[str, int]:
        """Preposition -> instructions containing it (``NO_PREPOSITION`` for none)."""
        counts: Counter[str] = Counter()
        for preps, n in self.evidence:
            for p in preps or (NO_PREPOSITION,):
                counts[p] += n
        return dict(counts)


@dataclass(frozen=True)
class ObjectStats:
    cyc: str
    concept: str | None
    synsets: tuple[str, ...]
    actions: tuple[tuple[str, str | None, int], ...]   # (action cyc name, action concept, count)


@dataclass(frozen=True)
class DisambiguationStats:
    instructions: int
    preposition_totals: dict[str, int]
    actions: tuple[ActionStats, ...]
    objects: tuple[ObjectStats, ...]

    def actions_for_synset(self, synset: str) -> tuple[ActionStats, ...]:
        """Statistics of the Cyc actions the original linked to ``synset`` (e.g. ``pour.v.01``)."""
        return tuple(a for a in self.actions if synset in a.synsets)

    def actions_for_concept(self, concept: str) -> tuple[ActionStats, ...]:
        return tuple(a for a in self.actions if a.concept == concept or a.cyc == concept)

    def preposition_counts(self, concept: str) -> dict[str, int]:
        """Preposition -> count over every action entry of ``concept`` (cogito or Cyc name)."""
        total: Counter[str] = Counter()
        for a in self.actions_for_concept(concept):
            total.update(a.preposition_counts())
        return dict(total)

    def action_counts_for_object(self, concept: str) -> dict[str, int]:
        """Action concept -> how often an object of ``concept`` was acted on with it."""
        total: Counter[str] = Counter()
        for o in self.objects:
            if o.concept == concept or o.cyc == concept:
                for _cyc, action, n in o.actions:
                    if action:
                        total[action] += n
        return dict(total)


def _parse(data: dict) -> DisambiguationStats:
    actions = tuple(ActionStats(a["cyc"], a["concept"], a["count"], tuple(a["synsets"]),
                                tuple((tuple(e["prepositions"]), e["count"]) for e in a["evidence"]))
                    for a in data["actions"])
    objects = tuple(ObjectStats(o["cyc"], o["concept"], tuple(o["synsets"]),
                                tuple((x["cyc"], x["concept"], x["count"]) for x in o["actions"]))
                    for o in data["objects"])
    return DisambiguationStats(data["instructions"], dict(data["preposition_totals"]), actions, objects)


@functools.lru_cache(maxsize=2)
def _load(path: Path) -> DisambiguationStats:
    try:
        return _parse(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise OntologyDataError(f"cannot read disambiguation statistics {path}: {exc}") from exc


def disambiguation_stats(path: Path | str | None = None) -> DisambiguationStats:
    """The shipped statistics (or those at ``path``), read once."""
    default = Path(str(resources.files("app.kb").joinpath("data", "disambiguator_stats.json")))
    return _load(Path(path).resolve() if path is not None else default)
