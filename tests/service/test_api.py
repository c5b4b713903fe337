"""The REST browse endpoints, errors and the docs, on SQLite and PostgreSQL."""
import json

from app import repository as repo
from app.db import session_scope
from app.models import Job, JobEvent, JobState, PlanStatus


def _fill(url, n=30):
    with session_scope(url) as s:
        ids = []
        for i in range(n):
            plan = repo.create_plan(s, task_concept="SettingATable" if i % 3 else "MakingTea", title=f"How to {i}",
                                    scene="kitchen", status=PlanStatus.debugged if i % 2 else PlanStatus.imported)
            repo.add_version(s, plan, plan_json={"plan": i})
            ids.append(plan.id)
        return ids


def test_list_filters_and_pages(client, service_env):
    _fill(service_env.database_url)
    r = client.get("/api/v1/plans", params={"task_concept": "SettingATable", "limit": 7, "offset": 14})
    assert r.status_code == 200
    body = r.json()
    assert body["total"] == 20 and len(body["items"]) == 6 and body["offset"] == 14
    assert all(p["task_concept"] == "SettingATable" for p in body["items"])
    both = client.get("/api/v1/plans", params={"task_concept": "SettingATable", "status": "debugged"}).json()
    assert both["total"] == 10
    assert client.get("/api/v1/plans", params={"q": "how to 2"}).json()["total"] == 11  # 2, 20..29


def test_plan_versions_and_version(client, service_env):
    ids = _fill(service_env.database_url, 2)
    assert client.get(f"/api/v1/plans/{ids[0]}").json()["latest_version"] == 1
    versions = client.get(f"/api/v1/plans/{ids[0]}/versions").json()
    assert [v["version"] for v in versions] == [1]
    assert client.get(f"/api/v1/plans/{ids[0]}/versions/1").json()["plan_json"] == {"plan": 0}


def test_errors_say_what_was_wrong(client, service_env):
    r = client.get("/api/v1/plans/12345")
    assert r.status_code == 404 and r.json()["detail"] == "plan 12345 does not exist"
    ids = _fill(service_env.database_url, 1)
    r = client.get(f"/api/v1/plans/{ids[0]}/versions/9")
    assert r.status_code == 404 and "has no version 9" in r.json()["detail"]
    r = client.get("/api/v1/plans", params={"status": "shiny", "limit": 0})
    assert r.status_code == 422
    assert "status" in r.json()["detail"] and "limit" in r.json()["detail"]
    r = client.get("/api/v1/plans/abc")
    assert r.status_code == 422 and "plan_id" in r.json()["detail"]
    assert client.get("/api/v1/jobs/nope").json()["detail"] == "job nope does not exist"


def test_health_reports_database_and_queue(client):
    r = client.get("/health")
    assert r.status_code == 200
    assert r.json() == {"status": "ok", "database": "ok", "queue": "ok", "queue_backend": "immediate"}


def test_health_fails_when_database_is_gone(monkeypatch, tmp_path):
    from fastapi.testclient import TestClient

    from app.config import get_settings
    from app.main import create_app
    monkeypatch.setenv("COGITO_DATABASE_URL", "postgresql+psycopg://nobody@127.0.0.1:1/none")
    monkeypatch.setenv("COGITO_QUEUE_BACKEND", "immediate")
    get_settings.cache_clear()
    try:
        r = TestClient(create_app()).get("/health")
    finally:
        get_settings.cache_clear()
    assert r.status_code == 503 and r.json()["database"].startswith("unreachable")


def test_every_endpoint_documents_an_example(client):
    spec = client.get("/openapi.json").json()
    assert client.get("/docs").status_code == 200
    text = json.dumps(spec)
    for path in ["/api/v1/plans", "/api/v1/plans/{plan_id}", "/api/v1/plans/{plan_id}/versions",
                 "/api/v1/plans/{plan_id}/versions/{number}", "/api/v1/jobs/{job_id}",
                 "/api/v1/jobs/{job_id}/events", "/health"]:
        assert path in spec["paths"], path
    for schema in ["PlanOut", "VersionOut", "JobOut", "HealthOut"]:
        assert "examples" in json.dumps(spec["components"]["schemas"][schema]), schema
    assert "text/event-stream" in text


def test_events_stream_ends_when_job_ends(client, service_env):
    with session_scope(service_env.database_url) as s:
        job = Job(kind="plan", request={}, state=JobState.succeeded, stage="done", progress=1.0)
        s.add(job)
        s.flush()
        for seq, stage in enumerate(["import", "plan", "done"], 1):
            s.add(JobEvent(job_id=job.id, seq=seq, stage=stage, progress=seq / 3, message=stage))
        job_id = job.id
    with client.stream("GET", f"/api/v1/jobs/{job_id}/events") as r:
        assert r.headers["content-type"].startswith("text/event-stream")
        body = "".join(r.iter_text())
    frames = [f for f in body.split("\n\n") if f]
    assert [json.loads(f.split("data: ", 1)[1])["stage"] for f in frames[:-1]] == ["import", "plan", "done"]
    assert frames[-1].startswith("event: end")
    with client.stream("GET", f"/api/v1/jobs/{job_id}/events", headers={"Last-Event-ID": "2"}) as r:
        resumed = "".join(r.iter_text())
    assert resumed.count("event: progress") == 1
