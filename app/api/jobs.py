"""Job state and its progress log as Server-Sent Events."""
from __future__ import annotations

import json
import time
from collections.abc import Iterator
from typing import Annotated

from fastapi import APIRouter, Header
from fastapi.responses import StreamingResponse
from sqlalchemy import select

from app.api.deps import SessionDep, SettingsDep
from app.api.schemas import ErrorOut, JobOut
from app.db import get_sessionmaker
from app.jobs import TERMINAL
from app.models import Job, JobEvent
from app.repository import NotFound

router = APIRouter(prefix="/jobs", tags=["jobs"])
NOT_FOUND = {404: {"model": ErrorOut, "description": "no such job"}}
POLL_SECONDS = 0.2


def _job(session, job_id: str) -> Job:
    job = session.get(Job, job_id)
    if job is None:
        raise NotFound(f"job {job_id} does not exist")
    return job


@router.get("/{job_id}", response_model=JobOut, responses=NOT_FOUND, summary="State, stage and progress of a job")
def get_job(job_id: str, session: SessionDep) -> JobOut:
    return JobOut.model_validate(_job(session, job_id))


@router.get("/{job_id}/events", responses={**NOT_FOUND, 200: {
    "content": {"text/event-stream": {"example": 'id: 3\nevent: progress\ndata: {"seq": 3, "stage": "projection", '
                                                 '"progress": 0.6, "message": "candidate 4 projected"}\n\n'}},
    "description": "one event per stage and per projected candidate; the stream ends with `event: end`"}},
    summary="Progress log as Server-Sent Events")
def job_events(job_id: str, session: SessionDep, settings: SettingsDep,
               last_event_id: Annotated[int | None, Header(alias="Last-Event-ID")] = None) -> StreamingResponse:
    _job(session, job_id)  # 404 before the stream starts
    return StreamingResponse(_stream(settings.database_url, job_id, last_event_id or 0),
                             media_type="text/event-stream", headers={"Cache-Control": "no-cache"})


def _stream(url: str, job_id: str, after: int) -> Iterator[str]:
    maker = get_sessionmaker(url)
    while True:
        with maker() as session:
            state = session.get(Job, job_id).state
            events = session.scalars(select(JobEvent).where(JobEvent.job_id == job_id, JobEvent.seq > after)
                                     .order_by(JobEvent.seq)).all()
            for ev in events:
                after = ev.seq
                payload = {"seq": ev.seq, "attempt": ev.attempt, "stage": ev.stage, "progress": ev.progress,
                           "message": ev.message, "data": ev.data, "at": ev.created_at.isoformat()}
                yield f"id: {ev.seq}\nevent: progress\ndata: {json.dumps(payload, default=str)}\n\n"
        if state in TERMINAL:
            yield f"event: end\ndata: {json.dumps({'state': state.value})}\n\n"
            return
        time.sleep(POLL_SECONDS)
