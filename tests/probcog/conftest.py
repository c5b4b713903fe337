"""Fixtures of the PROBCOG tests: the project's tiny BLN and (when present) ProbCog's meals model."""
from __future__ import annotations

from pathlib import Path

import pytest

from app.probcog.database import Database
from app.probcog.service import load_default_model, load_model

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "tests" / "fixtures" / "probcog" / "tiny"
MEALS = ROOT.parent / "shared" / "data" / "probcog" / "meals"
QUERY1 = ["sitsAtIn(?p,?pl,M)", "usesAnyIn(?p,?u,M)"]
# The data README's exact answers for query1 (meals_any_for_functional, all-zero columns -> uniform).
QUERY1_EXACT = {"usesAnyIn(P1,Plate,M)": 0.9989, "usesAnyIn(P1,Cup,M)": 0.9100, "usesAnyIn(P1,Bowl,M)": 0.0333,
                "sitsAtIn(P1,Seat1,M)": 1.0, "sitsAtIn(P2,Seat2,M)": 0.7939}


def meals_file(name: str) -> Path:
    path = MEALS / name
    if not path.exists():
        pytest.skip(f"{path} is absent: the GPL ProbCog meals fixture lives only in ../shared/ "
                    "(development and CI); the tiny fixture covers the same behaviour")
    return path


@pytest.fixture(scope="session")
def tiny():
    return load_model(TINY / "tiny.blnd")


@pytest.fixture(scope="session")
def tiny_evidence():
    return Database.from_file(TINY / "query.blogdb")


@pytest.fixture(scope="session")
def meals():
    return load_model(meals_file("meals_any_for_functional.blnd"))


@pytest.fixture(scope="session")
def query1():
    return Database.from_file(meals_file("query1.blogdb"))


@pytest.fixture(scope="session")
def default_model():
    return load_default_model()
