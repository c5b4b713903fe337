"""Pronoun resolution (``app/importer/coref.py``) on real spaCy parses, WordNet and the ontology:
number, recency, role and what the pronoun's verb wants decide between all earlier things.

The sentences are written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from app.importer import coref
from app.importer.service import get_importer


@pytest.fixture(scope="module")
def parser():
    return get_importer().parser


def _referent(parser, text, ante=None, at=-1, slot="object"):
    """The (lemma, coref) pairs the pronoun of instruction ``at`` became, as object or landmark."""
    ins = parser.parse_step(text, ante).instructions[at]
    objs = ins.objects if slot == "object" else next(p.objects for p in ins.preps if p.word == slot)
    return [(o.noun.lemma, o.coref) for o in objs if o.coref]


@pytest.mark.parametrize("text, slot, expected", [
    # selectional fit outweighs the object's role: one fills a container, not the juice
    ("Pour the juice into a jug and fill it to the top.", "object", ["jug"]),
    # number: "it" is no group of plates and cups; and one closes what opens
    ("Put the plates and the cups in the dishwasher and close it.", "object", ["dishwasher"]),
    # water poured into the kettle is held by it: what is put on the stove is the kettle
    ("Pour two cups of water into the kettle and put it on the stove.", "object", ["kettle"]),
    # a plural pronoun takes the whole coordinated group
    ("Take the forks and the knives out of the drawer and dry them with a towel.", "object", ["fork", "knife"]),
    # "them" in a gapped clause: the plural eggs, not the bowl
    ("Put three eggs in the bowl and the spoon next to them.", "next_to", ["egg"]),
    # a device is what is switched on, not the bread in it, nor the pot on the stove
    ("Put the bread in the toaster and switch it on.", "object", ["toaster"]),
    ("Put the pot on the stove and turn it on.", "object", ["stove"]),
    # "it" is no plural: the tray, though the cups were acted on
    ("Put the cups on the tray and carry it to the table.", "object", ["tray"]),
    # a landmark pronoun is never its own instruction's object, and "in it" wants a container
    ("Take the chicken out of the bag and put the vegetables in it.", "in", ["bag"]),
    ("Open the oven and put the tray in it.", "in", ["oven"]),
    # a thing laid in it goes into the pan that holds the butter, not into the butter
    ("Melt the butter in a wide pan and lay the fish fillets in it.", "in", ["pan"]),
    ("Warm a little oil in the wok and arrange the prawns in it.", "in", ["wok"]),
    # one pours into a strainer set over a pot, and fries in the fat just melted
    ("Set the colander over the pot and pour the broth into it.", "into", ["colander"]),
    ("Melt the butter in a small skillet and fry the mushrooms in it.", "in", ["butter"]),
    # a piece or a part is a thing one lays like any other, not the glue it was dipped in
    ("Dip a strip in the glue and lay it across the crack.", "object", ["strip"]),
    # recency and role still win where nothing speaks against them
    ("Take the cup out of the cupboard and put it on the table.", "object", ["cup"]),
    ("Pick up the plate and wipe it.", "object", ["plate"]),
    ("Take the milk out of the fridge and put it on the table.", "object", ["milk"]),   # a carton, no poured stuff
    ("Melt the chocolate in a bowl and pour it over the cake.", "object", ["chocolate"]),
    # a thing named ahead of the verb, in a leading clause
    ("When the cookies are cool, put them in a jar.", "object", ["cookie"]),
])
def test_the_pronoun_takes_the_best_scored_candidate(parser, text, slot, expected):
    assert _referent(parser, text, slot=slot) == [(lemma, True) for lemma in expected]


def test_a_leading_clause_is_nearer_than_the_previous_step(parser):
    before = parser.parse_step("Boil the noodles.")
    assert _referent(parser, "If you want cheese, sprinkle it over the pasta.", before.antecedent) == [("cheese", True)]


def test_what_a_leading_clause_s_verb_acts_on_outranks_its_subject(parser):
    assert _referent(parser, "If the dog ignores the ball for an hour, take it away and try again.", at=0) == [("ball", True)]


@pytest.mark.parametrize("text", [
    "Leftover pancakes keep well; wrap them in foil and chill them.",
    "Leftover dumplings freeze well. Spread them on a tray and freeze them.",
])
def test_a_statement_before_the_command_names_a_thing_in_view(parser, text):
    """The statement's subject is nearer than the lid the step before acted on."""
    before = parser.parse_step("Close the lid.")
    assert _referent(parser, text, before.antecedent, at=0) == _referent(parser, text, before.antecedent) != []
    assert _referent(parser, text, before.antecedent)[0][0] in ("pancake", "dumpling")


def test_a_place_named_in_a_command_not_yet_read_is_less_likely_than_its_thing(parser):
    """The parser made the closing "don't soak it" the root, so the commands before it are not
    built when its pronoun is resolved; of the words they name, the mat is a thing, the deck a place
    (what "for" names is no place: "For a runny egg, flip it")."""
    before = parser.parse_step("Close the lid.")
    assert _referent(parser, "unroll the mat on the deck and spray it lightly, don't soak it", before.antecedent) \
        == [("mat", True)]


@pytest.mark.parametrize("text, expected", [
    ("6. Keep them crisp. Lay the fried wontons on a wire rack as they come out of the oil.", [("wonton", True)]),
    ("8. Let them cool in the tin. Leave the muffins inside for ten minutes with the oven door open.", [("muffin", True)]),
])
def test_the_pronoun_of_a_short_summary_names_the_thing_its_details_name(parser, text, expected):
    """A step's short first sentence sums up its details: "them" is the wontons named next, not the
    lid of the step before."""
    before = parser.parse_step("Close the lid.")
    assert _referent(parser, text, before.antecedent, at=0) == expected


@pytest.mark.parametrize("text, expected", [
    ("Trim the fat off the lamb, rub it with oil and put it in the pan.", [("lamb", True)]),
    ("Peel the skin off the mango and slice it thinly.", [("mango", True)]),
])
def test_what_is_trimmed_or_peeled_off_a_thing_is_waste_and_the_thing_is_the_referent(parser, text, expected):
    assert _referent(parser, text) == expected


@pytest.mark.parametrize("text, expected", [
    ("Lift the prawns out of the marinade, shake off the extra and roll them in the crumbs.", [("prawn", True)]),
    ("Take the squid out of the milk, shake off the excess and drop it in the flour.", [("squid", True)]),
])
def test_what_is_shaken_off_without_saying_off_what_is_waste(parser, text, expected):
    """"shake off the extra" names no thing to go on with: "them" is what it was shaken off."""
    assert _referent(parser, text) == expected


def test_the_pronoun_of_a_summary_that_lets_a_stuff_rise_names_the_stuff_its_details_name(parser):
    """"Let it rise" lets the dough rise, though dough has no shape of its own (only a summary that
    fills something skips a stuff: "Fill it with soil. Shovel in the topsoil")."""
    text = "3. Let it rise. Put the dough in a greased bowl and cover the bowl with a cloth."
    assert _referent(parser, text, parser.parse_step("Close the lid.").antecedent, at=0) == [("dough", True)]
    assert _referent(parser, "3. Fill it with soil. Shovel in the topsoil and press it down.",
                     parser.parse_step("Set the pot on the bench.").antecedent, at=0) == [("pot", True)]


@pytest.mark.parametrize("text, expected", [
    # a portion of a stuff added is no thing the summary tastes
    ("4. Taste it before you serve it. Add a pinch of sugar if it is too sharp.", [("soup", True)]),
    ("4. Taste it. Stir in a little more oil if it seems dry.", [("soup", True)]),
    # nor is what the summary's verb is: one waters no water
    ("4. Water it well. Pour 2 gallons of water around the base of the pot.", [("soup", True)]),
])
def test_a_summary_s_pronoun_names_no_portion_of_a_stuff_its_details_add(parser, text, expected):
    before = parser.parse_step("Ladle the soup into a bowl.").antecedent
    assert _referent(parser, text, before, at=0) == expected


def test_a_stuff_stirred_is_no_seasoning_absorbed_by_what_came_before(parser):
    """"stir the sauce": the sauce is stirred, not added to anything, so "let it cool" lets the sauce
    cool ("stir in the salt and let it cool" still lets no salt cool)."""
    text = "Set the pan over low heat, stir the sauce until the lumps melt and let it cool."
    assert _referent(parser, text) == [("sauce", True)]
    assert _referent(parser, "Pour the cream into the pot, stir in the salt and let it cool.") == [("cream", True)]


def test_the_previous_step_is_the_candidate_when_the_step_names_nothing(parser):
    before = parser.parse_step("Wash the apples in the sink.")
    assert _referent(parser, "Dry them with a towel.", before.antecedent) == [("apple", True)]


@pytest.mark.parametrize("pronoun, expected", [
    ("them", [("spoon", True), ("fork", True)]),     # the previous step's coordinated objects, all
    ("it", [("drawer", True)]),                      # "it" is no group and no plural: the one singular thing
])
def test_them_in_the_next_step_names_all_the_things_the_previous_one_acted_on(parser, pronoun, expected):
    before = parser.parse_step("Take the spoons and the forks out of the drawer.")
    assert _referent(parser, f"Put {pronoun} on the tray.", before.antecedent) == expected
    assert all(not o.group for o in parser.parse_step(f"Put {pronoun} on the tray.", before.antecedent)
               .instructions[0].objects)      # the group is the antecedent's only, never an output's


@pytest.mark.parametrize("step, pronoun, expected", [
    # the colander was named last, but "them" wants a plural: the seeds, acted on before it
    ("Rinse the seeds in a colander and shake the colander well.", "Spread them out on a towel.", "seed"),
    # and "it" wants a singular: the pot, though the potatoes were acted on last
    ("Fill the pot with water and drop the potatoes into the sink.", "Put it on the stove.", "pot"),
])
def test_a_pronoun_of_the_next_step_may_name_any_thing_the_previous_step_named(parser, step, pronoun, expected):
    before = parser.parse_step(step)
    assert _referent(parser, pronoun, before.antecedent, at=0) == [(expected, True)]


def test_the_referent_keeps_no_amount_of_its_antecedent(parser):
    (put,) = [i for i in parser.parse_step("Pour 2 cups of water into the pot and set it on the stove.").instructions
              if i.verb.lemma == "set"]
    assert [(o.noun.lemma, o.coref, o.quantity) for o in put.objects] == [("pot", True, None)]


def test_every_kind_and_verb_of_the_table_is_known_to_the_ontology_or_wordnet():
    from app.kb.ontology import load_ontology
    from app.kb.wordnet import get_wordnet

    onto, wn = load_ontology(), get_wordnet()
    table = coref.rules()
    assert table, "coref.tsv has rows"
    for rule in table:
        for verb in rule.verbs:
            assert wn.synset(verb).pos() == "v", verb
        for kind in tuple(k for k in rule.wants + rule.avoids if k != "content"):
            assert onto.has_class(kind) or wn.synset(kind).pos() == "n", kind


def test_them_names_a_plural_thing_that_wordnet_files_as_a_quantity(parse):
    """"chunks" are a quantity in WordNet's first senses, still the thing put and covered."""
    _put, cover = parse("Put the chunks in a pot and cover them with water.")
    assert [o.noun.lemma for o in cover.objects] == ["chunk"]


def test_a_mass_noun_tagged_plural_is_still_it(parse):
    """"broccoli/NNS" has no plural ending: "it" may name it; tossing wants the food, not its bowl."""
    _move, toss = parse("Move the broccoli to a bowl and toss it with butter.")
    assert [o.noun.lemma for o in toss.objects] == ["broccoli"]


def test_a_pronoun_names_what_came_before_it_in_reading_order(parse):
    """The parser builds "zip" (the root) before "close"; "it" after them is still the suitcase."""
    *_, weigh = parse("Close the lid, zip the suitcase shut and weigh it on the scale.")
    assert [o.noun.lemma for o in weigh.objects] == ["suitcase"]


def test_after_filling_something_it_names_what_it_was_filled_with_when_poured_or_boiled(parse):
    _fill, bring = parse("Fill the pot with water and bring it to a boil.")
    assert [o.noun.lemma for o in bring.objects] == ["water"]
    _take, pour = parse("Take the pan off the stove and pour it over the rice.")
    assert [o.noun.lemma for o in pour.objects] == ["pan"]     # nothing was filled: the thing acted on


def test_a_thing_a_leading_clause_names_is_what_the_commands_after_it_act_on(parser):
    """"If the lamp has a paper shade, lift it off and set it on the bed": the shade, though the
    sentence is cut into its two commands and the clause commands nothing itself."""
    step = parser.parse_step("If the lamp has a paper shade, lift it off and set it on the bed.", None)
    assert [[(o.noun.lemma, o.coref) for o in i.objects] for i in step.instructions] == [[("shade", True)]] * 2
    # ("unscrew/JJ" opens the sentence's second piece: the clause is read apart from its commands)
    step = parser.parse_step("If the heater has a dust filter, unscrew it and rinse it under the tap.", None)
    assert [[(o.noun.lemma, o.coref) for o in i.objects] for i in step.instructions] == [[("filter", True)]] * 2


@pytest.mark.parametrize("text, expected", [
    ("If there is a drip tray underneath, lift that out too.", [("tray", True)]),
    ("Rinse the small brushes and dry those too.", [("brush", True)]),
])
def test_a_demonstrative_standing_alone_is_a_pronoun(parser, text, expected):
    assert _referent(parser, text) == expected


def test_a_demonstrative_for_a_fact_names_no_thing(parser):
    assert not any(i.objects for i in parser.parse_step("Keep that in mind.", None).instructions)


def test_a_plural_compound_is_still_them(parser):
    """"ice cubes" is one WordNet word (ice_cube), and still plural: the bowl is no "them"."""
    assert _referent(parser, "Fill the bowl with ice cubes and set the bottle on them.", slot="on") == [("ice_cube", True)]


@pytest.mark.parametrize("text, expected", [
    ("Roll up the loose cables and fasten each one with a clip.", [("cable", True)]),
    ("Pour the soup into bowls and top each one with cream.", [("bowl", True)]),
    ("Sort the apples on the counter and set aside any that are bruised.", [("apple", True)]),
    ("Check the eggs and throw away those that float.", [("egg", True)]),
    ("Wash the potatoes and cut the big ones in half.", [("potato", True)]),
    ("Slice the lemon into wedges and put one on each glass.", [("wedge", True)]),    # a bare "one"
])
def test_each_one_and_any_that_name_the_plural_thing_in_view(parser, text, expected):
    assert _referent(parser, text) == expected


@pytest.mark.parametrize("text, expected", [
    ("If soapy water still sits on the tray, scrub it again.", [("tray", True)]),
    ("Soak the sponge in the hot water and squeeze it hard.", [("sponge", True)]),
    ("Dip the rag in the warm water and wring it out.", [("rag", True)]),
])
def test_what_is_cleaned_or_squeezed_is_no_liquid(parser, text, expected):
    assert _referent(parser, text) == expected


def test_a_phrase_behind_a_pronoun_is_the_action_s_not_which_thing(parser):
    """"water the herbs in their pots" says which herbs; "leave it in its box" cannot: "it" names
    its thing already, so the box is where it is left."""
    ins = parser.parse_step("Take the cheese out of the fridge, but leave it in its wrapper.", None).instructions[-1]
    assert ins.verb.lemma == "leave" and [o.noun.lemma for o in ins.objects] == ["cheese"]
    assert [(p.word, [o.noun.lemma for o in p.objects]) for p in ins.preps] == [("in", ["wrapper"])]


def test_what_is_sealed_is_the_container_not_what_was_poured_into_it(parser):
    assert _referent(parser, "Pour the soup into a jar and seal it.") == [("jar", True)]


def test_a_thing_named_by_it_is_singular_for_a_later_each_one(parser):
    """"Ladle it into mugs and garnish each one": what "it" named (the soup of the step before) is
    one thing, so "each one" is the mugs."""
    ante = parser.parse_step("Heat the soup gently.").antecedent
    ins = parser.parse_step("Ladle it into mugs and garnish each one with a sprig of parsley.", ante).instructions[-1]
    assert [(o.noun.lemma, o.coref) for o in ins.objects] == [("mug", True)]


def test_what_is_brought_to_a_boil_is_the_liquid_not_the_salt_added_to_it(parser):
    text = "Pour the stock into a large pot, add a pinch of salt and bring it to a boil."
    assert _referent(parser, text) == [("stock", True)]


def test_a_side_of_a_thing_is_less_likely_the_referent_than_the_thing(parser):
    """"Brush the tops with the egg ... Cool them": the rolls, not their tops."""
    ante = parser.parse_step("Place the rolls on the tray and brush the tops with the egg mixture.").antecedent
    ins = parser.parse_step("Cool them on a wire rack for a few minutes and serve them with butter.", ante).instructions[0]
    assert [(o.noun.lemma, o.coref) for o in ins.objects] == [("roll", True)]


def test_the_outside_of_a_thing_is_less_likely_the_referent_than_the_thing(parser):
    """"Wipe the outside of the kettle ... never put it in the sink": the kettle."""
    text = "Wipe the outside of the kettle with a soft cloth, but never put it in the sink."
    assert _referent(parser, text) == [("kettle", True)]


def test_one_after_an_article_and_adjective_stands_for_a_thing_of_the_kind(parser):
    """"over the left one": another corner; "mist a dry one": a towel like the one just named."""
    (ins,) = parser.parse_step("Fold the top corner over the bottom one.").instructions
    assert [(o.noun.lemma, o.coref) for o in ins.preps[0].objects] == [("corner", True)]
    ins = parser.parse_step("Take the towel out of the dryer while it is damp, or mist a dry one with water.").instructions[-1]
    assert [(o.noun.lemma, o.coref) for o in ins.objects] == [("towel", True)]


def test_one_after_a_thing_not_described_is_of_a_kind_named_before(parser):
    """"push the straw into the widest one": one of the holes found before, no second straw (and
    "one" of several things names no plural)."""
    *_, push = parser.parse_step("Find the three holes in the lid and push the straw into the widest one.").instructions
    assert [(o.noun.lemma, o.coref) for o in push.preps[0].objects] == [("hole", True)]


def test_what_each_one_named_is_one_thing_for_a_later_it(parser):
    """"fill each one with soup, squeeze out the air and seal it": each bag, sealed one at a time."""
    text = "If you use jars, fill each one with hot jam and seal it."
    assert _referent(parser, text) == [("jar", True)]


def test_the_other_half_is_less_likely_the_referent_than_the_whole(parser):
    ante = parser.parse_step("Turn the napkin over and iron the other half.").antecedent
    ins = parser.parse_step("Unfold it and lay it on the table.", ante).instructions[0]
    assert [(o.noun.lemma, o.coref) for o in ins.objects] == [("napkin", True)]


def test_the_first_half_of_a_hyphenated_predicate_is_no_thing(parser):
    """"Let it air-dry": the blouse dries; "air" is how, not a second thing let dry."""
    ante = parser.parse_step("Rinse the blouse.").antecedent
    (ins,) = parser.parse_step("Let it air-dry until you are sure it is clean.", ante).instructions
    assert [(o.noun.lemma, o.coref) for o in ins.objects] == [("blouse", True)]


def test_what_is_sprinkled_is_the_food_the_butter_was_spread_over(parser):
    text = "Spread the butter over the warm toast and sprinkle it with cinnamon."
    assert _referent(parser, text) == [("toast", True)]


def test_what_is_held_is_the_thing_a_little_stuff_was_put_on(parser):
    """"Put a little toothpaste on the brush and hold it": the brush holds the toothpaste now."""
    text = "Put a little glue on the stick and hold it upright."
    assert _referent(parser, text) == [("stick", True)]


def test_what_is_squeezed_is_the_bag_the_mixture_was_poured_into_and_kept_milk_stays_milk(parser):
    assert _referent(parser, "Pour the puree into the cloth bag and squeeze it gently.") == [("bag", True)]
    assert _referent(parser, "Pour the juice into a glass bottle and keep it in the fridge.") == [("juice", True)]


def test_the_other_one_is_no_other_of_the_instruction_s_own_object(parser):
    """"Move the brush over the stain with the other one": a thing named before, not a second brush
    (which "the left one" would be: "fold the right corner over the left one")."""
    ante = parser.parse_step("Hold the fabric taut with one hand.").antecedent
    ins = parser.parse_step("Move the brush over the stain with the other one.", ante).instructions[0]
    tools = [(o.noun.lemma, o.coref) for p in ins.preps if p.word == "with" for o in p.objects]
    assert tools and tools[0][1] and tools[0][0] != "brush"


def test_them_after_a_list_named_in_a_leading_clause_is_every_thing_of_the_list(parse):
    """"If the fence has gaps or holes, fill them": the gaps and the holes, not the gaps alone."""
    filled, sanded = parse("If the fence has gaps or holes, fill them with putty and sand them once it is dry.")
    assert sorted(o.noun.lemma for o in filled.objects) == ["gap", "hole"]
    assert sorted(o.noun.lemma for o in sanded.objects) == ["gap", "hole"]
    assert all(o.coref for o in filled.objects)


def test_a_substitute_tool_is_the_tool_named_before_not_another_of_the_thing_worked_on(parse):
    """"wipe it with the damp cloth, then buff the mirror with a dry one": a dry cloth, not a mirror."""
    wiped, buffed = parse("Wipe the streaks away with the damp cloth, then buff the mirror with a dry one.")
    assert [(p.word, [o.noun.lemma for o in p.objects]) for p in buffed.preps] == [("with", ["cloth"])]


def test_what_is_shaken_after_a_cap_is_screwed_on_is_the_bottle(parse):
    *_, shaken = parse("Fill the jar with warm water, screw the lid on and shake it hard.")
    assert [o.noun.lemma for o in shaken.objects] == ["jar"]


def test_the_other_after_one_thing_of_a_pair_is_the_other_of_that_thing(parse):
    """"hold the base down with one hand and lift the arm with the other": the other hand."""
    held, lifted = parse("Hold the base down with one hand and lift the lever with the other.")
    assert [(p.word, [o.noun.lemma for o in p.objects]) for p in lifted.preps] == [("with", ["hand"])]


def test_what_is_kneaded_is_the_dough_not_the_water_poured_into_it(parser):
    ante = parser.parse_step("Pour the water into the flour and stir until a dough forms.").antecedent
    (kneaded,) = parser.parse_step("Knead it on a floured surface.", ante).instructions
    assert [o.noun.lemma for o in kneaded.objects] == ["dough"]


def test_most_of_it_is_scored_as_it_is_and_what_is_scooped_is_stuff(parser):
    ante = parser.parse_step("Brown the mince in a large pan.").antecedent
    scooped = parser.parse_step("Spoon off the fat. Tilt the pan and scoop most of it into an old jar.", ante).instructions[-1]
    assert [o.noun.lemma for o in scooped.objects] == ["fat"]


@pytest.mark.parametrize("text, expected", [
    # the ice knocked off is gone: "it" is the scraper
    ("Knock the ice off the scraper and put it in the boot.", "scraper"),
    # food taken out is kept: "it" is the food
    ("Take the food out of the fridge and put it in a cooler.", "food"),
])
def test_stuff_knocked_or_scraped_off_a_thing_leaves_the_thing_as_the_referent(parse, text, expected):
    _, put = parse(text)
    assert [o.noun.lemma for o in put.objects] == [expected]


def _objects_per_step(title, steps):
    from app.importer.service import StepText

    formal = get_importer().import_steps(title, [StepText(s) for s in steps])
    return [[(i.verb.lemma, [o.noun.lemma for o in i.objects]) for i in s.instructions] for s in formal.steps]


def test_what_the_title_acts_on_is_a_referent_when_the_things_named_lately_do_not_fit():
    """"How to Plant a Lemon Tree ... Water it deeply": one waters the tree, not the hole just filled."""
    steps = ["Dig a hole twice as wide as the pot.", "Fill the hole with compost and press it down firmly.",
             "Water it deeply."]
    assert _objects_per_step("How to Plant a Lemon Tree", steps)[-1] == [("water", ["lemon_tree"])]


def test_what_a_title_makes_is_no_referent_before_it_exists():
    assert _objects_per_step("Make a Paper Boat", ["Take a sheet of paper.", "Fold it in half."])[-1] == [
        ("fold", ["paper"])]


def test_what_a_title_makes_is_the_referent_once_nothing_named_lately_fits():
    """"How to Make a Meat Loaf ... Bake it": what is baked is the loaf being made, not the oven
    just preheated (a thing named lately that fits still wins: "fold it" folds the paper above)."""
    steps = ["Preheat the oven to 350 degrees.", "Bake it for an hour."]
    assert _objects_per_step("How to Make a Meat Loaf", steps)[-1] == [("bake", ["meat_loaf"])]


def test_what_the_title_acts_on_outranks_a_thing_named_three_commands_back():
    steps = ["Undo the strap, step back and wait for a few minutes.", "Hang it over the shower rail."]
    assert _objects_per_step("How to Air a Sleeping Bag", steps)[-1] == [("hang", ["sleeping_bag"])]


def test_the_title_s_compound_is_the_referent_as_the_steps_name_it():
    """"Soak an Air Plant" whose steps say "the plant": "shake it" shakes the plant, as a reader
    names it; where the steps say "air plant", the compound stays."""
    steps = ["Soak it in a bowl of water for an hour, so that the plant can drink.", "Shake it gently."]
    assert _objects_per_step("How to Soak an Air Plant", steps)[-1] == [("shake", ["plant"])]
    steps = ["Soak it in a bowl of water for an hour.", "Shake the air plant gently and dry it."]
    assert _objects_per_step("How to Soak an Air Plant", steps)[-1] == [("shake", ["air_plant"]), ("dry", ["air_plant"])]


def test_the_title_s_compound_is_named_as_the_steps_name_it_most_often():
    """"Bake Chicken Wings" whose steps say "chicken wings" once and "the wings" after: the wings."""
    steps = ["Soak them in salted water for an hour, so that the chicken wings stay juicy.",
             "Dry the wings and lay the wings on a rack."]
    assert _objects_per_step("How to Bake Chicken Wings", steps)[0] == [("soak", ["wing"])]
    steps = ["Soak them in salted water for an hour, so that the chicken wings stay juicy.",
             "Dry the chicken wings and lay the wings on a rack."]
    assert _objects_per_step("How to Bake Chicken Wings", steps)[0] == [("soak", ["chicken_wing"])]
    # the compound written as one word names it in full too ("dishrack" for dish_rack)
    steps = ["Empty it and soak it in hot soapy water.", "Scrub the dishrack with a brush.",
             "Let the rack dry upside down."]
    assert _objects_per_step("How to Clean a Dish Rack", steps)[0] == [("empty", ["dish_rack"]), ("soak", ["dish_rack"])]


def test_what_one_tastes_or_eats_is_a_food_not_the_pan_named_last():
    steps = ["Pour the sauce into the pan and heat the pan gently.", "Taste it and add more salt."]
    assert _objects_per_step("How to Warm a Sauce", steps)[-1][0] == ("taste", ["sauce"])


def test_her_or_him_as_an_object_is_the_animal_in_view_and_her_as_a_possessive_is_no_object():
    steps = ["Put a towel in the box and set the box on the floor.", "Pick your kitten up gently and lower her into the box.",
             "Brush her coat until it shines."]
    per_step = _objects_per_step("Take a Kitten to the Vet", steps)
    assert per_step[1] == [("pick_up", ["kitten"]), ("lower", ["kitten"])]
    assert per_step[2] == [("brush", ["coat"])]


@pytest.mark.parametrize("text, expected", [
    ("Pour the cream into a pan, add 2 teaspoons of sugar and warm it gently.", [("cream", True)]),
    ("Put the sliced cabbage in a bowl, sprinkle a tablespoon of salt over it and leave it for an hour.",
     [("cabbage", True)]),
    # a list of seasonings is no referent either
    ("Lay the chops in the pan, sprinkle the paprika and a pinch of salt over them and fry them for 3 minutes.",
     [("chop", True)]),
    # what is rubbed or worked in is the stuff itself
    ("Sprinkle coarse salt over the board and rub it in with a lemon.", [("salt", True)]),
])
def test_a_seasoning_just_added_is_part_of_the_thing_it_went_into(parser, text, expected):
    assert _referent(parser, text) == expected


def test_both_standing_alone_names_the_two_things_in_view(parser):
    text = "Rinse the brush and the comb, then soak both in warm soapy water for ten minutes."
    assert _referent(parser, text) == [("brush", True), ("comb", True)]


def test_them_after_a_listed_landmark_names_the_whole_list(parser):
    text = "Wipe a damp sponge over the shelves, the cabinet and the door, then dry them with a towel."
    assert _referent(parser, text) == [("shelf", True), ("cabinet", True), ("door", True)]


@pytest.mark.parametrize("text", [
    "Fry them for about 2 minutes until the bottoms are golden, then pour in 1/3 cup (80 ml) of water, "
    "cover the pan right away and steam them for 6 minutes.",
    "Fry them until golden, then pour in a little water and cover the pan.",
])
def test_a_command_read_again_sees_the_previous_step_not_the_later_commands(parser, text):
    """"Fry" is tagged a proper noun and read again behind a cue after the commands behind it were
    built: its "them" is what the step before acted on, not the water poured in later."""
    before = parser.parse_step("Heat the oil in a large skillet and arrange the dumplings in it.")
    first = parser.parse_step(text, before.antecedent).instructions[0]
    assert first.verb.lemma == "fry"
    assert [(o.noun.lemma, o.coref) for o in first.objects] == [("dumpling", True)]


@pytest.mark.parametrize("command, expected", [
    ("When the whole surface has changed color, take it off the heat.", "wok"),
    ("Remove it from the heat as soon as the oil smokes.", "wok"),
])
def test_what_comes_off_the_heat_is_the_pan_or_its_food_and_no_color(parser, command, expected):
    """Not the fan just switched on, and not the color a leading clause names (WordNet's usual
    senses of "color" are attributes)."""
    before = parser.parse_step("Set the wok on a burner over high heat.")
    before = parser.parse_step("Tilt the wok and switch on the fan.", before.antecedent)
    assert _referent(parser, command, before.antecedent) == [(expected, True)]


@pytest.mark.parametrize("command", ["When the whole surface has changed color, let it cool.",
                                     "When the whole surface has changed color, wipe it with a towel."])
def test_a_word_named_outside_the_commands_is_a_thing_only_in_its_usual_senses(parser, command):
    """WordNet's first three senses of "color" are attributes: the leading clause names no thing the
    pronoun could be (which earlier thing it is, the fan or the wok, recency decides)."""
    before = parser.parse_step("Set the wok on a burner over high heat.")
    before = parser.parse_step("Tilt the wok and switch on the fan.", before.antecedent)
    assert _referent(parser, command, before.antecedent) in ([("wok", True)], [("fan", True)])


def test_a_landmark_that_is_a_quality_or_a_phenomenon_is_no_referent(parser):
    """"over low heat": heat is no thing a robot lets cool; the syrup stirred over it is."""
    before = parser.parse_step("If a lump of toffee forms, stir the syrup over low heat until it melts again.")
    assert _referent(parser, "Let it cool in the pan for 10 minutes and pour it into a clean jug.", before.antecedent,
                     at=0) == [("syrup", True)]


def test_him_or_her_names_the_pet_named_steps_before_not_the_things_handled_since():
    """"him" wants an animal or a person: the kitten a statement named two steps back, not the door
    or the towel the commands since acted on (neither is animate)."""
    steps = ["Kittens love a warm hiding place.", "Fold an old towel into the basket.",
             "Open the little door and let him walk in.", "Stroke him gently and close the door."]
    per_step = _objects_per_step("Settle a Kitten in a Basket", steps)
    assert per_step[2][-1] == ("let", ["kitten"])
    assert per_step[3] == [("stroke", ["kitten"]), ("close", ["door"])]


def test_what_a_negated_use_refuses_is_no_referent(parser):
    """"Don't use bleach or a scrubbing pad on the lid": the things not used are kept away from the
    thing cleaned; "it" behind them is the lid (in the step) or what came before (in the next)."""
    assert _referent(parser, "Don't use bleach or a scrubbing pad on the lid, and never soak it.") == [("lid", True)]
    before = parser.parse_step("Rinse the swimsuit in cold water.")
    assert _referent(parser, "Do not use a dryer; hang it on a line instead.", before.antecedent) == [("swimsuit", True)]


def test_the_trace_records_every_candidate_with_the_terms_that_scored_it(parser):
    """``Resolver.trace`` (for analysing decisions) lists each pronoun's candidates with their
    features; the weighted features are the scores, and the winner is the resolution."""
    resolver = parser.objects.coref
    resolver.trace = []
    try:
        ins = parser.parse_step("Pour the juice into a jug and fill it to the top.").instructions[-1]
        ((pronoun, _, cands),) = [t for t in resolver.trace if t[1].lemma == "fill"][-1:]
    finally:
        resolver.trace = None
    assert pronoun.lower_ == "it" and ins.objects[0].noun.lemma == "jug"
    scores = {c.objs[0].noun.lemma: sum(coref.WEIGHTS[k] * v for k, v in f.items()) for c, f in cands}
    assert max(scores, key=scores.get) == "jug" and scores["juice"] < scores["jug"]


@pytest.mark.parametrize("text, expected", [
    # "Scrub/advcl the pan with the sponge, rinse/ROOT it": the parse builds "rinse" before the command that
    # names the pan, so both are words named before the pronoun; what a verb acts on outranks what it acts with
    ("Scrub the pan with the sponge, rinse it under the tap and dry it with the towel.", ["pan", "pan", "pan"]),
    ("Scrub the rack with the sponge, rinse it under the tap and dry it with the towel.", ["rack", "rack", "rack"]),
    # (and a thing seen outranks the place it is on)
    ("If you see the thorn on the side of the paw, pull it out gently with the tweezers.", ["thorn"]),
])
def test_what_a_verb_not_yet_built_acts_on_outranks_its_tool_and_place(parse, text, expected):
    assert [i.objects[0].noun.lemma for i in parse(text)] == expected


@pytest.mark.parametrize("text, expected", [
    # "the rest", "any extra" acted on: what is left of a thing in view, of either number
    ("Wrap half of the ribbon around the box and tie the rest in a bow.", [("ribbon", True)]),
    ("Lay the dough over the dish and cut off any extra with a knife.", [("dough", True)]),
    ("Shape four of the meatballs and fry the rest in batches.", [("meatball", True)]),
])
def test_the_rest_of_a_thing_in_view_is_that_thing(parser, text, expected):
    assert _referent(parser, text) == expected


def test_the_rest_of_a_named_thing_and_the_excess_stay_what_they_say(parser):
    ins = parser.parse_step("Pour the rest of the syrup over the cake and wipe off the excess.").instructions
    assert [(o.noun.lemma, o.coref) for i in ins for o in i.objects] == [("syrup", False), ("excess", False)]


@pytest.mark.parametrize("text, expected", [
    # a cover put on or taken off is no referent of the next pronoun: what it covers is
    ("Spoon the jam into a clean jar, screw the lid on and keep it in a cool cupboard.", [("jam", True)]),
    ("Put the oats in the pan, put the lid on and leave it for 10 minutes.", [("oat", True)]),
    # (with nothing else in view the cover is still what is meant)
    ("Take the lid off and rinse it.", [("lid", True)]),
])
def test_a_cover_put_on_or_taken_off_leaves_what_it_covers_in_view(parser, text, expected):
    assert _referent(parser, text) == expected
