"""Which instructions are robot commands, and which action a complement names: "let the soup
cool" is cooling, "pat the plates dry" drying, "check whether ..." a check with no object, while
"relax" and "sit back" are the reader's own rest.  Real spaCy, WordNet, mapping and ontology; the
sentences are written for these tests (none is from a gold file)."""
from __future__ import annotations

import pytest

from app.importer.service import get_importer
from app.importer.types import Word


@pytest.fixture(scope="module")
def importer():
    return get_importer()


def _commands(importer, text):
    return importer.instructions(text)[0]


@pytest.mark.parametrize("text, lemma, complement, action", [
    ("Let the soup cool for ten minutes.", "let", Word("cool", "VERB"), "CoolingFood"),
    ("Let the tea steep for 4 minutes.", "let", Word("steep", "VERB"), "Steeping"),
    ("Pat the carrots dry with a towel.", "pat", Word("dry", "ADJ"), "Drying"),
])
def test_a_complement_that_is_a_change_names_the_action_of_a_verb_that_names_none(importer, text, lemma, complement, action):
    (ins,) = _commands(importer, text)
    assert (ins.verb.lemma, ins.complement, ins.action) == (lemma, complement, action)


def test_the_small_clause_of_a_causative_names_the_action_whatever_the_causative_s_sense(importer):
    """With "on a rack" the causative reads as leaving something as it is; the pie still cools."""
    _, let = _commands(importer, "Take the pie out of the oven and let it cool on a wire rack.")
    assert (let.verb.lemma, [o.noun.lemma for o in let.objects], let.action) == ("let", ["pie"], "CoolingFood")


@pytest.mark.parametrize("text, thing, action, minutes", [
    ("Leave the sponges to soak for 20 minutes.", "sponge", "Soaking", 20),
    ("Leave the cake to cool for 30 minutes.", "cake", "CoolingFood", 30),
])
def test_an_infinitive_right_behind_the_object_of_leave_names_what_happens_to_it(importer, text, thing, action, minutes):
    """"leave the sponges to soak": leaving lets them soak, for the time the infinitive's phrase gives."""
    (ins,) = _commands(importer, text)
    assert ([o.noun.lemma for o in ins.objects], ins.action) == ([thing], action)
    assert (ins.time.value, ins.time.unit) == (minutes, "minute")


def test_a_purpose_behind_the_object_of_leave_is_no_complement(importer):
    """"leave enough room to stir": the room is left as it is; stirring is what it is for."""
    (ins,) = _commands(importer, "Leave enough room to stir the sauce.")
    assert ins.action == "LeavingAsIs" and ins.complement is None


def test_a_verb_with_an_action_of_its_own_keeps_it(importer):
    """"wipe it dry": wiping, with dryness as its result."""
    (ins,) = _commands(importer, "Wipe the counter dry.")
    assert ins.complement == Word("dry", "ADJ") and ins.action == "Wiping"


def test_a_complement_that_is_no_change_leaves_the_thing_alone(importer):
    """"let the dough rest": resting is no change the robot brings about (WordNet: verb.contact),
    so the robot only leaves the dough alone; so with no object ("allow to stand")."""
    (ins,) = _commands(importer, "Let the dough rest for an hour.")
    assert ins.complement == Word("rest", "VERB") and ins.action == "LeavingAsIs"
    (ins,) = _commands(importer, "Allow to stand for 15 minutes.")
    assert (ins.verb.lemma, ins.complement, ins.action) == ("allow", Word("stand", "VERB"), "LeavingAsIs")
    assert (ins.time.value, ins.time.unit) == (15, "minute")


@pytest.mark.parametrize("text", ["Check whether the oven is hot.", "Check if the rice is cooked."])
def test_checking_an_embedded_question_is_a_command_without_object(importer, text):
    (ins,) = _commands(importer, text)
    assert (ins.verb.lemma, ins.objects, ins.action) == ("check", (), "CheckingWhetherConditionObtains")


@pytest.mark.parametrize("text", ["Remember that the oven is hot.", "Decide whether you want a second cup."])
def test_a_mental_verb_with_a_clause_is_still_no_command(importer, text):
    assert _commands(importer, text) == ()


@pytest.mark.parametrize("text", ["Relax.", "Sit back and relax.", "Finally, sit back.", "Stretch your legs."])
def test_a_bare_verb_of_the_reader_s_own_body_is_no_command(importer, text):
    assert _commands(importer, text) == ()


@pytest.mark.parametrize("text, action", [
    ("Sleep.", "Sleeping"), ("Brush your teeth.", "TeethCleaning"),
    ("Breathe out through your nose.", "VoluntaryBodyMovement"), ("Breathe in deeply.", "VoluntaryBodyMovement"),
    ("Comb out the knots with your fingers.", "Grooming"),
])
def test_a_body_verb_that_names_an_action_stays(importer, text, action):
    """WordNet files "sleep", "breathe", "comb out" and "brush" (the teeth) with the body verbs;
    the ontology has them (a breath a step asks for is a movement made on purpose)."""
    ins, *_ = _commands(importer, text)
    assert ins.action == action


def test_a_paper_thing_filed_with_communication_is_a_thing(importer):
    """WordNet files "receipt" under noun.communication, the ontology has it as a paper object."""
    (ins,) = _commands(importer, "Throw the old receipts away.")
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects]) == ("throw_away", ["receipt"])


def test_an_abstract_object_still_makes_no_command(importer):
    assert _commands(importer, "Take your time.") == ()


@pytest.mark.parametrize("text, lemma, things", [
    ("Choose a quiet moment for the cat.", "choose", ["moment"]),
    ("Repeat the whole treatment with fresh vinegar.", "repeat", ["treatment"]),
    ("Adjust the seasoning to your liking.", "adjust", ["seasoning"]),
])
def test_a_verb_that_is_no_support_verb_acts_on_an_abstract_object(importer, text, lemma, things):
    """Only a support verb ("have fun", "take your time") makes no action of a noun that names no
    thing; the golds annotate "pick a calm moment" or "repeat the treatment" as commands."""
    (ins,) = _commands(importer, text)
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects]) == (lemma, things)


@pytest.mark.parametrize("text, lemma", [
    ("Repeat this two or three more times.", "repeat"),
    ("Rinse four times.", "rinse"),
    ("Keep stirring the whole time.", "keep"),
])
def test_how_often_or_how_long_is_no_object(importer, text, lemma):
    (ins,) = _commands(importer, text)
    assert (ins.verb.lemma, ins.objects) == (lemma, ())


@pytest.mark.parametrize("text", ["Treat yourself to a slice of cake.", "Give yourself a pat on the back."])
def test_the_reader_as_the_object_makes_no_robot_command(importer, text):
    assert _commands(importer, text) == ()


def test_the_reader_as_beneficiary_of_an_action_on_a_thing_keeps_the_command(importer):
    (ins,) = _commands(importer, "Pour yourself a glass of water.")
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects]) == ("pour", ["water"])


@pytest.mark.parametrize("text, lemma, objects", [
    ("Find the red cookbook.", "find", ("cookbook",)),      # WordNet files a cookbook under writings
    ("Read the label on the bottle.", "read", ("label",)),
    ("Check the messages.", "check", ("message",)),
])
def test_a_written_thing_is_still_a_thing_acted_on(importer, text, lemma, objects):
    (ins,) = _commands(importer, text)
    assert (ins.verb.lemma, tuple(o.noun.lemma for o in ins.objects)) == (lemma, objects)


@pytest.mark.parametrize("text", ["Have fun baking!", "Take your time.", "Give it a try."])
def test_an_action_on_no_thing_is_no_command(importer, text):
    assert _commands(importer, text) == ()


def test_let_cool_with_no_object_is_cooling(importer):
    (remove, let) = _commands(importer, "Remove from the oven and let cool in the pan for 5 minutes.")
    assert (let.verb.lemma, let.complement, let.action) == ("let", Word("cool", "VERB"), "CoolingProcess")
    assert (let.time.value, let.time.unit) == (5, "minute")


def test_a_label_of_advice_before_a_colon_is_no_verb(parse):
    """"Tip: If ..., a colander works": "tip" heads no command, and the rest is advice."""
    assert parse("Tip: If you have no rack, a clean towel works just as well.") == ()
    (ins,) = parse("Tip: rinse the brush after each use.")
    assert ins.verb.lemma == "rinse"


@pytest.mark.parametrize("text, verbs", [
    ("Squeeze the sponge until it stops dripping and wipe the tap with it.", ["squeeze", "wipe"]),
    ("Fold towels that crease easily and lay them flat on the shelf.", ["fold", "lay"]),
    ("Warm the milk until it steams and pour it into the mug.", ["warm", "pour"]),
    ("Stir until the sugar dissolves and the syrup thickens.", ["stir"]),              # no object: the clause's
    ("Wipe the pan if you use it often and keep it dry.", ["wipe"]),                   # the reader's own clause
])
def test_a_verb_with_an_object_coordinated_inside_a_clause_is_the_next_command(text, verbs, importer):
    instructions, _ = importer.instructions(text)
    assert [i.verb.lemma for i in instructions] == verbs


@pytest.mark.parametrize("text, verbs", [
    ("Rinse the lentils under running water and check that no stones are left.", ["rinse", "check"]),
    ("Add the warm milk and the butter and mix until a soft dough forms.", ["add", "mix"]),
    ("Sand the cut edge with a sanding block and brush the dust off the shelf.", ["sand", "brush"]),
    ("Hold the knot between your thumb and finger as you pull.", ["hold"]),      # a noun of a pair
    ("The hens scratch the ground and then rest in the shade.", []),              # what the hens do
    ("Fill the kettle with fresh water, then let it cool and repeat with vinegar.", ["fill", "let", "repeat"]),
    ("Hang the shirt up so that the creases fall out and dry.", ["hang_up"]),       # what the creases do
])
def test_a_base_verb_the_parser_coordinated_with_a_noun_or_a_participle_is_the_next_command(importer, text, verbs):
    """"add the milk and the butter and mix/conj<butter": no chain of commands reaches the verb."""
    instructions, _ = importer.instructions(text)
    assert [i.verb.lemma for i in instructions] == verbs


@pytest.mark.parametrize("text", ["Once the jam boils, stop stirring.", "Stop kneading as soon as the dough is smooth."])
def test_stopping_what_one_does_is_a_command(importer, text):
    """"stop stirring": unlike "consider adding", the gerund is what the reader stops doing now."""
    (ins,), _ = importer.instructions(text)
    assert (ins.verb.lemma, ins.action, ins.objects) == ("stop", "Stopping", ())


def test_the_command_behind_a_numbered_heading_is_parsed_without_the_heading_s_space(importer):
    """"Step 6: Switch everything off again, pour ...": with a leading space token the small model
    made "Switch" a clause of "pour"."""
    instructions, _ = importer.instructions(
        "Step 6: Switch everything off again, pour the baking soda into the sink and slowly add the vinegar.")
    assert [i.verb.lemma for i in instructions] == ["switch_off", "pour", "add"]


def test_a_verb_the_parser_took_for_a_noun_behind_and_before_until_is_a_command(importer):
    instructions, _ = importer.instructions("Put the nuts in the blender and pulse until they are fine.")
    assert [(i.verb.lemma, i.action) for i in instructions] == [
        ("put", "PuttingSomethingSomewhere"), ("pulse", "ChoppingSomething")]
    instructions, _ = importer.instructions("Add the flour and sugar for the crust.")
    assert [i.verb.lemma for i in instructions] == ["add"]
    # (a further thing of the kind of the one before is the list's: no salting)
    instructions, _ = importer.instructions("Pack in the lemon wedges and salt until the jar is full.")
    assert [i.verb.lemma for i in instructions] == ["pack"]
    instructions, _ = importer.instructions("Pour in the milk and the oil and mix until a soft dough forms.")
    assert [i.verb.lemma for i in instructions] == ["pour", "mix"]     # (a mix is food too, but mostly a verb)


def test_a_verb_behind_a_clause_with_a_particle_read_as_a_preposition_is_the_next_command(importer):
    """"let them dry and brush on/prep a coat of varnish": the particle stands for the object, and
    a coat of a stuff is the stuff put on."""
    instructions, _ = importer.instructions("Stain the shelves, let them dry overnight and brush on a coat of wax.")
    assert [i.verb.lemma for i in instructions] == ["stain", "let", "brush"]
    assert [o.noun.lemma for o in instructions[-1].objects] == ["wax"]


def test_a_base_verb_the_tagger_read_as_an_adjective_shares_its_partner_s_object(importer):
    instructions, _ = importer.instructions("Put a drop of oil on the hinge and open and close the gate a few times.")
    assert [(i.verb.lemma, tuple(o.noun.lemma for o in i.objects)) for i in instructions] == [
        ("put", ("oil",)), ("open", ("gate",)), ("close", ("gate",))]


def test_peeling_off_a_wrapping_is_a_command_that_removes_it(importer):
    """WordNet's first sense of "peel off" is taking off clothes (verb.body), which alone is no robot action."""
    instructions, _ = importer.instructions("Lift the lamp out of the box and peel off the plastic wrap.")
    assert [(i.verb.lemma, i.action) for i in instructions] == [
        ("lift", "LiftingAnObject"), ("peel_off", "RemovingSomething")]


@pytest.mark.parametrize("text, expected", [
    ("A drop of oil on a rag works even better, but keep it away from the paint.", [("keep", False)]),
    ("Tweezers help to lift the splinter out, but never squeeze the skin around it.", [("squeeze", True)]),
    ("It hardens when cold, so warm it in the microwave for a few seconds.", [("warm", False)]),
    ("The soup keeps in the fridge for a day and is fine to freeze, but never bring it back to a boil.",
     [("bring", True)]),
    ("The blade should lie almost flat against the skin, and don't press at all.", [("press", True)]),
    # a statement's own coordination is no command
    ("The dough rises slowly and doubles in size overnight.", []),
])
def test_a_command_behind_a_statement_and_but_so_or_and_is_read(parse, text, expected):
    assert [(i.verb.lemma.split("_")[0], i.negated) for i in parse(text)] == expected


def test_a_base_verb_with_an_object_behind_a_participle_clause_is_the_next_command(importer):
    """"..., turning it to the left, and unscrew/JJ the nozzle": the tagger's adjective takes an object."""
    instructions, _ = importer.instructions("Loosen the collar with the pliers, turning it to the left, and unscrew the nozzle by hand.")
    assert [(i.verb.lemma, [o.noun.lemma for o in i.objects]) for i in instructions] == [
        ("loosen", ["collar"]), ("unscrew", ["nozzle"])]


def test_a_command_only_the_articled_reading_finds_is_added_to_the_first_reading_s(importer):
    """"cover it with rubbing alcohol and screw/VBD the lid on": the first parse hung "screw" on the
    alcohol; the reading with the articles restored finds all three commands."""
    instructions, _ = importer.instructions("Drop the bead into the jar, cover it with rubbing alcohol and screw the lid on.")
    assert [i.verb.lemma for i in instructions] == ["drop", "cover", "screw"]
    instructions, _ = importer.instructions("Set the mango upright on a cutting board, stem end down.")
    assert [i.verb.lemma for i in instructions] == ["set"]


def test_a_leading_command_the_tagger_read_as_a_past_is_a_command(importer):
    """"Step 3: Screw/VBD the nuts back on by hand, then tighten them": spelled as its base form."""
    instructions, _ = importer.instructions("Step 3: Screw the nuts back on by hand, then tighten them with the wrench.")
    assert [(i.verb.lemma, [o.noun.lemma for o in i.objects]) for i in instructions] == [
        ("screw", ["nut"]), ("tighten", ["nut"])]


def test_commands_hung_on_the_statement_that_closes_a_comma_splice_are_read(importer):
    """"wipe ..., then press/advcl<picks ... and pull it off again, it picks up the dust"."""
    instructions, _ = importer.instructions(
        "wipe the lens with the cloth, then press a strip of tape on and pull it off again, it picks up the dust")
    assert [i.verb.lemma.split("_")[0] for i in instructions] == ["wipe", "press", "pull"]
    assert [o.noun.lemma for o in instructions[-1].objects] == ["tape"]


def test_a_next_clause_behind_then_that_the_tagger_read_as_a_past_is_a_command(importer):
    """", then lay/VBD/dep them on a towel": "lay" is the base form here, not the past of "lie"."""
    instructions, _ = importer.instructions("Rinse the brushes in warm water, or soak them for a minute, then lay them on a towel to dry.")
    assert [i.verb.lemma for i in instructions] == ["rinse", "soak", "lay"]


def test_sterilizing_is_a_command_that_disinfects(importer):
    """WordNet files "sterilize" under verbs of the body, which alone are no robot action."""
    (ins,), _ = importer.instructions("Sterilize the tweezers.")
    assert (ins.verb.lemma, ins.action) == ("sterilize", "Disinfecting")


def test_a_list_behind_stir_in_that_the_parser_made_the_subject_of_the_next_command_is_stirred_in(importer):
    """"Stir in the garlic, the chili powder/nsubj<pour, the oregano and ..., then pour in ...": "then" between
    the list's comma and the next verb keeps that verb a command, and the list is what is stirred in."""
    stir, pour = importer.instructions(
        "Stir in the garlic, the chili powder, the oregano and 1 teaspoon of salt, then pour in 1 cup (240 ml) of stock.")[0]
    assert (stir.verb.lemma, [o.noun.lemma for o in stir.objects]) == ("stir", ["garlic", "chili_powder", "oregano", "salt"])
    assert (pour.verb.lemma, [o.noun.lemma for o in pour.objects]) == ("pour", ["stock"])


def test_a_food_whose_first_senses_are_plants_is_what_is_stirred_in(importer):
    """"Stir in the onion": WordNet's first two senses of "onion" are plants, its third the food."""
    stir, _ = importer.instructions("Stir in the onion and cook it for 5 minutes.")[0]
    assert (stir.verb.lemma, [o.noun.lemma for o in stir.objects], stir.preps) == ("stir", ["onion"], ())


def test_an_opening_command_before_a_comma_and_a_next_command_tagged_as_a_past_is_read(importer):
    """"Quarter/NN/npadvmod<cut the onion, cut/VBD out the root and slice ...": both are commands."""
    instructions, _ = importer.instructions("Quarter the onion, cut out the root and slice the rest into thin strips.")
    assert [i.verb.lemma for i in instructions] == ["quarter", "cut_out", "slice"]
    assert [o.noun.lemma for o in instructions[0].objects] == ["onion"]


@pytest.mark.parametrize("text, preps", [
    ("Fold the corner in. Repeat this on the other three corners.", [("on", ["corner"])]),
    ("Wipe the left lens. Do the same on the right one.", [("on", ["lens"])]),
    ("Knot the ends. Do it again.", []),
])
def test_what_is_done_again_is_no_thing(importer, text, preps):
    """"Repeat this", "do the same", "do it again" name the action done before, not a thing: the
    golds annotate no object, only the phrase that says where it is done again."""
    ins = _commands(importer, text)[-1]
    assert ins.objects == () and [(p.word, [o.noun.lemma for o in p.objects]) for p in ins.preps] == preps


def test_a_state_tagged_as_the_root_behind_a_verb_taken_for_its_subject_is_still_the_command_s(importer):
    """"Pat/NNP/nsubj them/dobj dry/VBP/ROOT with paper towels": the tagger made the command a name
    and the state its verb; a noun has no object, so the sentence commands, the state names the
    action (drying) and its phrase is the action's."""
    cut, pat, lay = _commands(importer, "Cut the chicken into strips. Pat them dry with paper towels and lay them on wire racks.")
    assert (pat.verb.lemma, [o.noun.lemma for o in pat.objects], pat.action) == ("pat", ["strip"], "Drying")
    assert [(p.word, [o.noun.lemma for o in p.objects]) for p in pat.preps] == [("with", ["paper_towel"])]
    assert lay.verb.lemma == "lay" and [o.noun.lemma for o in lay.objects] == ["strip"]


@pytest.mark.parametrize("text, expected", [
    ("after about 10 min lift the lid and stir the sauce", [("lift", ["lid"]), ("stir", ["sauce"])]),
    ("for two layers pour half of the batter into each tin", [("pour", ["batter"])]),
    ("with wet hands shape the dough into balls", [("shape", ["dough"])]),
    ("for two loaves split the dough in half and shape each piece into a ball", [("split", ["dough"]), ("shape", ["piece"])]),
    # (and the statement behind the comma splice is cut off)
    ("for the greasy spots add a drop of dish soap to the water, the grease lifts right off", [("add", ["soap"])]),
])
def test_a_leading_phrase_with_no_comma_is_no_subject_of_the_command(importer, text, expected):
    """Forum lines drop the comma behind a leading phrase, and the parser makes its noun the subject of
    the command's verb ("for two layers/nsubj pour/VBP ..."): the command is read behind the phrase."""
    assert [(i.verb.lemma, [o.noun.lemma for o in i.objects]) for i in _commands(importer, text)] == expected


def test_a_statement_behind_a_personal_pronoun_after_a_comma_splice_is_cut_from_the_command(importer):
    """"and keep the saw sharp, a blunt one slips ..., i touch/VBP/ROOT mine up": a verb behind "i" is
    finite, so the root is a statement of its own and the command before the commas still counts."""
    assert [(i.verb.lemma, [o.noun.lemma for o in i.objects]) for i in _commands(
        importer, "and keep the saw sharp, a blunt one slips off the wood, i touch mine up with a file every month")] \
        == [("keep", ["saw"])]


@pytest.mark.parametrize("text", [
    "what you need: ice cubes, a plastic bag, a butter knife, dish soap, stain remover",
    "stuff you need: matches or a lighter, a big handful of tinder",
    "Things you'll need: a bucket, a sponge and a stepladder",
])
def test_a_line_of_what_is_needed_commands_nothing(importer, text):
    """Forum lists open with "what you need:" (no label the list of line labels knows): no "stain
    remover/VB" and no "stuff/VB matches"."""
    assert _commands(importer, text) == ()


def test_an_edit_label_of_a_forum_post_is_no_verb(importer):
    """"edit: peanut butter also loosens gum ...": the label heads a remark, it edits nothing."""
    assert _commands(importer, "edit: peanut butter also loosens gum if you dont have ice, lol") == ()


@pytest.mark.parametrize("text, expected", [
    ("dont pull the thread or tug at it while the glue is wet", [("pull", ["thread"], True), ("tug", [], True)]),
    ("never lift the bag with your back or twist while you carry it", [("lift", ["bag"], True), ("twist", [], True)]),
])
def test_a_verb_the_parser_listed_as_a_noun_behind_or_is_a_command_negated_like_its_partner(importer, text, expected):
    """"the thread or tug/NN at it", "your back or twist/NN while you ...": no noun takes "at it" or a
    clause with a subject of its own; the command is negated as the one "or" joins it to."""
    assert [(i.verb.lemma, [o.noun.lemma for o in i.objects], i.negated) for i in _commands(importer, text)] == expected


@pytest.mark.parametrize("text, expected", [
    ("Wear a mask while you sand and wipe the dust off with a damp cloth.", ["wear", "wipe_off"]),
    ("Rinse the rice an hour before you cook it and drain it in a sieve.", ["rinse", "drain"]),
    ("If you treat them gently and keep them dry, they last for years.", []),    # a condition goes on
])
def test_a_clause_of_time_ends_with_its_verb_and_the_next_verb_commands(importer, text, expected):
    """"while you sand and wipe the dust off": behind "while", "before" or "after" the reader's clause
    has one verb; a base-form verb with an object of its own after "and" is the next command."""
    assert [i.verb.lemma for i in _commands(importer, text)] == expected


@pytest.mark.parametrize("text, expected", [
    ("Tomatoes need a lot of sun, so watch where the shadows fall in the afternoon.", ["watch"]),
    ("Drain cleaners can damage old pipes.", []),
])
def test_a_statement_before_so_is_no_clause_of_the_command_behind_it(importer, text, expected):
    """"..., so watch where the shadows fall": the statement before the command is none of its
    complements (a verb that takes no clause heads no statement behind it: "drain cleaners can ...")."""
    assert [i.verb.lemma for i in _commands(importer, text)] == expected


def test_of_two_readings_of_a_command_the_one_behind_the_cue_that_grounds_more_things_wins(importer):
    """"Stir the ricotta, the egg and half of the parmesan together in a bowl" after a short first
    sentence: the plain parse loses the list and the bowl; read behind "Please" the command keeps
    them, and the reading that grounds more things is taken."""
    *_, stir = _commands(importer, "3. Make the filling. Stir the ricotta, the egg and half of the parmesan together in a bowl.")
    assert ([o.noun.lemma for o in stir.objects], [(p.word, [o.noun.lemma for o in p.objects]) for p in stir.preps]) \
        == (["ricotta", "egg", "parmesan"], [("in", ["bowl"])])


def test_a_sense_with_no_concept_of_its_own_takes_the_action_annotators_usually_gave_it(importer):
    """dab.v.01 has no concept in the mapping table; its hypernym's (putting) is broader than what the
    golds give "dab" in that sense eleven times out of eleven: applying stuff to a surface."""
    (ins,) = _commands(importer, "Dab a little glue on the knot.")
    assert (ins.verb.synset, ins.action) == ("dab.v.01", "ApplyingStuffToSurface")


@pytest.mark.parametrize("text, thing, complement, action", [
    # the parser made the noun a modifier of the verb ("the broth/compound simmer/NN", "the
    # mixture/amod rest/NN"): the noun is the thing, the verb what it does
    ("Lower the flame and let the broth simmer, covered, for 40 minutes.", "broth", Word("simmer", "VERB"), "SimmeringFood"),
    ("Let the batter rest for an hour before you fry it.", "batter", Word("rest", "VERB"), "LeavingAsIs"),
])
def test_a_verb_the_parser_made_the_head_of_the_object_of_let_is_what_the_thing_does(importer, text, thing, complement, action):
    *_, let = _commands(importer, text)
    assert (let.verb.lemma, [o.noun.lemma for o in let.objects], let.complement, let.action) == ("let", [thing], complement, action)


def test_what_is_let_happen_to_a_thing_puts_it_nowhere(importer):
    """WordNet's first sense of "set" is putting; a thing let set is only left alone to harden."""
    (ins,) = _commands(importer, "Let the varnish set overnight.")
    assert ([o.noun.lemma for o in ins.objects], ins.action) == (["varnish"], "LeavingAsIs")


@pytest.mark.parametrize("text, expected", [
    ("Lift the lid and check.", [("lift", ("lid",)), ("check", ())]),
    ("Grill the steaks for 4 minutes, then check for doneness.", [("grill", ("steak",)), ("check", ())]),
    ("Think it over and remember.", []),     # the reader's own thinking
])
def test_a_bare_check_is_a_command_and_other_bare_thinking_none(importer, text, expected):
    """"check" alone finds out whether something holds, which a robot can do; "remember" is the reader's."""
    assert [(i.verb.lemma, tuple(o.noun.lemma for o in i.objects)) for i in _commands(importer, text)] == expected


@pytest.mark.parametrize("text, expected", [
    ("Rehang the curtains on the rail.", ("rehang", "Hanging-Putting")),
    ("Reattach the nozzle to the hose.", ("reattach", "AttachingSomething")),
])
def test_doing_again_a_verb_wordnet_lacks_has_the_verb_s_senses(importer, text, expected):
    """WordNet has no "rehang" or "reattach": the senses are those of the verb done again."""
    (ins,) = _commands(importer, text)
    assert (ins.verb.lemma, ins.action) == expected


@pytest.mark.parametrize("text, action", [
    ("Don't crowd the skillet.", "FillingProcess"),            # crowd.v.02: fill to overflowing
    ("Unhook the leash from the collar.", "RemovingSomething"),
    ("Tow the trailer to the ramp.", "PullingAnObject"),
    ("Cut out the stem.", "RemovingSomething"),                 # cut_out.v.01: delete or remove
    ("Tip the cooked beans into a colander.", "PuttingSomethingSomewhere"),     # tipped into a place: put there
    ("Tip the bottle slightly.", "TiltingAnObject"),
    ("Tip in the chopped tomatoes and stir well.", "AddingSth"),     # tipped in: added to what is there
])
def test_household_verbs_map_to_actions(importer, text, action):
    ins, *_ = _commands(importer, text)
    assert ins.action == action


@pytest.mark.parametrize("text, prep", [
    ("Tie the goat to the stake.", ("to", ("stake",))),
    ("Hang the bucket over the stake.", ("over", ("stake",))),
])
def test_a_landmark_with_a_sense_of_an_artifact_is_a_place(importer, text, prep):
    """"stake" is first a share and a marker (no place), but also a post driven into the ground."""
    (ins,) = _commands(importer, text)
    assert prep in {(p.word, tuple(o.noun.lemma for o in p.objects)) for p in ins.preps}


@pytest.mark.parametrize("text, prep", [
    ("Press the tip of the drill onto the mark.", ("onto", ("mark",))),
    ("Turn the knob to the padlock symbol.", ("to", ("symbol",))),
])
def test_a_mark_made_on_a_surface_is_a_place(importer, text, prep):
    """"mark" and "symbol" are first a grade and a sign (thoughts, words), but a mark on a surface or a
    printed symbol is where a thing is pressed or turned to; "keep in mind" stays no place."""
    (ins,) = _commands(importer, text)
    assert prep in {(p.word, tuple(o.noun.lemma for o in p.objects)) for p in ins.preps}


def test_a_thought_is_still_no_place(importer):
    (ins,) = _commands(importer, "Keep the timer in mind.")
    assert ins.preps == ()
