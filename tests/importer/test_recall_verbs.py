"""Which words are the commands where the small spaCy model misreads the sentence: a coordinated
past-looking base form, a sentence-initial verb made subordinate to a later noun or a result
clause, a command behind ", so", a run-on command behind a removed parenthetical.  Real spaCy,
real WordNet; the sentences are written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from .conftest import core as _core


@pytest.mark.parametrize("text, second", [
    ("Wash the mugs and lay them on a towel.", ("lay", ("mug",), frozenset({("on", ("towel",))}))),
    ("Rinse the spoons and lay them on the rack.", ("lay", ("spoon",), frozenset({("on", ("rack",))}))),
])
def test_a_verb_coordinated_with_a_command_is_in_its_base_form(parse, text, second):
    """"lay" is tagged as the past of "lie"; behind "and" in a command it is the command "lay"."""
    first, other = parse(text)
    assert _core(other) == second


def test_a_past_form_with_a_subject_of_its_own_stays_no_command(parse):
    assert [i.verb.lemma for i in parse("Wash the mugs and the dog lay down.")] == ["wash"]


def test_a_sentence_initial_verb_the_parser_hung_on_a_later_object_heads_the_list(parse):
    (ins,) = parse("Dust the shelves, the TV stand and the lamps with a microfiber cloth.")
    assert _core(ins) == ("dust", ("shelf", "stand", "lamp"), frozenset({("with", ("cloth",))}))


def test_a_later_item_of_the_object_list_brings_its_phrase(parse):
    (ins,) = parse("Wipe the plates, the cups and the bowls with a soft sponge.")
    assert _core(ins) == ("wipe", ("plate", "cup", "bowl"), frozenset({("with", ("sponge",))}))


@pytest.mark.parametrize("text, expected, minutes", [
    ("Leave the dough in the bowl for an hour, so it can rise.", ("leave", ("dough",), frozenset({("in", ("bowl",))})), 60),
    ("Put the butter on the counter for 20 minutes before you begin, so it's soft enough to spread.",
     ("put", ("butter",), frozenset({("on", ("counter",))})), 20),
])
def test_a_command_before_a_result_clause_is_the_command(parse, text, expected, minutes):
    (ins,) = parse(text)
    assert _core(ins) == expected
    assert ins.time is not None and ins.time.value * (60 if ins.time.unit == "hour" else 1) == minutes


@pytest.mark.parametrize("text, expected", [
    ("The handle gets hot, so hold it with a towel.", ("hold", ("handle",), frozenset({("with", ("towel",))}))),
    ("The pan is heavy, so lift it with both hands.", ("lift", ("pan",), frozenset({("with", ("hand",))}))),
])
def test_behind_so_a_bare_verb_is_a_command_whatever_the_statement_before(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_behind_so_a_verb_with_a_subject_is_no_command(parse):
    assert parse("The pans get hot, so we use mitts.") == ()


def test_a_run_on_command_behind_a_parenthetical_is_a_command_of_its_own(parse):
    add, shake = parse("add 300ml of milk (to the top) shake the jug for 30 seconds")
    assert _core(add) == ("add", ("milk",), frozenset({("to", ("top",))}))
    assert _core(shake) == ("shake", ("jug",), frozenset())
    assert shake.time is not None and (shake.time.value, shake.time.unit) == (30.0, "second")


def test_a_command_s_object_the_parser_read_as_a_subject_of_a_verb_is_the_object(parse):
    """"shake the bottle head down": "head" taken for a verb whose subject is the bottle."""
    (ins,) = parse("Shake the bottle head down for 1 minute.")
    assert _core(ins)[:2] == ("shake", ("bottle",))


def test_be_careful_not_to_hands_over_a_negated_command(parse):
    (ins,) = parse("Be careful not to spill the milk.")
    assert _core(ins) == ("spill", ("milk",), frozenset()) and ins.negated


def test_be_careful_with_a_thing_is_no_command(parse):
    assert parse("Be careful with the sharp knife.") == ()


@pytest.mark.parametrize("text, expected", [
    ("Start by removing the racks from the oven and setting them aside.",
     [("remove", ("rack",), frozenset({("from", ("oven",))})), ("set_aside", ("rack",), frozenset())]),
    ("Begin by washing your hands.", [("wash", ("hand",), frozenset())]),
    ("Start the dishwasher.", [("start", ("dishwasher",), frozenset())]),
])
def test_start_by_doing_is_the_doing(parse, text, expected):
    assert [_core(i) for i in parse(text)] == expected


@pytest.mark.parametrize("text, expected", [
    # (as the golds have it: keeping on, in the action the gerund names; test_clauses.py)
    ("Keep stirring until the chocolate has melted completely.", [("keep", (), frozenset())]),
    ("Continue stirring the sauce.", [("stir", ("sauce",), frozenset())]),
    # what "keep" goes on doing to a thing is kept on with: the thing is the command's
    ("Keep adding flour until the dough stops sticking.", [("keep", ("flour",), frozenset())]),
    ("Keep feeding the rope through the loop.", [("keep", ("rope",), frozenset({("through", ("loop",))}))]),
])
def test_keep_doing_is_the_doing(parse, text, expected):
    assert [_core(i) for i in parse(text)] == expected


@pytest.mark.parametrize("text, expected", [
    ("If the sauce is too thick, add a splash of water, otherwise it burns.", ("add", ("water",), frozenset())),
    ("If you have no funnel, pour the oil in slowly: it spills easily.", ("pour", ("oil",), frozenset())),
])
def test_a_command_behind_a_leading_condition_hung_below_the_statement_after_it(parse, text, expected):
    """The parser made the command the complement of the statement that follows it."""
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_an_opening_base_verb_tagged_present_that_the_parser_hung_below_a_statement_is_the_command(parse):
    """"always handle/VBP/advcl the glasses ..., the oils ... leave/ROOT smudges": the forum line's commands."""
    found = [(i.verb.lemma, tuple(o.noun.lemma for o in i.objects), i.negated) for i in parse(
        "always handle the glasses by the stems and the feet, never touch the bowls, the oils from your skin leave smudges like paint")]
    assert found == [("handle", ("glass",), False), ("touch", ("bowl",), True)]


def test_a_command_the_parser_made_the_subject_of_the_steps_behind_its_colon_is_no_subject(parse):
    """"Backwash/VB,nsubj the sand filter ...: open/ROOT the valve": the steps behind the colon are commands."""
    found = [_core(i)[:2] for i in parse("1. Backwash the sand filter every few weeks: open the valve, "
                                         "run the pump for two minutes and close the valve again.")]
    assert found[:1] == [("open", ("valve",))] and ("close", ("valve",)) in found


def test_a_noun_phrase_parted_by_a_comma_from_a_base_form_tagged_past_is_no_subject(parse):
    """"first the quick rinse, put/VBD the plates ...": a heading of the step, then its commands."""
    found = [_core(i)[:2] for i in parse("first the quick rinse, put the plates in the sink and run the tap over them")]
    assert found == [("put", ("plate",)), ("run", ("tap",))]


@pytest.mark.parametrize("text, command", [
    ("Keep your elbows bent and plant your feet firmly on the floor.", ("plant", ("foot",), frozenset({("on", ("floor",))}))),
    ("Whisk in the milk a little at a time, stirring well after each addition, and grate in the nutmeg.",
     ("grate", ("nutmeg",), frozenset())),
])
def test_a_base_verb_the_parser_joined_to_a_complement_or_a_participle_is_a_command(parse, text, command):
    """"bent/oprd and plant/conj<bent ...", "stirring/advcl ..., and grate/conj<stirring in ...": commands."""
    assert _core(parse(text)[-1]) == command


def test_nouns_listed_before_a_verb_give_no_command(parse):
    assert parse("Tomato sauce and curry leave stains on plastic.") == ()
