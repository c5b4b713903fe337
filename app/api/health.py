"""Liveness that means something: the database answers and the queue answers."""
from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from app.api.deps import SettingsDep
from app.api.schemas import HealthOut
from app.db import ping
from app.jobs import get_huey

router = APIRouter(tags=["service"])


@router.get("/health", response_model=HealthOut, responses={503: {"model": HealthOut}},
            summary="Database and queue reachable")
def health(settings: SettingsDep):
    body = {"status": "ok", "database": "ok", "queue": "ok", "queue_backend": settings.queue_backend}
    try:
        ping(settings.database_url)
    except Exception as exc:
        body["database"] = f"unreachable: {type(exc).__name__}"
    try:
        get_huey().pending_count()
    except Exception as exc:
        body["queue"] = f"unreachable: {type(exc).__name__}"
    if body["database"] != "ok" or body["queue"] != "ok":
        body["status"] = "degraded"
        return JSONResponse(body, status_code=503)
    return body
