"""WordNet 3.0 synset -> household ontology concept links (``data/wn30_to_concept.tsv``).

The table holds direct links (the original COGITO importer's, revised and extended by cogito;
see ``tools/build_mapping.py``).  A synset without a direct link may still name a household
thing WordNet files under a mapped synset ("linguine" under "pasta", "skillet" under "pan"):
:func:`concept_for_synset` then walks up the WordNet hypernyms (breadth first, at most
``MAX_HYPERNYM_STEPS`` steps) and takes the concept of the closest mapped hypernym -- but only
when that concept is a household concept of the ontology, so "Jupiter" never becomes a
``CelestialObject`` and a generic link high up never swallows a whole subtree.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from app.kb.disambiguation_data import disambiguation_stats  # noqa: F401 - re-exported for the importer
from app.kb.errors import KBError, OntologyDataError
from app.kb.ontology import Ontology, load_ontology

MAX_HYPERNYM_STEPS = 4


class UnknownSynsetError(KBError):
    """A synset name that WordNet 3.0 does not have (e.g. ``cup.n.99``)."""


@dataclass(frozen=True)
class ConceptLink:
    """How a synset reached its concept: directly, or through a hypernym ``steps`` levels up."""

    synset: str
    concept: str
    via: str              # the synset whose direct link was used
    steps: int            # 0 for a direct link
    source: str           # cogito | cogito-subtree | knowrob_addons | knowrob_addons+cogito


class ConceptMapping:
    """The synset table with its reverse index; read once with :func:`load_mapping`."""

    def __init__(self, rows: dict[str, tuple[tuple[str, ...], str]], ontology: Ontology) -> None:
        self._rows = rows
        self._ontology = ontology
        reverse: dict[str, list[str]] = {}
        for synset, (concepts, _source) in sorted(rows.items()):
            for concept in concepts:
                reverse.setdefault(concept, []).append(synset)
        self._reverse = {c: tuple(s) for c, s in reverse.items()}

    @property
    def synsets(self) -> frozenset[str]:
        return frozenset(self._rows)

    @property
    def concepts(self) -> frozenset[str]:
        return frozenset(self._reverse)

    def concepts_for_synset(self, name: str) -> tuple[str, ...]:
        """Directly linked concepts, best first (empty when the table has no row)."""
        row = self._rows.get(name)
        return row[0] if row else ()

    def synsets_for_concept(self, concept: str) -> tuple[str, ...]:
        """Synsets linked directly to ``concept`` (sorted); subclasses are not included."""
        return self._reverse.get(concept, ())

    def link(self, name: str, fallback: bool = True, wordnet=None) -> ConceptLink | None:
        """The best concept of ``name`` and how it was found (None when nothing household fits)."""
        row = self._rows.get(name)
        if row:
            return ConceptLink(name, row[0][0], name, 0, row[1])
        if not fallback:
            return None
        synset = _lookup(name, wordnet)
        frontier, seen = [synset], {synset}
        for steps in range(1, MAX_HYPERNYM_STEPS + 1):
            frontier = sorted({h for s in frontier for h in s.hypernyms() + s.instance_hypernyms()} - seen,
                              key=lambda s: s.name())
            seen.update(frontier)
            for hyper in frontier:
                hit = self._rows.get(hyper.name())
                if hit and self._ontology.is_household(hit[0][0]):
                    return ConceptLink(name, hit[0][0], hyper.name(), steps, hit[1])
        return None

    def concept_for_synset(self, name: str, fallback: bool = True, wordnet=None) -> str | None:
        """Best concept of ``name``: its direct link, else its closest mapped household hypernym."""
        found = self.link(name, fallback, wordnet)
        return found.concept if found else None


def _lookup(name: str, wordnet):
    if wordnet is None:
        from app.kb.wordnet import get_wordnet

        wordnet = get_wordnet()
    try:
        return wordnet.synset(name)
    except Exception as exc:  # NLTK raises WordNetError / ValueError / AttributeError for bad names
        raise UnknownSynsetError(f"WordNet 3.0 has no synset {name!r}") from exc


def default_path() -> Path:
    return Path(str(resources.files("app.kb").joinpath("data", "wn30_to_concept.tsv")))


def read_table(path: Path) -> dict[str, tuple[tuple[str, ...], str]]:
    """``synset -> (concepts best first, source)`` from the TSV (comment lines start with '#')."""
    rows: dict[str, tuple[tuple[str, ...], str]] = {}
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise OntologyDataError(f"cannot read concept mapping {path}: {exc}") from exc
    for number, line in enumerate(lines, start=1):
        if not line or line.startswith("#") or line.startswith("synset\t"):
            continue
        fields = line.split("\t")
        if len(fields) < 3 or not fields[1]:
            raise OntologyDataError(f"{path}:{number}: expected 'synset<TAB>concepts<TAB>source'")
        rows[fields[0]] = (tuple(fields[1].split("|")), fields[2])
    return rows


@functools.lru_cache(maxsize=4)
def _load(path: Path) -> ConceptMapping:
    return ConceptMapping(read_table(path), load_ontology())


def load_mapping(path: Path | str | None = None) -> ConceptMapping:
    """The mapping table at ``path`` (default: the shipped one), read once per path."""
    return _load(Path(path).resolve() if path is not None else default_path())


def concepts_for_synset(name: str) -> tuple[str, ...]:
    """Directly linked concepts of a synset, best first: ``cup.n.01`` -> (DrinkingMug, Cup)."""
    return load_mapping().concepts_for_synset(name)


def concept_for_synset(name: str) -> str | None:
    """Best concept, falling back to the closest mapped household hypernym (see module doc)."""
    return load_mapping().concept_for_synset(name)


def synsets_for_concept(concept: str) -> tuple[str, ...]:
    return load_mapping().synsets_for_concept(concept)
