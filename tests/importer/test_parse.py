"""Semantic parsing on real spaCy parses: the structures of paper 001, sec. 3.1, built bottom-up.

The sentences are written for these tests (none is from the dev set)."""
from __future__ import annotations

import pytest

from app.importer.service import get_importer


@pytest.fixture(scope="module")
def parse():
    parser = get_importer().parser

    def run(text, ante=None):
        return parser.parse_step(text, ante).instructions

    return run


def _landmarks(ins):
    return {(p.word, tuple(o.noun.lemma for o in p.objects)) for p in ins.preps}


def test_coordinated_verbs_give_two_instructions_and_the_pronoun_is_resolved(parse):
    take, put = parse("Take the mug and put it on the counter.")
    assert (take.verb.lemma, [o.noun.lemma for o in take.objects]) == ("take", ["mug"])
    assert put.verb.lemma == "put"
    assert [(o.noun.lemma, o.coref) for o in put.objects] == [("mug", True)]
    assert _landmarks(put) == {("on", ("counter",))}


def test_nested_complex_preposition_keeps_its_structure(parse):
    (ins,) = parse("Put the fork to the left of the top left corner of the place mat.")
    assert _landmarks(ins) == {("to_the_left_of", ("corner",))}
    corner = ins.preps[0].objects[0]
    assert set(corner.adjectives) >= {"top", "left"}
    assert [(p.word, [o.noun.lemma for o in p.objects]) for p in corner.preps] == [("of", ["place_mat"])]


@pytest.mark.parametrize("text, prep, landmark", [
    ("Set the glass in front of the plate.", "in_front_of", "plate"),
    ("Put the salt shaker next to the pepper.", "next_to", "pepper"),
    ("Stack the bowls on top of the plates.", "on_top_of", "plate"),
    ("Lay the spoon to the right of the knife.", "to_the_right_of", "knife"),
])
def test_multiword_prepositions(parse, text, prep, landmark):
    (ins,) = parse(text)
    assert _landmarks(ins) == {(prep, (landmark,))}


def test_wordnet_compounds_are_one_word_but_adjectives_are_not(parse):
    (ins,) = parse("Pour the cold water into the frying pan.")
    assert [o.noun.lemma for o in ins.objects] == ["water"]
    assert "cold" in ins.objects[0].adjectives
    assert _landmarks(ins) == {("into", ("frying_pan",))}


def test_condition_gives_one_instruction(parse):
    (ins,) = parse("When the rice is soft, remove the pot from the stove.")
    assert ins.verb.lemma == "remove"
    assert ins.condition is not None and "rice" in ins.condition
    assert _landmarks(ins) == {("from", ("stove",))}


@pytest.mark.parametrize("text, obj, amounts", [
    ("Add 250 ml of cream.", "cream", [(250.0, None, "milliliter")]),
    ("Add 1 to 2 tablespoons of honey.", "honey", [(1.0, 2.0, "tablespoon")]),
    # the parser made the first number the object and the rest a phrase "to 3 cups"
    ("Add 2 to 3 cups of water.", "water", [(2.0, 3.0, "cup")]),
    ("Stir in a pinch of salt.", "salt", [(1.0, None, "pinch")]),
    ("Crack 3 eggs into the bowl.", "egg", [(3.0, None, "piece")]),
    ("Fill the jug 3/4 full with juice.", "jug", [(0.75, None, "full")]),
    ("Preheat the oven to 350 degrees F (175 degrees C).", "oven", [(350.0, None, "fahrenheit"), (175.0, None, "celsius")]),
    # a length a number counts measures the thing behind "of"
    ("Unwind 6 feet of the hose.", "hose", [(6.0, None, "foot")]),
    ("Cut 2 m of ribbon.", "ribbon", [(2.0, None, "meter")]),
])
def test_amounts(parse, text, obj, amounts):
    (ins,) = parse(text)
    assert [o.noun.lemma for o in ins.objects] == [obj]
    assert [(q.value, q.upper, q.unit) for q in ins.quantities] == amounts


@pytest.mark.parametrize("text, duration", [
    ("Simmer the sauce for 20 minutes.", (20.0, None, "minute")),
    ("Bake the cake for 30 to 35 minutes.", (30.0, 35.0, "minute")),
    ("Wait 30 to 45 minutes.", (30.0, 45.0, "minute")),    # ("30/npadvmod to/prep 45 minutes": no goal)
    ("Chill the dough for a couple of hours.", (2.0, None, "hour")),
])
def test_durations(parse, text, duration):
    (ins,) = parse(text)
    assert (ins.time.value, ins.time.upper, ins.time.unit) == duration
    assert not ins.preps      # the duration is no spatial post-condition


def test_negation(parse):
    (ins,) = parse("Do not open the oven door.")
    assert ins.negated and ins.verb.lemma == "open"
    (ins,) = parse("Never leave the stove unattended.")
    assert ins.negated


@pytest.mark.parametrize("text", ["DON'T pour hot fat into the sink.", "DONT pour hot fat into the sink",
                                  "WARNING: DON\u2019T pour hot fat into the sink."])
def test_a_negation_in_capitals_is_a_negation(parse, text):
    """The tokenizer splits "don't" and "dont", not "DON'T": a warning in capitals forbids too."""
    (ins,) = parse(text)
    assert ins.negated and ins.verb.lemma == "pour" and [o.noun.lemma for o in ins.objects] == ["fat"]


@pytest.mark.parametrize("text", [
    "This sauce tastes even better the next day.",
    "You can use any kind of bowl.",
    "Most people like their coffee strong.",
    "If the soup is too thick, it needs more water.",
])
def test_statements_and_advice_give_nothing(parse, text):
    assert parse(text) == ()


def test_mis_tagged_sentence_initial_verb_is_repaired(parse):
    (ins,) = parse("open fridge")            # the small model tags "open" as an adjective here
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects]) == ("open", ["fridge"])


def test_phrasal_verbs(parse):
    assert parse("Turn on the toaster.")[0].verb.lemma == "turn_on"
    assert parse("Take out the trash.")[0].verb.lemma == "take_out"


def test_parenthetical_instruction_and_amount(parse):
    first, second = parse("Put the bread into the toaster (then switch it on).")
    assert second.verb.lemma == "switch_on" and second.objects[0].coref
    (ins,) = parse("Add 2 cups (480 ml) of broth.")
    assert sorted((q.value, q.unit) for q in ins.quantities) == [(2.0, "cup"), (480.0, "milliliter")]


def test_pronoun_of_a_new_step_refers_to_the_previous_step():
    parser = get_importer().parser
    first = parser.parse_step("Get the kettle.")
    (ins,) = parser.parse_step("Fill it with water.", first.antecedent).instructions
    assert [(o.noun.lemma, o.coref) for o in ins.objects] == [("kettle", True)]


def test_coordinated_verbs_share_their_object(parse):
    peel, slice_ = parse("Peel and slice the carrots.")
    assert [o.noun.lemma for o in peel.objects] == [o.noun.lemma for o in slice_.objects] == ["carrot"]


def test_capitalized_verb_the_tagger_reads_as_a_name(parse):
    (ins,) = parse("Sear the steaks on both sides.")       # "Sear" is tagged NNP before the repair
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects]) == ("sear", ["steak"])
    (ins,) = parse("Lay the steaks in the marinade.")      # "Lay" is not the past of "lie" here
    assert ins.verb.lemma == "lay" and _landmarks(ins) == {("in", ("marinade",))}


def test_causative_let_takes_the_thing_that_changes(parse):
    _, let = parse("Remove the cake from the oven and let it cool for 10 minutes.")
    assert let.verb.lemma == "let"
    assert [(o.noun.lemma, o.coref) for o in let.objects] == [("cake", True)]
    assert (let.time.value, let.time.unit) == (10.0, "minute")


def test_noun_lemma_follows_wordnet_not_the_verb(parse):
    (ins,) = parse("Fold the clothes.")
    assert [o.noun.lemma for o in ins.objects] == ["clothes"]
    # "leftovers", a word of its own in WordNet, is the golds' "leftover", still a thing "them" can name
    assert [[o.noun.lemma for o in i.objects] for i in parse("Wrap the leftovers and freeze them.")] == [
        ["leftover"], ["leftover"]]
    # a plural in -ies of a noun in -i, which WordNet's own rules miss
    (ins,) = parse("Halve the chilies lengthwise.")
    assert [o.noun.lemma for o in ins.objects] == ["chili"]


def test_control_verbs_hand_over_to_the_verb_they_govern(parse):
    (ins,) = parse("Remember to turn off the oven.")
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects]) == ("turn_off", ["oven"])
    (ins,) = parse("Try not to burn the garlic.")
    assert ins.verb.lemma == "burn" and ins.negated


def test_manner_phrases_are_no_post_conditions(parse):
    (ins,) = parse("Add sugar to taste.")
    assert ins.preps == ()


@pytest.mark.parametrize("text", [
    "Make sure the pan is hot before adding the oil.",
    "Keep in mind that ovens vary.",
    "Consider adding a pinch of cinnamon.",
    "Enjoy!",
])
def test_advice_with_an_imperative_verb_gives_nothing(text):
    importer = get_importer()
    instrs, _ = importer.instructions(text)
    assert instrs == ()


def test_be_sure_to_is_the_governed_instruction(parse):
    (ins,) = parse("Be sure to wash the spinach.")
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects]) == ("wash", ["spinach"])


@pytest.mark.parametrize("text, amount", [
    ("Whisk 2 1/4 cups of flour.", (2.25, "cup")),        # a mixed number
    ("Add 1 1/2 cups of sugar.", (1.5, "cup")),
    ("Add a few drops of soap.", None),                   # "a few" is no number
    ("Use a couple of drops of oil.", (2.0, "drop")),     # "a couple" is two
    ("Cook for 2 more minutes.", None),                   # (a duration, no amount)
])
def test_mixed_numbers_and_vague_counts(text, amount):
    from app.importer.service import get_importer
    (ins,) = get_importer().parser.parse_step(text).instructions
    assert (tuple((q.value, q.unit) for q in ins.quantities)[:1] or (None,))[0] == amount


def test_more_with_a_number_keeps_the_number():
    from app.importer.service import get_importer
    (ins,) = get_importer().parser.parse_step("Bake for 10 more minutes.").instructions
    assert (ins.time.value, ins.time.unit) == (10.0, "minute")


def test_a_duration_hung_below_until_is_the_instruction_s_time():
    from app.importer.service import get_importer
    found = get_importer().parser.parse_step("Add the garlic and cook until fragrant, about 30 seconds.").instructions
    assert [(i.verb.lemma, i.time and (i.time.value, i.time.unit)) for i in found] == [
        ("add", None), ("cook", (30.0, "second"))]


@pytest.mark.parametrize("text, level", [("Fill each glass three-quarters full.", 0.75), ("Fill the jar 3/4 full.", 0.75),
                                         ("Fill the cup two thirds full.", 2 / 3)])
def test_fill_levels_in_words_and_figures(text, level):
    from app.importer.service import get_importer
    (ins,) = get_importer().parser.parse_step(text).instructions
    assert [(q.unit, round(q.value, 3)) for q in ins.quantities] == [("full", round(level, 3))]


def test_a_foot_no_number_counts_is_a_thing_and_a_counted_length_no_place(parse):
    """"the foot of the bed" is a place; "at about 5 feet" says how high, it names no landmark."""
    (ins,) = parse("Fold the blanket at the foot of the bed.")
    assert _landmarks(ins) == {("at", ("foot",))}
    (ins,) = parse("Snip the stems off just above a leaf at about 4 feet (1.2 m).")
    assert _landmarks(ins) == {("above", ("leaf",))}
