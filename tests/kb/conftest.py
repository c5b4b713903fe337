"""Shared fixtures of the knowledge-base tests."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.kb.mapping import load_mapping
from app.kb.ontology import load_ontology
from app.kb.wordnet import get_wordnet

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"
FIXTURES = ROOT / "tests" / "fixtures" / "kb"
SHARED_GOLD = SHARED / "data" / "howtos" / "comp_ehow" / "gold.jsonl"
SHARED_ONTOLOGY = SHARED / "data" / "ontology"


def read_instructions(path: Path) -> list[dict]:
    """Every gold instruction of a gold file (GOLD_FORMAT.md), with its how-to and step."""
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        step = json.loads(line)
        for instr in step["instructions"]:
            out.append({**instr, "where": f"{step['howto']}:{step['step']}"})
    return out


def require_shared(path: Path) -> Path:
    if not path.exists():
        pytest.skip(f"{path} is not available (the shared data folder is absent); "
                    "the same behaviour is covered by tests/fixtures/kb")
    return path


@pytest.fixture(scope="session")
def wn_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A cache folder of this test session, so tests never touch the repository's var/cache."""
    return tmp_path_factory.mktemp("cogito-cache")


@pytest.fixture(scope="session")
def wordnet(wn_cache: Path):
    return get_wordnet(wn_cache)


@pytest.fixture(scope="session")
def onto():
    return load_ontology()


@pytest.fixture(scope="session")
def mapping(wordnet):
    return load_mapping()
