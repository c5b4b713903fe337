"""The FastAPI application: routers under /api/v1, errors that say what was wrong."""
from __future__ import annotations

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

from app.api import health, jobs, plans, probcog
from app.repository import NotFound

API_PREFIX = "/api/v1"


def _validation_message(exc: RequestValidationError) -> str:
    parts = []
    for err in exc.errors():
        where = ".".join(str(p) for p in err.get("loc", ()) if p != "body") or "request"
        parts.append(f"{where}: {err.get('msg')}")
    return "; ".join(parts)


def create_app() -> FastAPI:
    api = FastAPI(title="cogito", version="0.1.0",
                  description="Web how-to instructions turned into robot plans that are debugged and optimized "
                              "in simulation (a modern COGITO). Browse the plan library, follow jobs.")

    @api.exception_handler(NotFound)
    def _not_found(_: Request, exc: NotFound) -> JSONResponse:
        return JSONResponse({"detail": str(exc)}, status_code=404)

    @api.exception_handler(RequestValidationError)
    def _invalid(_: Request, exc: RequestValidationError) -> JSONResponse:
        return JSONResponse({"detail": _validation_message(exc), "errors": jsonable(exc.errors())}, status_code=422)

    api.include_router(health.router)
    api.include_router(health.router, prefix=API_PREFIX)
    api.include_router(plans.router, prefix=API_PREFIX)
    api.include_router(jobs.router, prefix=API_PREFIX)
    api.include_router(probcog.router, prefix=API_PREFIX)
    return api


def jsonable(errors):
    from fastapi.encoders import jsonable_encoder
    return jsonable_encoder(errors)


app = create_app()
