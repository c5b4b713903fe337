"""Fixtures shared by the whole suite: databases (SQLite always, PostgreSQL when
COGITO_TEST_POSTGRES_URL is set), service settings, and the shared data folder."""
from __future__ import annotations

import os
import uuid
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared"
POSTGRES_URL = os.environ.get("COGITO_TEST_POSTGRES_URL")
REDIS_URL = os.environ.get("COGITO_TEST_REDIS_URL")


def shared_path(*parts: str) -> Path:
    """A file of ../shared/, or skip: it sits beside the project here and in CI, not on a user's machine."""
    path = SHARED.joinpath(*parts)
    if not path.exists():
        pytest.skip(f"{path} is absent (../shared/ is only beside the project in development and CI)")
    return path


@pytest.fixture
def shared():
    return shared_path


def _postgres_schema_url() -> tuple[str, str]:
    """A fresh schema per test: isolation without dropping anyone's tables."""
    import psycopg
    schema = "t_" + uuid.uuid4().hex[:12]
    plain = POSTGRES_URL.replace("postgresql+psycopg://", "postgresql://")
    with psycopg.connect(plain, autocommit=True) as conn:
        conn.execute(f'CREATE SCHEMA "{schema}"')
    sep = "&" if "?" in POSTGRES_URL else "?"
    return f"{POSTGRES_URL}{sep}options=-csearch_path%3D{schema}", schema


def _drop_schema(schema: str) -> None:
    import psycopg
    plain = POSTGRES_URL.replace("postgresql+psycopg://", "postgresql://")
    with psycopg.connect(plain, autocommit=True) as conn:
        conn.execute(f'DROP SCHEMA IF EXISTS "{schema}" CASCADE')


def _fresh_postgres():
    from app.db import dispose_all
    if not POSTGRES_URL:
        pytest.skip("COGITO_TEST_POSTGRES_URL is not set (.ci/run sets it when PostgreSQL answers on 127.0.0.1:5432)")
    url, schema = _postgres_schema_url()
    yield url
    dispose_all()
    _drop_schema(schema)


@pytest.fixture(params=["sqlite", pytest.param("postgres", marks=pytest.mark.postgres)])
def db_url(request, tmp_path):
    """An empty database URL, once on SQLite and once on PostgreSQL (skipped without it)."""
    from app.db import dispose_all
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'cogito.db'}"
        dispose_all()
    else:
        yield from _fresh_postgres()


@pytest.fixture
def postgres_url():
    """A fresh PostgreSQL schema's URL (skips without COGITO_TEST_POSTGRES_URL)."""
    yield from _fresh_postgres()


@pytest.fixture
def migrated_url(db_url):
    from app.migrate import upgrade
    upgrade(db_url)
    return db_url


@pytest.fixture
def service_env(migrated_url, tmp_path, monkeypatch):
    """Settings for an in-process service on the migrated database, jobs run immediately."""
    from app.config import get_settings
    from app.jobs import reset_queue
    monkeypatch.setenv("COGITO_DATABASE_URL", migrated_url)
    monkeypatch.setenv("COGITO_QUEUE_BACKEND", "immediate")
    monkeypatch.setenv("COGITO_DATA_DIR", str(tmp_path / "data"))
    monkeypatch.setenv("COGITO_CACHE_DIR", str(tmp_path / "cache"))
    get_settings.cache_clear()
    reset_queue()
    yield get_settings()
    get_settings.cache_clear()
    reset_queue()


@pytest.fixture
def client(service_env):
    from fastapi.testclient import TestClient

    from app.main import create_app
    with TestClient(create_app()) as c:
        yield c
