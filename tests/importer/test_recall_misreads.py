"""Words the small spaCy model misreads in how-to text: a stuff WordNet names with "of", an -ing noun
taken for a verb, a noun taken for a modal or a comparative, an adjective taken for the object, a
verb joined to a landmark, a first word taken for a subject, a word written in capitals, and
lines that head a list or a day of a schedule.  Real spaCy, real WordNet; the sentences are
written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from .conftest import core as _core


def _nouns(ins):
    return [o.noun.lemma for o in ins.objects] + [o.noun.lemma for p in ins.preps for o in p.objects]


@pytest.mark.parametrize("text, lemmas", [
    ("Whisk the whites with the cream of tartar and a pinch of salt.", ["white", "cream_of_tartar", "salt"]),
    ("Dissolve the bicarbonate of soda in warm water.", ["bicarbonate_of_soda", "water"]),
])
def test_a_stuff_wordnet_names_with_of_is_one_word(parse, text, lemmas):
    """"cream of tartar" is a leavening salt, not cream; its "and" still lists the next thing."""
    (ins,) = parse(text)
    assert _nouns(ins) == lemmas


def test_a_shape_of_a_stuff_is_not_joined_with_it(parse):
    """"a loaf of bread" is WordNet's loaf_of_bread too, but a loaf is a kind of bread: no compound."""
    (ins,) = parse("Cut a loaf of bread into thick slices.")
    assert "loaf_of_bread" not in _nouns(ins)


@pytest.mark.parametrize("text, thing", [
    ("1. Make the chocolate frosting. Beat the butter until pale.", "frosting"),
    ("Check the flood icing by dragging a knife through it.", "icing"),
])
def test_an_ing_noun_read_as_a_verb_is_the_thing_acted_on(parse, text, thing):
    first = parse(text)[0]
    assert [o.noun.lemma for o in first.objects] == [thing]


def test_a_participle_with_an_adverb_stays_a_participle(parse):
    """"a spot facing away from the wind": facing is how the spot lies, no facing of a garment."""
    (ins,) = parse("Choose a sheltered spot facing away from the wind.")
    assert [o.noun.lemma for o in ins.objects] == ["spot"]


def test_a_noun_the_tagger_took_for_a_modal_is_the_object(parse):
    shake, hold = parse("Shake the can hard and hold it upright.")
    assert _core(shake) == ("shake", ("can",), frozenset())
    assert [o.noun.lemma for o in hold.objects] == ["can"]


def test_listed_adjectives_before_a_comma_do_not_hide_the_noun(parse):
    """"a light, even mist": the parser made "light" the object and the mist an apposition."""
    (ins,) = parse("Spray a light, even mist over the leaves.")
    assert _core(ins) == ("spray", ("mist",), frozenset({("over", ("leaf",))}))


def test_each_alone_names_the_things_just_handled(parse):
    take, scrub = parse("Take the jars out of the water and dry each with a towel.")
    assert [o.noun.lemma for o in scrub.objects] == ["jar"] and scrub.objects[0].coref


@pytest.mark.parametrize("text, thing", [
    ("Tear some parsley over the salad and scatter grated Romano on top.", "romano"),    # scatter/NN/nsubj
    ("Tear some basil over the salad and scatter toasted pine nuts on top.", "pine_nut"),
])
def test_a_verb_the_parser_made_a_noun_before_a_participle_is_the_next_command(parse, text, thing):
    """"and scatter/NN grated/VBD Romano": scatter is a command, grated the cheese's."""
    tear, scatter = parse(text)
    assert _core(tear)[2] == frozenset({("over", ("salad",))})
    assert (scatter.verb.lemma, [o.noun.lemma for o in scatter.objects]) == ("scatter", [thing])


def test_a_noun_in_er_before_upside_down_is_the_thing_turned(parse):
    (ins,) = parse("Stand the decanter upside down on a rack.")
    assert [o.noun.lemma for o in ins.objects] == ["decanter"]


@pytest.mark.parametrize("text, lemmas", [
    ("Grate the zest of the lime into the bowl.", ["zest"]),
    ("Chop the mint, the chives and the zest of the lime together.", ["mint", "chive", "zest"]),
    # (and a part of a food stirred in is what goes in, as "stir in the juice of a lemon")
    ("Stir in the zest of the orange.", ["zest"]),
])
def test_a_noun_tagged_as_a_superlative_keeps_its_own_lemma(parse, text, lemmas):
    """"the zest/JJS": the tagger's superlative lemma is "z" (a letter in WordNet); the word is no
    adjective at all, so it is its own lemma."""
    (ins,) = parse(text)
    assert [o.noun.lemma for o in ins.objects] == lemmas


@pytest.mark.parametrize("text, lemma", [
    ("Hold the can upright while you spray.", "can"),          # can/MD upright/VB/dobj
    ("Keep the decanter upright in the cupboard.", "decanter"),  # decanter/JJS upright/NN/dobj
    ("Hold the can upside down and shake it.", "can"),
])
def test_a_word_of_posture_behind_a_thing_is_how_the_thing_is_held(parse, text, lemma):
    """"Hold the can upright": the tagger reads "can" as a modal and "upright" as the object; the
    thing held is the can, upright is how."""
    ins = parse(text)[0]
    assert [o.noun.lemma for o in ins.objects] == [lemma]


@pytest.mark.parametrize("text, lemma", [
    ("Make caramel sauce in a heavy pan.", "sauce"),
    ("Let the sauce bubble gently for 5 minutes.", "sauce"),
])
def test_a_food_behind_make_is_the_thing_made_not_an_action(parse, text, lemma):
    """"make caramel sauce": "sauce" is also a verb, but a food is what is made; "let the sauce bubble"
    still lets the sauce do something."""
    ins = parse(text)[0]
    assert [o.noun.lemma for o in ins.objects] == [lemma]


@pytest.mark.parametrize("text, fruit", [
    ("Peel and core the quinces, cut them into thin slices and toss them in a bowl with the sugar, the nutmeg "
     "and the currants.", "quince"),
    ("Peel and core the apples, cut them into chunks and toss them in a pan with the butter, the sugar and the "
     "raisins.", "apple"),
])
def test_a_first_word_taken_for_a_subject_before_a_comma_splice_is_a_command(parse, text, fruit):
    """"Peel/NN/nsubj and core the quinces, cut/ROOT them": the first two commands share the fruit."""
    found = [(i.verb.lemma, tuple(o.noun.lemma for o in i.objects)) for i in parse(text)]
    assert found[:3] == [("peel", (fruit,)), ("core", (fruit,)), ("cut", (fruit,))]


@pytest.mark.parametrize("text", ["pour the cream in REALLY slowly while you whisk",
                                  "now pour the warm milk into the eggs REALLY slowly while you whisk, it splutters"])
def test_an_adverb_in_capitals_is_no_thing(parse, text):
    (ins,) = parse(text)
    assert "really" not in _nouns(ins)


def test_a_setting_in_capitals_keeps_its_name(parse):
    (ins,) = parse("Set the cooker to LOW.")
    assert [o.noun.lemma for p in ins.preps for o in p.objects] == ["low"]


@pytest.mark.parametrize("line", ["Before you begin:", "What to avoid:", "Cleaning the filter:"])
def test_a_short_line_ending_in_a_colon_heads_a_list_and_is_no_command(parse, line):
    assert parse(line) == ()


@pytest.mark.parametrize("text", ["Day 2, evening: Stir the jam and skim off the foam.",
                                  "Weeks 3 to 4: Stir the jam and skim off the foam."])
def test_a_day_of_a_schedule_before_a_colon_is_a_label(parse, text):
    assert [i.verb.lemma for i in parse(text)] == ["stir", "skim_off"]


@pytest.mark.parametrize("text, stuff", [("Pour in boiling water to cover the eggs.", "water"),
                                         ("Add the lentils, pour in the stock and stir.", "stock")])
def test_in_right_behind_pour_before_no_container_is_its_particle(parse, text, stuff):
    """"pour in the stock" pours the stock in; "pour the batter in the pan" has a place."""
    pour = next(i for i in parse(text) if i.verb.lemma == "pour")
    assert _core(pour) == ("pour", (stuff,), frozenset())
    (batter,) = parse("Pour the batter in the pan.")
    assert _core(batter) == ("pour", ("batter",), frozenset({("in", ("pan",))}))


def test_a_setting_turned_down_is_no_referent(parse):
    """"turn the heat down and let it cook": the pot's contents cook, not the heat."""
    *_, let = parse("Cover the pot, turn the heat down and let it cook for an hour.")
    assert [o.noun.lemma for o in let.objects] != ["heat"] and let.objects[0].coref


@pytest.mark.parametrize("text, things", [
    ("Don't overfill the pan, or the fat spits out and the bacon burns.", ("pan",)),
    ("Don't fill the jar to the top, or the lid pops off.", ("jar",)),
])
def test_the_verb_of_a_consequence_behind_or_is_no_plural_object(parse, text, things):
    """", or the fat spits/VBZ out": what happens otherwise, no "spits" acted on."""
    (ins,) = parse(text)
    assert tuple(o.noun.lemma for o in ins.objects) == things and ins.negated


def test_a_thing_tagged_as_an_adjective_before_how_it_lies_is_the_object(parse):
    (ins,) = parse("Lay a dishcloth flat on the counter.")
    assert _core(ins) == ("lay", ("dishcloth",), frozenset({("on", ("counter",))}))


def test_a_verb_joined_to_a_landmark_before_an_adverb_is_a_command(parse):
    """"into the jug and press/NN again": a second command, no second landmark."""
    squeeze, press = parse("Squeeze the juice out of the cloth into the jug and press again until no more juice comes out.")
    assert ("into", ("jug",)) in _core(squeeze)[2] and press.verb.lemma == "press"


@pytest.mark.parametrize("text, second", [
    ("Clean the chain with an old rag and oil it lightly.", ("oil", ("chain",), frozenset())),
    ("Dry the skillet with a towel and oil it while it is still warm.", ("oil", ("skillet",), frozenset())),
])
def test_a_word_behind_and_with_an_object_pronoun_is_a_command(parse, text, second):
    """"with an old rag and oil/NN it/appos": no noun takes "it" behind it; the word is the next
    command, the pronoun its object, and what follows (how, with what) is that command's."""
    first, ins = parse(text)
    assert _core(ins) == second and all(o.noun.lemma != second[0] for p in first.preps for o in p.objects)


def test_a_condition_on_that_is_no_statement_about_a_thing(parse):
    """"If that fails, rub ...": not "Batter that sticks ...", a thing described."""
    (ins,) = parse("If that fails, rub a little more wax on it.")
    assert ins.verb.lemma == "rub" and [o.noun.lemma for o in ins.objects] == ["wax"]


def test_a_command_behind_advice_to_the_reader_is_kept(parse):
    (ins,) = parse("You don't need to rinse the jar, but wipe the rim with a damp cloth.")
    assert _core(ins) == ("wipe", ("rim",), frozenset({("with", ("cloth",))}))


def test_commands_under_a_last_noun_read_as_the_verb_are_kept(parse):
    """"... pick out the thyme stems/VBZ/ROOT": the commands were the root's subject; the first of
    them is the root, the noun the last one's object."""
    found = [(i.verb.lemma, tuple(o.noun.lemma for o in i.objects)) for i in
             parse("Pour in the stock and simmer for 10 minutes more, then take the pot off the heat and pick out the thyme stems.")]
    assert found == [("pour", ("stock",)), ("simmer", ()), ("take", ("pot",)), ("pick", ("stem",))]


def test_on_right_behind_the_verb_before_more_of_a_stuff_is_its_particle(parse):
    """"spray on more oil" sprays the oil; "walk on the grass" has a place."""
    spray, leave = parse("If that fails, spray on more oil and leave the bolt overnight.")
    assert _core(spray) == ("spray", ("oil",), frozenset())
    (walk,) = parse("Walk on the grass barefoot.")
    assert _core(walk) == ("walk", (), frozenset({("on", ("grass",))}))


@pytest.mark.parametrize("text, expected", [
    # "your back/advmod": a noun with its possessive right behind the verb is the thing measured
    ("Measure your back from the neck to the waist.", ("measure", ("back",))),
    # "each end/npadvmod": no "slip on" of the side named behind the first phrase
    ("slip each end into the top hole on the same side to form a loop", ("slip", ("end",))),
])
def test_a_thing_the_parser_read_as_an_adverb_is_the_object(parse, text, expected):
    (ins,) = parse(text)
    assert (ins.verb.lemma, tuple(o.noun.lemma for o in ins.objects)) == expected


def test_a_second_verb_the_parser_made_a_modifier_of_the_thing_is_a_command(parse):
    """"Wash and hull/VBP/amod 1 cup/conj<Wash of raspberries": both verbs act on the raspberries."""
    wash, hull, *rest = parse("Wash and hull 1 cup of raspberries and slice them, and rinse a handful of cherries.")
    assert [(i.verb.lemma, _nouns(i)) for i in (wash, hull)] == [("wash", ["raspberry"]), ("hull", ["raspberry"])]
    assert [i.verb.lemma for i in rest] == ["slice", "rinse"]


@pytest.mark.parametrize("text, thing, phrases", [
    ("Keep your fingers away from the steam and press the warm felt back into shape with your thumbs.", "felt",
     {("into", ("shape",)), ("with", ("thumb",))}),
    ("Grease a loaf pan with soft butter or oil.", "pan", {("with", ("butter", "oil"))}),
    # a participle behind a noun stays a participle: the brine is what is poured
    ("Pour any brine left in the bowl over the top.", "brine", {("over", ("top",))}),
])
def test_a_thing_tagged_as_a_verb_behind_its_adjective_is_the_object(parse, text, thing, phrases):
    """"the warm/JJ felt/VBD", "a loaf pan/VBP": the word tagged as a verb is the thing acted on."""
    ins = parse(text)[-1]
    assert _core(ins)[1:] == ((thing,), frozenset(phrases))


def test_the_fillers_of_chat_written_text_are_no_things(parse):
    """"dont use cooking oil lol": the tagger makes "lol" the noun of the phrase."""
    wiped, used = parse("wipe the chain with a rag. dont use cooking oil lol")
    assert _core(used) == ("use", ("cooking_oil",), frozenset())


def test_round_behind_the_object_says_which_way_not_what(parse):
    """"wipe the record/compound round/NN in a circle": the record is wiped, round and round."""
    for text, thing in [("rub the mirror round in a circle with the soft cloth", "mirror"),
                        ("wipe the plate round in a circle with a dry towel", "plate")]:
        (ins,) = parse(text)
        assert [o.noun.lemma for o in ins.objects] == [thing]


@pytest.mark.parametrize("text, things", [
    ("stir in a pinch more sugar", ["sugar"]),
    ("add a handful more rice and beans", ["rice", "bean"]),
])
def test_an_amount_before_more_is_no_thing_of_its_own(parse, text, things):
    """"add a pinch/dobj more salt/dobj": the parser made the amount a second object."""
    (ins,) = parse(text)
    assert sorted(o.noun.lemma for o in ins.objects) == sorted(things)
