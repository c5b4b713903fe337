"""``cogito probcog query`` and the REST request/response models."""
from __future__ import annotations

import json

import pytest
from pydantic import ValidationError
from typer.testing import CliRunner

from app.cli import app
from app.probcog.schemas import ProbcogQueryRequest, run_request
from tests.probcog.conftest import QUERY1_EXACT, TINY, meals_file

runner = CliRunner()


def test_cli_query_json_on_the_tiny_probcog_model():
    res = runner.invoke(app, ["probcog", "query", "--model", str(TINY / "tiny.blnd"), "--evidence",
                              str(TINY / "query.blogdb"), "--query", "sitsAtIn(P1,?s,M)", "--query",
                              "usesAnyIn(P1,Mug,M)", "--method", "exact", "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["method"] == "exact" and out["seconds"] >= 0
    assert out["results"]["sitsAtIn(P1,SeatA,M)"] == pytest.approx(0.112 / 0.130, abs=1e-6)
    assert out["results"]["usesAnyIn(P1,Mug,M)"] == pytest.approx(0.902, abs=1e-6)


def test_cli_query_on_the_meals_fixture():
    res = runner.invoke(app, ["probcog", "query", "--model", str(meals_file("meals_any_for_functional.blnd")),
                              "--evidence", str(meals_file("query1.blogdb")), "--query", "usesAnyIn(P1,?u,M)",
                              "--query", "sitsAtIn(P2,Seat2,M)", "--json"])
    assert res.exit_code == 0, res.output
    results = json.loads(res.stdout)["results"]
    assert results["usesAnyIn(P1,Plate,M)"] == pytest.approx(QUERY1_EXACT["usesAnyIn(P1,Plate,M)"], abs=0.005)
    assert results["sitsAtIn(P2,Seat2,M)"] == pytest.approx(QUERY1_EXACT["sitsAtIn(P2,Seat2,M)"], abs=0.005)


def test_cli_default_model_human_output(tmp_path):
    ev = tmp_path / "ev.txt"
    ev.write_text("mealT(M)=Breakfast\ntakesPartIn(P1,M)\nname(P1)=Anna\n")
    res = runner.invoke(app, ["probcog", "query", "--model", "table_setting", "--evidence", str(ev),
                              "--query", "sitsAtIn(P1,?s,M)"])
    assert res.exit_code == 0, res.output
    assert "sitsAtIn(P1,Seat1,M)" in res.stdout and "exact" in res.stdout


def test_cli_errors_are_messages_not_tracebacks(tmp_path):
    bad = tmp_path / "ev.txt"
    bad.write_text("takesPartIn(P1,M)\nname(P1\n")
    res = runner.invoke(app, ["probcog", "query", "--model", "table_setting", "--evidence", str(bad),
                              "--query", "sitsAtIn(P1,?s,M)"])
    assert res.exit_code == 2 and "ev.txt:2:" in res.output and "Traceback" not in res.output
    res = runner.invoke(app, ["probcog", "query", "--model", str(tmp_path / "none.blnd"), "--query", "x(A)"])
    assert res.exit_code == 2 and "no such model file" in res.output
    ev = tmp_path / "three.txt"
    ev.write_text("takesPartIn(P1,M)\ntakesPartIn(P2,M)\ntakesPartIn(P3,M)\n")
    res = runner.invoke(app, ["probcog", "query", "--model", str(TINY / "tiny.blnd"), "--evidence", str(ev),
                              "--query", "sitsAtIn(?p,?s,M)"])
    assert res.exit_code == 2 and "probability zero" in res.output


def test_request_accepts_builtin_or_inline_model_never_a_path():
    req = ProbcogQueryRequest(model="table_setting", evidence=["mealT(M)=Breakfast", "takesPartIn(P1,M)",
                                                              "name(P1)=Bert"], queries=["sitsAtIn(P1,?s,M)"])
    resp = run_request(req)
    assert resp.method == "exact" and max(resp.results, key=resp.results.get) == "sitsAtIn(P1,Seat2,M)"
    inline = ProbcogQueryRequest(model_yaml=(TINY.parent / "tiny_model.yaml").read_text(),
                                 evidence=(TINY / "query.blogdb").read_text().split(),
                                 queries=["sitsAtIn(P1,SeatA,M)"], method="sampling", samples=5000)
    out = run_request(inline)
    assert out.method == "sampling" and out.ess > 1000
    assert out.results["sitsAtIn(P1,SeatA,M)"] == pytest.approx(0.112 / 0.130, abs=0.02)
    for bad in ({"model": "/etc/passwd", "queries": ["a(B)"]}, {"model": "../models/x.yaml", "queries": ["a(B)"]},
                {"queries": ["a(B)"]}, {"model": "table_setting", "model_yaml": "x", "queries": ["a(B)"]},
                {"model": "table_setting", "queries": []}):
        with pytest.raises(ValidationError):
            ProbcogQueryRequest(**bad)
