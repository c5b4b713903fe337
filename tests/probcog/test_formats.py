"""Reading and writing models: ProbCog's .blnd/.blnl/.xml/.blogdb, cogito's YAML, errors with lines."""
from __future__ import annotations

import pytest

from app.probcog.database import Database, parse_atom
from app.probcog.errors import DatabaseError, ModelError, ModelSyntaxError
from app.probcog.format import dumps_model, loads_model, read_model
from app.probcog.probcog_format import read_blnd, read_blnl
from app.probcog.service import DEFAULT_MODEL, load_model
from tests.probcog.conftest import TINY, meals_file

FIXTURES = TINY.parent


def test_tiny_reader_reorders_outcomes_and_makes_unseen_rows_uniform(tiny):
    sits = tiny.fragments_for("sitsAtIn")[0]
    assert sits.parents[1] == "pl"  # a parameter parent
    # rows are in declaration order (SeatA first) although the XML lists SeatB first
    assert sits.table[0] == (0.8, 0.2)  # Ann, SeatA, True
    assert sits.table[2] == (0.3, 0.7)  # Ann, SeatB, True
    assert sits.table[7] == (0.5, 0.5)  # Bob, SeatB, False: all zero in the XML -> uniform
    agg = tiny.aggregator_for("usesAnyIn")
    assert (agg.function, agg.over, agg.parent.predicate) == ("OR", ("f",), "usesAnyForIn")
    assert len(tiny.constraints) == 2


def test_probcog_meals_model_reads(meals):
    assert len(meals.fragments) == 9 and len(meals.constraints) == 2
    assert meals.domain_map["objType_pl"].values == ("Seat3", "Seat1", "Seat0", "Seat2")
    for frag in meals.fragments:  # every row is a distribution, also the all-zero ones of the XML
        assert all(abs(sum(row) - 1.0) < 1e-9 for row in frag.table)
    non_functional = read_blnd(meals_file("meals_any_for.blnd"))
    assert len(non_functional.constraints) == 3 and not non_functional.aggregators


def test_yaml_round_trip_keeps_the_model(tiny):
    again = loads_model(dumps_model(tiny))
    assert again == tiny
    guests = read_model(FIXTURES / "guests.yaml")  # preconditions and a logical predicate
    assert loads_model(dumps_model(guests)) == guests


def test_default_model_loads_and_has_the_constraints():
    model = load_model("table_setting")
    assert model.name == "table_setting"
    assert {c.text for c in model.constraints} >= {"sitsAtIn(p, pl, m) ^ sitsAtIn(p2, pl, m) => p = p2"}
    assert load_model(DEFAULT_MODEL) == model


def test_blnl_syntax_error_names_file_and_line():
    with pytest.raises(ModelSyntaxError) as err:
        read_blnl(FIXTURES / "bad.blnl")
    assert err.value.path.endswith("bad.blnl") and err.value.line == 2
    assert "bad.blnl:2:" in str(err.value)


def test_yaml_errors_name_file_and_line(tmp_path):
    text = (TINY.parent / "tiny_model.yaml").read_text()
    bad_row = tmp_path / "bad_row.yaml"
    bad_row.write_text(text.replace("Ann, SeatB, True:", "Ann, SeatC, True:"))
    with pytest.raises(ModelSyntaxError) as err:
        read_model(bad_row)
    line = next(k for k, s in enumerate(bad_row.read_text().splitlines(), 1) if "SeatC" in s)
    assert err.value.line == line and "SeatC" in str(err.value)
    broken = tmp_path / "broken.yaml"
    broken.write_text(text.replace("domains:", "domains: [", 1))
    with pytest.raises(ModelSyntaxError) as err:
        read_model(broken)
    assert err.value.line is not None and "broken.yaml" in str(err.value)
    bad_constraint = tmp_path / "bad_constraint.yaml"
    bad_constraint.write_text(text.replace("=> p = p2", "=> => p"))
    with pytest.raises(ModelSyntaxError) as err:
        read_model(bad_constraint)
    line = next(k for k, s in enumerate(bad_constraint.read_text().splitlines(), 1) if "=> =>" in s)
    assert err.value.line == line


def test_xml_and_blnd_errors_name_the_line(tmp_path):
    for name in ("tiny.blnd", "tiny.blnl", "query.blogdb"):
        (tmp_path / name).write_text((TINY / name).read_text())
    xml = (TINY / "tiny.xml").read_text().replace("0.9 0.1 0.6 0.4", "0.9 0.1 0.6")
    (tmp_path / "tiny.xml").write_text(xml)
    with pytest.raises(ModelSyntaxError) as err:
        read_blnd(tmp_path / "tiny.blnd")
    line = next(k for k, s in enumerate(xml.splitlines(), 1) if "<DEFINITION>" in s and
                "takesPartIn" in xml.splitlines()[k])
    assert err.value.path.endswith("tiny.xml") and err.value.line == line and "3 numbers" in str(err.value)
    blnd = (TINY / "tiny.blnd").read_text().replace("random Boolean takesPartIn", "randum Boolean takesPartIn")
    (tmp_path / "tiny.blnd").write_text(blnd)
    with pytest.raises(ModelSyntaxError) as err:
        read_blnd(tmp_path / "tiny.blnd")
    assert err.value.line == next(k for k, s in enumerate(blnd.splitlines(), 1) if "randum" in s)


def test_database_text_rows_and_dicts():
    db = Database.from_strings(["name(P1)=Anna", "takesPartIn(P1,M);", "!takesPartIn(P2,M)", "// note", ""])
    assert [str(a) for a in db.atoms] == ["name(P1)=Anna", "takesPartIn(P1,M)", "takesPartIn(P2,M)=False"]
    assert Database.from_dict(db.to_dict()) == db
    assert Database.from_rows([("name", ["P1"], "Anna"), ("takesPartIn", ("P1", "M"), "True")]).atoms == db.atoms[:2]
    with pytest.raises(DatabaseError, match="given both"):
        Database.from_strings(["name(P1)=Anna", "name(P1)=Bert"])
    with pytest.raises(ModelSyntaxError) as err:
        Database.from_strings(["name(P1)=Anna", "name(P1"], path="ev.blogdb")
    assert "ev.blogdb:2:" in str(err.value)
    with pytest.raises(ModelSyntaxError):
        parse_atom("usesAnyIn(P1,?u,M)")


def test_inconsistent_model_is_a_model_error(tmp_path):
    text = (TINY.parent / "tiny_model.yaml").read_text().replace("args: [objType_p, seatT, objType_m]",
                                                                "args: [objType_p, chairT, objType_m]")
    with pytest.raises((ModelError, ModelSyntaxError), match="chairT"):
        loads_model(text, tmp_path / "m.yaml")


def test_constraint_with_unknown_predicate_is_rejected_at_load():
    text = (TINY.parent / "tiny_model.yaml").read_text().replace("=> p = p2", "=> likes(p,p2)")
    with pytest.raises(ModelError, match="unknown predicate 'likes'"):
        loads_model(text, "m.yaml")


def test_yaml_aliases_and_huge_groundings_are_refused(tiny):
    from app.probcog.service import query
    bomb = "format: cogito-bln/1\na: &a [x, x, x]\nb: [*a, *a, *a]\n"
    with pytest.raises(ModelSyntaxError, match="aliases"):
        loads_model(bomb, "bomb.yaml")
    many = [f"takesPartIn(P{k},M)" for k in range(600)]  # 600 persons: 720,000 seat-constraint groundings
    with pytest.raises(ModelError, match="too many constants"):
        query(tiny, many, ["sitsAtIn(P1,SeatA,M)"])
