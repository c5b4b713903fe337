"""Bayesian logic networks: query marginals, store observed episodes, relearn a model from them."""
from __future__ import annotations

from typing import Any

from fastapi import APIRouter
from fastapi.responses import JSONResponse
from pydantic import BaseModel, ConfigDict, Field

from app import repository as repo
from app.api.deps import SessionDep
from app.api.schemas import ErrorOut, JobAccepted
from app.jobs import submit_job
from app.pipeline import RELEARN_JOB
from app.probcog.schemas import ProbcogQueryRequest, ProbcogQueryResponse

router = APIRouter(prefix="/probcog", tags=["probcog"])
BAD = {422: {"model": ErrorOut, "description": "bad model, evidence, query or observations"}}


class ObservationsIn(BaseModel):
    """Observed meals in the table-setting model's format (``app/probcog/models/README.md``)."""

    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [{"meals": [
        {"id": "Obs001", "meal": "Breakfast", "persons": [
            {"name": "Anna", "seat": "Seat1", "eats": {"Cereals": ["Bowl", "Spoon"], "Coffee": ["Cup"]}}]}]}]})

    meals: list[dict[str, Any]] = Field(..., min_length=1, max_length=1000)


class ObservationsStored(BaseModel):
    model: str
    stored: int
    total: int


@router.post("/query", response_model=ProbcogQueryResponse, responses=BAD,
             summary="Marginals of ground atoms (a stored relearned model replaces the shipped one)")
def probcog_query(body: ProbcogQueryRequest, session: SessionDep):
    from app.probcog.errors import ProbcogError
    from app.probcog.schemas import run_request
    if body.model is not None:
        text = repo.stored_prob_model_text(session, body.model)
        if text is not None:
            body = body.model_copy(update={"model": None, "model_yaml": text})
    try:
        return run_request(body)
    except ProbcogError as exc:
        return JSONResponse({"detail": str(exc)}, status_code=422)


@router.post("/models/{name}/observations", status_code=201, response_model=ObservationsStored, responses=BAD,
             summary="Store observed episodes (meals) for relearning a model")
def add_observations(name: str, body: ObservationsIn, session: SessionDep):
    from app.probcog.errors import ProbcogError
    from app.probcog.observations import observations_to_database
    from app.probcog.service import BUILTIN_MODELS, load_observations
    if name not in BUILTIN_MODELS:
        return JSONResponse({"detail": f"unknown model {name!r} (known: {', '.join(BUILTIN_MODELS)})"},
                            status_code=404)
    episodes = []
    shipped = {a.args[0] for a in load_observations().atoms if a.predicate == "mealT"}
    for k, meal in enumerate(body.meals):
        try:
            db = observations_to_database({"meals": [meal]}, f"meals[{k}]")
        except ProbcogError as exc:
            return JSONResponse({"detail": str(exc)}, status_code=422)
        if str(meal["id"]) in shipped:
            return JSONResponse({"detail": f"meals[{k}]: id {meal['id']!r} is one of the shipped observations"},
                                status_code=422)
        episodes.append((str(meal["id"]), [{"predicate": a.predicate, "args": list(a.args), "value": a.value}
                                           for a in db.atoms]))
    if len({eid for eid, _ in episodes}) != len(episodes):
        return JSONResponse({"detail": "meal ids repeat within the request"}, status_code=422)
    try:
        stored = repo.add_observations(session, name, episodes, source="api")
    except ValueError as exc:
        return JSONResponse({"detail": str(exc)}, status_code=422)
    return ObservationsStored(model=name, stored=stored, total=repo.count_observations(session, name))


@router.post("/models/{name}/relearn", status_code=202, response_model=JobAccepted, responses=BAD,
             summary="Relearn a model from the shipped and the stored observations (a job)")
def relearn(name: str, session: SessionDep):
    from app.probcog.service import BUILTIN_MODELS
    if name not in BUILTIN_MODELS:
        return JSONResponse({"detail": f"unknown model {name!r} (known: {', '.join(BUILTIN_MODELS)})"},
                            status_code=404)
    job = submit_job(session, RELEARN_JOB, {"model": name})
    url = f"/api/v1/jobs/{job.id}"
    return JSONResponse({"job_id": job.id, "status_url": url}, status_code=202, headers={"Location": url})
