"""Which text is parsed as a command (``clauses.py``) and the structure of gapped, noun-attached and
small-clause phrases, on real spaCy parses and real WordNet.

The sentences are written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from .conftest import core as _core


def _cores(instructions):
    return [_core(i) for i in instructions]


# --- parsed again behind an imperative cue, or cut into commands --------------------------------

@pytest.mark.parametrize("text, expected", [
    ("Place spoons on tray.", [("place", ("spoon",), frozenset({("on", ("tray",))}))]),
    ("Boil water on stove, then add rice.", [("boil", ("water",), frozenset({("on", ("stove",))})),
                                             ("add", ("rice",), frozenset())]),
])
def test_a_determinerless_command_the_tagger_read_as_a_noun_is_parsed_again(parse, text, expected):
    assert _cores(parse(text)) == expected


@pytest.mark.parametrize("text, expected", [
    ("Toast the pine nuts in a dry pan over low heat for 3 minutes, shaking the pan often, until they turn golden.",
     ("toast", ("pine_nut",), frozenset({("in", ("pan",)), ("over", ("heat",))}))),
    ("Toast the pine nuts in a frying pan over medium heat, shaking the pan often, until they smell nutty.",
     ("toast", ("pine_nut",), frozenset({("in", ("frying_pan",)), ("over", ("heat",))}))),
])
def test_a_command_found_with_a_mistagged_verb_but_no_object_is_read_again_behind_the_cue(parse, text, expected):
    """"Toast/NN the pine nuts/nsubj ...": the first parse finds the verb but hangs its object on a
    later verb; behind "Please" the whole phrase is the command's."""
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_command_behind_a_leading_clause_is_parsed_again_and_keeps_its_antecedent(parse):
    (ins,) = parse("When the grill is hot, lay your seasoned fillets on it diagonally.")
    assert _core(ins) == ("lay", ("fillet",), frozenset({("on", ("grill",))}))
    assert ins.preps[0].objects[0].coref


@pytest.mark.parametrize("text, verbs", [
    ("Skim the foam from the broth with a ladle and discard.", ["skim", "discard"]),
    ("Put carrots and water in a pot and cook", ["put", "cook"]),
])
def test_a_verb_the_parser_coordinated_with_a_noun_starts_a_command(parse, text, verbs):
    found = parse(text)
    assert [i.verb.lemma for i in found] == verbs
    assert all(len(p.objects) == 1 for i in found for p in i.preps)    # "discard", "cook" are no landmarks


@pytest.mark.parametrize("text, landmarks", [
    ("Season the fish with salt and pepper.", {("with", ("salt", "pepper"))}),
    ("Let the grill sit for 10 minutes to loosen up grime and grease.", set()),
])
def test_coordinated_nouns_of_one_kind_and_words_inside_a_clause_start_no_command(parse, text, landmarks):
    (ins,) = parse(text)
    assert set(_core(ins)[2]) == landmarks


@pytest.mark.parametrize("text", ["Why not add a little honey?", "Step 4",
                                  "I sit on the sofa, grab the remote and switch on the TV.",
                                  "We open the cupboard, take out a bowl and fill it with cereal.",
                                  "The oil will coat the pan, help it heat evenly, and keep food from sticking."])
def test_questions_headings_and_narratives_give_no_command(parse, text):
    assert parse(text) == ()


@pytest.mark.parametrize("text, expected", [
    ("Step 3: Rinse the glasses.", ("rinse", ("glass",), frozenset())),
    ("Tomato marinade: mix the oil and the vinegar.", ("mix", ("oil", "vinegar"), frozenset())),
])
def test_a_heading_label_before_a_colon_is_no_part_of_the_command(parse, text, expected):
    assert _cores(parse(text)) == [expected]


def test_a_command_spliced_to_a_statement_by_a_comma_is_a_command(parse):
    (ins,) = parse("The pan is hot, add the butter.")
    assert _core(ins) == ("add", ("butter",), frozenset())


# --- structure of the verb phrase --------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("Put the mugs on the top shelf and the bowls on the bottom shelf.",
     [("put", ("mug",), frozenset({("on", ("shelf",))})), ("put", ("bowl",), frozenset({("on", ("shelf",))}))]),
    ("Put the spoons in the drawer and the pans in the cupboard.",
     [("put", ("spoon",), frozenset({("in", ("drawer",))})), ("put", ("pan",), frozenset({("in", ("cupboard",))}))]),
    ("Dry the glasses with a towel and the plates with a cloth.",
     [("dry", ("glass",), frozenset({("with", ("towel",))})), ("dry", ("plate",), frozenset({("with", ("cloth",))}))]),
    ("Set the cup to the right of the plate and the napkin to the left of the plate.",
     [("set", ("cup",), frozenset({("to_the_right_of", ("plate",))})),
      ("set", ("napkin",), frozenset({("to_the_left_of", ("plate",))}))]),
])
def test_a_gapped_clause_is_a_second_instruction_with_the_same_verb(parse, text, expected):
    assert _cores(parse(text)) == expected


@pytest.mark.parametrize("text, expected", [
    ("Put the mugs and the bowls on the shelf.", [("put", ("mug", "bowl"), frozenset({("on", ("shelf",))}))]),
    ("Wash the cups with soap and water in the sink.", [("wash", ("cup",), frozenset({("with", ("soap", "water"))}))]),
])
def test_coordination_without_a_second_phrase_of_the_same_kind_is_no_gapping(parse, text, expected):
    assert _cores(parse(text))[:1] == expected


def test_a_place_behind_the_object_of_a_verb_that_moves_nothing_tells_which_object(parse):
    (empty,) = parse("Empty the tray under the toaster.")
    assert _core(empty) == ("empty", ("tray",), frozenset())
    assert [(p.word, p.objects[0].noun.lemma) for p in empty.objects[0].preps] == [("under", "toaster")]
    (slide,) = parse("Slide the tray under the toaster.")
    assert _core(slide) == ("slide", ("tray",), frozenset({("under", ("toaster",))}))
    (rinse,) = parse("Rinse the brush under the tap.")
    assert _core(rinse)[2] == frozenset({("under", ("tap",))})


def test_a_resulting_state_the_tagger_took_for_a_verb_keeps_its_object(parse):
    (ins,) = parse("Pat the salmon dry with paper towels.")
    assert _core(ins) == ("pat", ("salmon",), frozenset({("with", ("paper_towel",))}))


@pytest.mark.parametrize("text", ["Drain cleaners can damage old pipes.", "Dust collects quickly on open shelves.",
                                  "Salt draws moisture out of vegetables.",
                                  "Wet sponges breed germs fast, so they need a rinse every day.",
                                  "Spare filters in two sizes are sold separately."])
def test_a_statement_opening_with_a_noun_that_is_also_a_verb_gives_no_command(parse, text):
    assert parse(text) == ()


@pytest.mark.parametrize("text, verb", [("Let it cool.", "let"), ("Use whatever is left.", "use")])
def test_a_small_clause_or_a_free_relative_is_no_statement(parse, text, verb):
    assert [i.verb.lemma for i in parse(text)] == [verb]


@pytest.mark.parametrize("text, verbs", [
    ("Rinse the cups - don't use soap.", ["rinse", "use"]),
    ("Stir the soup; it burns easily.", ["stir"]),
    ("Cook for 3 - 4 minutes.", ["cook"]),        # a range, no dash between sentences
])
def test_a_spaced_dash_or_a_semicolon_ends_a_sentence(parse, text, verbs):
    found = parse(text)
    assert [i.verb.lemma for i in found] == verbs
    if text.startswith("Rinse"):
        assert found[1].negated
    if text.startswith("Cook"):
        assert (found[0].time.value, found[0].time.upper) == (3, 4)


@pytest.mark.parametrize("text", ["Ingredients: flour, eggs, milk.", "Feel free to add more garlic.",
                                  "Tip: You can also use lemon juice.",
                                  # a line of an ingredient list, whatever verb its noun also is
                                  "1 sheet of baking paper, cut to fit the tin",
                                  "1 egg, whisked with a fork",
                                  # a two-noun label and a list that commands nothing
                                  "Box contents: 2 brackets, 6 screws, 1 wall plug."])
def test_lists_suggestions_and_statements_give_no_command(parse, text):
    assert parse(text) == ()


@pytest.mark.parametrize("text, verbs, negated", [
    ("Step 2: Add the eggs.", ["add"], False),
    ("Tip: Use a timer.", ["use"], False),              # a tip that commands is a command
    ("Warning: Never put metal in the microwave.", ["put"], True),
    ("The frame: sand the edges lightly.", ["sand"], False),     # an article may open the part's name
    ("\u2022 Lift out the tray and tap it on a towel.", ["lift", "tap"], False),   # a bullet is a list mark
    ("10 minutes later, add the rice.", ["add"], False),        # an amount of time opens a command
])
def test_a_heading_label_still_heads_its_command(parse, text, verbs, negated):
    found = parse(text)
    assert [i.verb.lemma for i in found] == verbs and found[0].negated == negated


def test_an_adjective_the_parser_made_the_object_leaves_the_object_to_the_noun_before_it(parse):
    """"Lay the quilt/amod flat/JJ/dobj on the bed": the quilt is laid, flat is how it lies."""
    assert _cores(parse("Lay the quilt flat on the bed.")) == [("lay", ("quilt",), frozenset({("on", ("bed",))}))]


@pytest.mark.parametrize("text, verbs", [
    ("Rinse the cups and dry.", ["rinse", "dry"]),
    ("Add the flour and stir.", ["add", "stir"]),
    ("Drain the pasta and serve.", ["drain", "serve"]),
    ("Season with the salt and pepper.", ["season"]),     # a list of things, no last command
    ("Add the eggs and milk.", ["add"]),
])
def test_a_bare_verb_closing_the_sentence_behind_and_is_a_command(parse, text, verbs):
    assert [i.verb.lemma for i in parse(text)] == verbs


@pytest.mark.parametrize("text, verbs", [
    # a reason's verbs are its own: the clause goes on behind "and"
    ("Never rinse rice in the sink, because the starch can settle in the trap and block the drain.", ["rinse"]),
    ("Don't store onions with potatoes, because they give off gas and spoil the potatoes.", ["store"]),
    # behind a comma and "and", the command resumes
    ("Sprinkle the salt over the ice slowly, because it clumps, and add a cup of cold water.", ["sprinkle", "add"]),
    # a time clause ends where the next command starts
    ("Wring out the cloth until it stops dripping and hang it on the rail.", ["wring_out", "hang"]),
])
def test_a_verb_coordinated_inside_a_reason_is_no_command(parse, text, verbs):
    assert [i.verb.lemma for i in parse(text)] == verbs


def test_a_command_behind_or_is_a_command_of_its_own(parse):
    """"shake it over the sink or pat it dry": two ways to do it, both commands ("salt or pepper" stays one list)."""
    assert [i.verb.lemma for i in parse("Shake the lettuce over the sink or pat it dry with a towel.")] == ["shake", "pat"]
    (ins,) = parse("Season the soup with salt or pepper.")
    assert [o.noun.lemma for p in ins.preps for o in p.objects] == ["salt", "pepper"]


@pytest.mark.parametrize("text, expected", [
    ("Toss the seeds with cinnamon and sugar instead of salt.",
     ("toss", ("seed",), frozenset({("with", ("cinnamon", "sugar"))}))),
    ("Use a soft cloth rather than a brush.", ("use", ("cloth",), frozenset())),
    ("Wipe the table with a damp cloth instead of a paper towel.",
     ("wipe", ("table",), frozenset({("with", ("cloth",))}))),
    # two adjectives compared: the noun behind them stays the command's
    ("Rinse the bowl with warm rather than hot water.", ("rinse", ("bowl",), frozenset({("with", ("water",))}))),
])
def test_the_thing_not_to_use_is_no_object_tool_or_place(parse, text, expected):
    (ins,) = parse(text)
    assert _core(ins) == expected


def test_a_list_behind_a_colon_says_what_the_piles_are_and_is_no_object(parse):
    (ins,) = parse("Sort everything into boxes: things to keep, things to give away, and trash.")
    assert _core(ins) == ("sort", (), frozenset({("into", ("box",))}))


def test_an_alternative_landmark_with_a_phrase_is_no_gapped_command(parse):
    """"in a wok or a large pan over high heat": one heating, in either vessel, over the heat."""
    (ins,) = parse("Heat 1 tablespoon of oil in a wok or a large frying pan over high heat.")
    assert _core(ins) == ("heat", ("oil",), frozenset({("in", ("wok", "frying_pan")), ("over", ("heat",))}))
    (ins,) = parse("Heat 1 tablespoon of oil in a skillet or a large saucepan over medium heat.")
    assert _core(ins)[:2] == ("heat", ("oil",))


@pytest.mark.parametrize("text, expected", [
    ("Wrap any rolls you don't eat in foil and keep them in the freezer.",
     [("wrap", ("roll",), frozenset({("in", ("foil",))})), ("keep", ("roll",), frozenset({("in", ("freezer",))}))]),
    ("Fill the pots with the soil you dug out and press it down with your hands.",
     [("fill", ("pot",), frozenset({("with", ("soil",))})), ("press_down", ("soil",), frozenset({("with", ("hand",))}))]),
])
def test_a_verb_with_a_pronoun_object_behind_a_relative_clause_is_the_next_command(parse, text, expected):
    assert _cores(parse(text)) == expected


@pytest.mark.parametrize("text", ["Batter that sticks to a waffle iron burns a little more each time you use it.",
                                  "Heat sets grease for good."])
def test_a_statement_about_a_thing_gives_no_command(parse, text):
    """"Batter/NN that sticks ...": a noun that is also a verb, then a relative clause in the third
    person; "Heat/compound sets/VBZ": the subject the parser made a compound."""
    assert parse(text) == ()


@pytest.mark.parametrize("text, verbs", [
    ("Warm rubber stretches over the rim more easily.", []),
    ("Wet or damp wool shrinks in a hot dryer, so dry it flat.", ["dry"]),
    ("Dry soil crumbles; wet clay clings to the spade.", []),
])
def test_an_adjective_that_is_also_a_verb_before_a_bare_noun_and_a_verb_states(parse, text, verbs):
    """"Warm/VB rubber stretches/NNS": the tagger read the subject's adjective as the command."""
    assert [i.verb.lemma for i in parse(text)] == verbs


def test_a_clause_saying_where_the_thing_is_keeps_its_place(parse):
    (ins,) = parse("Remove any bits of food that are stuck in the drain.")
    assert _core(ins) == ("remove", ("food",), frozenset())


def test_an_optional_aside_leaves_the_list_whole(parse):
    (ins,) = parse("Add the nuts and, if desired, a pinch of cinnamon.")
    assert _core(ins) == ("add", ("nut", "cinnamon"), frozenset())
    (ins,) = parse("Stir in the sugar and, if you like, a teaspoon of vanilla.")
    assert _core(ins)[1] == ("sugar", "vanilla")


@pytest.mark.parametrize("text, expected", [
    # the reason's verb is the parser's root ("hand-tight is enough"); the command is still read
    ("Never use pliers on a chrome tap, because its threads strip easily and hand-tight is enough.",
     [("use", ("pliers",), frozenset({("on", ("tap",))}))]),
    # a reason between two commands leaves the second one
    ("Add the vinegar slowly, because it foams up, and season the sauce with salt.",
     [("add", ("vinegar",), frozenset()), ("season", ("sauce",), frozenset({("with", ("salt",))}))]),
    # a reason at the end of a line without a period
    ("never fill a damp feeder, because wet seed goes mouldy", [("fill", ("feeder",), frozenset())]),
])
def test_a_reason_clause_commands_nothing_and_hides_no_command(parse, text, expected):
    assert [_core(i) for i in parse(text)] == expected


def test_a_first_command_the_model_hung_below_the_command_behind_then_is_read(parse):
    """"Tug/NNP the blade/nsubj<lower gently, then lower the arm": both commands."""
    assert [_core(i) for i in parse("Tug the strap gently, then lower the lid onto the towel.")] == [
        ("tug", ("strap",), frozenset()), ("lower", ("lid",), frozenset({("onto", ("towel",))}))]


def test_a_command_the_parser_hung_on_the_landmark_before_and_is_read(parse):
    """"... with the sponge and hose/VB/conj<sponge the grate down": two commands."""
    assert [_core(i) for i in parse("Scrub the grease off with the wire brush and hose the grate down.")] == [
        ("scrub", ("grease",), frozenset({("with", ("brush",))})), ("hose_down", ("grate",), frozenset())]


def test_a_plural_subject_the_parser_made_a_compound_makes_a_statement(parse):
    """"Flat screens/NNS/compound scratch/VBP easily": advice about screens, no command to scratch."""
    assert parse("Flat screens scratch easily, and rough cloths can leave marks.") == ()
    assert parse("Glossy tiles stain easily, and harsh cleaners can dull their finish.") == ()


def test_a_command_the_parser_made_an_adverbial_clause_behind_a_comma_is_read(parse):
    """"Empty/JJ all the pockets, close/advcl the zippers and fasten the buttons": three commands."""
    assert [_core(i)[0] for i in parse("Empty all the bins, close the lids and fasten the clips.")] == [
        "empty", "close", "fasten"]


def test_a_list_of_things_between_commas_is_no_subject_of_the_next_command(parse):
    """"Tip/NN in the lentils, the tomatoes/nsubj and the stock, bring everything to a boil": three commands."""
    cores = [_core(i) for i in parse(
        "Tip in the beans, the carrots and the stock, bring everything to a boil and then lower the heat.")]
    assert [c[0] for c in cores] == ["tip", "bring", "lower"]
    assert cores[0][1] == ("bean", "carrot", "stock")


def test_a_negated_command_behind_comma_and_closes_a_when_clause(parse):
    """"... when you go to bed or leave the house, and never use indoor lights outside": two commands
    (going to bed and leaving the house are the reader's, in the clause)."""
    cores = [_core(i) for i in parse(
        "Turn the fan off when you go to bed or leave the room, and never use the fan near water.")]
    assert [c[0] for c in cores] == ["turn_off", "use"]


@pytest.mark.parametrize("text, expected", [
    ("Spread the rice out on a tray (don't put it in the fridge, which makes the grains hard).",
     [("spread_out", ("rice",), frozenset({("on", ("tray",))}), False),
      ("put", ("rice",), frozenset({("in", ("fridge",))}), True)]),
    # the aside's pronoun sees the commands before it: the lid, not the jar; "on tight" is no place
    ("Cover the jar loosely with its lid (don't screw it on tight) and leave it on a plate.",
     [("cover", ("jar",), frozenset({("with", ("lid",))}), False),
      ("screw", ("lid",), frozenset(), True),
      ("leave", ("jar",), frozenset({("on", ("plate",))}), False)]),
    # an aside that lists alternatives adds no objects
    ("Add 2 teaspoons of sugar (or honey, or none at all) and heat the milk.",
     [("add", ("sugar",), frozenset(), False), ("heat", ("milk",), frozenset(), False)]),
])
def test_a_negated_command_in_an_aside_is_an_instruction(parse, text, expected):
    assert sorted((*_core(i), i.negated) for i in parse(text)) == sorted(expected)


def test_a_command_behind_so_is_one_whoever_the_statement_before_is_about(parse):
    """"they" are the peppers, no narrator: the parser made "cut/VBD" the root and the statement its
    complement."""
    *_, cut = parse("Let the peppers rest for 5 minutes. They stay very hot inside, so cut them in half for children.")
    assert _core(cut) == ("cut", ("pepper",), frozenset({("in", ("half",))}))
    assert parse("I walk to the bedroom, then find the computer.") == ()


def test_let_coordinated_with_a_subordinate_clause_is_the_next_command(parse):
    """The parser made "let" a conjunct of the verb of the "until" / "once" clause before it."""
    *_, let = parse("Heat the wine over low heat until small bubbles rise to the surface and don't let the wine boil.")
    assert (let.verb.lemma, [o.noun.lemma for o in let.objects], let.negated) == ("let", ["wine"], True)


def test_them_that_no_thing_of_the_step_can_be_names_the_previous_steps_things():
    """"them" is no lid: what the step before acted on is in view again."""
    from app.importer.service import get_importer

    parser = get_importer().parser
    before = parser.parse_step("Arrange the dumplings in the hot pan.")
    *_, let = parser.parse_step("Take the lid off once the water has cooked away and let them fry for another minute.",
                                before.antecedent).instructions
    assert (let.verb.lemma, [(o.noun.lemma, o.coref) for o in let.objects]) == ("let", [("dumpling", True)])


@pytest.mark.parametrize("text, expected", [
    ("now shake the bag hard for 5 minutes, wrap it in a towel or wear gloves, it gets painfully cold",
     [("shake", ("bag",), frozenset()), ("wrap", ("bag",), frozenset({("in", ("towel",))})),
      ("wear", ("glove",), frozenset())]),
    ("Shave after a hot shower or hold a wet washcloth on your face, the heat softens the stubble.",
     [("shave", (), frozenset()), ("hold", ("washcloth",), frozenset({("on", ("face",))}))]),
    ("then tighten the pedals with the wrench, firm is enough, you dont have to stand on it",
     [("tighten", ("pedal",), frozenset({("with", ("wrench",))}))]),
    # (a list the parser cut is no statement: "the onion/nsubj" is still put in the bowl)
    ("Put the cabbage, the carrots and the onion in your largest bowl, sprinkle the salt over them.",
     [("put", ("cabbage", "carrot", "onion"), frozenset({("in", ("bowl",))})), ("sprinkle", ("salt",))]),
])
def test_a_statement_spliced_on_behind_the_commands_is_read_apart(parse, text, expected):
    """The parser made the closing statement the root and the commands its clauses."""
    cores = _cores(parse(text))
    assert len(cores) == len(expected) and [c[:len(e)] for c, e in zip(cores, expected)] == expected


def test_a_spliced_statement_after_one_word_is_no_command(parse):
    assert parse("Yellow, hazy headlights can cut the light on the road by half.") == ()


def test_a_first_command_the_parser_made_the_subject_of_the_next_is_read_behind_the_cue(parse):
    """"park/NN,nsubj on level ground, switch off ...": no comma parts a subject from its verb, and
    behind "Please" the parser hangs "park" on "switch" as an adverbial clause."""
    assert _cores(parse("Park on level ground, switch off the engine and take the key out of the ignition.")) == [
        ("park", (), frozenset({("on", ("ground",))})), ("switch_off", ("engine",), frozenset()),
        ("take", ("key",), frozenset({("out_of", ("ignition",))}))]


@pytest.mark.parametrize("text, action", [("Keep whisking for 30 seconds.", "Whisking"),
                                          ("Keep stirring for 2 minutes.", "Stirring")])
def test_keep_with_a_gerund_is_keeping_on_in_the_gerunds_action(text, action):
    """As the golds annotate it: the verb *keep* in WordNet's sense of continuing, the action the
    gerund names, the gerund's phrases the command's."""
    from app.importer.service import import_text

    (ins,) = import_text(text, "x").steps[0].instructions
    assert (ins.verb.lemma, ins.verb.synset, ins.action) == ("keep", "continue.v.01", action)
    assert ins.time is not None


def test_whether_the_reader_owns_a_thing_leaves_the_list_of_commands_whole(parse):
    """"... if you have one and pour ...": the owning clause is no clause the next command is part of."""
    text = "Set the colander over a bowl, line it with a paper towel if you have one and pour the yogurt into the colander."
    assert [c[0] for c in map(_core, parse(text))] == ["set", "line", "pour"]


def test_a_base_verb_with_no_adverb_sense_tagged_as_an_adverb_is_the_command(parse):
    """"Sort/RB 1/2 cup of dried beans": WordNet knows no adverb "sort"; the cup is the amount."""
    assert [_core(i)[:2] for i in parse("Sort 1/2 cup of dried beans and rinse them.")] == [("sort", ("bean",)), ("rinse", ("bean",))]


def test_a_command_behind_a_statement_the_first_command_hangs_below_is_a_command(parse):
    """"check/advcl<say the tag first, some of them say ..., and pull out the pads": the parser made
    the statement the root and the first command its clause; the command behind ", and" stays."""
    text = "check the tag first, some of them say dry clean only, and pull out the shoulder pads"
    assert [_core(i)[0] for i in parse(text)] == ["check", "pull_out"]


def test_how_often_before_the_comma_is_no_subject(parse):
    """"Every few minutes/nsubj, walk ...": a frequency the parser made the subject."""
    assert [_core(i)[0] for i in parse("Every few minutes, walk to the far end and look at the wall from there.")] == ["walk", "look"]


def test_a_negated_command_hung_below_the_statement_behind_it_is_a_command(parse):
    """"Don't overfill/advcl it: a thin layer ... is/ROOT easier ...": the statement is the root."""
    (ins,) = parse("Don't overfill it: a thin layer of glue is much easier to spread than a thick one.")
    assert _core(ins)[0] == "overfill" and ins.negated


def test_a_noun_opening_the_subject_of_a_statement_is_not_lowercased_into_a_command():
    """"Tissue paper flowers/nsubj cost/VBP next to nothing": read as a verb, "tissue" would weave
    the flowers; the tagger had it right, and the statement gives no command."""
    from app.importer.service import StepText, get_importer

    (step,) = get_importer().import_steps("flowers", [StepText(
        "Tissue paper flowers cost next to nothing and brighten any party table.")], require_instructions=False).steps
    assert step.instructions == ()


def test_a_title_case_line_without_punctuation_is_a_title_but_a_sentence_in_title_case_commands():
    """"Sheet Pan Chicken" names the dish ("sheet" is a verb too); with its period, "Place The
    Cups On The Tray." is a command however it is capitalized."""
    from app.importer.service import StepText, get_importer

    title, step = get_importer().import_steps("bread", [StepText("Sheet Pan Chicken"),
                                                        StepText("Place The Cups On The Tray.")],
                                              require_instructions=False).steps
    assert title.instructions == () and [i.verb.lemma for i in step.instructions] == ["place"]


def test_commands_the_parser_hung_below_the_statement_after_them_are_read():
    """"when the kettle clicks, lift/advcl the lid ..., youll see/ROOT the steam": the commands behind a
    leading "when" (an adverb, not a mark); "Don't tug/NN/dep hard: the thread snaps/ROOT": a negated
    command the tagger made a noun."""
    from app.importer.service import StepText, get_importer

    when, tug = get_importer().import_steps("kettle", [
        StepText("when the kettle clicks, lift the lid and check the water, youll see the steam right away"),
        StepText("Don't tug hard: the thread snaps easily.")], require_instructions=False).steps
    assert [i.verb.lemma for i in when.instructions] == ["lift", "check"]
    assert [(i.verb.lemma, i.negated) for i in tug.instructions] == [("tug", True)]


def test_a_command_the_parser_made_the_subject_of_a_later_clause_is_read(parse):
    """"Bake/nsubj the pie ..., until a knife ... comes/ROOT out clean": the first word is the command."""
    (ins,) = parse("Bake the pie for 30 minutes, until a knife pushed into the center comes out clean.")
    assert _core(ins) == ("bake", ("pie",), frozenset()) and ins.time.value == 30


def test_yourself_behind_the_object_hands_the_object_out(parse):
    """"treat yourself" is the reader's own good; "hand out the menus yourself" is a command."""
    assert [i.verb.lemma for i in parse("When the guests arrive, hand out the menus yourself.")] == ["hand"]
    assert parse("Treat yourself to a slice of cake.") == ()


def test_an_adjective_the_parser_made_a_second_object_describes_the_noun(parse):
    (ins,) = parse("Push each wet bead onto a skewer.")
    assert _core(ins) == ("push", ("bead",), frozenset({("onto", ("skewer",))}))


def test_a_participle_behind_the_object_says_which_object(parse):
    """"Use only the adapter/nsubj supplied/VBD/ccomp": the parser made a clause of a reduced relative."""
    (ins,) = parse("Use only the adapter supplied.")
    assert _core(ins) == ("use", ("adapter",), frozenset())
    (ins,) = parse("Fit the bolts supplied.")
    assert _core(ins) == ("fit", ("bolt",), frozenset())


def test_an_ordinal_opening_a_line_is_no_ingredient_amount(parse):
    """"1 egg, beaten": an ingredient line; "first thing, put ...": a command (an ordinal counts no thing)."""
    assert [i.verb.lemma for i in parse("first thing, put the towels in the washer.")] == ["put"]
    assert parse("2 eggs, beaten with a fork") == ()


def test_a_command_with_its_own_condition_behind_a_statement_is_read(parse):
    """"..., the bread is/ROOT done, and if it stays dented, bake/conj it ...": the conjunct commands."""
    found = parse("Press the loaf; if it springs back, the bread is done, and if it stays dented, bake it for five more minutes.")
    assert [i.verb.lemma for i in found] == ["press", "bake"] and found[1].time.value == 5


@pytest.mark.parametrize("text, expected", [
    # the parser's root inside the leading condition ("the board looks/ROOT soft") states nothing
    ("If it is flaking or the board looks soft, sand the patch lightly and paint it.", ["sand", "paint"]),
    # a condition with no comma whose verb the tagger read as a noun, made the command's subject
    ("if one cracks just glue the pieces back together.", ["glue"]),
    ("when its finished add the rinse aid.", ["add"]),
    # ... or a base form with no subject behind the condition's subject and verb
    ("if your elbows feel sore take the brace off, it only takes a minute", ["take_off"]),
    # (a noun that is a verb only rarely is a real subject: "feel" is the condition's, no command)
    ("if your knuckles feel loose take the tape off and start again, its worth the extra minute", ["take_off", "start"]),
    # ... or a base form whose singular "subject" it cannot agree with: the condition's word
    ("if you find one lift it off with tape", ["lift"]),
    ("if its still runny add a spoonful of flour", ["add"]),
])
def test_the_command_behind_a_leading_condition_is_read(parse, text, expected):
    assert [i.verb.lemma for i in parse(text)] == expected


@pytest.mark.parametrize("text, expected", [
    ("stir the soup and taste it, if its still bland add a pinch more salt", ["stir", "taste", "add"]),
    ("check the leaves for aphids, if you see one wipe it off with a damp cloth", ["check", "wipe_off"]),
    ("rinse the jar, if the label is still on soak it in hot water", ["rinse", "soak"]),
])
def test_a_condition_with_no_comma_behind_a_command_leads_to_the_next_command(parse, text, expected):
    """"..., if its still runny add/advcl more ice": the condition after the comma has no comma of
    its own, and the parser hung the next command on the first."""
    assert [i.verb.lemma for i in parse(text)] == expected


@pytest.mark.parametrize("text", [
    "GARDEN HOSE REEL - CARE INSTRUCTIONS",         # a heading in capitals, whatever its punctuation
    "BOAT CARE: SANDING THE DECK",
    "Kit contents: glue stick, brush, sanding pads.",   # a list named by its label's last word
    "Pack contents: charger, power adapter, two cables.",
    "In the box: charger, power adapter, two cables.",
    "You will also need: a saw, a 3/4 in. (19 mm) spade bit and a ruler.",
])
def test_headings_and_lists_of_parts_give_no_command(parse, text):
    assert parse(text) == ()


def test_a_label_of_advice_or_of_a_part_still_heads_its_command(parse):
    assert [i.verb.lemma for i in parse("Note: wipe the nozzle after each use.")] == ["wipe"]
    assert [i.verb.lemma for i in parse("The box: check that you have four pegs and a mallet.")] == ["check"]


def test_a_prohibition_behind_a_comma_is_a_command_of_its_own(parse):
    """", and dont fold/conj<rolled it up tight": a negated base form behind a comma, hung on a participle."""
    found = parse("store it rolled up or lying flat, and dont fold it up tight, the creases stay forever")
    assert [(i.verb.lemma, i.negated) for i in found] == [("fold_up", True)]


@pytest.mark.parametrize("text, expected", [
    # nouns of a list the tagger read as commands: "bleach/NN" before "or", "dish/VB" before a noun
    ("Never use soap, bleach or dish detergent on the wooden board.", ["use"]),
    # (a verb before "and" and another verb is a command of its own)
    ("Wash the cups, rinse and dry them.", ["wash", "rinse", "dry"]),
])
def test_members_of_a_list_of_things_are_no_commands(parse, text, expected):
    assert [i.verb.lemma for i in parse(text)] == expected


@pytest.mark.parametrize("text, expected", [
    # the parse of the whole sentence has nothing at the first verb ("season/NN 2 lbs/nsubj ... cut/VBD them");
    # read alone up to the comma before the next command, the piece is that command
    ("season 2 lbs of pork chops with dry rub, cut them into strips and fry them in the same oil",
     ["season", "cut", "fry"]),
    # (the cut is where a command follows, not inside the list of what is tipped in)
    ("Tip in the beans and their liquid, the garlic and a pinch of salt, return the sausages to the pan and cover it.",
     ["tip", "return", "cover"]),
])
def test_a_first_command_the_whole_parse_missed_is_read_from_its_piece(parse, text, expected):
    found = parse(text)
    assert [i.verb.lemma for i in found] == expected
    if expected[0] == "tip":
        assert [o.noun.lemma for o in found[0].objects] == ["bean", "liquid", "garlic", "salt"]
        assert [o.noun.lemma for o in found[2].objects] == ["pan"]     # "cover it": the pan, not the salt


def test_a_first_command_missed_in_a_piece_cut_at_a_later_command_is_read_too(parse):
    """"Tip/NN in the beans ..., spread them out ... and | stir-fry them": the piece before the later
    command is read in two at its comma, so "them" are the beans and the corn, not the garlic of before."""
    found = parse("Add the garlic and the ginger and cook them for a minute. Tip in the beans and the corn, "
                  "spread them out over the hot pan with a spatula and stir-fry them for 2 minutes.")
    assert [(i.verb.lemma, tuple(o.noun.lemma for o in i.objects)) for i in found][2:] == [
        ("tip", ("bean", "corn")), ("spread_out", ("bean", "corn")), ("stir_fry", ("bean", "corn"))]



@pytest.mark.parametrize("text, first, second", [
    # the list of what is stirred in goes on where the parser made its members a second object of "put"
    ("Put the grated ginger in a small bowl and stir in the vinegar, the salt and the sugar straight away.",
     ("put", ("ginger",)), ("stir", ("vinegar", "salt", "sugar"))),
    ("Melt the butter with the oil in a small pan and stir in the garlic, crushed, and a pinch of pepper.",
     ("melt", ("butter",)), ("stir", ("garlic", "pepper"))),
    # ", one section at a time": how the hair is braided, no thing brushed
    ("Brush her hair with a little oil and braid the strands from the top down, one section at a time.",
     ("brush", ("hair",)), ("braid", ("strand",))),
])
def test_a_list_member_the_parser_gave_the_first_command_stays_in_its_list(parse, text, first, second):
    found = parse(text)
    assert [(i.verb.lemma, tuple(o.noun.lemma for o in i.objects)) for i in found] == [first, second]
