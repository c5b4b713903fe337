"""Particles, amounts and times in the verb phrase, and commands hidden in a coordination, on real
spaCy parses and real WordNet.

The sentences are written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from .conftest import core as _core


@pytest.mark.parametrize("text, expected", [
    ("Rinse off the mugs.", ("rinse_off", ("mug",), frozenset())),            # object hung on the particle
    ("Dry off the spoons.", ("dry", ("spoon",), frozenset())),                # no "dry off" in WordNet
    ("Wipe down the shelves.", ("wipe", ("shelf",), frozenset())),
    ("Turn the burner down.", ("turn_down", ("burner",), frozenset())),
    ("Set the dough aside.", ("set_aside", ("dough",), frozenset())),
    ("Walk down the hallway.", ("walk", (), frozenset({("down", ("hallway",))}))),   # a motion: a place
    # "wipe out" (destroy) and "hand down" (bequeath) are no actions the robot knows, wiping and handing are
    ("Wipe out the bathtub.", ("wipe", ("bathtub",), frozenset())),
    ("Hand the tray down to the helper.", ("hand", ("tray",), frozenset({("to", ("helper",))}))),
    ("Rub off the rust.", ("rub_off", ("rust",), frozenset())),     # abrading is a way of removing
])
def test_particles(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Take the pan off the heat and let it stand for 5 minutes with the lid on", [("take", ("pan",)), ("let", ("pan",))]),
    ("Turn the oven and the fan on.", [("turn_on", ("oven", "fan"))]),
])
def test_a_bare_particle_behind_a_later_verb_is_not_the_first_verb_s(parse, text, expected):
    """"... and let it stand with the lid on": the "on" belongs to the lid, not to "take"."""
    assert [_core(i)[:2] for i in parse(text)] == expected


@pytest.mark.parametrize("text, expected", [
    ("Hold the string taut and don't let go until it is tied.", [("hold", ("string",)), ("let_go", ())]),
    ("Let go of the handle and step aside.", [("let_go_of", ("handle",)), ("step", ())]),
    # (the parser reads a first "Let" as the auxiliary of "let's go")
    ("Let go as soon as the kite has climbed, and close the gate quietly.", [("let_go", ()), ("close", ("gate",))]),
])
def test_let_go_is_one_verb_and_its_conjunct_a_command(parse, text, expected):
    """WordNet's *let go (of)* releases; no "go" is let happen, and the verb coordinated with the
    "go" is the next command."""
    assert [_core(i)[:2] for i in parse(text)] == expected


@pytest.mark.parametrize("text, objects", [
    ("Brush the dog to loosen the old hair, then lay a towel under him.", [("dog",), ("towel",)]),
    ("Sweep the porch to clear the leaves, then lay the mat back down in front of the door.", [("porch",), ("mat",)]),
])
def test_behind_then_a_past_spelled_like_a_base_form_is_the_next_command(parse, text, objects):
    """The parser made "lay" the past of "lie" and the root; behind its own "then" it is laying."""
    instructions = parse(text)
    assert [_core(i)[1] for i in instructions] == objects and _core(instructions[1])[0].startswith("lay")


def test_behind_a_comma_and_a_conjunction_verbs_with_an_object_are_commands_though_they_could_be_nouns(parse):
    """The parser coordinated "clip" with the noun "back" ("clip" and "back" are both artifacts in
    WordNet); a comma, "and", and the object of "clip or pin" make them commands."""
    text = "Drape the quilt over the rail with the back facing you, and clip or pin the corners if it is breezy."
    assert [_core(i)[:2] for i in parse(text)] == [("drape", ("quilt",)), ("clip", ("corner",)), ("pin", ("corner",))]


@pytest.mark.parametrize("text, second", [
    ("Take the towels out as soon as the cycle ends and shake each one hard over the tub.", ("shake", ("towel",))),
    ("Take the mats out as soon as the program ends and hang each one over the rail.", ("hang", ("mat",))),
])
def test_a_base_form_behind_a_verb_that_agrees_with_it_ends_the_clause(parse, text, second):
    """"as soon as the cycle ends and shake ...": "shake" cannot share the subject of "ends", so it
    is the next command, not more of the time clause."""
    assert [_core(i)[:2] for i in parse(text)][1:] == [second]


def test_a_root_past_with_no_subject_is_a_command_in_its_base_form(parse):
    """The parser made "lay" the root, the past of "lie", with no subject: it is laying, and the
    command before it and the one coordinated with it stay."""
    instructions = parse("Rake the soil as flat as you can, lay the fabric over it and pin it with stakes.")
    assert [_core(i)[:2] for i in instructions] == [("rake", ("soil",)), ("lay", ("fabric",)), ("pin", ("fabric",))]


def test_commands_the_parser_hung_as_a_clause_below_a_result_statement_stay(parse):
    """"Switch/ccomp the oven off and leave ..., so they dry/ROOT out": the statement behind "so" is
    the root, the commands before it are still commands."""
    text = ("Let them cool in the oven. Switch the oven off and leave the tray inside for another hour "
            "with the door shut, so they dry out without cracking.")
    assert [_core(i)[:2] for i in parse(text)][1:] == [("switch_off", ("oven",)), ("leave", ("tray",))]


@pytest.mark.parametrize("text, expected", [
    ("Lemon juice stings in cuts and scrapes, so wear gloves while you squeeze them.", ("wear", ("glove",))),
    ("Chili oil burns in cuts and eyes, so wash your hands after chopping.", ("wash", ("hand",))),
])
def test_a_subject_parted_from_the_verb_by_comma_so_is_the_statement_s(parse, text, expected):
    """The parser made the statement's noun ("stings", "burns") the subject of the command behind
    ", so"; no subject stands before its verb's ", so"."""
    assert [_core(i)[:2] for i in parse(text)] == [expected]


def test_commands_hung_below_a_participle_behind_its_comma_are_commands(parse):
    """", saving the juice, then cut/dep<saving the leek ...": the participle is no command, the verbs
    behind its comma are."""
    text = "Meanwhile, peel the pears and chop them roughly, saving the juice, then cut the leek into rings and slice the onion thinly."
    assert [_core(i)[:2] for i in parse(text)] == [("peel", ("pear",)), ("chop", ("pear",)), ("cut", ("leek",)), ("slice", ("onion",))]


def test_a_command_the_parser_coordinated_with_a_number_is_a_command(parse):
    """"..., one/NUM on top of the other ..., and smooth/conj<one out the creases"."""
    text = "Lay the two sheets on a large bed or a clean floor, one on top of the other with the wrong sides together, and smooth out the creases."
    assert [_core(i)[:2] for i in parse(text)] == [("lay", ("sheet",)), ("smooth", ("crease",))]


@pytest.mark.parametrize("text, objects", [
    ("Hold the nozzle about 6 inches (15 cm) from the wall.", ("nozzle",)),    # how far, an amount
    ("Pinch off pieces the size of a walnut.", ("piece",)),                     # how big, a comparison
    ("Keep the fuel bottle away from the flame.", ("bottle",)),
])
def test_a_distance_or_a_size_behind_the_object_is_no_second_thing(parse, text, objects):
    (ins,) = parse(text)
    assert _core(ins)[1] == objects


def test_behind_let_a_verb_the_parser_compounded_with_the_noun_is_what_the_thing_does(parse):
    """"let the soup/compound bubble/NN": the soup is let bubble, no bubble is let."""
    stir, let = parse("Stir in the stock and let the soup bubble gently for 5 minutes.")
    assert _core(let)[:2] == ("let", ("soup",))


def test_a_particle_far_from_the_verb_and_its_object_makes_no_phrasal_verb(parse):
    (ins,) = parse("Place the knives in the block with the blades down.")
    assert ins.verb.lemma == "place"


@pytest.mark.parametrize("text, expected", [
    ("Pour off most of the grease.", ("pour", ("grease",), frozenset())),
    ("Pick the wad of lint off the screen.", ("pick", ("lint",), frozenset({("off", ("screen",))}))),   # a clump is no thing of its own
    # in a place, a container word is the container, not a measure of its content
    ("Drop two ice cubes into a glass of lemonade.", ("drop", ("ice_cube",), frozenset({("into", ("glass",))}))),
    ("Pour a glass of milk.", ("pour", ("milk",), frozenset())),
    ("Never mix a chemical drain cleaner with bleach.", ("mix", ("cleaner",), frozenset({("with", ("bleach",))}))),   # cleaner/JJR
    ("Press the bottom flap down.", ("press", ("flap",), frozenset())),     # bottom/dobj flap/VBN: the position says which flap
    ("Bend the bottom flap up.", ("bend", ("flap",), frozenset())),
    ("Add some of the broth.", ("add", ("broth",), frozenset())),
    ("Pour half of the soup into the bowl.", ("pour", ("soup",), frozenset({("into", ("bowl",))}))),
])
def test_a_part_of_some_stuff_is_that_stuff_and_its_place_is_the_action_s(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, verbs", [
    ("Scrub the sink with a brush, then rinse.", ["scrub", "rinse"]),
    ("Stir in the onions and season with salt.", ["stir", "season"]),
])
def test_behind_then_or_before_a_phrase_of_its_own_a_mistagged_verb_starts_a_command(parse, text, verbs):
    assert [i.verb.lemma for i in parse(text)] == verbs


def test_abstract_nouns_of_one_kind_stay_coordinated(parse):
    (ins,) = parse("Check the apples for firmness and color.")
    assert _core(ins)[2] == frozenset({("for", ("firmness", "color"))})


@pytest.mark.parametrize("text", ["Water the ferns once a week.", "Stir the sauce every few minutes.",
                                  "Turn the chops every 2 minutes."])
def test_a_frequency_is_no_duration(parse, text):
    (ins,) = parse(text)
    assert ins.time is None and all(o.noun.lemma != "minute" for o in ins.objects)


@pytest.mark.parametrize("text, value, unit", [("Let the beans soak for half an hour.", 0.5, "hour"),
                                               ("Fry the garlic for another minute.", 1.0, "minute")])
def test_durations(parse, text, value, unit):
    (ins,) = parse(text)
    assert (ins.time.value, ins.time.unit) == (value, unit)


def test_plural_pinches_are_a_unit(parse):
    (add,) = parse("Add two pinches of salt.")
    assert [o.noun.lemma for o in add.objects] == ["salt"]
    assert [(q.value, q.unit) for q in add.quantities] == [(2.0, "pinch")]


def test_a_duration_with_at_least_an_and_a_second_verb(parse):
    cover, chill = parse("Cover and chill for at least an hour.")
    assert cover.verb.lemma == "cover" and (chill.verb.lemma, chill.time.value, chill.time.unit) == ("chill", 1.0, "hour")


def test_an_adverb_the_parser_took_for_the_landmark_leaves_the_noun_below_it(parse):
    (ins,) = parse("Cut the toast in half diagonally.")
    assert _core(ins) == ("cut", ("toast",), frozenset({("in", ("half",))}))


def test_a_noun_the_parser_tagged_as_a_present_verb_is_no_command(parse):
    assert [i.verb.lemma for i in parse("Turn the vase a quarter turn every week.")] == ["turn"]


def test_a_verb_with_a_pronoun_object_behind_and_is_a_command_even_when_it_names_a_food(parse):
    slice_, toast = parse("Slice the loaf and toast it.")
    assert _core(slice_) == ("slice", ("loaf",), frozenset()) and toast.verb.lemma == "toast"


@pytest.mark.parametrize("text, objects", [
    ("Spread a third of the jam over the sponge.", ("jam",)),
    ("Pour half of the batter into the tin.", ("batter",)),
])
def test_a_fraction_of_some_stuff_is_that_stuff(parse, text, objects):
    (ins,) = parse(text)
    assert _core(ins)[1] == objects


def test_about_before_an_amount_says_roughly_and_the_stuff_is_the_object(parse):
    fill, add = parse("Fill the sink with warm water and add about a tablespoon (15 ml) of dish soap.")
    assert _core(add)[:3] == ("add", ("soap",), frozenset())


def test_a_noun_the_parser_compounded_with_the_verb_behind_let_is_no_adjective(parse):
    """"dress" is also an adjective in WordNet; as the subject of "let ... hang" it is the thing."""
    (let,) = parse("Let the dress hang for 15 minutes so that the creases drop out.")
    assert _core(let)[:2] == ("let", ("dress",))


def test_a_verb_wordnet_writes_with_the_word_behind_its_hyphen_is_one_verb(parse):
    """spaCy splits "stir-fry" in three; WordNet has stir_fry."""
    (ins,) = parse("Stir-fry the beef for 2 minutes.")
    assert _core(ins)[:2] == ("stir_fry", ("beef",))


def test_an_adverb_the_parser_made_the_head_of_the_object_says_how(parse):
    """"mix the tzatziki/compound well/NN": "well" is used far more as an adverb than as a noun."""
    (ins,) = parse("Mix the tzatziki well.")
    assert _core(ins) == ("mix", ("tzatziki",), frozenset())


@pytest.mark.parametrize("text, expected", [
    ("Stack the firewood bark side up under the roof.", ("stack", ("firewood",), frozenset({("under", ("roof",))}))),
])
def test_the_way_a_side_faces_says_how_the_thing_lies(parse, text, expected):
    """"bark side up": neither the side nor the verb's particle; the thing acted on is the firewood."""
    (ins,) = parse(text)
    assert _core(ins) == expected
