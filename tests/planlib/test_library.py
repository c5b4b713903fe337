"""Plan schemas stored, looked up by command and instantiated through a PlanStore."""
from __future__ import annotations

import pytest

from app.planlib import (ANY_SCENE, Command, LibraryError, LikelyLet, Loc, PlanLibrary, PlanSchema, from_json,
                         table_setting_schema, to_json)


def test_schema_is_stored_and_found_by_command(store):
    lib = PlanLibrary(store)
    schema = table_setting_schema()
    assert schema.signature == "meal,persons"
    pid, version = lib.store_schema(schema)
    assert (pid, version) == (1, 1)
    hit = lib.lookup(Command.of("SettingATable", scene="kitchen", persons=("Anna", "Bert"), meal="breakfast"))
    assert hit is not None and (hit.plan_id, hit.version, hit.status, hit.scene) == (1, 1, "schema", ANY_SCENE)
    assert hit.schema.name == "set-the-table" and hit.schema.params == schema.params
    assert hit.schema.plan.root == schema.plan.root
    assert lib.lookup(Command.of("SettingATable", persons=("Anna",))) is None  # other signature
    assert lib.lookup(Command.of("MakingPancakes", persons=("Anna",), meal="breakfast")) is None


def test_scene_specific_plans_win_and_versions_count_up(store):
    lib = PlanLibrary(store)
    lib.store_schema(table_setting_schema())
    generic = table_setting_schema()
    kitchen = PlanSchema("set-the-table", generic.plan)
    assert lib.store_schema(kitchen, scene="kitchen") == (2, 1)
    assert lib.store_schema(kitchen, scene="kitchen", status="optimized", parent_version=1) == (2, 2)
    hit = lib.lookup(Command.of("SettingATable", scene="kitchen", persons=("Anna",), meal="lunch"))
    assert (hit.plan_id, hit.version, hit.status) == (2, 2, "optimized")
    other = lib.lookup(Command.of("SettingATable", scene="living-room", persons=("Anna",), meal="lunch"))
    assert (other.plan_id, other.scene) == (1, ANY_SCENE)
    assert store.latest_version(2).parent_version == 1


def test_instantiation_binds_the_parameters(store):
    lib = PlanLibrary(store)
    lib.store_schema(table_setting_schema())
    cmd = Command.of("SettingATable", persons=("Anna", "Bert"), meal="breakfast")
    plan = lib.plan_for(cmd)
    assert plan.params == () and ("schema", "set-the-table") in plan.meta
    assert plan.root.goal.action.get("persons") == ("Anna", "Bert")
    text = to_json(plan)
    assert '"name":"?persons"' not in text and '"name":"?meal"' not in text  # no unbound parameter left
    assert dict(plan.find_type(LikelyLet)[0].spec.args) == {"persons": ("Anna", "Bert"), "meal": "breakfast"}
    assert from_json(to_json(plan)) == plan
    assert len(plan.goals(Loc)) == 5  # one template trip set per person, inside the for-each


@pytest.mark.parametrize("args, message", [
    ({"persons": ("Anna",)}, "missing \\?meal"),
    ({"persons": ("Anna",), "meal": "lunch", "wine": "red"}, "unknown \\?wine"),
    ({"persons": (), "meal": "lunch"}, "must be of kind 'strings'"),
    ({"persons": "Anna", "meal": "lunch"}, "must be of kind 'strings'"),
])
def test_bad_instantiations_are_refused(args, message):
    with pytest.raises(LibraryError, match=message):
        table_setting_schema().instantiate(args)


def test_unknown_commands_and_statuses_are_clear_errors(store):
    lib = PlanLibrary(store)
    with pytest.raises(LibraryError, match="no plan for SettingATable\\(meal,persons\\) in scene 'kitchen'"):
        lib.plan_for(Command.of("SettingATable", scene="kitchen", persons=("A",), meal="x"))
    with pytest.raises(LibraryError, match="status must be one of"):
        lib.store_schema(table_setting_schema(), status="great")
    pid, _ = lib.store_schema(table_setting_schema())
    store.rows[-1] = type(store.rows[-1])(**{**store.rows[-1].__dict__, "plan_json": "{broken"})
    with pytest.raises(LibraryError, match=f"stored plan {pid} v1 is unreadable"):
        lib.lookup(Command.of("SettingATable", persons=("A",), meal="x"))
