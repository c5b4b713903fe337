"""The GOLD_FORMAT scoring, on hand-made predictions (exact numbers) and on real imports."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.importer.evaluate import GoldFormatError, cross_validate, evaluate, read_gold, score

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "importer"
DEV_GOLD = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "howtos" / "comp_ehow" / "gold.jsonl"


def _ins(verb, objects=(), preps=(), action="PuttingSomethingSomewhere", synset="put.v.01", q=(), time=None,
         negated=False, concept="X"):
    return {"verb": {"lemma": verb, "synset": synset}, "action": action, "negated": negated,
            "objects": [{"lemma": o, "synset": f"{o}.n.01", "concept": concept} for o in objects],
            "preps": [{"prep": p, "objects": [{"lemma": lm, "synset": f"{lm}.n.01", "concept": concept}]}
                      for p, lm in preps],
            "quantities": list(q), "time": time}


GOLD = [
    {"howto": "h", "step": 1, "text": "Put the cup on the table.",
     "instructions": [_ins("put", ["cup"], [("on", "table")])]},
    {"howto": "h", "step": 2, "text": "Add 2 cups of milk and stir.",
     "instructions": [_ins("add", ["milk"], q=[{"value": 2, "unit": "cup"}], action="AddingSth", synset="add.v.01"),
                      _ins("stir", action="Stirring", synset="stir.v.01")]},
    {"howto": "h", "step": 3, "text": "It tastes good.", "instructions": []},
]


def test_perfect_prediction_scores_everything():
    predicted = {(r["howto"], r["step"]): r["instructions"] for r in GOLD}
    report = score(GOLD, predicted)
    assert (report.instructions, report.correct_core, report.correct_full, report.kb_correct) == (3, 3, 3, 3)
    assert (report.false_negative, report.false_positive, report.sense_accuracy) == (0, 0, 1.0)


def test_core_full_false_positives_and_kb_level():
    predicted = {
        ("h", 1): [_ins("put", ["cup"], [("on", "table")], action="TakingSomething")],   # wrong action
        ("h", 2): [_ins("add", ["milk"], action="AddingSth", synset="add.v.01"),          # amount missing
                   _ins("stir", ["milk"], action="Stirring", synset="stir.v.01")],         # extra object
        ("h", 3): [_ins("taste", action="Tasting", synset="taste.v.01")],                  # advice read as command
    }
    report = score(GOLD, predicted)
    assert report.correct_core == 2            # put, add
    assert report.correct_full == 1            # add lacks its quantity
    assert report.false_negative == 1          # stir
    assert report.false_positive == 2          # "stir milk" and "taste"
    assert report.kb_correct == 1              # put has the wrong action concept
    assert report.failures["not_recognized"] == 1
    # senses: put(3 ok) + add(2 ok) + stir verb matched by lemma (1 ok) = 6 of 6
    assert (report.sense_correct, report.sense_total) == (6, 6)
    js = report.to_json()
    assert {"instructions", "correct_core", "correct_full", "false_negative", "false_positive",
            "sense_accuracy", "kb_correct", "per_howto"} <= set(js)
    assert js["per_howto"][0]["false_positive"] == 2
    assert "errors" not in js


def test_errors_list_every_failure_with_its_cause():
    """``--errors``: each failed gold instruction and each false positive, with the paper's cause."""
    from app.importer.render import error_lines

    predicted = {
        ("h", 1): [_ins("put", ["cup"], [("on", "table")], action="TakingSomething")],
        ("h", 2): [_ins("add", ["milk"], action="AddingSth", synset="add.v.01")],
        ("h", 3): [_ins("taste", action="Tasting", synset="taste.v.01")],
    }
    report = score(GOLD, predicted)
    causes = [(e["step"], e["cause"]) for e in report.to_json(errors=True)["errors"]]
    assert causes == [(1, "misc_import_error"), (2, "not_recognized"), (3, "false_positive")]
    text = "\n".join(error_lines(report))
    assert "h:2 not_recognized" in text and "gold stir[stir.v.01] () -> Stirring" in text
    assert "h:3 false_positive" in text and "pred taste[taste.v.01] () -> Tasting" in text


def test_unmapped_landmark_fails_kb_level():
    pred = _ins("put", ["cup"], [("on", "table")])
    pred["preps"][0]["objects"][0]["concept"] = None
    report = score(GOLD[:1], {("h", 1): [pred]})
    assert (report.correct_core, report.kb_correct, report.failures) == (1, 0, {"missing_concept_mapping": 1})


def test_bad_gold_file_is_a_clear_error(tmp_path):
    bad = tmp_path / "gold.jsonl"
    bad.write_text('{"howto": "x"}\n', encoding="utf-8")
    with pytest.raises(GoldFormatError, match="gold.jsonl:1"):
        read_gold(bad)


def test_own_heldout_style_howtos():
    """Three how-tos written for this project (tests/fixtures/importer/own), scored for real."""
    report = evaluate(FIXTURES / "own" / "gold.jsonl")
    assert report.instructions == 31
    assert report.correct_core / report.instructions >= 0.85
    assert report.false_positive <= 2


def test_cross_validation_learns_from_the_other_howtos_only():
    from app.importer.service import get_importer

    senses = get_importer().senses
    before = senses.counts
    report = cross_validate(FIXTURES / "own" / "gold.jsonl")
    assert senses.counts is before          # the shipped counts are back in place
    assert report.instructions == 31 and report.correct_core >= 26


def test_cli_eval_import_json(tmp_path):
    from typer.testing import CliRunner

    from app.cli import app

    gold = tmp_path / "gold.jsonl"
    gold.write_text("\n".join(json.dumps(r) for r in [
        {"howto": "t", "step": 1, "text": "Put the cup on the table.", "instructions": [
            {"verb": {"lemma": "put", "synset": "put.v.01"}, "action": "PuttingSomethingSomewhere", "negated": False,
             "objects": [{"lemma": "cup", "synset": "cup.n.01"}],
             "preps": [{"prep": "on", "objects": [{"lemma": "table", "synset": "table.n.02"}]}],
             "quantities": [], "time": None}]},
        {"howto": "t", "step": 2, "text": "The cup is blue.", "instructions": []}]), encoding="utf-8")
    result = CliRunner().invoke(app, ["eval", "import", "--gold", str(gold), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert (data["instructions"], data["correct_core"], data["false_positive"], data["kb_correct"]) == (1, 1, 0, 1)
    assert data["sense_accuracy"] == 1.0
    result = CliRunner().invoke(app, ["eval", "import", "--gold", str(tmp_path / "none.jsonl")])
    assert result.exit_code == 2 and "cannot read gold file" in result.output
    wrong = gold.read_text(encoding="utf-8").replace('"lemma": "cup"', '"lemma": "mug"')
    gold.write_text(wrong, encoding="utf-8")
    result = CliRunner().invoke(app, ["eval", "import", "--gold", str(gold), "--errors"])
    assert result.exit_code == 0, result.output
    assert "t:1 not_recognized: Put the cup on the table." in result.output
    assert "gold put[put.v.01] (mug) on(table)" in result.output and "pred put[put.v.01] (cup) on(table)" in result.output


@pytest.mark.skipif(not DEV_GOLD.is_file(), reason="the dev set ../shared/data/howtos/comp_ehow is not present")
def test_dev_set_meets_the_targets():
    report = evaluate(DEV_GOLD)
    n = report.instructions
    assert n == 115
    assert report.correct_core / n >= 0.90
    assert report.kb_correct / n >= 0.85
    assert report.sense_accuracy >= 0.85
    assert report.false_positive / n <= 0.03


def test_leave_one_set_out_scores_each_file_with_counts_learned_from_the_other_only():
    from app.importer.evaluate import leave_one_set_out, predict
    from app.importer.senses import train
    from app.importer.service import get_importer

    importer = get_importer()
    before = importer.senses.counts
    a, b = FIXTURES / "own" / "gold.jsonl", FIXTURES / "heldout" / "gold.jsonl"
    report = leave_one_set_out([a, b])
    assert importer.senses.counts is before          # the shipped counts are back in place
    expected = []
    try:
        for held, other in ((a, b), (b, a)):
            importer.senses.use_counts(train(read_gold(other)))
            expected.append(score(read_gold(held), predict(read_gold(held), importer)))
    finally:
        importer.senses.use_counts(before)
    assert report.instructions == sum(r.instructions for r in expected) == 126
    assert (report.correct_core, report.kb_correct, report.sense_correct) == (
        sum(r.correct_core for r in expected), sum(r.kb_correct for r in expected), sum(r.sense_correct for r in expected))
    # (a file kept out of training: the other file is scored with no counts learned from it)
    untrained = leave_one_set_out([a, b], untrained=[b])
    importer.senses.use_counts(train([]))
    try:
        alone = score(read_gold(a), predict(read_gold(a), importer))
    finally:
        importer.senses.use_counts(before)
    assert untrained.instructions == 126
    assert untrained.sense_correct - expected[1].sense_correct == alone.sense_correct


def test_cli_leave_one_set_out_needs_two_files():
    from typer.testing import CliRunner

    from app.cli import app

    result = CliRunner().invoke(app, ["eval", "import", "--gold", str(FIXTURES / "own" / "gold.jsonl"), "--loso"])
    assert result.exit_code != 0 and "at least two gold files" in result.output
