"""The plan library through the service: planlib's PlanStore on the database, exports, probcog."""
import json

import pytest

from app.db import session_scope
from app.repository import SqlPlanStore


def _store_default_plan(url, persons=2):
    from app.planlib.library import PlanLibrary
    from app.planlib.table_setting import default_table_setting_plan
    plan = default_table_setting_plan([(f"P{i}", f"Seat{i}") for i in range(persons)])
    with session_scope(url) as s:
        return PlanLibrary(SqlPlanStore(s)).save_version(plan, scene="kitchen", status="imported",
                                                         signature="persons"), plan


def test_schema_is_stored_and_looked_up_by_command(migrated_url):
    from app.planlib.library import Command, PlanLibrary
    from app.planlib.table_setting import table_setting_schema
    with session_scope(migrated_url) as s:
        lib = PlanLibrary(SqlPlanStore(s))
        plan_id, version = lib.store_schema(table_setting_schema())
        assert version == 1
        assert lib.store_schema(table_setting_schema())[1] == 2          # a new version, same plan
    with session_scope(migrated_url) as s:
        lib = PlanLibrary(SqlPlanStore(s))
        entry = lib.lookup(Command.of("SettingATable", scene="kitchen", persons=("Anna", "Bert"), meal="breakfast"))
        assert entry is not None and entry.plan_id == plan_id and entry.version == 2 and entry.status == "schema"
        assert lib.lookup(Command.of("SettingATable", persons=("Anna",))) is None  # other signature


def test_stored_plan_json_round_trips_exactly(migrated_url):
    from app.planlib.serialize import to_json
    (plan_id, version), plan = _store_default_plan(migrated_url)
    with session_scope(migrated_url) as s:
        stored = SqlPlanStore(s).latest_version(plan_id)
    assert stored.plan_json == to_json(plan)


@pytest.mark.parametrize("fmt,needle", [("json", '"task"'), ("sexpr", "(achieve"), ("bt", "--> navigate"),
                                        ("virtualhome", "[Grab] <")])
def test_export_formats(client, service_env, fmt, needle):
    (plan_id, _), _ = _store_default_plan(service_env.database_url)
    r = client.get(f"/api/v1/plans/{plan_id}/export", params={"format": fmt})
    assert r.status_code == 200, r.text
    assert needle.lower() in r.text.lower()
    if fmt == "json":
        assert json.loads(r.text)
    if fmt == "virtualhome":
        from app.planlib.export import parse_line
        lines = r.text.strip().splitlines()
        assert all(parse_line(line) for line in lines)
        assert sum(line.startswith("[Grab]") for line in lines) == 10  # 5 items x 2 persons, one per trip


def test_export_errors(client, service_env):
    (plan_id, _), _ = _store_default_plan(service_env.database_url)
    assert client.get(f"/api/v1/plans/{plan_id}/export", params={"format": "pdf"}).status_code == 422
    assert client.get("/api/v1/plans/999/export").json()["detail"] == "plan 999 does not exist"


def test_probcog_query_route(client):
    body = {"model": "table_setting", "evidence": ["takesPartIn(P1,M)", "mealT(M)=Breakfast"],
            "queries": ["usesAnyIn(P1,?u,M)"], "method": "exact"}
    r = client.post("/api/v1/probcog/query", json=body)
    assert r.status_code == 200, r.text
    results = r.json()["results"]
    assert results and all(0.0 <= p <= 1.0 for p in results.values())
    assert r.json()["method"] == "exact"
    bad = client.post("/api/v1/probcog/query", json={**body, "queries": ["noSuchPredicate(P1)"]})
    assert bad.status_code == 422 and "noSuchPredicate" in bad.json()["detail"]
    assert client.post("/api/v1/probcog/query", json={**body, "model": "../etc/passwd"}).status_code == 422
