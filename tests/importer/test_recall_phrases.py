"""The verb phrase where the small spaCy model misattaches its parts: particles behind the object,
a modifier read as the object's head, phrases hung on measured or contained stuff, an adverb read
as a landmark, places that say which fixed thing is meant, time windows and frequencies.  Real
spaCy, real WordNet; the sentences are written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from .conftest import core as _core


@pytest.mark.parametrize("text, expected", [
    ("Plug the kettle back in.", ("plug_in", ("kettle",), frozenset())),          # "back" between
    ("Switch the kettle back on.", ("switch_on", ("kettle",), frozenset())),
    ("Hang the jacket back up.", ("hang_up", ("jacket",), frozenset())),
    ("Put the cups back in the cupboard.", ("put_back", ("cup",), frozenset({("in", ("cupboard",))}))),
    ("Put the lid back first.", ("put_back", ("lid",), frozenset())),      # "back" hung on "first"
    ("Turn the gas right down.", ("turn_down", ("gas",), frozenset())),     # how far, between
    ("Pull the drawer all the way out.", ("pull", ("drawer",), frozenset())),       # how far: no particle
])
def test_a_particle_behind_the_object_and_another_particle_joins_when_wordnet_has_the_verb(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_modifier_the_parser_made_the_head_of_the_object_is_no_object(parse):
    """"a cast iron/dobj frying pan/acl": the compound behind is the thing put on the burner."""
    (ins,) = parse("Put a nonstick frying pan on the burner.")
    assert _core(ins) == ("put", ("frying_pan",), frozenset({("on", ("burner",))}))


@pytest.mark.parametrize("text, expected", [
    ("Mix 1 cup of flour with 1 cup of water in a bowl.",
     ("mix", ("flour",), frozenset({("with", ("water",)), ("in", ("bowl",))}))),
    ("Put a bag of rice on the top shelf.", ("put", ("bag",), frozenset({("on", ("shelf",))}))),
    ("Set a jar of honey at the back of the tray.", ("set", ("jar",), frozenset({("at", ("back",))}))),
])
def test_phrases_hung_on_measured_or_contained_stuff_are_the_action_s(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text", ["Cut the apple in half lengthwise.", "Slice the bagel in half horizontally.",
                                  "cut the lemons in half crosswise"])
def test_an_adverb_behind_the_landmark_is_no_landmark(parse, text):
    (ins,) = parse(text)
    assert ("in", ("half",)) in _core(ins)[2]


@pytest.mark.parametrize("text, expected", [
    ("Mop the kitchen and the floor behind the door.", ("mop", ("kitchen", "floor"), frozenset())),
    ("Vacuum the floor under the bed.", ("vacuum", ("floor",), frozenset())),
    ("Scrub the sink under the window.", ("scrub", ("sink",), frozenset())),
])
def test_a_static_place_behind_a_fixed_thing_says_which_thing(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected
    assert ins.objects[-1].preps     # the place is kept on the object


@pytest.mark.parametrize("text, place", [
    ("Put the vase under the window.", ("under", ("window",))),        # a verb that takes a place
    ("Rinse the cups and the plates under the tap.", ("under", ("tap",))),   # cups are no fixed things
])
def test_a_place_of_a_movable_thing_or_of_a_placing_verb_stays_the_action_s(parse, text, place):
    (ins,) = parse(text)
    assert place in _core(ins)[2]


def test_a_time_window_is_the_instruction_s_time(parse):
    (ins,) = parse("Stir the sauce during the last 5 minutes.")
    assert ins.time is not None and (ins.time.value, ins.time.unit) == (5.0, "minute")


@pytest.mark.parametrize("text", ["Stir the soup every few minutes.",
                                  "Shake the basket gently every few minutes so the fries cook evenly."])
def test_how_often_is_no_duration(parse, text):
    (ins,) = parse(text)
    assert ins.time is None


@pytest.mark.parametrize("text, expected", [
    ("Move the stool away from the stove.", ("move", ("stool",), frozenset({("away_from", ("stove",))}))),
    ("Keep the towel away from the burner.", ("keep", ("towel",), frozenset({("away_from", ("burner",))}))),
])
def test_an_adverb_with_its_preposition_is_one_preposition_not_a_particle(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_bare_noun_the_tagger_took_for_an_adverb_is_the_object(parse):
    """"Preheat oven/RB to 220 degrees C": recipes drop the article; "oven" is nothing but a noun."""
    (ins,) = parse("Preheat oven to 220 degrees C.")
    assert _core(ins)[:2] == ("preheat", ("oven",))


@pytest.mark.parametrize("text, expected", [
    ("Season the fish with salt for extra flavor.", ("season", ("fish",), frozenset({("with", ("salt",))}))),
    ("Make a sauce for a savory dish.", ("make", ("sauce",), frozenset())),
    # a verb of seeking keeps what it seeks, or is the phrasal verb WordNet has
    ("Check the pot for steam.", ("check", ("pot",), frozenset({("for", ("steam",))}))),
    ("Look for a ripe avocado.", ("look_for", ("avocado",), frozenset())),
])
def test_a_for_phrase_is_a_purpose_unless_the_verb_seeks_it(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Place the fish on the grill with the skin side down.", ("place", ("fish",), frozenset({("on", ("grill",))}))),
    ("Put the steaks on the tray with the fat side up.", ("put", ("steak",), frozenset({("on", ("tray",))}))),
    ("Serve the fish with the sauce on the side.",
     ("serve", ("fish",), frozenset({("with", ("sauce",)), ("on", ("side",))}))),
    # the parser made the state the landmark, or a participle or an adverb says it of the thing
    ("Let the box dry in the sun with the lid open.", ("let", ("box",), frozenset({("in", ("sun",))}))),
    ("Hang the coat on the door with the zip still open.", ("hang", ("coat",), frozenset({("on", ("door",))}))),
    ("Strap the splint to the leg with the padding running along the inside of the knee.",
     ("strap", ("splint",), frozenset({("to", ("leg",))}))),
    ("Let the hat dry on a towel with the brim upside down.", ("let", ("hat",), frozenset({("on", ("towel",))}))),
    # what the thing lacks is no instrument either
    ("Shape the dough into a ball with no cracks.", ("shape", ("dough",), frozenset({("into", ("ball",))}))),
])
def test_with_and_a_state_is_how_the_thing_lies_not_an_instrument(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Bake in a preheated oven for 10 minutes.", ("bake", (), frozenset({("in", ("oven",))}))),
    ("Sprinkle the pizzas with Mozzarella and Fontina cheeses.", ("sprinkle", ("pizza",), frozenset({("with", ("cheese",))}))),
])
def test_a_noun_the_tagger_took_for_a_verb_is_still_the_landmark(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_pat_of_butter_is_an_amount_of_butter(parse):
    (ins,) = parse("Melt a small pat of butter on the griddle.")
    assert _core(ins) == ("melt", ("butter",), frozenset({("on", ("griddle",))}))
    assert [(q.value, q.unit) for q in ins.quantities] == [(1, "pat")]


@pytest.mark.parametrize("text, expected", [
    # a compound the tagger made a clause ("baking/VBG powder") is still an item of the object list
    ("In a large bowl whisk the flour, baking powder, salt and brown sugar together.",
     ("whisk", ("baking_powder", "brown_sugar", "flour", "salt"), frozenset({("in", ("bowl",))}))),
    # a coordinated phrase is the verb's too
    ("Spread the hummus onto a plate or into a bowl.",
     ("spread", ("hummus",), frozenset({("onto", ("plate",)), ("into", ("bowl",))}))),
    # a word in a hyphenated modifier is no part of a compound ("lemon-garlic sauce" is no garlic sauce)
    ("Make a lemon-garlic sauce.", ("make", ("sauce",), frozenset())),
    # examples are no places; "a number of portions" are portions
    ("Choose a thick fillet, like tuna or salmon steak.", ("choose", ("fillet",), frozenset())),
    ("Slice the fillets into the desired number of portions.", ("slice", ("fillet",), frozenset({("into", ("portion",))}))),
])
def test_lists_coordinated_phrases_hyphens_and_examples(parse, text, expected):
    (ins,) = parse(text)
    assert (ins.verb.lemma, tuple(sorted(o.noun.lemma for o in ins.objects)), _core(ins)[2]) == expected


@pytest.mark.parametrize("text, expected", [
    ("Place pillows neatly on bed.", ("place", ("pillow",), frozenset({("on", ("bed",))}))),   # pillows/VBZ
    ("turn on light.", ("turn_on", ("light",), frozenset())),        # "light": mostly an adjective in WordNet
    ("Wash each dish one at a time with a sponge.", ("wash", ("dish",), frozenset({("with", ("sponge",))}))),
    ("Repeat for the other plates.", ("repeat", (), frozenset({("for", ("plate",))}))),
    ("Put clean dishes in dishrack.", ("put", ("dish",), frozenset({("in", ("dish_rack",))}))),   # written together
])
def test_crowd_sourced_commands(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # a phrasal verb WordNet knows only figuratively is the verb and an adverb
    ("Hang the rag out to dry.", ("hang", ("rag",), frozenset())),
    ("Sweep up the crumbs.", ("sweep", ("crumb",), frozenset())),
    ("Pick up the toys.", ("pick_up", ("toy",), frozenset())),
    # a spoon or pieces of a stuff are an amount of it
    ("Pour a spoon of sugar into the glass.", ("pour", ("sugar",), frozenset({("into", ("glass",))}))),
    ("Place three pieces of ice into the glass.", ("place", ("ice",), frozenset({("into", ("glass",))}))),
    # examples after "including" are no places
    ("Sweep the floor, including under the table.", ("sweep", ("floor",), frozenset())),
])
def test_figurative_phrasal_verbs_amount_words_and_examples(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Spray the mirror with glass cleaner.", ("spray", ("mirror",), frozenset({("with", ("cleaner",))}))),  # lemma "clean"
    ("Scoop the litter box daily.", ("scoop", ("box",), frozenset())),     # "daily" is mostly an adverb
])
def test_a_noun_spacy_lemmatizes_as_an_adjective_and_an_adverb_that_is_also_a_noun(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_an_accented_verb_is_the_wordnet_verb(parse):
    (ins,) = parse("Sauté the onions in olive oil until soft.")
    assert _core(ins) == ("saute", ("onion",), frozenset({("in", ("olive_oil",))}))


@pytest.mark.parametrize("text, amount", [
    ("Preheat the oven to 350 degrees.", (350, "fahrenheit")),     # no scale: an American how-to
    ("Bake at 425° for 10 minutes.", (425, "fahrenheit")),
    ("Heat the oil to 180 degrees C.", (180, "celsius")),
])
def test_a_temperature_without_a_scale_is_fahrenheit_and_no_landmark(parse, text, amount):
    (ins,) = parse(text)
    assert [(q.value, q.unit) for q in ins.quantities] == [amount]
    assert all(o.noun.lemma != "degree" for p in ins.preps for o in p.objects)


def test_an_angle_is_no_temperature(parse):
    (ins,) = parse("Turn the dial 90 degrees to the left.")
    assert all(q.unit not in ("fahrenheit", "celsius") for q in ins.quantities)


@pytest.mark.parametrize("text, expected", [
    ("Water the tomatoes in the evening.", ("water", ("tomato",), frozenset())),
    ("Put the dough in the fridge overnight.", ("put", ("dough",), frozenset({("in", ("fridge",))}))),
])
def test_a_time_of_day_is_no_place(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_way_of_acting_is_no_place_and_a_phrase_counts_once(parse):
    (ins,) = parse("Wipe the glass in a circular motion with newspaper.")
    assert _core(ins) == ("wipe", ("glass",), frozenset({("with", ("newspaper",))}))
    assert len(ins.preps) == 1


@pytest.mark.parametrize("text, expected", [
    ("Dig a hole twice as wide as the root ball.", ("dig", ("hole",), frozenset())),   # a comparison
    ("Fill the tub with 3 to 4 inches of lukewarm water.", ("fill", ("tub",), frozenset({("with", ("water",))}))),
])
def test_comparisons_and_lengths_of_a_stuff(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, verb, duration", [
    ("Simmer for a while.", "simmer", None),          # a vague time is no manner idiom
    ("Freeze for up to 3 months.", "freeze", (3, "month")),
])
def test_a_command_with_only_a_time_stays_a_command(parse, text, verb, duration):
    (ins,) = parse(text)
    assert ins.verb.lemma == verb
    assert (None if ins.time is None else (ins.time.value, ins.time.unit)) == duration


def test_a_manner_idiom_alone_is_still_advice(parse):
    assert parse("Keep in mind that ovens vary.") == ()


def test_at_room_temperature_is_a_condition_not_a_place(parse):
    (ins,) = parse("Thaw at room temperature.")
    assert _core(ins) == ("thaw", (), frozenset())


def test_a_layer_of_a_stuff_is_the_stuff(parse):
    (ins,) = parse("Apply a thin layer of polish with a cloth.")
    assert _core(ins) == ("apply", ("polish",), frozenset({("with", ("cloth",))}))


@pytest.mark.parametrize("text, expected", [
    ("Mash 3 ripe bananas in a large bowl with a fork.",          # mash/NN, bananas/appos
     ("mash", ("banana",), frozenset({("in", ("bowl",)), ("with", ("fork",))}))),
    ("Put the lamp and the books back on the dresser.",           # back/advmod<books
     ("put_back", ("book", "lamp"), frozenset({("on", ("dresser",))}))),
    ("Scrub the soles with a toothbrush.", ("scrub", ("sole",), frozenset({("with", ("toothbrush",))}))),  # spaCy: "sol"
    ("Don't use too much.", ("use", (), frozenset())),
])
def test_objects_particles_and_lemmas_the_small_model_misplaces(parse, text, expected):
    (ins,) = parse(text)
    assert (ins.verb.lemma, tuple(sorted(o.noun.lemma for o in ins.objects)), _core(ins)[2]) == expected


def test_refrigerate_for_up_to_a_day_is_a_duration(parse):
    (ins,) = parse("Refrigerate them for up to a day.")
    assert ins.preps == () and (ins.time.value, ins.time.unit) == (1, "day")


@pytest.mark.parametrize("text, expected", [
    ("Add a bunch of grapes.", ("add", ("grape",), frozenset())),
    ("Let the shoes air dry for 8 to 12 hours.", ("let", ("shoe",), frozenset())),
])
def test_a_bunch_of_grapes_and_air_drying(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_noun_the_parser_made_a_verb_behind_a_noun_heads_the_landmark(parse):
    """"on the door rack/VB": one place, the rack of the door; no command "rack"."""
    (ins,) = parse("put the spices on the door rack")
    assert _core(ins) == ("put", ("spice",), frozenset({("on", ("rack",))}))


@pytest.mark.parametrize("text, expected", [
    ("Take the bathmat off of the bathtub edge.", ("take", ("bath_mat",), frozenset({("off", ("edge",))}))),
    ("Plug in vacuum.", ("plug_in", ("vacuum",), frozenset())),
])
def test_off_of_is_off_and_a_particle_before_a_bare_object(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_command_behind_a_temperature_is_still_read(parse):
    preheat, line = parse("Preheat your oven to 375 degrees and line a muffin tin with paper liners.")
    assert [(q.value, q.unit) for q in preheat.quantities] == [(375, "fahrenheit")]
    assert _core(line) == ("line", ("tin",), frozenset({("with", ("liner",))}))
    assert line.quantities == ()


@pytest.mark.parametrize("text, expected", [
    # the second amount hangs inside the first one's stuff ("baking/VBG soda/dobj and a pinch/conj")
    ("Sprinkle 1 teaspoon of baking soda and a pinch of salt over the rice.",
     ("sprinkle", ("baking_soda", "salt"), frozenset({("over", ("rice",))}))),
    ("Add 2 cups of flour and 1 cup of sugar to the bowl.",
     ("add", ("flour", "sugar"), frozenset({("to", ("bowl",))}))),
    # "over pie/nmod or fresh/conj berries": the first alternative hung on the second's head
    ("Spoon the cream over cake or fresh strawberries.",
     ("spoon", ("cream",), frozenset({("over", ("cake", "strawberry"))}))),
])
def test_coordinated_amounts_and_alternatives_the_parser_hung_inside_a_phrase(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # "the garbage can/MD": a WordNet compound whose last word the tagger took for a modal
    ("put the lid in the trash can and close the door",
     ("put", ("lid",), frozenset({("in", ("trash_can",))}))),
    ("Carry the bag to the garbage can outside.", ("carry", ("bag",), frozenset({("to", ("garbage_can",))}))),
    # "equal parts of": an amount of no measure holds every stuff listed
    ("Fill the jar with equal parts of vinegar and water.",
     ("fill", ("jar",), frozenset({("with", ("vinegar", "water"))}))),
    ("Wipe off as much of the grease as you can with a rag.", ("wipe_off", ("grease",), frozenset({("with", ("rag",))}))),
    # "the glass turntable/JJ/oprd": no adjective to WordNet, so the head of the object
    ("Remove the glass turntable.", ("remove", ("turntable",), frozenset())),
    # "over the walls/pobj, the floor/npadvmod and the ceiling": a list split at its comma
    ("Spread the paint over the walls, the door and the ceiling.",
     ("spread", ("paint",), frozenset({("over", ("wall", "door", "ceiling"))}))),
])
def test_phrases_the_parser_broke_apart_are_whole_again(parse, text, expected):
    assert _core(parse(text)[0]) == expected


def test_a_state_right_behind_the_object_is_no_second_command(parse):
    """"tie the bag shut/VBD/conj": the result of tying, not "shut" as a command of its own."""
    (ins,) = parse("Tie the bag shut.")
    assert _core(ins) == ("tie", ("bag",), frozenset()) and ins.complement.lemma == "shut"
    assert len(parse("Tie the bag and shut the lid.")) == 2


def test_an_adverb_with_an_article_is_the_noun(parse):
    """"iron the back/RB": with its article, the word is the thing (not "move the chair back")."""
    assert _core(parse("Iron the back of the shirt.")[0])[1] == ("back",)


@pytest.mark.parametrize("text, expected", [
    # a sweep over the thing's own positions is a manner (its tool hangs below the range and stays)
    ("Wipe the oven door from top to bottom with a sponge.", ("wipe", ("door",), frozenset({("with", ("sponge",))}))),
    ("Clean the shelves from top to bottom.", ("clean", ("shelf",), frozenset())),
    # (also where the parser hung the "from" on another phrase's landmark)
    ("Fold it in half from top to bottom to make a long strip.", ("fold", (), frozenset({("in", ("half",))}))),
    # things are a real source and goal, articles or not
    ("Move the cups from the table to the sink.",
     ("move", ("cup",), frozenset({("from", ("table",)), ("to", ("sink",))}))),
    ("Pour the water from jug to glass.", ("pour", ("water",), frozenset({("from", ("jug",)), ("to", ("glass",))}))),
])
def test_from_top_to_bottom_is_how_not_where(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, expected", [
    ("Microwave the bowl on high for 5 minutes.", ("microwave", ("bowl",), frozenset({("on", ("high",))}))),
    ("Fold the towel in half twice.", ("fold", ("towel",), frozenset({("in", ("half",))}))),
])
def test_a_setting_or_part_the_tagger_read_as_adjective_or_adverb_is_the_landmark(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, expected", [
    # "9. Put the box back ..., so your cat can find it": parsed with its number, a statement
    ("9. Put the box back in the same spot, so your cat can find it easily.",
     ("put_back", ("box",), frozenset({("in", ("spot",))}))),
    # a numbered heading is cut off whatever follows it
    ("Step 4: While you wait, spray the handle with a disinfectant.",
     ("spray", ("handle",), frozenset({("with", ("disinfectant",))}))),
])
def test_a_list_number_or_numbered_heading_before_the_command_is_no_part_of_it(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, lemma", [
    ("Fill the coffee pot with water.", "coffeepot"),     # WordNet writes the artifact as one word
    ("Spread the table cloth over the table.", "tablecloth"),
    ("Add the pork chops.", "chop"),                      # a food keeps its head
])
def test_two_words_wordnet_writes_as_one_artifact_are_that_thing(parse, text, lemma):
    assert _core(parse(text)[0])[1][0] == lemma


@pytest.mark.parametrize("text, objects", [
    # a list of amounts the parser strung as appositions and conjuncts of each other
    ("Mix 2 cups (480 ml) of warm water, 1/4 cup of vinegar and a few drops of soap in a bucket.",
     ("water", "vinegar", "soap")),
    ("Add 1/2 cup (120 g) of yogurt and the banana.", ("yogurt", "banana")),    # "the banana": a thing of its own
    ("Add the sauce, a mix of tomato and basil.", ("sauce",)),                   # an apposition proper
])
def test_a_recipe_list_of_amounts_is_every_stuff(parse, text, objects):
    assert _core(parse(text)[0])[1] == objects


def test_a_compound_wordnet_has_only_in_the_plural(parse):
    """"coffee grounds": WordNet's coffee_grounds, no "coffee ground"."""
    assert _core(parse("Throw away the used coffee grounds.")[0])[1] == ("coffee_grounds",)


@pytest.mark.parametrize("text, expected", [
    # "to/prep<from sink": the parser hung the goal below the source
    ("Move plates from table to sink.", ("move", ("plate",), frozenset({("from", ("table",)), ("to", ("sink",))}))),
    # a complex preposition behind a landmark is a second relation of the thing, not of the landmark
    ("Place the mat on the floor in front of the bathtub.",
     ("place", ("mat",), frozenset({("on", ("floor",)), ("in_front_of", ("bathtub",))}))),
    ("Put the ring into the small box inside the drawer.", ("put", ("ring",), frozenset({("into", ("box",))}))),
])
def test_a_source_and_goal_or_two_relations_of_the_thing(parse, text, expected):
    assert _core(parse(text)[0]) == expected


def test_the_thing_let_happen_to_when_the_parser_made_it_a_compound(parse):
    """"Don't let the milk/compound boil/VB": the milk is what is let boil."""
    (ins,) = parse("Don't let the milk boil.")
    assert _core(ins) == ("let", ("milk",), frozenset()) and ins.negated and ins.complement.lemma == "boil"


@pytest.mark.parametrize("text, expected", [
    ("Move all chairs out of the way.", ("move", ("chair",), frozenset())),      # a manner
    ("Take the cups out of the cupboard.", ("take", ("cup",), frozenset({("out_of", ("cupboard",))}))),
])
def test_out_of_the_way_is_no_source(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, expected", [
    # a place the parser took for the object of "put on", "put in"
    ("Put on drying rack.", ("put", (), frozenset({("on", ("rack",))}))),
    ("Put in the oven for 20 minutes.", ("put", (), frozenset({("in", ("oven",))}))),
    # clothes are put on, stuff and dishes put in
    ("Put on your gloves.", ("put_on", ("glove",), frozenset())),
    ("Put in 1 cup of strawberries.", ("put_in", ("strawberry",), frozenset())),
    ("Put in the cups.", ("put_in", ("cup",), frozenset())),
])
def test_put_on_a_rack_is_no_putting_on(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, expected", [
    ("Check that the pasta is hot in the middle.", ("check", (), frozenset())),    # what is found out
    ("Put the cups on the shelf above the sink.", ("put", ("cup",), frozenset({("on", ("shelf",))}))),
    ("Store the pan in a cupboard with a paper towel inside to soak up moisture.",
     ("store", ("pan",), frozenset({("in", ("cupboard",))}))),       # "with X inside": how it lies
])
def test_checks_and_descriptions_of_a_landmark(parse, text, expected):
    assert _core(parse(text)[0]) == expected


def test_season_to_taste_keeps_what_it_is_seasoned_with(parse):
    """"Season/NN to taste/VB with salt": the idiom is no clause of its own."""
    assert _core(parse("Season to taste with salt and pepper.")[0]) == (
        "season", (), frozenset({("with", ("salt", "pepper"))}))


@pytest.mark.parametrize("text, expected", [
    ("Wash the sweater by hand.", ("wash", ("sweater",), frozenset())),           # the means, no place
    ("Put lamp by window.", ("put", ("lamp",), frozenset({("by", ("window",))}))),
    ("Spray the mirror with glass cleaner.", ("spray", ("mirror",), frozenset({("with", ("cleaner",))}))),  # cleaner/RBR
])
def test_by_hand_and_a_comparative_that_is_a_noun(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, first", [
    ("Taste and add more salt.", ("taste", (), frozenset())),       # what is added more of is no shared object
    ("Peel and slice the carrots.", ("peel", ("carrot",), frozenset())),
])
def test_coordinated_verbs_share_an_object_but_not_more_of_something(parse, text, first):
    assert _core(parse(text)[0]) == first


@pytest.mark.parametrize("text, lemma", [
    ("Load the dishwaher.", "dishwasher"),     # a dropped letter of a household noun
    ("Sweep the debri into a pile.", "debris"),
    ("Add the quinoa.", "quinoa"),             # a word WordNet lacks is no misspelling of "quinora"
])
def test_a_household_noun_with_a_dropped_letter_is_read_as_that_noun(parse, text, lemma):
    assert _core(parse(text)[0])[1][0] == lemma


@pytest.mark.parametrize("text, expected", [
    ("Vacuum the rug, including under the sofa, around the chairs, and behind the door.",
     ("vacuum", ("rug",), frozenset())),                       # a list of places, all examples
    ("Put everything, including the cups, in the cupboard.", ("put", (), frozenset({("in", ("cupboard",))}))),
])
def test_the_places_an_including_lists_are_examples(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, expected", [
    ("Wipe the seat, the lid and the base with a cloth.",          # "the lid/appos and the base": a list
     ("wipe", ("seat", "lid", "base"), frozenset({("with", ("cloth",))}))),
    ("Fill the box with potting soil.", ("fill", ("box",), frozenset({("with", ("soil",))}))),   # potting/VBG soil/dobj
    ("Lay the sleeve on the board with the seam along the edge.",   # absolute: how it lies
     ("lay", ("sleeve",), frozenset({("on", ("board",))}))),
    ("Wipe the table with a cloth at the end.", ("wipe", ("table",), frozenset({("with", ("cloth",))}))),
    ("Set the bulbs in the tray with the roots below the rim.",     # absolute: where its parts go
     ("set", ("bulb",), frozenset({("in", ("tray",))}))),
])
def test_lists_participle_nouns_and_absolute_with_phrases(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, objects", [
    ("Put the fruit and 8 fresh mint leaves into a pitcher.", ("fruit", "leaf")),   # mint/nsubj leaves/VBZ
    ("fill each glass three-quarters full", ("glass",)),                           # glass/dative
])
def test_objects_the_parser_gave_other_roles(parse, text, objects):
    assert _core(parse(text)[0])[1] == objects


def test_a_noun_in_ing_with_an_adjective_is_the_noun(parse):
    """"of fresh bedding/VBG": the bedding (its own lemma, not "bed"); "for cooking" stays an activity."""
    assert _core(parse("Spread 2 inches of fresh bedding over the floor.")[0]) == (
        "spread", ("bedding",), frozenset({("over", ("floor",))}))


@pytest.mark.parametrize("text, expected", [
    # "a spoonful of filling/VBG", "a thin layer of icing/VBG": a food or a stuff a portion is of
    ("Drop a spoonful of filling onto each square.", ("drop", ("filling",), frozenset({("onto", ("square",))}))),
    ("Cover the cupcakes with a thin layer of icing.", ("cover", ("cupcake",), frozenset({("with", ("icing",))}))),
    # (an activity is no thing: "at the end of baking")
    ("Sprinkle the seeds over the bread at the end of baking.", ("sprinkle", ("seed",), frozenset({("over", ("bread",))}))),
])
def test_a_stuff_in_ing_a_portion_is_of_is_the_noun(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, expected", [
    # a manner phrase ("in pairs") is no goal: the goal in the object's clause is the verb's
    ("Put the boots that are worn every day on the mat, in pairs.", ("put", ("boot",), frozenset({("on", ("mat",))}))),
    # a clause that has its place already ("belong elsewhere") leaves the goal to the verb
    ("Carry the toys that belong elsewhere to the bedroom.", ("carry", ("toy",), frozenset({("to", ("bedroom",))}))),
    # a phrase the parser coordinated with an adverb ("up and out of") is the verb's
    ("Pull the plug straight up and out of the tub.", ("pull", ("plug",), frozenset({("out_of", ("tub",))}))),
    # a phrase the parser hung on a measure of how far ("about 8 inches deep with ...") is the verb's
    ("Dig a hole about 5 inches deep with the shovel.", ("dig", ("hole",), frozenset({("with", ("shovel",))}))),
])
def test_the_goal_the_parser_hung_in_the_object_s_clause_is_the_verb_s(parse, text, expected):
    assert _core(parse(text)[0]) == expected


@pytest.mark.parametrize("text, expected", [
    ("Place the rolls on the tray a little apart from each other.", ("place", ("roll",), frozenset({("on", ("tray",))}))),
    ("Stack the bowls on top of one another.", ("stack", ("bowl",), frozenset())),
])
def test_each_other_and_one_another_are_no_landmarks(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Put the cups in the sink or in the dishwasher.", ("put", ("cup",), frozenset({("in", ("sink", "dishwasher"))}))),
    ("Never stand on a stool or on the top step of a ladder.", ("stand", (), frozenset({("on", ("stool", "step"))}))),
    # the repeated preposition hung below the first phrase ("or with/conj<rubbing", "and on/conj<go")
    ("Wipe the probe with rubbing alcohol or with soap and cool water, then dry it.",
     ("wipe", ("probe",), frozenset({("with", ("rubbing_alcohol", "soap", "water"))}))),
    ("Spray oil on the bolts where they go into the frame and on the hinge.",
     ("spray", ("oil",), frozenset({("on", ("bolt", "hinge"))}))),
    # ... or hung on the verb behind "or"
    ("Clean the cut with a pad soaked in saline or with a mild antiseptic.",
     ("clean", ("cut",), frozenset({("with", ("pad", "antiseptic"))}))),
])
def test_a_preposition_repeated_for_a_second_landmark_is_one_phrase(parse, text, expected):
    ins, *_ = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Cover the tray with a sheet of foil.", ("cover", ("tray",), frozenset({("with", ("foil",))}))),
    ("Wrap the handle with two strips of tape.", ("wrap", ("handle",), frozenset({("with", ("tape",))}))),
    ("Cover the dish tightly with another sheet of foil.", ("cover", ("dish",), frozenset({("with", ("foil",))}))),
    ("Cut off the strips of fat.", ("cut_off", ("strip",), frozenset())),     # the strips themselves
    ("Set two chunks of hickory on the coals.", ("set", ("hickory",), frozenset({("on", ("coal",))}))),
    ("Wear two pairs of rubber gloves.", ("wear", ("glove",), frozenset())),
])
def test_a_sheet_or_strip_of_stuff_behind_a_or_a_number_measures_the_stuff(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, level", [
    ("Fill the kettle about three-quarters full with water.", 0.75),
    ("Fill a large pot 2/3 full with cold water.", 0.6667),
    ("Fill the sink halfway with warm water.", 0.5),
])
def test_a_fill_level_is_the_filling_s_amount_and_the_water_its_filler(parse, text, level):
    """Left in the text, "about three-quarters full with water" derails the parse ("about" a
    preposition, the water the level's); read off like a temperature, the water is what fills."""
    (ins,) = parse(text)
    assert _core(ins)[2] == frozenset({("with", ("water",))})
    assert [(q.value, q.unit) for q in ins.quantities] == [(level, "full")]


def test_no_fill_level_outside_a_filling(parse):
    (ins,) = parse("Soak the racks in a bathtub full of hot water.")
    assert not [q for q in ins.quantities if q.unit == "full"]


def test_pour_in_enough_water_pours_the_water(parse):
    """"in" right behind the verb, before "enough" stuff, is the verb's particle: no place "in water"."""
    (ins,) = parse("Pour in enough water to cover the beans.")
    assert _core(ins) == ("pour", ("water",), frozenset())


@pytest.mark.parametrize("text, expected", [
    ("Stir 2 tablespoons (30 ml) of soy sauce, 1 tablespoon of honey and 1 teaspoon of cornstarch together.",
     ("stir", ("soy_sauce", "honey", "cornstarch"), frozenset())),
    ("Dig a hole about 6 to 8 inches (15 to 20 cm) deep with the trowel.",
     ("dig", ("hole",), frozenset({("with", ("trowel",))}))),
])
def test_a_converted_amount_in_parentheses_leaves_the_amount_phrase_whole(parse, text, expected):
    """Cut out, "(30 ml)" left two spaces in a row, a token the small model hangs anywhere: it parted
    the first amount from the list, and the depth from the tool."""
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_word_seldom_a_noun_behind_the_landmark_is_no_landmark(parse):
    """"to the shelf/compound upright/NN": the books go to the shelf, standing upright."""
    (ins,) = parse("Put the books back on the shelf upright.")
    assert ("on", ("shelf",)) in _core(ins)[2]


@pytest.mark.parametrize("text, expected", [
    ("Pack the carrots tightly into a clean jar with 2 garlic cloves and a few sprigs of fresh dill.",
     ("pack", ("carrot",), frozenset({("into", ("jar",)), ("with", ("garlic_clove", "dill"))}))),
    ("Pack the beets into a clean jar with 2 peeled garlic cloves and a sprig of dill.",
     ("pack", ("beet",), frozenset({("into", ("jar",)), ("with", ("garlic_clove", "dill"))}))),
])
def test_food_packed_in_with_the_things_is_the_action_s_partner_not_a_feature_of_the_jar(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, obj", [("Grind in a little black pepper.", "black_pepper"),
                                       ("Stir in a little chopped dill.", "dill")])
def test_in_before_a_little_food_that_is_a_plant_first_is_a_particle(parse, text, obj):
    """WordNet lists "black pepper" and "dill" as plants first and as foods second; a little of
    them worked in is still stuff, no place "in the pepper"."""
    (ins,) = parse(text)
    assert _core(ins)[1:] == ((obj,), frozenset())


def test_a_particle_between_two_objects_is_the_preposition_of_the_second(parse):
    """"pull the leaves off/prt a head/dobj of lettuce": the leaves come off the lettuce (a head of
    lettuce is lettuce), and "them" is the leaves."""
    first, second = parse("Pull the outer leaves off a head of cabbage and throw them away.")
    assert _core(first) == ("pull", ("leaf",), frozenset({("off", ("cabbage",))}))
    assert _core(second) == ("throw_away", ("leaf",), frozenset())


def test_how_much_at_a_time_is_no_thing_acted_on(parse):
    first, _ = parse("Scrub the tiles a small patch at a time, and rinse the brush often.")
    assert _core(first) == ("scrub", ("tile",), frozenset())


def test_a_compound_the_parser_read_as_a_clause_behind_with_is_one_landmark(parse):
    """"with citrus/nsubj seasoning/VBG salt/dobj": the salt is what is sprinkled on."""
    (ins,) = parse("Sprinkle the potatoes with citrus seasoning salt for a tangy option.")
    assert _core(ins) == ("sprinkle", ("potato",), frozenset({("with", ("salt",))}))


def test_away_from_at_the_end_of_the_object_s_clause_is_where_the_thing_goes(parse):
    (ins,) = parse("Move any chairs that stand in front of the radiator away from the wall.")
    assert _core(ins) == ("move", ("chair",), frozenset({("away_from", ("wall",))}))


@pytest.mark.parametrize("text, expected", [
    # how the thing lies, without a comma: no "breast side" as the thing set down
    ("Set the turkey breast side up in a roasting pan.", ("set", ("turkey",), frozenset({("in", ("pan",))}))),
    # a compound whose first word is the command behind "Never": store_cheese is a cheese
    ("Never store cheese next to the bananas.", ("store", ("cheese",), frozenset({("next_to", ("banana",))}))),
    # a phrasal verb whose usual sense is an action the robot knows, though WordNet files it as social
    ("Shut down the laptop.", ("shut_down", ("laptop",), frozenset())),
])
def test_poses_initial_compounds_and_device_phrasals(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_stuff_word_wordnet_knows_mostly_as_an_adjective_is_still_the_thing_poured(parse):
    (ins,) = parse("Never pour liquid onto the laptop.")
    assert _core(ins) == ("pour", ("liquid",), frozenset({("onto", ("laptop",))}))


@pytest.mark.parametrize("text, expected", [
    ("Lay the jars on a towel on the counter.", ("lay", ("jar",), frozenset({("on", ("towel",)), ("on", ("counter",))}))),
    ("Keep the soup in a sealed container in the fridge.",
     ("keep", ("soup",), frozenset({("in", ("container",)), ("in", ("fridge",))}))),
])
def test_a_second_place_that_is_furniture_or_an_appliance_is_the_action_s_too(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Leave the bread on the board in a warm place for an hour.",
     ("leave", ("bread",), frozenset({("on", ("board",)), ("in", ("place",))}))),
    ("Put the bowl on the counter in a sunny spot.", ("put", ("bowl",), frozenset({("on", ("counter",)), ("in", ("spot",))}))),
    # (a part of the landmark says where on it: the middle of the table)
    ("Put the vase on the table in the middle.", ("put", ("vase",), frozenset({("on", ("table",))}))),
])
def test_a_second_place_that_is_a_place_of_no_thing_is_the_action_s_too(parse, text, expected):
    """"on the board in a warm place": a warm place is no part of the board, so it is where the
    bread is left, as a room would be."""
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # a stuff the thing is held in or under
    ("Wash the grapes in a colander under running water.",
     ("wash", ("grape",), frozenset({("in", ("colander",)), ("under", ("water",))}))),
    ("Clean the nozzle with an old toothbrush in warm water.",
     ("clean", ("nozzle",), frozenset({("with", ("toothbrush",)), ("in", ("water",))}))),
    # a cover over the thing
    ("Leave the dough in a bowl under a clean cloth.",
     ("leave", ("dough",), frozenset({("in", ("bowl",)), ("under", ("cloth",))}))),
    # a room or a building the first place stands in
    ("Hang the rake on a nail in the garage.", ("hang", ("rake",), frozenset({("on", ("nail",)), ("in", ("garage",))}))),
    ("Keep the plant on a windowsill in a cool room.",
     ("keep", ("plant",), frozenset({("on", ("windowsill",)), ("in", ("room",))}))),
])
def test_a_second_place_of_stuff_a_cover_or_a_room_is_the_action_s_too(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    ("Put the jars on the shelf in the pantry.", ("put", ("jar",), frozenset({("on", ("shelf",))}))),
    ("Store the paint on the shelf under the sink.", ("store", ("paint",), frozenset({("on", ("shelf",))}))),
])
def test_a_shelf_s_room_and_a_fixture_above_it_say_which_shelf(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # "to lock it": an infinitive with an object of its own, no "up to" a lock
    ("Push the lever up to lock it.", ("push", ("lever",), frozenset())),
    ("Pull the lever up to open the valve.", ("pull", ("lever",), frozenset())),   # (as the golds write it)
])
def test_an_infinitive_behind_a_particle_is_no_landmark(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_noun_the_model_does_not_know_read_as_an_adjective_of_the_particle_is_the_object(parse):
    """"Pull the dipstick/JJ/amod out/dobj": WordNet knows "dipstick" only as a noun."""
    pulled, wiped, pushed = parse("Pull the dipstick out, wipe it with a rag and push it back in.")
    assert _core(pulled) == ("pull_out", ("dipstick",), frozenset())
    assert _core(wiped) == ("wipe", ("dipstick",), frozenset({("with", ("rag",))}))
    assert [o.noun.lemma for o in pushed.objects] == ["dipstick"]


@pytest.mark.parametrize("text, expected", [
    ("Store the cushions indoors in a shed.", ("store", ("cushion",), frozenset({("in", ("shed",))}))),
    # a quantifier is no adverb of place: "all of the toys" are things taken
    ("Take out the bowl and all of the toys.", ("take_out", ("bowl", "toy"), frozenset())),
])
def test_a_word_wordnet_knows_only_as_an_adverb_is_no_thing_acted_on(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_measure_behind_the_object_that_says_how_deep_is_an_amount_not_a_thing(parse):
    """"spread mulch 3 inches/dobj (8 cm) deep": the inches are how deep, given in two units."""
    (ins,) = parse("Spread mulch about 3 inches (8 cm) deep around the young tree.")
    assert _core(ins) == ("spread", ("mulch",), frozenset({("around", ("tree",))}))
    assert sorted((q.value, q.unit) for q in ins.quantities) == [(3.0, "inch"), (8.0, "centimeter")]


@pytest.mark.parametrize("text, expected", [
    # the parser made "to corner" an infinitive and "right" an adverb: the words still say how it sweeps
    ("Fold the cloth from corner to corner to form a triangle.", ("fold", ("cloth",), frozenset())),
    ("Rub the wax in from side to side until it shines.", ("rub", ("wax",), frozenset())),
    ("Feed the ribbon into the loop from right to left.", ("feed", ("ribbon",), frozenset({("into", ("loop",))}))),
    # two places with no article are a path, not a sweep
    ("Move the pot from stove to sink.", ("move", ("pot",), frozenset({("from", ("stove",)), ("to", ("sink",))}))),
])
def test_from_one_position_to_another_is_a_manner_whatever_the_parse(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # "water back" is a stove's water jacket to WordNet; here "back" is the particle
    ("Turn the water back on.", ("turn_on", ("water",), frozenset())),
    # "a thin coat of oil" is oil ("add a second coat" keeps the coat)
    ("Wipe a thin coat of oil over the hinge.", ("wipe", ("oil",), frozenset({("over", ("hinge",))}))),
    ("Add a second coat.", ("add", ("coat",), frozenset())),
])
def test_particles_are_no_compound_heads_and_a_coat_of_stuff_is_the_stuff(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_little_of_a_compound_stuff_and_a_tool_at_the_end_of_the_landmark_s_of_chain(parse):
    """"Dab a little/JJ/dobj rubbing alcohol/advcl onto the keys of the keyboard with/prep<keyboard a swab"."""
    (ins,) = parse("Dab a little rubbing alcohol onto the keys of the keyboard with a cotton swab.")
    assert _core(ins) == ("dab", ("rubbing_alcohol",), frozenset({("onto", ("key",)), ("with", ("swab",))}))


@pytest.mark.parametrize("text, lemma", [
    ("Put the lid back on.", "put_back"),          # "back" hung on "on": putting it back, no putting on (of clothes)
    ("Switch the kettle back on.", "switch_on"),
    ("Plug the toaster back in.", "plug_in"),
])
def test_of_two_particles_the_phrasal_verb_the_annotators_write_wins(parse, text, lemma):
    (ins,) = parse(text)
    assert ins.verb.lemma == lemma


def test_around_behind_a_goal_s_landmark_says_which_landmark(parse):
    """"into the loop around your neck": the loop that is around the neck, no second place."""
    (ins,) = parse("Push the wide end up into the loop around your wrist from underneath.")
    assert _core(ins) == ("push", ("end",), frozenset({("into", ("loop",))}))


def test_from_right_behind_a_with_landmark_says_which_one(parse):
    """"serve it with the juices from the pan": the pan's juices, no place the serving comes from."""
    _, served = parse("Slice the roast and serve it with the gravy from the tray.")
    assert _core(served) == ("serve", ("roast",), frozenset({("with", ("gravy",))}))


@pytest.mark.parametrize("text, expected", [
    # the rest of the list the parser made a second object, or an apposition of the first
    ("Wipe the crumbs off the table, the chairs and the bench.",
     ("wipe", ("crumb",), frozenset({("off", ("table", "chair", "bench"))}))),
    ("While the car warms up, brush the snow off the roof, the hood and the trunk.",
     ("brush", ("snow",), frozenset({("off", ("roof", "hood", "trunk"))}))),
    # a list of objects stays the objects
    ("Put the cups, the plates and the bowls in the sink.",
     ("put", ("cup", "plate", "bowl"), frozenset({("in", ("sink",))}))),
    # how it is done is no tool: "with a gentle twist"
    ("Pull the weed out slowly with a gentle twist.", ("pull_out", ("weed",), frozenset())),
])
def test_landmark_lists_behind_a_comma_and_manners_behind_with(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # how the thing lies or how it looks: no tool, no partner
    ("Arrange the slices in a greased tin, with a little space between them.",
     ("arrange", ("slice",), frozenset({("in", ("tin",))}))),
    ("Hold the board in the vise with the rough edge of the plank facing up.",
     ("hold", ("board",), frozenset({("in", ("vise",))}))),
    ("Serve the soup in bowls, with a little chopped parsley scattered on top.",
     ("serve", ("soup",), frozenset({("in", ("bowl",))}))),
    # "a cup at a time" is how much at once; the flour behind the particle is the thing
    ("Mix in the flour a cup at a time.", ("mix_in", ("flour",), frozenset())),
])
def test_absolute_with_phrases_and_amounts_at_a_time(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # "to air for an hour": an infinitive, not a place (but "set it to LOW for 2 hours" is a setting)
    ("Leave the jars on the counter to air for an hour.", ("leave", ("jar",), frozenset({("on", ("counter",))}))),
    ("Set the cooker to LOW for 2 hours.", ("set", ("cooker",), frozenset({("to", ("low",))}))),
])
def test_an_infinitive_with_a_duration_behind_to_is_no_landmark(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_manner_phrase_names_no_referent(parse):
    """"lay the beans on the tray in a single layer and put it in the freezer": the tray."""
    _, put = parse("Lay the beans on the baking tray in a single layer and put it in the freezer.")
    assert [o.noun.lemma for o in put.objects] == ["baking_tray"]


@pytest.mark.parametrize("text, expected", [
    ("Don't sand off too much.", ("sand", (), frozenset())),                     # how much, no thing
    ("Snap a row of staples off the strip.", ("snap", ("staple",), frozenset({("off", ("strip",))}))),
    ("Keep a spare stick of staples in the drawer.", ("keep", ("staple",), frozenset({("in", ("drawer",))}))),
    ("Cut out the biscuits with a round cutter.", ("cut_out", ("biscuit",), frozenset({("with", ("cutter",))}))),
])
def test_amount_words_and_phrasal_verbs_annotators_write_joined(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, expected", [
    # the length it is cut to is an amount
    ("Trim the wick to 1/4 inch (6 mm) before you light the candle.", ("trim", ("wick",), frozenset())),
    # a second landmark that "by" describes is no gapped command
    ("scatter about 1 cup (250 g) of grit over the steps and the slope by the shed",
     ("scatter", ("grit",), frozenset({("over", ("step", "slope"))}))),
])
def test_target_lengths_and_landmarks_described_by_a_locative(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_up_to_behind_a_with_landmark_is_no_absolute_phrase(parse):
    """"with hot water up to the line": the water is what fills it ("with the lid up" would be a pose)."""
    (ins,) = parse("Fill the kettle with cold water up to the mark.")
    assert ("with", ("water",)) in _core(ins)[2]


def test_a_locative_behind_an_amount_landmark_is_the_action_s(parse):
    """"fold it in half around the filling": no half is described by "around" (a guard of the rule
    that "around" behind a goal's landmark describes it: "into the loop around your neck")."""
    (ins,) = parse("Fold each tortilla in half around the filling.")
    assert _core(ins) == ("fold", ("tortilla",), frozenset({("in", ("half",)), ("around", ("filling",))}))


@pytest.mark.parametrize("text", ["Leave the dough alone for an hour.", "Brush the crown, but leave the brim alone."])
def test_leaving_a_thing_alone_is_the_phrasal_verb(parse, text):
    assert parse(text)[-1].verb.lemma == "leave_alone"


@pytest.mark.parametrize("text, preps", [
    ("Season the chops on both sides with salt.", {("with", ("salt",))}),
    ("Grill the peppers for 3 minutes on each side.", set()),
    ("Spread the jam on both sides of the bread.", {("on", ("side",))}),    # which sides: a place
])
def test_on_each_or_both_sides_says_how_not_where(parse, text, preps):
    """The golds drop "on both sides" / "on each side" (19 of 22 times): a manner, no landmark."""
    (ins,) = parse(text)
    assert _core(ins)[2] == frozenset(preps)


@pytest.mark.parametrize("text, preps", [
    ("Pull the squeegee down the window in one stroke.", set()),
    ("Run your hand down each leg of the table.", set()),      # "down" the parser made a particle
    ("Run hot water through the filter for a minute.", {("through", ("filter",))}),
    ("Cut small notches along the rim of the lid with scissors.", {("along", ("rim",)), ("with", ("scissors",))}),
    ("Push the thread through the eye of the needle and into the cloth.", {("through", ("eye",)), ("into", ("cloth",))}),
])
def test_the_way_down_or_up_is_no_post_condition_what_a_thing_passes_through_or_along_is(parse, text, preps):
    """The golds never keep "down" or "up": the way there, not where the thing ends up.  What it
    passes through or along is a landmark of its own, as the development sets from dev30 on annotate
    it (59 times; the earlier sets once)."""
    (ins,) = parse(text)
    assert _core(ins)[2] == frozenset(preps)


@pytest.mark.parametrize("text, preps", [
    ("Scrub the mirror with a sponge from the top down.", {("with", ("sponge",))}),
    ("Push the bread out from the inside with a spoon.", {("with", ("spoon",))}),
    ("Gather a strand of hair from the top of your head.", {("from", ("top",))}),     # of the head: a source
    ("Scrape the seeds from its underside.", {("from", ("underside",))}),
])
def test_from_a_position_of_the_thing_says_which_way_not_where_from(parse, text, preps):
    """"from the top down", "from the inside": the golds drop a bare position behind "from" (which
    way the action goes) and keep one that names its whole ("the top of your head")."""
    (ins,) = parse(text)
    assert _core(ins)[2] == frozenset(preps)


@pytest.mark.parametrize("text, preps", [
    ("Keep the brush in its case.", {("in", ("case",))}),       # WordNet's first three cases are no things
    ("Take the parcel to your neighbour.", {("to", ("neighbour",))}),
    ("Check the forecast for your destination.", set()),         # whose forecast, not where it goes
])
def test_a_possessed_landmark_is_a_place_when_it_can_hold_or_receive_the_thing(parse, text, preps):
    (ins,) = parse(text)
    assert _core(ins)[2] == frozenset(preps)


def test_about_the_size_of_a_thing_says_how_big_not_where(parse):
    (ins,) = parse("Pinch off a lump of dough about the size of a walnut.")
    assert _core(ins)[2] == frozenset()


def test_a_goal_hung_at_the_end_of_the_object_s_of_chain_is_the_action_s(parse):
    """"keep a set of keys/pobj in/prep<keys the drawer": the verb takes its thing to a place."""
    (ins,) = parse("Keep a small set of assorted keys in the hall drawer.")
    assert _core(ins)[2] == frozenset({("in", ("drawer",))})


def test_home_behind_a_noun_the_parser_compounded_with_it_is_where_the_thing_goes(parse):
    """"take your rubbish/compound home/dobj": the rubbish is taken; "clean the home" still cleans it."""
    (taken,) = parse("take your rubbish home with you")
    (cleaned,) = parse("Clean the home thoroughly.")
    assert (_core(taken)[1], _core(cleaned)[1]) == (("rubbish",), ("home",))


@pytest.mark.parametrize("text, preps", [
    ("Wait an hour between coats.", set()),
    ("Tuck socks between towels and sheets.", {("between", ("towel", "sheet"))}),
    ("Tuck the socks between the towels and sheets.", {("between", ("towel", "sheet"))}),
    ("Hold the thread between two fingers.", {("between", ("finger",))}),
])
def test_between_a_bare_plural_says_when_not_where(parse, text, preps):
    """The golds keep "between the towels", "between two fingers" and drop "between coats", "between
    washes": a bare plural is the gap between repetitions, a time."""
    (ins,) = parse(text)
    assert _core(ins)[2] == frozenset(preps)


def test_a_place_hung_on_the_state_a_thing_is_brought_to_is_the_action_s(parse):
    """"to a simmer in/prep<simmer a small saucepan": a state has no place; the saucepan is where it happens."""
    bring, _ = parse("Bring the milk, the sugar and the vanilla to a simmer in a small saucepan, then take the pan off the heat.")
    assert _core(bring)[2] == frozenset({("to", ("simmer",)), ("in", ("saucepan",))})


@pytest.mark.parametrize("text, preps", [
    ("Loop the twine once around the post and knot it.", {("around", ("post",))}),
    ("Once in the jar, cover the jam with a lid.", {("with", ("lid",))}),
])
def test_once_before_a_phrase_says_how_often_unless_a_comma_makes_it_a_condition(parse, text, preps):
    """"wind the cord once around the handle": one turn round it; "once in the jar, ..." is the condition."""
    ins = parse(text)[0]
    assert _core(ins)[2] == frozenset(preps)


@pytest.mark.parametrize("text, preps", [
    ("Lay a ring of stones around the fire pit.", {("around", ("fire_pit",))}),
    ("Set the corner of a towel between the pots.", {("between", ("pot",))}),
])
def test_a_place_around_or_between_hung_at_the_end_of_the_object_s_of_chain_is_where_it_goes(parse, text, preps):
    """"lay a ring of stones/pobj around/prep<stones the pit": the ring goes around the pit."""
    ins = parse(text)[0]
    assert _core(ins)[2] == frozenset(preps)


def test_a_noun_wordnet_lacks_still_heads_its_phrase_when_it_is_built_as_a_noun(parse):
    """"a fabric protectant": WordNet has no protectant, but the phrase names one, not the fabric."""
    (ins,) = parse("Spray a fabric protectant over the cushions.")
    assert _core(ins) == ("spray", ("protectant",), frozenset({("over", ("cushion",))}))


@pytest.mark.parametrize("text, objects", [
    ("Pour 2 cups (480 ml) of chicken stock, white wine or water into the pot.", ("chicken_stock", "white_wine", "water")),
    ("Add a teaspoon of salt and the pepper to the pot.", ("salt", "pepper")),
])
def test_every_stuff_listed_behind_one_amount_is_acted_on_once(parse, text, objects):
    """"2 cups of stock/pobj, wine/conj or water": the amount is of any of them, and each is poured."""
    ins = parse(text)[0]
    assert sorted(_core(ins)[1]) == sorted(objects)


@pytest.mark.parametrize("text, preps", [
    ("Whisk the honey into 2 cups of hot water.", {("into", ("water",))}),
    ("Pour the coffee into a mug of hot milk.", {("into", ("mug",))}),
])
def test_a_numbered_measure_is_no_container_the_stuff_it_measures_is_the_place(parse, text, preps):
    """"into 2 cups of water": the water the honey goes into; "into a mug of milk" is the mug."""
    ins = parse(text)[0]
    assert _core(ins)[2] == frozenset(preps)


@pytest.mark.parametrize("text, preps", [
    ("Inspect the seal on the lid.", frozenset()),
    ("Check the batteries on the shelf.", frozenset()),
    ("Read the temperature on the gauge.", frozenset({("on", ("gauge",))})),
])
def test_on_behind_the_object_of_a_check_says_which_thing_is_checked(parse, text, preps):
    """"check the date on the carton": which date; what is read "on the display" is read there."""
    ins = parse(text)[0]
    assert _core(ins)[2] == preps


def test_a_plural_the_parser_made_the_verb_of_a_clause_behind_the_command_is_its_object(parse):
    """"tear the basil/nsubj leaves/VBZ/ccomp over the soup": the leaves are torn over it."""
    (alone,) = parse("Tear the basil leaves over the top.")
    _, tear = parse("Take the pot off the heat and tear the basil leaves over the soup.")
    assert (_core(alone), _core(tear)) == (("tear", ("leaf",), frozenset({("over", ("top",))})),
                                           ("tear", ("leaf",), frozenset({("over", ("soup",))})))


def test_a_body_part_rested_on_a_place_is_placed_there_and_on_top_of_is_no_particle():
    """"rest your hand on top of the lid" places the hand ("relax your shoulders" stays advice);
    "on" of "on top of" makes no "rest_on"."""
    from app.importer.service import StepText, get_importer

    rest, relax = get_importer().import_steps("hands", [StepText("Rest your hand on top of the lid."),
                                                        StepText("Relax your shoulders.")],
                                              require_instructions=False).steps
    assert [_core(i) for i in rest.instructions] == [("rest", ("hand",), frozenset({("on_top_of", ("lid",))}))]
    assert relax.instructions == ()


@pytest.mark.parametrize("text, objects", [
    ("Put the cake on a tray and bake it for 20 minutes, until the top puffs slightly and the middle feels soft.",
     [("put", ("cake",)), ("bake", ("cake",))]),
    ("Warm the stew gently and don't boil it, or the color fades.", [("warm", ("stew",)), ("boil", ("stew",))]),
    ("Warm the stew gently and don't boil it, or the meat toughens.", [("warm", ("stew",)), ("boil", ("stew",))]),
])
def test_a_clause_of_its_own_behind_the_object_list_adds_no_object(parse, text, objects):
    """"and the middle feels/VBZ soft": a verb with its predicate, no plural "feels"; "or the color
    fades/NNS/conj" behind a later verb is no item of the first verb's list, nor is "the meat/compound
    toughens/NNS", a verb WordNet has no noun for."""
    assert [(i.verb.lemma, _core(i)[1]) for i in parse(text)] == objects


def test_a_grind_or_a_sprinkling_of_a_stuff_is_the_stuff_with_no_amount(parse):
    """"a good grind of pepper": the pepper is stirred in; a grind is no measure the gold records."""
    (ins,) = parse("Stir in a pinch of sugar and a grind of black pepper.")
    assert _core(ins)[1] == ("sugar", "black_pepper") and all(q.unit != "grind" for q in ins.quantities)


@pytest.mark.parametrize("text, landmark", [
    ("Throw the peels on the compost heap.", "compost_heap"),
    ("Warm the milk to body temperature.", "body_temperature"),
])
def test_a_two_noun_compound_wordnet_has_is_one_word_whatever_its_sense(parse, text, landmark):
    """GOLD_FORMAT: the WordNet compound where one exists -- a compost heap is a group in WordNet, a
    body temperature an attribute, and each is one landmark."""
    (ins,) = parse(text)
    assert [o.noun.lemma for p in ins.preps for o in p.objects] == [landmark]


@pytest.mark.parametrize("text, preps", [
    ("Stir the sugar into the milk in a saucepan.", {("into", ("milk",)), ("in", ("saucepan",))}),
    ("Wash the towels in warm water on the gentle setting.", {("in", ("water",)), ("on", ("setting",))}),
    ("Put the spoons into the box on the shelf.", {("into", ("box",))}),
])
def test_a_place_behind_a_stuff_is_the_action_s_not_the_stuff_s(parse, text, preps):
    """"into the milk in a saucepan": milk is in no place of its own, the stirring happens in the pan;
    "into the box on the shelf" says which box."""
    (ins,) = parse(text)
    assert _core(ins)[2] == frozenset(preps)


@pytest.mark.parametrize("text, expected", [
    ("Layer the cookies between sheets of wax paper in the tin.",
     ("layer", ("cookie",), frozenset({("between", ("wax_paper",)), ("in", ("tin",))}))),
    ("Pipe lengths of dough into the hot oil.", ("pipe", ("dough",), frozenset({("into", ("oil",))}))),
    ("Lift the strips of skin off the fish.", ("lift", ("strip",), frozenset({("off", ("fish",))}))),
])
def test_bare_plural_sheets_or_lengths_of_a_stuff_measure_the_stuff(parse, text, expected):
    """"between sheets of wax paper", "lengths of dough": the stuff, as "a sheet of foil" is foil;
    "the strips of skin" are the strips."""
    (ins,) = parse(text)
    assert _core(ins) == expected


@pytest.mark.parametrize("text, lemmas", [
    ("Peel the carrots with a vegetable peeler.", ("carrot", "peeler")),
    ("Step 10: Peel off the thin brown skin with a vegetable peeler if you want clean white pieces, then grate it.",
     ("skin", "peeler")),
    ("Rinse the pliers.", ("pliers",)),
])
def test_a_noun_in_er_keeps_its_own_lemma_not_the_verb_spacy_reads_in_it(parse, text, lemmas):
    """Where the tagger reads a verb in the noun, its lemma is the verb's ("peel"); WordNet has the noun
    "peeler" (and "pliers" stays a plural tool)."""
    first = parse(text)[0]
    words = tuple(o.noun.lemma for o in [*first.objects, *(x for p in first.preps for x in p.objects)])
    assert words == lemmas


@pytest.mark.parametrize("text, expected", [
    # a clause set off by a comma comments on the thing: the machines are no place of the using
    ("Don't use a marker, which smears in the damp air.", ("use", ("marker",), frozenset())),
    # (a clause without the comma still gives a placing verb its goal)
    ("Put the toys your child has outgrown in a box.", ("put", ("toy",), frozenset({("in", ("box",))}))),
])
def test_a_comment_on_the_object_gives_the_action_no_place(parse, text, expected):
    assert _core(parse(text)[0]) == expected


def test_under_running_water_is_a_place_even_when_the_next_command_hangs_on_running(parse):
    """"under running/VBG/pcomp water/dobj and peel/conj<running ...": the water is the landmark."""
    scrub, peel = parse("Scrub the carrots under running water and peel off the thin skin.")
    assert _core(scrub) == ("scrub", ("carrot",), frozenset({("under", ("water",))}))
    assert _core(peel)[:2] == ("peel_off", ("skin",))
