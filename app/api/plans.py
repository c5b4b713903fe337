"""Browse the plan library: list (filters, pages, total), one plan, its versions, one version."""
from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Query
from fastapi.responses import Response

from app import repository as repo
from app.api.deps import SessionDep, SettingsDep
from app.api.schemas import (ErrorOut, JobAccepted, PlanCreate, PlanCreated, PlanOut, PlanPage, VersionDetail,
                             VersionOut)
from app.jobs import submit_job, wait_for
from app.models import JobState, PlanStatus
from app.pipeline import PLAN_JOB  # also registers the job handlers

router = APIRouter(prefix="/plans", tags=["plans"])
NOT_FOUND = {404: {"model": ErrorOut, "description": "no such plan or version"}}


@router.post("", status_code=202, response_model=JobAccepted, summary="Turn a how-to into a plan (a job)",
             responses={201: {"model": PlanCreated, "description": "done within ?wait seconds"},
                        422: {"model": ErrorOut, "description": "bad request, or the how-to could not be imported"}})
def create_plan(body: PlanCreate, session: SessionDep, settings: SettingsDep,
                wait: Annotated[float, Query(ge=0, le=120, description="seconds to wait for the result")] = 0):
    from fastapi.responses import JSONResponse

    job = submit_job(session, PLAN_JOB, body.model_dump())
    status_url = f"/api/v1/jobs/{job.id}"
    if wait > 0 or job.state in (JobState.succeeded, JobState.failed):
        job = wait_for(settings, job.id, wait)
        if job.state == JobState.succeeded:
            plan = repo.get_plan(session, job.plan_id)
            session.refresh(plan)
            body_out = PlanCreated(job_id=job.id, plan=PlanOut.model_validate(plan), version=job.result["version"])
            return JSONResponse(body_out.model_dump(mode="json"), status_code=201,
                                headers={"Location": f"/api/v1/plans/{plan.id}"})
        if job.state == JobState.failed:
            return JSONResponse({"detail": job.error, "job_id": job.id}, status_code=422,
                                headers={"Location": status_url})
    return JSONResponse(JobAccepted(job_id=job.id, status_url=status_url).model_dump(), status_code=202,
                        headers={"Location": status_url})


@router.get("", response_model=PlanPage, summary="List plans of the library")
def list_plans(session: SessionDep,
               task_concept: Annotated[str | None, Query(description="exact task concept", examples=["SettingATable"])] = None,
               status: Annotated[PlanStatus | None, Query(description="imported, debugged, optimized or flawed")] = None,
               q: Annotated[str | None, Query(max_length=200, description="text in title or task concept", examples=["table"])] = None,
               scene: Annotated[str | None, Query(max_length=100, examples=["kitchen"])] = None,
               limit: Annotated[int, Query(ge=1, le=200)] = 20,
               offset: Annotated[int, Query(ge=0)] = 0) -> Response:
    page = repo.list_plans(session, task_concept=task_concept, status=status, q=q, scene=scene,
                           limit=limit, offset=offset)
    body = PlanPage(items=[PlanOut.model_validate(p) for p in page.items], total=page.total,
                    limit=page.limit, offset=page.offset)
    # Already validated: serialize once instead of letting FastAPI validate the page a second time.
    return Response(body.model_dump_json(), media_type="application/json")


@router.get("/{plan_id}", response_model=PlanOut, responses=NOT_FOUND, summary="One plan")
def get_plan(plan_id: int, session: SessionDep) -> Response:
    body = PlanOut.model_validate(repo.get_plan(session, plan_id))
    return Response(body.model_dump_json(), media_type="application/json")


@router.get("/{plan_id}/export", responses={**NOT_FOUND, 200: {"content": {
    "application/json": {}, "text/plain": {"example": "[Walk] <kitchen_table> (1)\n[Grab] <cup> (1)\n"
                                                      "[PutBack] <cup> (1) <kitchen_table> (1)"}}}},
            summary="The latest version as JSON, s-expression, behaviour tree or VirtualHome program")
def export_plan(plan_id: int, session: SessionDep,
                format: Annotated[Literal["json", "sexpr", "bt", "virtualhome"], Query(
                    description="json (canonical), sexpr (RPL/CRAM-like), bt (py_trees), virtualhome")] = "json",
                version: Annotated[int | None, Query(ge=1, description="default: the latest")] = None) -> Response:
    from app.planlib.export import MEDIA_TYPES, export
    from app.planlib.serialize import plan_from_dict
    plan = repo.get_plan(session, plan_id)
    row = repo.get_version(session, plan_id, version or plan.latest_version)
    return Response(export(plan_from_dict(row.plan_json), format), media_type=MEDIA_TYPES[format])


@router.get("/{plan_id}/versions", response_model=list[VersionOut], responses=NOT_FOUND,
            summary="The versions of a plan, oldest first, with flaws and transformations")
def list_versions(plan_id: int, session: SessionDep) -> list[VersionOut]:
    return [VersionOut.model_validate(v) for v in repo.list_versions(session, plan_id)]


@router.get("/{plan_id}/versions/{number}", response_model=VersionDetail, responses=NOT_FOUND,
            summary="One version with its plan")
def get_version(plan_id: int, number: int, session: SessionDep) -> VersionDetail:
    return VersionDetail.model_validate(repo.get_version(session, plan_id, number))
