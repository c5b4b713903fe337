"""The shipped data files are exactly what their generators in app/kb/tools produce."""
from __future__ import annotations

from app.kb.tools import build_disambiguation_stats, build_mapping, build_ontology
from tests.kb.conftest import SHARED_ONTOLOGY, require_shared


def test_household_ttl_is_up_to_date() -> None:
    owl = require_shared(SHARED_ONTOLOGY / "knowrob_hydro.owl")
    assert build_ontology.main(["--knowrob", str(owl), "--check"]) == 0


def test_concept_mapping_is_up_to_date(wordnet) -> None:
    seed = require_shared(SHARED_ONTOLOGY / "wn30_to_cyc.tsv")
    assert build_mapping.main(["--seed", str(seed), "--check", "--quiet"]) == 0


def test_disambiguation_stats_are_up_to_date() -> None:
    folder = require_shared(SHARED_ONTOLOGY)
    assert build_disambiguation_stats.main(
        ["--xml", str(folder / "disambiguator.xml"), "--seed", str(folder / "wn30_to_cyc.tsv"), "--check"]) == 0
