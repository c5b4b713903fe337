"""Response and request bodies of the REST API (pydantic), with the examples /docs shows."""
from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

from app.models import JobState, PlanStatus


class ErrorOut(BaseModel):
    detail: str = Field(examples=["plan 42 does not exist"])


class PlanOut(BaseModel):
    model_config = ConfigDict(from_attributes=True, json_schema_extra={"examples": [{
        "id": 7, "task_concept": "SettingATable", "signature": "meal,persons", "scene": "kitchen",
        "title": "How to Set a Table", "status": "optimized", "howto_id": 3, "latest_version": 4,
        "created_at": "2026-12-13T10:00:00Z", "updated_at": "2026-12-13T10:00:09Z"}]})

    id: int
    task_concept: str
    signature: str
    scene: str
    title: str
    status: PlanStatus
    howto_id: int | None
    latest_version: int
    created_at: datetime
    updated_at: datetime


class PlanPage(BaseModel):
    items: list[PlanOut]
    total: int = Field(description="plans matching the filters, over all pages")
    limit: int
    offset: int


class VersionOut(BaseModel):
    model_config = ConfigDict(from_attributes=True, json_schema_extra={"examples": [{
        "version": 2, "parent_version": 1, "projected_duration": 156.2,
        "flaws": [{"kind": "Collision", "node": "n12", "detail": "base hit chair2"}],
        "transformations": [{"rule": "navigate-around-obstacle", "explanation": "avoid chair2 on the way to seat 2"}],
        "created_at": "2026-12-13T10:00:05Z"}]})

    version: int
    parent_version: int | None
    projected_duration: float | None
    flaws: list[Any]
    transformations: list[Any]
    created_at: datetime


class VersionDetail(VersionOut):
    plan_id: int
    plan_json: dict[str, Any]


class JobOut(BaseModel):
    model_config = ConfigDict(from_attributes=True, json_schema_extra={"examples": [{
        "id": "4a1f0c2e-7d0b-4f61-9a57-2b1f2f3c9d10", "kind": "plan", "state": "running", "stage": "import",
        "progress": 0.2, "error": None, "plan_id": None, "attempts": 1,
        "created_at": "2026-12-13T10:00:00Z", "started_at": "2026-12-13T10:00:00Z", "finished_at": None}]})

    id: str
    kind: str
    state: JobState
    stage: str
    progress: float
    error: str | None
    plan_id: int | None
    attempts: int
    result: dict[str, Any] | None = None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None


class HealthOut(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [
        {"status": "ok", "database": "ok", "queue": "ok", "queue_backend": "sqlite"}]})

    status: str
    database: str
    queue: str
    queue_backend: str


class PlanContext(BaseModel):
    persons: list[str] = Field(default_factory=list, max_length=12, examples=[["Anna", "Bert", "Dorothy"]])
    meal: str | None = Field(None, max_length=50, examples=["breakfast"])
    scene: str = Field("kitchen", max_length=100, pattern=r"^[a-z][a-z0-9_]*$", examples=["kitchen"])


class PlanCreate(BaseModel):
    """A how-to to turn into a plan: a URL to fetch, or the text itself (one step per line)."""

    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [
        {"url": "https://www.wikihow.com/Set-a-Table", "context": {"persons": ["Anna", "Bert"], "meal": "breakfast"}},
        {"text": "Place the place mat in front of the chair.\nPlace the plate on the place mat.",
         "title": "How to Set a Table"}]})

    url: str | None = Field(None, max_length=2048, pattern=r"^https?://", description="http(s) URL of a how-to page")
    text: str | None = Field(None, min_length=1, max_length=100_000)
    title: str | None = Field(None, max_length=500)
    context: PlanContext = Field(default_factory=PlanContext)

    @model_validator(mode="after")
    def _one_source(self) -> "PlanCreate":
        if (self.url is None) == (self.text is None):
            raise ValueError("give exactly one of 'url' or 'text'")
        return self


class JobAccepted(BaseModel):
    model_config = ConfigDict(json_schema_extra={"examples": [
        {"job_id": "4a1f0c2e-7d0b-4f61-9a57-2b1f2f3c9d10", "status_url": "/api/v1/jobs/4a1f0c2e-7d0b-4f61-9a57-2b1f2f3c9d10"}]})

    job_id: str
    status_url: str


class PlanCreated(BaseModel):
    job_id: str
    plan: PlanOut
    version: int
