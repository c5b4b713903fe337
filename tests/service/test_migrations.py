"""The schema comes from Alembic, and Alembic agrees with the models."""
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from sqlalchemy import inspect

from app.db import get_engine
from app.migrate import downgrade, include_name, upgrade
from app.models import Base

TABLES = {"howtos", "formal_instructions", "plans", "plan_versions", "jobs", "job_events", "prob_models",
          "observations"}


def _tables(url):
    return set(inspect(get_engine(url)).get_table_names()) - {"alembic_version"}


def test_upgrade_downgrade_upgrade(db_url):
    upgrade(db_url)
    assert TABLES <= _tables(db_url)
    downgrade(db_url, "base")
    assert not (TABLES & _tables(db_url))
    upgrade(db_url)
    assert TABLES <= _tables(db_url)


def test_models_and_migrations_agree(db_url):
    upgrade(db_url)
    with get_engine(db_url).connect() as conn:
        ctx = MigrationContext.configure(conn, opts={"compare_type": True, "include_name": include_name})
        diff = compare_metadata(ctx, Base.metadata)
    assert diff == []


def test_sqlite_pragmas(tmp_path):
    url = f"sqlite:///{tmp_path / 'p.db'}"
    with get_engine(url).connect() as conn:
        assert conn.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"
        assert conn.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1
        assert conn.exec_driver_sql("PRAGMA busy_timeout").scalar() >= 5000
