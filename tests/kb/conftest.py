"""Shared fixtures of the knowledge-base tests."""
from __future__ import annotations

from pathlib import Path

import pytest

from app.kb.wordnet import get_wordnet

SHARED = Path(__file__).resolve().parents[2].parent / "shared"
FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "kb"


@pytest.fixture(scope="session")
def wn_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A cache folder of this test session, so tests never touch the repository's var/cache."""
    return tmp_path_factory.mktemp("cogito-cache")


@pytest.fixture(scope="session")
def wordnet(wn_cache: Path):
    return get_wordnet(wn_cache)
