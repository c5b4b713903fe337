"""Request-scoped dependencies: the settings and one database session per request."""
from __future__ import annotations

from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from app.config import Settings, get_settings
from app.db import session_scope


def get_db(settings: Annotated[Settings, Depends(get_settings)]) -> Iterator[Session]:
    """Commit when the route returns, roll back when it raises."""
    with session_scope(settings.database_url) as session:
        yield session


SessionDep = Annotated[Session, Depends(get_db)]
SettingsDep = Annotated[Settings, Depends(get_settings)]
