"""Where a phrase belongs: to the action (a goal, a tool) or to the thing acted on (which one).
The small spaCy model attaches phrases by position; these tests fix what a reader of a how-to
expects.  Real spaCy, real WordNet; the sentences are written for these tests (none is from a
gold file)."""
from __future__ import annotations

import pytest

from .conftest import core as _core


@pytest.mark.parametrize("text, expected", [
    # the parser hangs the goal in the object's relative clause
    ("Put the books your son has finished on the top shelf.",
     ("put", ("book",), frozenset({("on", ("shelf",))}))),
    ("Put the spoons that you used into the sink.", ("put", ("spoon",), frozenset({("into", ("sink",))}))),
    ("Carry the mugs that don't belong in the bedroom back to the kitchen.",
     ("carry", ("mug",), frozenset({("to", ("kitchen",))}))),
])
def test_the_goal_of_a_placing_verb_is_found_in_its_object_s_relative_clause(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_relative_clause_that_says_where_the_thing_is_keeps_its_place(parse):
    (ins,) = parse("Put away the shoes that are on the stairs.")
    assert ins.preps == ()


@pytest.mark.parametrize("text, expected", [
    ("Choose a pot with a drainage hole.", ("choose", ("pot",), frozenset())),
    ("Select two lemons with thin skins.", ("select", ("lemon",), frozenset())),
    ("Put on a jacket with a hood.", ("put_on", ("jacket",), frozenset())),      # what one wears has it
    ("Wear gloves with long cuffs.", ("wear", ("glove",), frozenset())),
    ("Set aside any pears with soft spots.", ("set_aside", ("pear",), frozenset())),
    ("Cover the crack in the vase with tape.", ("cover", ("crack",), frozenset({("with", ("tape",))}))),
    ("Fill the holes between the tiles with grout.", ("fill", ("hole",), frozenset({("with", ("grout",))}))),
    ("Mist the seedlings in their trays twice a day.", ("mist", ("seedling",), frozenset())),
])
def test_a_phrase_that_says_which_thing_is_no_phrase_of_the_action(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, prep", [
    ("Check the bread with a knife.", ("with", ("knife",))),          # checking chooses nothing: a tool
    ("Dig a hole in the bed of soil.", ("in", ("bed",))),               # a hole dug, and where
    ("Put the pens in their box.", ("in", ("box",))),                   # a placing verb: its goal
])
def test_tools_goals_and_places_stay_the_action_s(parse, text, prep):
    (ins,) = parse(text)
    assert prep in _core(ins)[2]


@pytest.mark.parametrize("text, expected", [
    ("Scatter the walnuts on top.", ("scatter", ("walnut",), frozenset())),
    ("Hold the lid in place.", ("hold", ("lid",), frozenset())),
    ("Put the bowl on top of the plate.", ("put", ("bowl",), frozenset({("on_top_of", ("plate",))}))),
])
def test_a_preposition_and_a_bare_noun_that_make_an_adverb_name_no_landmark(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_garnish_after_a_comma_is_how_the_dish_looks_not_a_partner(parse):
    (ins,) = parse("Serve the tea in tall glasses, with a sprig of mint on the rim.")
    assert _core(ins) == ("serve", ("tea",), frozenset({("in", ("glass",))}))


def test_a_plural_the_parser_made_a_verb_behind_and_is_a_second_object(parse):
    (ins,) = parse("Hang blouses and tops upside down, with a peg at each side.")
    assert _core(ins)[1] == ("blouse", "top")


def test_a_block_of_cheese_is_the_cheese(parse):
    (ins,) = parse("Put a block of cheddar on the board.")
    assert _core(ins) == ("put", ("cheddar",), frozenset({("on", ("board",))}))


@pytest.mark.parametrize("text, expected", [
    ("Pull out the drawer at the bottom of the fridge.", ("pull_out", ("drawer",), frozenset())),
    ("Take out the filter at the back.", ("take_out", ("filter",), frozenset())),
])
def test_where_a_thing_taken_out_is_says_which_thing(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Pour in the milk in a thin stream.", ("pour", ("milk",), frozenset())),
    ("Lay the biscuits on the tray in rows.", ("lay", ("biscuit",), frozenset({("on", ("tray",))}))),
    ("Cut the stems at an angle.", ("cut", ("stem",), frozenset())),
    ("Stir the sauce in a circle with a whisk.", ("stir", ("sauce",), frozenset({("with", ("whisk",))}))),
    ("Fold the napkin in half.", ("fold", ("napkin",), frozenset({("in", ("half",))}))),   # the result
    # the portions a thing is handled in
    ("Add the warm milk in small amounts, whisking all the time.", ("add", ("milk",), frozenset())),
    ("Pull the old wallpaper off in long strips.", ("pull_off", ("wallpaper",), frozenset())),
    ("Break the chocolate off in chunks.", ("break_off", ("chocolate",), frozenset())),
    ("Peel the pastry off the mat in one sheet.", ("peel", ("pastry",), frozenset({("off", ("mat",))}))),
    ("Fry the cutlets for 3 minutes per side.", ("fry", ("cutlet",), frozenset())),        # how much of each, no place
    # ... but a mixture's parts are of its stuff, and a sheet of a stuff is wrapped round
    ("Roll the dough into a log in a sheet of parchment.", ("roll", ("dough",), frozenset({("into", ("log",)), ("in", ("parchment",))}))),
    ("Soak the brushes in equal parts of vinegar and water.", ("soak", ("brush",), frozenset({("in", ("vinegar", "water"))}))),
])
def test_an_arrangement_or_shape_is_a_manner_not_a_place(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Add the vinegar to the jug, following the label.", ("add", ("vinegar",), frozenset({("to", ("jug",))}))),
    ("Wash the brush under warm water without soap.", ("wash", ("brush",), frozenset({("under", ("water",))}))),
])
def test_following_and_without_name_no_place(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_alternatives_under_an_amount_are_both_the_stuff(parse):
    (ins,) = parse("Add 1 cup of raspberries or blackberries.")
    assert _core(ins)[1] == ("raspberry", "blackberry")


def test_a_compound_whose_last_word_the_parser_made_a_verb_is_the_object(parse):
    """"Peel the garlic/dobj cloves/VBZ/ccomp": WordNet's garlic clove, and what "them" names."""
    peel, crush = parse("Step 1: Peel the garlic cloves and crush them.")
    assert _core(peel) == ("peel", ("garlic_clove",), frozenset())
    assert _core(crush)[1] == ("garlic_clove",)


@pytest.mark.parametrize("text, expected", [
    ("Cut the price tag off the scarf.", ("cut", ("price_tag",), frozenset({("off", ("scarf",))}))),
    ("Read the weather forecast.", ("read", ("weather_forecast",), frozenset())),
    ("Fold the T-shirts.", ("fold", ("t-shirt",), frozenset())),
])
def test_compounds_wordnet_has_that_name_no_physical_thing_or_are_hyphened(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_verb_in_s_behind_a_noun_under_until_is_a_clause_not_a_compound(parse):
    _close, wait = parse("Close the lid and wait until the door locks before you go.")
    assert _core(wait) == ("wait", (), frozenset())


def test_for_with_a_possessive_is_whose_not_what_is_sought(parse):
    (ins,) = parse("Check the map for your town.")
    assert _core(ins) == ("check", ("map",), frozenset())


def test_in_case_opens_a_clause_whose_noun_is_no_object(parse):
    (ins,) = parse("Put the bottles in a bag in case a lid leaks.")
    assert _core(ins) == ("put", ("bottle",), frozenset({("in", ("bag",))}))


@pytest.mark.parametrize("text, objects", [
    ("Wash the plates and chipped mugs.", ("plate", "mug")),            # a participle behind "and"
])
def test_coordinated_objects_the_parser_broke_apart(parse, text, objects):
    (ins,) = parse(text)
    assert _core(ins)[1] == objects


def test_a_list_of_objects_the_parser_broke_at_a_comma_is_one_list():
    """The parse the small model gives "move the lamp/dobj, the clock/npadvmod and the vase/conj
    off the shelf" on some pages (built here as a spaCy Doc with those arcs)."""
    from spacy.tokens import Doc
    from spacy.vocab import Vocab

    from app.importer import syntax as S

    words = ["Move", "the", "lamp", ",", "the", "clock", "and", "the", "vase", "off", "the", "shelf", "."]
    heads = [0, 2, 0, 0, 5, 0, 5, 8, 5, 5, 11, 9, 0]
    deps = ["ROOT", "det", "dobj", "punct", "det", "npadvmod", "cc", "det", "conj", "prep", "det", "pobj", "punct"]
    pos = ["VERB", "DET", "NOUN", "PUNCT", "DET", "NOUN", "CCONJ", "DET", "NOUN", "ADP", "DET", "NOUN", "PUNCT"]
    doc = Doc(Vocab(), words=words, heads=heads, deps=deps, pos=pos)
    assert [t.text for t in S.coordinated(doc[2])] == ["lamp", "clock", "vase"]


@pytest.mark.parametrize("text, expected", [
    ("Put the milk in the fridge on the top shelf.",
     ("put", ("milk",), frozenset({("in", ("fridge",)), ("on", ("shelf",))}))),
    ("Put the plates in the cupboard on the bottom shelf.",
     ("put", ("plate",), frozenset({("in", ("cupboard",)), ("on", ("shelf",))}))),
    ("Put the keys in the bowl on the table.", ("put", ("key",), frozenset({("in", ("bowl",))}))),
])
def test_a_place_behind_an_appliance_furniture_or_room_is_a_place_inside_it(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_pose_after_a_comma_is_no_clause(parse):
    """", stems down": the small model makes "stems" the sentence's verb and the command its subject."""
    fill, stand = parse("Fill a vase with water and stand the tulips in it, stems down.")
    assert _core(fill) == ("fill", ("vase",), frozenset({("with", ("water",))}))
    assert _core(stand) == ("stand", ("tulip",), frozenset({("in", ("vase",))}))
    (rinse,) = parse("Rinse the plant, stems down.")    # the command alone, no subject "stems"
    assert _core(rinse) == ("rinse", ("plant",), frozenset())


def test_a_command_coordinated_with_to_taste_is_a_command(parse):
    season, serve = parse("Season with pepper to taste and serve warm.")
    assert (season.verb.lemma, serve.verb.lemma) == ("season", "serve")


@pytest.mark.parametrize("text, expected", [
    ("Take the cups off the shelf under the window.", ("take", ("cup",), frozenset({("off", ("shelf",))}))),
    ("Lay a towel over the floor under the sink.", ("lay", ("towel",), frozenset({("over", ("floor",))}))),
    ("Sweep the floor in front of the oven.", ("sweep", ("floor",), frozenset())),
    ("Put the chair next to the desk.", ("put", ("chair",), frozenset({("next_to", ("desk",))}))),
])
def test_a_static_place_behind_a_source_path_or_fixed_thing_says_which(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_face_down_is_how_the_thing_lies(parse):
    lay, = parse("Lay the photo face down on the glass.")
    assert _core(lay) == ("lay", ("photo",), frozenset({("on", ("glass",))}))


def test_a_word_of_position_the_parser_made_an_object_modifies_the_next(parse):
    fold = parse("Fold the top flap down over the lid and tape it.")[0]
    assert _core(fold) == ("fold", ("flap",), frozenset({("over", ("lid",))}))


@pytest.mark.parametrize("text, prep", [
    ("Whisk the eggs on medium speed for a minute.", ("on", ("speed",))),    # a setting of the device
    ("Fold the sheet in thirds.", ("in", ("third",))),                       # a result, no manner
    ("Repeat on the other end.", ("on", ("end",))),                        # a place, no time
    ("Lay the bottle on its side.", ("on", ("side",))),                      # how it ends up
])
def test_settings_results_and_sides_are_kept(parse, text, prep):
    (ins,) = parse(text)
    assert prep in _core(ins)[2]


def test_a_day_is_a_time_not_a_place(parse):
    (ins,) = parse("Water the plants on Sunday.")
    assert _core(ins)[2] == frozenset()


@pytest.mark.parametrize("text, expected", [
    ("Rinse the screen under running water.", ("rinse", ("screen",), frozenset({("under", ("water",))}))),
    ("Pull the filter out of its slot.", ("pull", ("filter",), frozenset({("out_of", ("slot",))}))),
    ("Clean the blades of a pair of shears with alcohol.", ("clean", ("blade",), frozenset({("with", ("alcohol",))}))),
    ("Lay a napkin flat on the tray.", ("lay", ("napkin",), frozenset({("on", ("tray",))}))),
])
def test_phrases_the_parser_hid_below_a_state_a_chain_or_a_possessive(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_amounts_with_a_second_unit_in_brackets_stay_one_list(parse):
    (ins,) = parse("Put 1 cup (240 ml) of apple vinegar, 1 cup (240 ml) of water, 1 tablespoon (18 g) of salt"
                   " and 2 tablespoons (25 g) of honey in a pot.")
    assert _core(ins) == ("put", ("vinegar", "water", "salt", "honey"), frozenset({("in", ("pot",))}))


def test_water_at_room_temperature_is_the_filling_not_a_pose(parse):
    (ins,) = parse("Fill a clean glass jar with water at room temperature, about 68°F (20°C).")
    assert _core(ins) == ("fill", ("jar",), frozenset({("with", ("water",))}))


def test_a_noun_before_a_superlative_is_the_object_and_the_superlative_keeps_its_phrase(parse):
    for text in ("Take off the label nearest to the cap.", "Remove the tile closest to the door."):
        (ins,) = parse(text)
        assert _core(ins)[2] == frozenset(), text


def test_a_second_object_behind_a_comma_and_in_no_list_renames_the_first(parse):
    (ins,) = parse("Find the valve, the little knob that controls the water.")
    assert _core(ins)[1] == ("valve",)


def test_an_alternative_whose_conjunct_went_into_a_compound_is_still_listed(parse):
    (ins,) = parse("Wipe it with a soft cloth or paper towels.")
    assert _core(ins)[2] == frozenset({("with", ("cloth", "paper_towel"))})


def test_a_goal_hung_on_the_stuff_of_the_last_listed_amount_is_the_action_s(parse):
    """"the rest of the sugar/pobj into/prep<sugar the milk": an amount of stuff is no place, in any
    place of a list."""
    whisk, _ = parse("Whisk the egg, the soft butter and the rest of the sugar into the milk, then beat in the flour.")
    assert _core(whisk) == ("whisk", ("egg", "butter", "sugar"), frozenset({("into", ("milk",))}))


@pytest.mark.parametrize("text, expected", [
    ("Wash the skin around the cut with soapy water.", ("wash", ("skin",), frozenset({("with", ("water",))}))),
    ("Wipe the area around the handles with a damp cloth.", ("wipe", ("area",), frozenset({("with", ("cloth",))}))),
    # behind a verb of motion the thing goes around
    ("Twist the wire around the post.", ("twist", ("wire",), frozenset({("around", ("post",))}))),
])
def test_around_right_behind_the_object_says_which_one_unless_the_verb_moves_it(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_to_a_depth_of_a_measure_is_an_amount_not_a_place(parse):
    (ins,) = parse("Fill the tray with water to a depth of about 2 inches (5 cm).")
    assert _core(ins) == ("fill", ("tray",), frozenset({("with", ("water",))}))
    assert {(q.value, q.unit) for q in ins.quantities} == {(2, "inch"), (5, "centimeter")}


@pytest.mark.parametrize("text, expected", [
    ("Loosen the seat bolt a few turns with the wrench.", ("loosen", ("bolt",), frozenset({("with", ("wrench",))}))),
])
def test_how_far_an_action_goes_behind_its_object_is_no_second_object(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_in_hot_weather_says_when_not_where(parse):
    (ins,) = parse("Mist the leaves every morning in dry weather.")
    assert _core(ins) == ("mist", ("leaf",), frozenset())


def test_the_rest_of_an_object_list_the_parser_made_the_next_command_s_subject_is_the_object(parse):
    """"Put the cabbage, the carrots/nsubj<sprinkle and the onion in the bowl, sprinkle ...": the list goes on."""
    put = parse("Put the beans, the peppers and the onion in a large bowl, pour the dressing over them and toss them.")[0]
    assert _core(put) == ("put", ("bean", "pepper", "onion"), frozenset({("in", ("bowl",))}))


def test_every_apposition_of_a_list_that_goes_on_to_its_conjunct_is_an_item(parse):
    """"the yolk, the mustard/appos, half/appos of the juice and a pinch/conj of salt"."""
    put = parse("Put the yolk, the garlic, half of the vinegar and a pinch of salt in the bowl and whisk them together.")[0]
    assert _core(put) == ("put", ("yolk", "garlic", "vinegar", "salt"), frozenset({("in", ("bowl",))}))


def test_a_list_item_behind_the_object_s_comma_hung_on_the_verb_is_an_object(parse):
    """"put the flour, the sugar/npadvmod<put, half/appos of the butter and ...": the list goes on."""
    (put,) = parse("Put the flour, the sugar, half of the butter and a pinch of salt in a bowl.")
    assert _core(put) == ("put", ("flour", "sugar", "butter", "salt"), frozenset({("in", ("bowl",))}))


def test_a_bar_of_soap_is_the_soap_and_the_bar_alone_is_a_bar(parse):
    (rub,) = parse("Rub a bar of dry soap over the zipper.")
    assert _core(rub) == ("rub", ("soap",), frozenset({("over", ("zipper",))}))
    (put,) = parse("Put the bar on the shelf.")
    assert _core(put)[1] == ("bar",)


def test_two_ways_of_one_action_joined_by_or_share_its_phrases_and_a_sequence_does_not(parse):
    tear, cut = parse("Tear or cut the bread into small cubes.")
    assert [_core(tear), _core(cut)] == [("tear", ("bread",), frozenset({("into", ("cube",))})),
                                         ("cut", ("bread",), frozenset({("into", ("cube",))}))]
    peel, _ = parse("Peel and slice the carrots into rounds.")
    assert _core(peel) == ("peel", ("carrot",), frozenset())


def test_a_placing_verb_s_goal_over_a_thing_hung_in_its_object_s_relative_clause_is_its_goal(parse):
    lay = parse("Lay the cloth you washed over the rail, then hang the towel next to it.")[0]
    assert _core(lay) == ("lay", ("cloth",), frozenset({("over", ("rail",))}))


def test_a_list_split_at_its_commas_names_each_item_once(parse):
    (put,) = parse("Put the handle, the screw and the cap back on in the reverse order.")
    assert [o.noun.lemma for o in put.objects] == ["handle", "screw", "cap"]


@pytest.mark.parametrize("text, expected", [
    ("Open the vents at the top.", ("open", ("vent",), frozenset())),
    ("Lift the turf out in pieces.", ("lift", ("turf",), frozenset())),
    # a placing verb takes the thing to the part
    ("Put the jar at the back of the shelf.", ("put", ("jar",), frozenset({("at", ("back",))}))),
])
def test_at_a_part_of_the_whole_says_which_thing_and_in_pieces_is_a_manner(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_tool_closing_the_object_s_relative_clause_is_the_action_s(parse):
    wipe = parse("Wipe off any oil that is still sitting on the blade with a soft cloth, and put the knife away.")[0]
    assert _core(wipe) == ("wipe_off", ("oil",), frozenset({("with", ("cloth",))}))
    # a clause whose verb takes its own "with" keeps it
    (empty,) = parse("Empty the pot you filled with water.")
    assert _core(empty) == ("empty", ("pot",), frozenset())


@pytest.mark.parametrize("text, expected", [
    ("Keep the seedlings in the shade for a week.", ("keep", ("seedling",), frozenset({("in", ("shade",))}))),
    ("Move the pot into the shade.", ("move", ("pot",), frozenset({("into", ("shade",))}))),
])
def test_the_shade_is_a_place_things_are_kept_in(text, expected):
    """The knowledge base links WordNet's shade (a state) to a place, so the phrase is kept."""
    from app.importer.service import get_importer

    (ins,), _ = get_importer().instructions(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Hold a wrapper flat in one palm.", ("hold", ("wrapper",), frozenset({("in", ("palm",))}))),
    ("Pinch the top shut.", ("pinch", ("top",), frozenset())),
    ("Pull the free end snug.", ("pull", ("end",), frozenset())),
    # a part is the thing, not a state of the fruit
    ("Press an orange half onto the cone.", ("press", ("half",), frozenset({("onto", ("cone",))}))),
])
def test_a_state_the_corpus_uses_as_an_adjective_heads_no_object(parse, text, expected):
    """The tagger made "flat", "shut", "snug" the object's noun and the thing their modifier: the
    thing is the object, whatever WordNet's rarer noun senses of the state are ("a flat")."""
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Wet the bristles under a lukewarm tap.", ("wet", ("bristle",), frozenset({("under", ("tap",))}))),
    ("Dampen the sponge under the faucet.", ("dampen", ("sponge",), frozenset({("under", ("faucet",))}))),
    # (a thing above says which one: the saucer is the one under the pot)
    ("Empty the saucer under the pot.", ("empty", ("saucer",), frozenset())),
])
def test_under_a_tap_is_where_a_verb_that_moves_nothing_acts(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Put a small bowl of water and a floured baking tray next to your cutting board.",
     ("put", ("bowl", "baking_tray"), frozenset({("next_to", ("cutting_board",))}))),
])
def test_a_relation_the_parser_hung_on_the_object_is_the_actions(parse, text, expected):
    """"next/advmod" hangs on the last listed object; the relation places both."""
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Scoop out a mugful of the cooking water.", ("scoop_out", ("water",), frozenset())),
    ("Pour a bucketful of warm water over the steps.", ("pour", ("water",), frozenset({("over", ("step",))}))),
])
def test_a_containers_fill_is_an_amount_of_the_stuff(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_place_the_parser_took_for_the_state_of_the_object_is_the_action_s(parse):
    """"keep it in/oprd the fridge": a preposition with its landmark is no resulting state."""
    *_, keep = parse("Fold the dough into a ball, or press it into a disc in a sheet of plastic wrap, "
                     "and keep it in the fridge for up to 3 days.")
    assert _core(keep) == ("keep", ("dough",), frozenset({("in", ("fridge",))}))


@pytest.mark.parametrize("text, expected", [
    ("Hold the frame by its edges and lift it off the wall.", ("hold", ("frame",), frozenset())),
    ("Carry the tray by the handles.", ("carry", ("tray",), frozenset())),
    ("Put the boots by the door.", ("put", ("boot",), frozenset({("by", ("door",))}))),   # a place beside
])
def test_behind_a_verb_of_holding_by_names_the_part_held(parse, text, expected):
    assert _core(parse(text)[0]) == expected


def test_a_tool_that_closes_the_phrase_but_hangs_on_the_object_s_participle_is_the_action_s(parse):
    """"pull out any threads caught under the buttons with/prep<caught the tweezers": the tweezers pull."""
    (ins,) = parse("Pull out any threads caught under the buttons with the tweezers.")
    assert ins.verb.lemma == "pull_out" and ("with", ("tweezer",)) in _core(ins)[2]
    (lined,) = parse("Set the loaves on a rack lined with a cloth.")      # which rack, no tool of setting
    assert _core(lined) == ("set", ("loaf",), frozenset({("on", ("rack",))}))


@pytest.mark.parametrize("text, expected", [
    ("Leave the boots on the mat behind the sofa.",
     ("leave", ("boot",), frozenset({("on", ("mat",)), ("behind", ("sofa",))}))),
    ("Set the bucket on the floor beside the bathtub.",
     ("set", ("bucket",), frozenset({("on", ("floor",)), ("beside", ("bathtub",))}))),
])
def test_a_place_behind_or_beside_another_is_a_second_place_of_the_thing(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # behind a comma, a thing and where it lies say how the whole looks: no partner of the action
    ("Rest the violin on a cushion, with a soft cloth under its neck.",
     ("rest", ("violin",), frozenset({("on", ("cushion",))}))),
    # its own parts and where they go
    ("Fit the new bulb in the socket with its pins on the same side as the notch.",
     ("fit", ("bulb",), frozenset({("in", ("socket",))}))),
    # but what is served beside it is served with it
    ("Serve the stew with the rice on the side.",
     ("serve", ("stew",), frozenset({("with", ("rice",)), ("on", ("side",))}))),
])
def test_a_with_phrase_that_says_how_a_thing_lies_is_no_partner(parse, text, expected):
    assert [_core(i) for i in parse(text)] == [expected]


@pytest.mark.parametrize("text, expected", [
    ("Slice the beef thinly across the grain.", ("slice", ("beef",), frozenset())),     # which way the fibres run
    ("Brush the suede gently against the nap.", ("brush", ("suede",), frozenset())),
    ("Close the gate on your way out.", ("close", ("gate",), frozenset())),             # when
    ("Wash the socks on their own in warm water.", ("wash", ("sock",), frozenset({("in", ("water",))}))),   # how
    ("Never leave the cushions out in the rain.", ("leave", ("cushion",), frozenset())),   # the weather
])
def test_a_phrase_of_direction_time_or_weather_is_no_place(parse, text, expected):
    assert [_core(i) for i in parse(text)] == [expected]


@pytest.mark.parametrize("text, expected", [
    # a numbered length or amount with no stuff behind it measures; it is no thing acted on
    ("Shake the tube and squeeze 2 ounces onto the sponge.",
     [("shake", ("tube",), frozenset()), ("squeeze", (), frozenset({("onto", ("sponge",))}))]),
    ("Squeeze about 1 ounce (30 ml) into your palm.", [("squeeze", (), frozenset({("into", ("palm",))}))]),
    # a unit that is also a thing stays a thing
    ("Put 2 cups on the tray.", [("put", ("cup",), frozenset({("on", ("tray",))}))]),
])
def test_a_bare_measure_is_no_object(parse, text, expected):
    assert [_core(i) for i in parse(text)] == expected


def test_in_the_middle_of_is_one_preposition_like_in_the_center_of(parse):
    """GOLD_FORMAT lists "in_the_center_of"; "in the middle of" the golds write as one preposition
    too, with the whole as landmark (9 of 16 times over the 55 development sets, 7 of 10 from dev30 on;
    the others write "in" with the middle)."""
    (ins,) = parse("Stand the candle in the middle of the cake.")
    assert _core(ins) == ("stand", ("candle",), frozenset({("in_the_middle_of", ("cake",))}))


def test_a_relation_hung_on_a_distance_is_the_actions(parse):
    """"12 inches away from the curtains": how far, and from what -- the action's relation."""
    assert [_core(i) for i in parse("Keep the lamp at least 12 inches (30 cm) away from the curtains.")] == [
        ("keep", ("lamp",), frozenset({("away_from", ("curtain",))}))]


@pytest.mark.parametrize("text, expected", [
    ("Put two pumps of soap on the sponge.", ("put", ("soap",), frozenset({("on", ("sponge",))}))),
    ("Squirt a swirl of cream on each cake.", ("squirt", ("cream",), frozenset({("on", ("cake",))}))),
])
def test_pumps_and_swirls_measure_the_stuff(parse, text, expected):
    assert [_core(i) for i in parse(text)] == [expected]


@pytest.mark.parametrize("text, expected", [
    # how often is no second thing shaken
    ("Drain the beans in a colander and shake it a couple of times.",
     [("drain", ("bean",), frozenset({("in", ("colander",))})), ("shake", ("colander",), frozenset())]),
    # a gerund behind "by" is how it is done: its object is no landmark ("by the folding corners")
    ("Collapse the box into a flat stack by folding three flaps down to the base.",
     [("collapse", ("box",), frozenset({("into", ("stack",))}))]),
    ("Roll the dough into a rope by rolling it between your palms.",
     [("roll", ("dough",), frozenset({("into", ("rope",))}))]),
    # a noun repeated around "by" says how, no place
    ("Lay the slices side by side on the rack.", [("lay", ("slice",), frozenset({("on", ("rack",))}))]),
    # "into place", like "in place", is an adverb
    ("Push the shelf into place.", [("push", ("shelf",), frozenset())]),
    # the with-phrase behind the thing used says which one
    ("Never use a ladder with a cracked rung.", [("use", ("ladder",), frozenset())]),
])
def test_phrases_of_manner_and_choice_are_no_place(parse, text, expected):
    assert [_core(i) for i in parse(text)] == expected


@pytest.mark.parametrize("text, expected", [
    # "cleaner" tagged a comparative, listed with a noun, is the cleaning stuff
    ("Never spray water or cleaner into the keyboard.", ("spray", ("water", "cleaner"), frozenset({("into", ("keyboard",))}))),
    # the part of a fill level is no thing acted on
    ("Keep the tank at least a quarter full.", ("keep", ("tank",), frozenset())),
])
def test_objects_listed_and_fill_levels(parse, text, expected):
    assert [_core(i) for i in parse(text)] == [expected]


@pytest.mark.parametrize("text, expected", [
    ("Hang a lantern at each end of the tent.", ("hang", ("lantern",), frozenset({("at", ("end",))}))),
    ("Put the cold pack at the far end.", ("put", ("pack",), frozenset({("at", ("end",))}))),
    # a bare "at the end" is a time
    ("At the end, add the parsley.", ("add", ("parsley",), frozenset())),
])
def test_at_a_chosen_end_is_a_place(parse, text, expected):
    assert [_core(i) for i in parse(text)] == [expected]


def test_the_verb_close_with_its_object_makes_no_close_to(parse):
    """"close the doors to the garden": the verb is no "close to"; "put it close to the wall" is."""
    (ins,) = parse("Close the doors to the garden.")
    assert ins.verb.lemma == "close" and all(p.word != "close_to" for p in ins.preps)
    (ins,) = parse("Place the lamp close to the wall.")
    assert _core(ins) == ("place", ("lamp",), frozenset({("close_to", ("wall",))}))
