"""Jobs: progress, failures with their reason, and a worker killed mid-job losing nothing."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
import uuid
from datetime import timedelta
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest
from sqlalchemy import func, select

from app.db import session_scope
from app.models import FormalInstructions, HowTo, Job, JobEvent, JobState, Plan, PlanVersion, utcnow

POSTGRES_URL = os.environ.get("COGITO_TEST_POSTGRES_URL")
REDIS_URL = os.environ.get("COGITO_TEST_REDIS_URL")

ROOT = Path(__file__).resolve().parents[2]
SET_A_TABLE = ROOT / "tests" / "fixtures" / "importer" / "wikihow_set-a-table.html"
STEPS = ("Place the place mat in front of the chair.\n"
         "Place the plate in the center of the place mat.\n"
         "Place the fork to the left of the plate.\n")


def _count(url, model):
    with session_scope(url) as s:
        return s.scalar(select(func.count()).select_from(model))


def test_job_success_records_events_and_plan(client, service_env):
    r = client.post("/api/v1/plans", json={"text": STEPS, "title": "How to Set a Table"}, params={"wait": 30})
    assert r.status_code == 201, r.text
    body = r.json()
    assert r.headers["location"] == f"/api/v1/plans/{body['plan']['id']}"
    assert body["plan"]["status"] == "imported" and body["version"] == 1
    job = client.get(f"/api/v1/jobs/{body['job_id']}").json()
    assert job["state"] == "succeeded" and job["progress"] == 1.0 and job["plan_id"] == body["plan"]["id"]
    with client.stream("GET", f"/api/v1/jobs/{body['job_id']}/events") as stream:
        text = "".join(stream.iter_text())
    stages = [line.split('"stage": "')[1].split('"')[0] for line in text.splitlines() if line.startswith("data: {\"seq")]
    assert stages[0] == "running" and "import" in stages and "plan" in stages and stages[-1] == "done"
    assert text.rstrip().endswith('{"state": "succeeded"}')


def test_plan_job_records_the_defaults_it_filled(client, service_env):
    steps = "Place the place mat in front of the chair.\nPlace the napkin to the left of the center of the place mat.\n" \
            "Place the plate in the center.\n"
    r = client.post("/api/v1/plans", json={"text": steps, "title": "How to Set a Table"}, params={"wait": 30})
    assert r.status_code == 201, r.text
    plan_id = r.json()["plan"]["id"]
    versions = client.get(f"/api/v1/plans/{plan_id}/versions").json()
    assert [v["version"] for v in versions] == [1, 2] and versions[1]["parent_version"] == 1
    (fill,) = versions[1]["transformations"]
    assert fill["rule"] == "region-landmark-from-discourse" and fill["explanation"]
    gap = '"role": "of"'  # the Missing marker of "the center" (of what?)
    assert gap in json.dumps(client.get(f"/api/v1/plans/{plan_id}/versions/1").json()["plan_json"])
    assert gap not in json.dumps(client.get(f"/api/v1/plans/{plan_id}/versions/2").json()["plan_json"])


def test_failed_job_says_why_and_stores_nothing(client, service_env):
    r = client.post("/api/v1/plans", json={"text": "The weather was lovely all week long."}, params={"wait": 30})
    assert r.status_code == 422
    detail = r.json()["detail"]
    assert "instruction" in detail.lower()
    job = client.get(f"/api/v1/jobs/{r.json()['job_id']}").json()
    assert job["state"] == "failed" and job["error"] == detail
    for model in (HowTo, FormalInstructions, Plan, PlanVersion):
        assert _count(service_env.database_url, model) == 0


@pytest.mark.parametrize("body,needle", [
    ({}, "exactly one of 'url' or 'text'"),
    ({"url": "https://example.org/a", "text": "Place the cup."}, "exactly one"),
    ({"url": "ftp://example.org/a"}, "url"),
    ({"text": "Place the cup.", "context": {"persons": ["A"] * 13}}, "persons"),
    ({"text": "Place the cup.", "colour": "red"}, "colour"),
])
def test_bad_plan_requests_are_refused_with_the_reason(client, service_env, body, needle):
    r = client.post("/api/v1/plans", json=body)
    assert r.status_code == 422 and needle in r.json()["detail"]
    assert _count(service_env.database_url, Job) == 0


def test_private_url_fails_the_job_before_any_connection(client, service_env, monkeypatch):
    import socket
    monkeypatch.setattr(socket, "getaddrinfo", lambda *a, **k: [(socket.AF_INET, socket.SOCK_STREAM, 6, "",
                                                                 ("10.1.2.3", 80))])
    r = client.post("/api/v1/plans", json={"url": "http://intranet.example/howto"}, params={"wait": 10})
    assert r.status_code == 422 and "10.1.2.3" in r.json()["detail"]


def test_janitor_requeues_a_job_whose_lease_ran_out(service_env):
    import app.pipeline  # noqa: F401  (registers the plan job)
    from app.jobs import recover_orphans
    with session_scope(service_env.database_url) as s:
        job = Job(kind="plan", request={"text": STEPS}, state=JobState.running, attempts=1, worker="elsewhere:1",
                  lease_expires_at=utcnow() - timedelta(seconds=5))
        live = Job(kind="plan", request={"text": STEPS}, state=JobState.running, attempts=1, worker="elsewhere:2",
                   lease_expires_at=utcnow() + timedelta(seconds=60))
        s.add_all([job, live])
        s.flush()
        dead_id, live_id = job.id, live.id
    assert recover_orphans(service_env) == [dead_id]
    with session_scope(service_env.database_url) as s:
        # immediate queue: the re-enqueued job ran again right away, as attempt 2
        assert s.get(Job, dead_id).state == JobState.succeeded and s.get(Job, dead_id).attempts == 2
        assert s.get(Job, live_id).state == JobState.running


# --- a real consumer process, killed mid-job -------------------------------------------------


class _StallingPage:
    """Serves the how-to; the first request hangs until released, so the worker is mid-job."""

    def __init__(self, body: bytes, content_type: str):
        self.first_request = threading.Event()
        self.release = threading.Event()
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def do_GET(self):
                if not outer.first_request.is_set():
                    outer.first_request.set()
                    outer.release.wait(60)
                try:
                    self.send_response(200)
                    self.send_header("Content-Type", content_type)
                    self.send_header("Content-Length", str(len(body)))
                    self.end_headers()
                    self.wfile.write(body)
                except OSError:
                    pass  # the killed worker's socket is gone

            def log_message(self, *args):
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}/set-a-table"
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def close(self):
        self.release.set()
        self.server.shutdown()


def _backends():
    yield pytest.param("sqlite", id="sqlite-queue")
    yield pytest.param("redis", id="redis-queue", marks=pytest.mark.skipif(
        not REDIS_URL, reason="COGITO_TEST_REDIS_URL is not set (.ci/run sets it when Redis answers)"))
    yield pytest.param("postgres", id="postgres-queue", marks=pytest.mark.skipif(
        not POSTGRES_URL, reason="COGITO_TEST_POSTGRES_URL is not set (.ci/run sets it when PostgreSQL answers)"))


def _wait(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.1)
    raise AssertionError(f"timed out waiting for {what}")


@pytest.mark.slow
@pytest.mark.parametrize("backend", list(_backends()))
def test_worker_killed_mid_job_loses_nothing(backend, tmp_path, monkeypatch, request):
    import app.pipeline  # noqa: F401  (registers the plan job)
    from app.config import get_settings
    from app.jobs import reset_queue, submit_job
    from app.migrate import upgrade

    if backend == "postgres":
        url = request.getfixturevalue("postgres_url")  # the PostgreSQL queue lives in the PostgreSQL database
    else:
        url = f"sqlite:///{tmp_path / 'cogito.db'}"
    upgrade(url)
    if SET_A_TABLE.exists():
        page = _StallingPage(SET_A_TABLE.read_bytes(), "text/html; charset=utf-8")
    else:
        page = _StallingPage(STEPS.encode(), "text/plain; charset=utf-8")
    env = {"COGITO_DATABASE_URL": url, "COGITO_QUEUE_BACKEND": backend, "COGITO_QUEUE_NAME": f"t{uuid.uuid4().hex[:8]}",
           "COGITO_QUEUE_PATH": str(tmp_path / "queue.db"), "COGITO_REDIS_URL": REDIS_URL or "redis://127.0.0.1:6379/15",
           "COGITO_JOB_LEASE_SECONDS": "3", "COGITO_WORKERS": "1", "COGITO_FETCH_ALLOW_HOSTS": "127.0.0.1",
           "COGITO_CACHE_DIR": str(tmp_path / "cache")}
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    get_settings.cache_clear()
    reset_queue()
    workers = []

    def start_worker():
        proc = subprocess.Popen([sys.executable, "-m", "app.cli", "worker"], cwd=ROOT, env={**os.environ, **env},
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
        workers.append(proc)
        return proc

    try:
        with session_scope(url) as s:
            job_id = submit_job(s, "plan", {"url": page.url, "context": {"scene": "kitchen"}}).id
        first = start_worker()
        assert page.first_request.wait(60), "the worker never fetched the page"
        _wait(lambda: _job(url, job_id).state == JobState.running, 10, "the job to run")
        os.killpg(first.pid, signal.SIGKILL)          # consumer and its worker processes, no clean-up
        first.wait(10)
        assert _job(url, job_id).state == JobState.running   # orphaned, mid-job
        page.release.set()
        start_worker()
        _wait(lambda: _job(url, job_id).state in (JobState.succeeded, JobState.failed), 90, "the retried job")
        job = _job(url, job_id)
        assert job.state == JobState.succeeded, job.error
        assert job.attempts == 2
        for model in (HowTo, FormalInstructions, Plan):
            assert _count(url, model) == 1, model.__name__
        assert _count(url, PlanVersion) == job.result["version"]   # one run's versions, not two runs'
        with session_scope(url) as s:
            attempts = set(s.scalars(select(JobEvent.attempt).where(JobEvent.job_id == job_id)))
        assert attempts == {1, 2}
    finally:
        for proc in workers:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)
                try:
                    proc.wait(15)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
        page.close()
        get_settings.cache_clear()
        reset_queue()


def _job(url, job_id) -> Job:
    with session_scope(url) as s:
        return s.get(Job, job_id)


def test_janitor_re_enqueues_a_lost_message_once_and_leaves_a_waiting_one(service_env, monkeypatch, tmp_path):
    """A queued job whose message was lost gets one new message; one still in the queue gets none."""
    import app.pipeline  # noqa: F401  (registers the plan job)
    from app.config import get_settings
    from app.jobs import get_huey, recover_orphans, reset_queue
    monkeypatch.setenv("COGITO_QUEUE_BACKEND", "sqlite")
    monkeypatch.setenv("COGITO_QUEUE_PATH", str(tmp_path / "queue.db"))
    get_settings.cache_clear()
    reset_queue()
    settings = get_settings()
    old = utcnow() - timedelta(seconds=settings.job_lease_seconds + 5)
    with session_scope(settings.database_url) as s:
        lost = Job(kind="plan", request={"text": STEPS}, state=JobState.queued, updated_at=old)
        waiting = Job(kind="plan", request={"text": STEPS}, state=JobState.queued, updated_at=old)
        s.add_all([lost, waiting])
        s.flush()
        lost_id, waiting_id = lost.id, waiting.id
    huey = get_huey()
    huey.cogito_execute(waiting_id)
    for _ in range(3):  # three janitor rounds
        recover_orphans(settings)
    messages = [str(t.args[0]) for t in huey.pending()]
    assert messages.count(lost_id) == 1 and messages.count(waiting_id) == 1
