"""The plan library's rules: version numbers per plan, parents that exist, lookup by command."""
import pytest
from sqlalchemy.exc import IntegrityError

from app import repository as repo
from app.db import session_scope
from app.models import PlanStatus, PlanVersion


def _plan(session, **kw):
    defaults = dict(task_concept="SettingATable", signature="meal,persons", scene="kitchen",
                    title="How to Set a Table")
    defaults.update(kw)
    return repo.create_plan(session, **defaults)


def test_versions_number_from_one_and_track_parents(migrated_url):
    with session_scope(migrated_url) as s:
        plan = _plan(s)
        v1 = repo.add_version(s, plan, plan_json={"root": "a"}, projected_duration=216.4)
        v2 = repo.add_version(s, plan, plan_json={"root": "b"}, parent_version=1, status=PlanStatus.optimized,
                              projected_duration=156.2, flaws=[{"kind": "Collision"}],
                              transformations=[{"rule": "stack-plates", "explanation": "carry plates together"}])
        assert (v1.version, v2.version) == (1, 2)
        plan_id = plan.id
    with session_scope(migrated_url) as s:
        plan = repo.get_plan(s, plan_id)
        assert plan.latest_version == 2 and plan.status == PlanStatus.optimized
        versions = repo.list_versions(s, plan_id)
        assert [v.parent_version for v in versions] == [None, 1]
        assert versions[1].transformations[0]["rule"] == "stack-plates"


def test_parent_must_exist(migrated_url):
    with session_scope(migrated_url) as s:
        plan = _plan(s)
        with pytest.raises(ValueError, match="no version 3"):
            repo.add_version(s, plan, plan_json={}, parent_version=3)


def test_version_number_is_unique_per_plan(migrated_url):
    with pytest.raises(IntegrityError):
        with session_scope(migrated_url) as s:
            plan = _plan(s)
            s.add(PlanVersion(plan_id=plan.id, version=1, plan_json={}, flaws=[], transformations=[]))
            s.add(PlanVersion(plan_id=plan.id, version=1, plan_json={}, flaws=[], transformations=[]))
            s.flush()
    with session_scope(migrated_url) as s:   # the failed unit of work left nothing behind
        assert repo.list_plans(s).total == 0


def test_filters_pages_and_totals(migrated_url):
    with session_scope(migrated_url) as s:
        for i in range(25):
            _plan(s, task_concept="SettingATable" if i % 2 else "MakingPancakes", title=f"plan {i}",
                  status=PlanStatus.optimized if i % 5 == 0 else PlanStatus.imported)
    with session_scope(migrated_url) as s:
        page = repo.list_plans(s, task_concept="SettingATable", limit=5, offset=10)
        assert page.total == 12 and len(page.items) == 2
        assert repo.list_plans(s, status=PlanStatus.optimized).total == 5
        assert repo.list_plans(s, q="PANCAKE").total == 13
        assert repo.list_plans(s, q="plan 2").total == 6  # plan 2, plan 20..24


def test_lookup_by_command_prefers_optimized(migrated_url):
    with session_scope(migrated_url) as s:
        sig = "meal,persons"
        a = _plan(s, signature=sig, status=PlanStatus.imported)
        b = _plan(s, signature=sig, status=PlanStatus.optimized)
        _plan(s, signature="persons")
        found = repo.find_plans_by_command(s, "SettingATable", sig, "kitchen")
        assert [p.id for p in found] == [b.id, a.id]


def test_missing_rows_say_which(migrated_url):
    with session_scope(migrated_url) as s:
        with pytest.raises(repo.NotFound, match="plan 99 does not exist"):
            repo.get_plan(s, 99)
        plan = _plan(s)
        with pytest.raises(repo.NotFound, match=f"plan {plan.id} has no version 1"):
            repo.get_version(s, plan.id, 1)


def test_howto_is_stored_once_per_source_and_content(migrated_url):
    with session_scope(migrated_url) as s:
        a = repo.upsert_howto(s, source="https://example.org/set-table", title="Set", steps=["Place the cup."])
        b = repo.upsert_howto(s, source="https://example.org/set-table", title="Set", steps=["Place the cup."])
        c = repo.upsert_howto(s, source="https://example.org/set-table", title="Set", steps=["Place the mug."])
        assert a.id == b.id != c.id
