"""Alembic driven from code, so ``cogito db upgrade`` works without an alembic.ini in the CWD."""
from __future__ import annotations

from pathlib import Path

from alembic import command
from alembic.config import Config

MIGRATIONS_DIR = Path(__file__).resolve().parent.parent / "migrations"
# Huey's PostgresHuey keeps its own tables in our database; they are not part of our schema.
FOREIGN_TABLE_PREFIXES = ("huey_",)


def include_name(name, type_, parent_names) -> bool:
    """Alembic filter: compare only cogito's own tables."""
    if type_ == "table":
        return not (name or "").startswith(FOREIGN_TABLE_PREFIXES) and name != "alembic_version"
    return True


def alembic_config(database_url: str) -> Config:
    if not MIGRATIONS_DIR.is_dir():
        raise RuntimeError(f"migrations folder not found at {MIGRATIONS_DIR}")
    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS_DIR))
    cfg.set_main_option("sqlalchemy.url", database_url.replace("%", "%%"))  # configparser escaping
    return cfg


def upgrade(database_url: str, revision: str = "head") -> None:
    command.upgrade(alembic_config(database_url), revision)


def downgrade(database_url: str, revision: str = "base") -> None:
    command.downgrade(alembic_config(database_url), revision)
