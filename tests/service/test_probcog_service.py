"""Stored observations relearn the table-setting model, and queries then use the relearned model."""
from sqlalchemy import func, select

from app.db import session_scope
from app.models import Observation, ProbModel

EVIDENCE = ["name(P1)=Anna", "takesPartIn(P1,M)", "mealT(M)=Breakfast"]
QUERY = {"model": "table_setting", "evidence": EVIDENCE, "queries": ["usesAnyIn(P1,Bowl,M)"], "method": "exact"}


def _bowl(client) -> float:
    r = client.post("/api/v1/probcog/query", json=QUERY)
    assert r.status_code == 200, r.text
    return r.json()["results"]["usesAnyIn(P1,Bowl,M)"]


def _meals(n, start=0):
    return [{"id": f"Obs{start + i:03d}", "meal": "Breakfast",
             "persons": [{"name": "Anna", "seat": "Seat1", "eats": {"Cereals": ["Bowl", "Spoon"]}}]}
            for i in range(n)]


def test_observations_relearn_the_model(client, service_env):
    before = _bowl(client)
    r = client.post("/api/v1/probcog/models/table_setting/observations", json={"meals": _meals(200)})
    assert r.status_code == 201, r.text
    assert r.json() == {"model": "table_setting", "stored": 200, "total": 200}
    assert _bowl(client) == before            # stored, not yet learned
    job = client.post("/api/v1/probcog/models/table_setting/relearn")
    assert job.status_code == 202
    state = client.get(job.headers["location"]).json()
    assert state["state"] == "succeeded", state
    assert state["result"]["stored_episodes"] == 200
    after = _bowl(client)
    assert after > before + 0.2               # Anna now mostly eats cereals from a bowl at breakfast
    with session_scope(service_env.database_url) as s:
        assert s.scalar(select(func.count()).select_from(ProbModel)) == 1


def test_bad_observations_change_nothing(client, service_env):
    assert client.post("/api/v1/probcog/models/table_setting/observations",
                       json={"meals": _meals(3)}).status_code == 201
    again = client.post("/api/v1/probcog/models/table_setting/observations", json={"meals": _meals(2, start=2)})
    assert again.status_code == 422 and "Obs002" in again.json()["detail"]
    broken = client.post("/api/v1/probcog/models/table_setting/observations",
                         json={"meals": [{"id": "X1", "meal": "Breakfast"}]})
    assert broken.status_code == 422 and "persons" in broken.json()["detail"]
    shipped = client.post("/api/v1/probcog/models/table_setting/observations",
                          json={"meals": [{**_meals(1)[0], "id": "Meal01"}]})
    assert shipped.status_code == 422 and "shipped" in shipped.json()["detail"]
    assert client.post("/api/v1/probcog/models/nope/observations", json={"meals": _meals(1)}).status_code == 404
    with session_scope(service_env.database_url) as s:
        assert s.scalar(select(func.count()).select_from(Observation)) == 3
