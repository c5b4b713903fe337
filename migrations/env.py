"""Alembic environment: batch mode on SQLite, the models' naming convention, Huey's tables ignored."""
from __future__ import annotations

from alembic import context
from sqlalchemy import pool

from app.db import get_engine
from app.migrate import include_name
from app.models import Base

config = context.config
target_metadata = Base.metadata

def run_migrations_offline() -> None:
    url = config.get_main_option("sqlalchemy.url")
    context.configure(url=url, target_metadata=target_metadata, literal_binds=True,
                      render_as_batch=url.startswith("sqlite"), include_name=include_name)
    with context.begin_transaction():
        context.run_migrations()


def run_migrations_online() -> None:
    url = config.get_main_option("sqlalchemy.url")
    connection = config.attributes.get("connection")
    if connection is None:
        engine = get_engine(url)
        with engine.connect() as connection:
            _run(connection, url)
    else:
        _run(connection, url)


def _run(connection, url: str) -> None:
    context.configure(connection=connection, target_metadata=target_metadata,
                      render_as_batch=url.startswith("sqlite"), include_name=include_name,
                      compare_type=True)
    with context.begin_transaction():
        context.run_migrations()


if context.is_offline_mode():
    run_migrations_offline()
else:
    run_migrations_online()
