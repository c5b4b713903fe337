"""Parser rules for how-tos the importer has never seen: what the small spaCy model gets wrong on
imperatives, and clauses that are no commands.  Real spaCy parses, real WordNet.

The sentences are written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from app.importer.service import StepText, get_importer

from .conftest import core as _core


def test_a_plural_noun_is_read_as_the_physical_thing(parse):
    (ins,) = parse("Sprinkle the water on the leaves.")
    assert _core(ins) == ("sprinkle", ("water",), {("on", ("leaf",))})


def test_a_sentence_initial_verb_parsed_as_a_compound_is_the_verb(parse):
    (ins,) = parse("Soak dirty forks in warm water for an hour.")
    assert _core(ins)[:2] == ("soak", ("fork",))
    assert ("in", ("water",)) in _core(ins)[2]


@pytest.mark.parametrize("text, verb", [("Put the plates away in the cupboard.", "put_away"),
                                        ("Put the bowl and the cup back on the shelf.", "put_back")])
def test_a_particle_after_the_object_makes_the_phrasal_verb(parse, text, verb):
    (ins,) = parse(text)
    assert ins.verb.lemma == verb


def test_a_goal_parsed_as_a_dative_and_a_phrase_about_no_thing_belong_to_the_action(parse):
    (ins,) = parse("Bring the soup to a boil over low heat.")
    assert _core(ins) == ("bring", ("soup",), {("to", ("boil",)), ("over", ("heat",))})


def test_a_source_after_the_last_of_coordinated_objects_is_the_action_s(parse):
    (ins,) = parse("Take the cups and the plates from the shelf.")
    assert _core(ins)[2] == {("from", ("shelf",))}


def test_a_modifier_the_parser_took_for_the_head_leaves_the_compound_as_landmark(parse):
    (ins,) = parse("Fry the onions in a nonstick frying pan.")
    assert _core(ins)[2] == {("in", ("frying_pan",))}


def test_coordinated_modifiers_are_no_landmarks_of_their_own(parse):
    (ins,) = parse("Never put vinegar on a marble or granite floor.")
    assert _core(ins)[2] == {("on", ("floor",))}


def test_a_repeated_pronoun_refers_to_what_the_first_referred_to(parse):
    parser = get_importer().parser
    first = parser.parse_step("Make a sandwich.")
    (ins,) = parser.parse_step("If you are taking it to work, wrap it in foil.", first.antecedent).instructions
    assert ins.objects[0].noun.lemma == "sandwich"


def test_a_compound_that_names_nothing_the_robot_tells_apart_is_its_head():
    formal = get_importer().import_steps("t", [StepText("Fill the pot with fresh water.")],
                                         require_instructions=False)
    (ins,) = formal.steps[0].instructions
    assert ins.preps[0].objects[0].noun.lemma == "water"


@pytest.mark.parametrize("text", ["This keeps the bread soft for days.", "This helps the milk stay cold longer."])
def test_statements_and_their_complements_are_no_commands(parse, text):
    assert [i.verb.lemma for i in parse(text) if i.objects or i.preps] == []


@pytest.mark.parametrize("text, expected", [
    ("Once the oil is hot, lower the fish into the pan.", ("lower", ("fish",), {("into", ("pan",))})),
    ("When the kettle whistles, take the kettle off the stove.", ("take", ("kettle",), {("off", ("stove",))})),
    ("Next, lay the spoon to the right of the knife.", ("lay", ("spoon",), {("to_the_right_of", ("knife",))})),
    ("For a crisp crust, use a hot oven.", ("use", ("oven",), set())),
    ("When in doubt, throw the milk out.", ("throw_out", ("milk",), set())),
    ("Bake the bread until golden.", ("bake", ("bread",), set())),
])
def test_commands_behind_openers_and_subordinate_clauses(parse, text, expected):
    assert [_core(i) for i in parse(text)] == [expected]


def test_a_command_parsed_as_an_adverbial_clause_of_the_next_is_kept(parse):
    assert [_core(i)[:2] for i in parse("Wipe the table, then dry it.")] == [("wipe", ("table",)), ("dry", ("table",))]


def test_a_verb_tagged_as_adjective_in_a_coordination_takes_its_object(parse):
    assert [_core(i)[:2] for i in parse("Unplug the kettle and empty the water tank.")][1][0] == "empty"


def test_a_pronoun_landmark_refers_to_the_previous_object(parse):
    put, pour = parse("Put a tea bag in the mug and pour hot water over it.")
    assert _core(pour)[2] == {("over", ("tea_bag",))}


@pytest.mark.parametrize("text", ["Have fun baking!", "Take your time."])
def test_an_action_on_nothing_physical_is_no_command(text):
    formal = get_importer().import_steps("t", [StepText(text)], require_instructions=False)
    assert formal.steps[0].instructions == ()
