"""The job queue: Huey carries job ids, the database carries the truth.

A job row goes queued → running → succeeded | failed.  A worker *claims* a job with a
compare-and-set update and holds a lease it renews from a heartbeat thread; everything a job
produces is written in one transaction together with ``state = succeeded``, and only while the
worker still holds the lease.  So a worker killed mid-job (SIGKILL) leaves a running job whose
lease runs out (or whose pid is gone): the janitor of the next consumer re-enqueues it, it runs
again from the start, and nothing is written twice.  Huey alone would lose the message: it
deletes a task when a worker takes it.
"""
from __future__ import annotations

import logging
import os
import socket
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from datetime import datetime, timedelta, timezone
from typing import Any, Callable

from huey import MemoryHuey, PostgresHuey, RedisHuey, SqliteHuey
from huey.api import Huey
from sqlalchemy import func, or_, select, update
from sqlalchemy.orm import Session

from app.config import Settings, get_settings
from app.db import dispose_all, get_sessionmaker, session_scope
from app.models import Job, JobEvent, JobState, utcnow

log = logging.getLogger("cogito.jobs")

TERMINAL = (JobState.succeeded, JobState.failed)


class JobError(Exception):
    """A failure the user caused or must know about (bad URL, unknown scene): not retried."""


class LeaseLost(RuntimeError):
    """Another worker took the job over; this worker's results must not be written."""


# --- handlers ---------------------------------------------------------------------------

Handler = Callable[["JobContext", dict[str, Any]], None]
HANDLERS: dict[str, Handler] = {}


def job_handler(kind: str) -> Callable[[Handler], Handler]:
    """Register the function that runs jobs of ``kind`` (``app/pipeline.py`` registers them)."""
    def register(fn: Handler) -> Handler:
        HANDLERS[kind] = fn
        return fn
    return register


def worker_id() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


@dataclass
class JobContext:
    """What a handler may do: report progress, and commit its results atomically with success."""

    job_id: str
    attempt: int
    worker: str
    settings: Settings

    def progress(self, stage: str, progress: float, message: str = "", data: dict[str, Any] | None = None) -> None:
        with session_scope(self.settings.database_url) as session:
            job = self._owned(session)
            seq = (session.scalar(select(func.max(JobEvent.seq)).where(JobEvent.job_id == self.job_id)) or 0) + 1
            session.add(JobEvent(job_id=self.job_id, seq=seq, attempt=self.attempt, stage=stage,
                                 progress=progress, message=message, data=data))
            job.stage, job.progress = stage, max(0.0, min(1.0, progress))

    def commit_result(self, write: Callable[[Session], dict[str, Any]]) -> dict[str, Any]:
        """Run ``write(session)`` and mark the job succeeded in the same transaction."""
        with session_scope(self.settings.database_url) as session:
            job = self._owned(session)
            result = write(session)
            seq = (session.scalar(select(func.max(JobEvent.seq)).where(JobEvent.job_id == self.job_id)) or 0) + 1
            session.add(JobEvent(job_id=self.job_id, seq=seq, attempt=self.attempt, stage="done", progress=1.0,
                                 message="succeeded", data=result))
            job.state, job.stage, job.progress = JobState.succeeded, "done", 1.0
            job.result, job.finished_at, job.lease_expires_at = result, utcnow(), None
            job.plan_id = result.get("plan_id", job.plan_id)
            return result

    def _owned(self, session: Session) -> Job:
        job = session.get(Job, self.job_id, with_for_update=True)
        if job is None or job.worker != self.worker or job.attempts != self.attempt or job.state != JobState.running:
            raise LeaseLost(f"job {self.job_id} is no longer held by {self.worker}")
        return job


# --- the queue --------------------------------------------------------------------------

_huey: Huey | None = None
_huey_lock = threading.Lock()


def make_huey(settings: Settings) -> Huey:
    name = settings.queue_name
    if settings.queue_backend == "immediate":
        huey: Huey = MemoryHuey(name, immediate=True)
    elif settings.queue_backend == "redis":
        huey = RedisHuey(name, url=settings.redis_url)
    elif settings.queue_backend == "postgres":
        dsn = settings.database_url.replace("postgresql+psycopg://", "postgresql://")
        if not dsn.startswith("postgresql"):
            raise ValueError("COGITO_QUEUE_BACKEND=postgres needs COGITO_DATABASE_URL to be a PostgreSQL URL")
        huey = PostgresHuey(name, dsn=dsn)
    else:
        huey = SqliteHuey(name, filename=str(queue_file(settings)))
    huey.cogito_execute = huey.task(name="cogito.execute_job", retries=0)(_execute_task)
    return huey


def queue_file(settings: Settings) -> Path:
    """The SqliteHuey file: COGITO_QUEUE_PATH, else beside the SQLite database."""
    if settings.queue_path:
        path = settings.queue_path
    else:
        db = settings.sqlite_path
        path = (db.parent if db else Path(settings.data_dir)) / "cogito-queue.db"
    path.parent.mkdir(parents=True, exist_ok=True)
    return path


def get_huey() -> Huey:
    global _huey
    with _huey_lock:
        if _huey is None:
            _huey = make_huey(get_settings())
        return _huey


def reset_queue() -> None:
    """Forget the cached queue (tests switch settings between backends)."""
    global _huey
    with _huey_lock:
        _huey = None


def _enqueue(job_id: str) -> None:
    get_huey().cogito_execute(job_id)


def submit_job(session: Session, kind: str, request: dict[str, Any]) -> Job:
    """Create the job row, commit it, then enqueue; the janitor re-enqueues if the enqueue is lost."""
    if kind not in HANDLERS:
        raise ValueError(f"unknown job kind {kind!r} (registered: {', '.join(sorted(HANDLERS)) or 'none'})")
    job = Job(kind=kind, request=request, state=JobState.queued, stage="queued")
    session.add(job)
    session.commit()
    _enqueue(job.id)
    session.refresh(job)
    return job


# --- running a job ----------------------------------------------------------------------


def _execute_task(job_id: str) -> None:
    run_job(job_id, get_settings())


def claim(settings: Settings, job_id: str, worker: str) -> int | None:
    """Compare-and-set a queued (or lease-expired) job to running; the attempt number, or None."""
    now = utcnow()
    with session_scope(settings.database_url) as session:
        result = session.execute(
            update(Job).where(Job.id == job_id, or_(Job.state == JobState.queued,
                                                    (Job.state == JobState.running) & (Job.lease_expires_at < now)))
            .values(state=JobState.running, attempts=Job.attempts + 1, worker=worker, stage="starting",
                    lease_expires_at=now + timedelta(seconds=settings.job_lease_seconds),
                    started_at=func.coalesce(Job.started_at, now))
            .execution_options(synchronize_session=False))
        if result.rowcount != 1:
            return None
        return session.get(Job, job_id).attempts


def run_job(job_id: str, settings: Settings) -> None:
    me = worker_id()
    attempt = claim(settings, job_id, me)
    if attempt is None:
        log.info("job %s is not claimable (done, or held by a live worker)", job_id)
        return
    with session_scope(settings.database_url) as session:
        job = session.get(Job, job_id)
        kind, request = job.kind, dict(job.request)
    if attempt > settings.job_max_attempts:
        _fail(settings, job_id, me, attempt, f"gave up after {attempt - 1} attempts (worker died or crashed each time)")
        return
    if kind not in HANDLERS:
        _fail(settings, job_id, me, attempt, f"this worker has no handler for jobs of kind {kind!r}")
        return
    ctx = JobContext(job_id=job_id, attempt=attempt, worker=me, settings=settings)
    stop = threading.Event()
    beat = threading.Thread(target=_heartbeat, args=(settings, job_id, me, attempt, stop), daemon=True)
    beat.start()
    try:
        ctx.progress("running", 0.0, f"attempt {attempt} on {me}")
        HANDLERS[kind](ctx, request)
    except LeaseLost as exc:
        log.warning("%s", exc)
    except JobError as exc:
        _fail(settings, job_id, me, attempt, str(exc))
    except Exception as exc:  # an unexpected crash: retry while attempts remain
        log.exception("job %s crashed", job_id)
        if attempt < settings.job_max_attempts:
            _requeue(settings, job_id, me, attempt, f"{type(exc).__name__}: {exc}")
        else:
            _fail(settings, job_id, me, attempt, f"{type(exc).__name__}: {exc}")
    finally:
        stop.set()
        beat.join(timeout=5)


def _heartbeat(settings: Settings, job_id: str, me: str, attempt: int, stop: threading.Event) -> None:
    period = max(0.2, settings.job_lease_seconds / 3)
    while not stop.wait(period):
        with session_scope(settings.database_url) as session:
            renewed = session.execute(
                update(Job).where(Job.id == job_id, Job.worker == me, Job.attempts == attempt,
                                  Job.state == JobState.running)
                .values(lease_expires_at=utcnow() + timedelta(seconds=settings.job_lease_seconds))
                .execution_options(synchronize_session=False)).rowcount
        if not renewed:
            return


def _finish(settings: Settings, job_id: str, me: str, attempt: int, state: JobState, error: str) -> None:
    with session_scope(settings.database_url) as session:
        job = session.get(Job, job_id, with_for_update=True)
        if job is None or job.worker != me or job.attempts != attempt or job.state != JobState.running:
            return
        seq = (session.scalar(select(func.max(JobEvent.seq)).where(JobEvent.job_id == job_id)) or 0) + 1
        session.add(JobEvent(job_id=job_id, seq=seq, attempt=attempt, stage=job.stage, progress=job.progress,
                             message=("failed: " if state == JobState.failed else "retrying: ") + error))
        job.state, job.error, job.lease_expires_at = state, error, None
        if state == JobState.failed:
            job.finished_at = utcnow()


def _fail(settings: Settings, job_id: str, me: str, attempt: int, error: str) -> None:
    _finish(settings, job_id, me, attempt, JobState.failed, error)


def _requeue(settings: Settings, job_id: str, me: str, attempt: int, error: str) -> None:
    _finish(settings, job_id, me, attempt, JobState.queued, error)
    _enqueue(job_id)


# --- the janitor ------------------------------------------------------------------------


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def recover_orphans(settings: Settings) -> list[str]:
    """Re-enqueue jobs whose worker is gone: lease expired, or a dead pid on this host.

    Also re-enqueues queued jobs older than one lease whose queue message was lost (a crash
    between commit and enqueue): only those with no message waiting in the queue, so a backlog
    is not doubled every round. A duplicate is still harmless, the claim is atomic.
    """
    now = utcnow()
    host = socket.gethostname()
    stale_queued = now - timedelta(seconds=settings.job_lease_seconds)
    orphans: list[str] = []
    with session_scope(settings.database_url) as session:
        running = session.scalars(select(Job).where(Job.state == JobState.running)).all()
        for job in running:
            owner_host, _, pid = (job.worker or "").rpartition(":")
            dead = owner_host == host and pid.isdigit() and not _pid_alive(int(pid))
            expired = job.lease_expires_at is not None and job.lease_expires_at < now
            if dead or expired:
                job.state, job.stage = JobState.queued, "requeued"
                job.lease_expires_at = None
                orphans.append(job.id)
        queued = session.scalars(select(Job.id).where(Job.state == JobState.queued,
                                                      Job.updated_at < stale_queued)).all()
    waiting = _waiting_job_ids() if queued else set()
    for job_id in orphans + [j for j in queued if j not in orphans and j not in waiting]:
        _enqueue(job_id)
    if orphans:
        log.warning("re-enqueued %d job(s) left by dead workers: %s", len(orphans), ", ".join(orphans))
    return orphans


def _waiting_job_ids() -> set[str]:
    """Job ids whose message sits in the queue now; empty when the backend cannot list them."""
    try:
        return {str(task.args[0]) for task in get_huey().pending() if task.args}
    except Exception:  # an unreadable message or an unlisting backend: re-enqueue, duplicates are safe
        log.warning("could not list the queue; re-enqueuing every stale queued job", exc_info=True)
        return set()


def run_consumer(settings: Settings, workers: int | None = None) -> None:
    """``cogito worker``: Huey's consumer with worker processes plus the janitor thread.

    The caller imports the module that registers the handlers (``app.pipeline``) first."""
    huey = get_huey()
    dispose_all()  # the forked workers must not inherit pooled connections
    recover_orphans(settings)

    stop = threading.Event()

    def janitor() -> None:
        while not stop.wait(max(1.0, settings.job_lease_seconds / 2)):
            try:
                recover_orphans(settings)
            except Exception:  # the database may be briefly unavailable; try again next round
                log.exception("janitor round failed")

    threading.Thread(target=janitor, name="cogito-janitor", daemon=True).start()

    @huey.on_startup()
    def _fresh_connections() -> None:
        dispose_all()

    consumer = huey.create_consumer(workers=workers or settings.workers, worker_type="process",
                                    periodic=False, initial_delay=0.05, max_delay=0.5, backoff=1.15)
    try:
        consumer.run()
    finally:
        stop.set()


def wait_for(settings: Settings, job_id: str, timeout: float) -> Job | None:
    """Poll until the job ends or ``timeout`` passes (for ``POST /plans?wait=``)."""
    deadline = time.monotonic() + timeout
    maker = get_sessionmaker(settings.database_url)
    while True:
        with maker() as session:
            job = session.get(Job, job_id)
            if job is None or job.state in TERMINAL or time.monotonic() >= deadline:
                return job
        time.sleep(0.1)
