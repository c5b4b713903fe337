"""Browse the plan library: list (filters, pages, total), one plan, its versions, one version."""
from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from app import repository as repo
from app.api.deps import SessionDep
from app.api.schemas import ErrorOut, PlanOut, PlanPage, VersionDetail, VersionOut
from app.models import PlanStatus

router = APIRouter(prefix="/plans", tags=["plans"])
NOT_FOUND = {404: {"model": ErrorOut, "description": "no such plan or version"}}


@router.get("", response_model=PlanPage, summary="List plans of the library")
def list_plans(session: SessionDep,
               task_concept: Annotated[str | None, Query(description="exact task concept", examples=["SettingATable"])] = None,
               status: Annotated[PlanStatus | None, Query(description="imported, debugged, optimized or flawed")] = None,
               q: Annotated[str | None, Query(max_length=200, description="text in title or task concept", examples=["table"])] = None,
               scene: Annotated[str | None, Query(max_length=100, examples=["kitchen"])] = None,
               limit: Annotated[int, Query(ge=1, le=200)] = 20,
               offset: Annotated[int, Query(ge=0)] = 0) -> PlanPage:
    page = repo.list_plans(session, task_concept=task_concept, status=status, q=q, scene=scene,
                           limit=limit, offset=offset)
    return PlanPage(items=[PlanOut.model_validate(p) for p in page.items], total=page.total,
                    limit=page.limit, offset=page.offset)


@router.get("/{plan_id}", response_model=PlanOut, responses=NOT_FOUND, summary="One plan")
def get_plan(plan_id: int, session: SessionDep) -> PlanOut:
    return PlanOut.model_validate(repo.get_plan(session, plan_id))


@router.get("/{plan_id}/versions", response_model=list[VersionOut], responses=NOT_FOUND,
            summary="The versions of a plan, oldest first, with flaws and transformations")
def list_versions(plan_id: int, session: SessionDep) -> list[VersionOut]:
    return [VersionOut.model_validate(v) for v in repo.list_versions(session, plan_id)]


@router.get("/{plan_id}/versions/{number}", response_model=VersionDetail, responses=NOT_FOUND,
            summary="One version with its plan")
def get_version(plan_id: int, number: int, session: SessionDep) -> VersionDetail:
    return VersionDetail.model_validate(repo.get_version(session, plan_id, number))
