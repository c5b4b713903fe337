"""Exports: s-expression, py_trees behaviour tree, VirtualHome program."""
from __future__ import annotations

import json

import py_trees
import pytest

from app.planlib import (ExportError, Flip, Plan, Primitive, Seq, WithFailureHandling, an_object,
                         default_table_setting_plan, export, plan_from_howto, to_sexpr, to_virtualhome)
from app.planlib.export import leaves, parse_line, to_behaviour_tree
from tests.conftest import shared_path
from tests.planlib.conftest import FIXTURES


def _vh_actions() -> dict[str, set[int]]:
    out = {}
    for line in (FIXTURES / "virtualhome_actions.tsv").read_text().splitlines():
        if line and not line.startswith("#"):
            name, counts = line.split("\t")
            out[name] = {int(c) for c in counts.split(",")}
    return out


def _check_program(lines):
    known = _vh_actions()
    for line in lines:
        action, args = parse_line(line)
        assert action in known, line
        assert len(args) in known[action], f"{line}: VirtualHome's {action} takes {known[action]} objects"


def test_virtualhome_program_of_the_default_plan(set_a_table_howto):
    plan = default_table_setting_plan([("Anna", "Seat1"), ("Bert", "Seat2")])
    program = to_virtualhome(plan)
    _check_program(program.lines)
    assert program.skipped == ()
    assert program.lines[:5] == ("[Walk] <cupboard> (1)", "[Open] <cupboard> (1)", "[Walk] <plate> (1)",
                                 "[Find] <plate> (1)", "[Grab] <plate> (1)")
    assert "[PutBack] <plate> (1) <table> (1)" in program.lines
    assert "[PutBack] <plate> (2) <table> (1)" in program.lines  # Bert's plate is another plate
    assert sum(line.startswith("[Open]") for line in program.lines) == 10
    assert sum(line.startswith("[Close]") for line in program.lines) == 10
    assert "[Open] <kitchen_cabinet> (1)" in program.lines  # VirtualHome has no drawers


def test_virtualhome_program_of_the_set_a_table_howto(set_a_table_howto):
    program = to_virtualhome(plan_from_howto(set_a_table_howto))
    _check_program(program.lines)
    grabs = [parse_line(line)[1][0][0] for line in program.lines if line.startswith("[Grab]")]
    assert grabs == ["placemat", "napkin", "plate", "fork", "knife", "spoon", "cup"]
    assert "[PutBack] <placemat> (1) <table> (1)" in program.lines


def test_virtualhome_parser_reads_real_programs():
    for line in (FIXTURES / "virtualhome_programs.jsonl").read_text().splitlines():
        _check_program(json.loads(line)["program"])
    with pytest.raises(ExportError, match="not a VirtualHome script line"):
        parse_line("[Grab] cup (1)")


def test_virtualhome_vocabulary_matches_the_shared_dataset():
    path = shared_path("data", "virtualhome", "programs_train.jsonl")
    seen: dict[str, set[int]] = {}
    with path.open() as f:
        for line in f:
            for step in json.loads(line)["program"]:
                action, args = parse_line(step)
                seen.setdefault(action, set()).add(len(args))
    assert seen == _vh_actions()


def test_actions_virtualhome_lacks_are_reported_not_dropped():
    plan = Plan(Seq((Flip(an_object("Pancake", ref="p1"), id="flip1"),)), task="T")
    program = to_virtualhome(plan)
    assert program.lines == () and program.skipped == (("flip1", "VirtualHome has no action for flip"),)


def test_behaviour_tree_mirrors_the_plan_and_runs_its_actions_in_order():
    plan = default_table_setting_plan([("Anna", "Seat1")])
    prims = plan.find_type(Primitive)
    ran: list[str] = []
    tree = to_behaviour_tree(plan, execute=lambda node: ran.append(node.id) or True)
    assert len(leaves(tree)) == len(prims) == 50
    tree.tick()
    assert tree.root.status == py_trees.common.Status.SUCCESS
    assert ran == [p.id for p in prims]


def test_behaviour_tree_retries_a_failed_action():
    plan = plan_from_howto_like_retry()
    attempts: list[str] = []

    def execute(node):
        attempts.append(node.id)
        return len(attempts) > 1  # the first attempt fails

    tree = to_behaviour_tree(plan, execute)
    statuses = []
    while not statuses or statuses[-1] == py_trees.common.Status.RUNNING:
        tree.tick()
        statuses.append(tree.root.status)
    assert attempts == ["pick", "pick"]
    assert statuses == [py_trees.common.Status.RUNNING, py_trees.common.Status.SUCCESS]


def test_behaviour_tree_gives_up_after_the_retries():
    tree = to_behaviour_tree(plan_from_howto_like_retry(), execute=lambda node: False)
    for _ in range(3):
        tree.tick()
    assert tree.root.status == py_trees.common.Status.FAILURE


def plan_from_howto_like_retry() -> Plan:
    from app.planlib import PickUp
    return Plan(WithFailureHandling(PickUp(an_object("Cup"), id="pick"), retries=2, id="wfh"), task="T")


def test_sexpr_and_the_export_dispatch(set_a_table_howto):
    plan = plan_from_howto(set_a_table_howto)
    text = to_sexpr(plan)
    assert text.startswith("(def-top-level-plan SettingATable ()")
    assert "(napkin1 (an object (type Napkin) (lemma napkin)))" in text
    assert "(achieve (loc ?napkin1 (a location (left-of (a location (region center) (of ?placemat1)))))" in text
    assert text.count("(") == text.count(")")
    assert "(:tag " in to_sexpr(plan, with_ids=True)
    assert export(plan, "json").startswith('{"$":"Plan"')
    assert "pick-up" in export(plan, "bt") and export(plan, "virtualhome").startswith("[Walk] <placemat> (1)")
    with pytest.raises(ExportError, match="unknown export format 'pdf'"):
        export(plan, "pdf")
