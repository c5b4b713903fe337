"""The original importer's statistics, converted to cogito concepts and synsets."""
from __future__ import annotations

import pytest

from app.kb.disambiguation_data import NO_PREPOSITION, disambiguation_stats
from app.kb.errors import OntologyDataError


def test_counts_of_the_original() -> None:
    stats = disambiguation_stats()
    assert stats.instructions == 97
    pour = stats.actions_for_synset("pour.v.01")
    assert [a.cyc for a in pour] == ["FluidFlow-Translation"]
    assert pour[0].preposition_counts() == {"into": 7, "from": 1, "over": 1}
    assert stats.preposition_counts("PuttingSomethingSomewhere") == {"on": 5, "in": 2, "into": 1}
    assert stats.preposition_counts("SelectingSomething")[NO_PREPOSITION] == 9
    assert stats.action_counts_for_object("StoveTopCookingPot")["PuttingSomethingSomewhere"] == 4


def test_cyc_names_become_cogito_concepts(onto) -> None:
    stats = disambiguation_stats()
    adding = stats.actions_for_concept("AddingSth")
    assert {a.cyc for a in adding} == {"AddingSomething"}
    for entry in stats.actions + stats.objects:
        assert entry.concept is None or onto.has_class(entry.concept), entry.cyc
    for obj in stats.objects:
        for _cyc, action, _n in obj.actions:
            assert action is None or onto.is_action(action)


def test_bad_file_is_a_clear_error(tmp_path) -> None:
    bad = tmp_path / "stats.json"
    bad.write_text("{\"instructions\": 3}", encoding="utf-8")
    with pytest.raises(OntologyDataError, match="stats.json"):
        disambiguation_stats(bad)
