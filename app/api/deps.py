"""Request-scoped dependencies: the settings and one database session per request."""
from __future__ import annotations

from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from app.config import Settings, get_settings
from app.db import session_scope


async def current_settings() -> Settings:
    """Async on purpose: a pure lookup, so FastAPI need not hop to its thread pool for it."""
    return get_settings()


def get_db(settings: Annotated[Settings, Depends(current_settings)]) -> Iterator[Session]:
    """Commit when the route returns, roll back when it raises."""
    with session_scope(settings.database_url) as session:
        yield session


SessionDep = Annotated[Session, Depends(get_db)]
SettingsDep = Annotated[Settings, Depends(current_settings)]
