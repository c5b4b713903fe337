"""End to end: a saved wikiHow page served on 127.0.0.1, fetched, extracted, parsed and formalized
into the seven Set-a-Table instructions of paper 001, Fig. 11; and the ``cogito import`` command."""
from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from app.cli import app
from app.importer.service import import_url

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "importer"

EXPECTED = [   # (object, preposition, landmark, part_of of the landmark)
    ("place_mat", "in_front_of", "chair", None),
    ("napkin", "to_the_left_of", "center", "place_mat"),
    ("plate", "in", "center", None),
    ("fork", "on", "side", "napkin"),
    ("knife", "to", "right", None),
    ("spoon", "next_to", "knife", None),
    ("cup", "to", "corner", "place_mat"),
]


def test_wikihow_page_on_loopback_imports_to_the_seven_instructions(http_server):
    url = http_server.url("wikihow_set-a-table.html")
    formal = import_url(url, allow_hosts=frozenset({"127.0.0.1"}))
    assert len(formal.actions) == 7
    got = []
    for action in formal.actions:
        assert action.concept == "PuttingSomethingSomewhere"
        assert action.missing_roles == ()
        (obj,) = action.object_acted_on
        (rel,) = action.purpose
        got.append((obj.lemma, rel.preposition, rel.ground.lemma,
                    rel.ground.part_of.lemma if rel.ground.part_of else None))
        assert rel.figure.id == obj.id
    assert got == EXPECTED
    assert formal.actions[0].purpose[0].relation == "inFrontOf-Generally"
    assert formal.actions[1].purpose[0].relation == "toTheLeftOf"
    assert formal.actions[5].purpose[0].relation == "nextTo"
    assert [o.lemma for o in formal.task_args] == ["table"]


def test_cli_import_json_has_the_gold_fields(tmp_path):
    path = tmp_path / "tea.txt"
    path.write_text("Fill the kettle with water and turn it on.\nWait for 3 minutes.\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["import", str(path), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    fill, turn = data["steps"][0]["instructions"]
    assert fill["verb"]["lemma"] == "fill" and fill["action"] == "FillingProcess"
    assert fill["preps"] == [{"prep": "with", "objects": [
        {"lemma": "water", "synset": "water.n.01", "concept": "Water"}]}]
    assert turn["objects"][0]["coref"] is True and turn["objects"][0]["lemma"] == "kettle"
    wait = data["steps"][1]["instructions"][0]
    assert wait["time"] == {"value": 3.0, "unit": "minute"} and wait["missing_roles"] == []
    assert set(fill) >= {"verb", "action", "negated", "objects", "preps", "quantities", "time", "missing_roles"}


def test_cli_import_saved_page_prints_the_formal_representation():
    result = CliRunner().invoke(app, ["import", str(FIXTURES / "wikihow_set-a-table.html")])
    assert result.exit_code == 0, result.output
    assert "(methodForAction (" in result.output and "(actionSequence (TheList place1" in result.output
    assert "(purposeOf-Generic place1 (inFrontOf-Generally placemat1 chair1))" in result.output


def test_cli_import_errors_are_messages_not_tracebacks(tmp_path):
    runner = CliRunner()
    result = runner.invoke(app, ["import", str(tmp_path / "missing.txt")])
    assert result.exit_code == 2 and "no such file" in result.output
    notes = tmp_path / "notes.txt"
    notes.write_text("The kitchen is bright.\nIl pleut.\n", encoding="utf-8")
    result = runner.invoke(app, ["import", str(notes)])
    assert result.exit_code == 2 and "no English instruction" in result.output
    junk = tmp_path / "junk.bin"
    junk.write_bytes(bytes(range(256)) * 4)
    result = runner.invoke(app, ["import", str(junk)])
    assert result.exit_code == 2 and "Traceback" not in result.output
