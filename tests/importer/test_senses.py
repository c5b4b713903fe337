"""Word-sense disambiguation against real WordNet 3.0 and the project's ontology and mapping."""
from __future__ import annotations

import pytest

from app.importer.senses import SenseCounts, SenseDisambiguator, train
from app.importer.service import get_importer
from app.importer.types import Instr, Obj, Prep, Word


@pytest.fixture(scope="module")
def untrained():
    """A disambiguator with no learned counts: only WordNet order, the mapping and the 2010 statistics."""
    base = get_importer().senses
    return SenseDisambiguator(base.wn, base.mapping, base.onto, base.stats, SenseCounts())


def _instr(verb, objects=(), preps=()):
    return Instr(Word(verb, "VERB"), tuple(Obj(Word(o, "NOUN")) for o in objects),
                 tuple(Prep(p, (Obj(Word(lm, "NOUN")),)) for p, lm in preps))


def test_nouns_prefer_senses_that_name_household_things(untrained):
    # plate.n.01 is a sheet of metal; the dinner plate is WordNet's 4th sense
    plate = untrained.noun("plate")
    assert plate.synset == "plate.n.04" and plate.concept == "DinnerPlate"
    assert untrained.noun("burner").synset == "burner.n.02"      # the stove's burner, not a person
    assert "home_plate.n.01" in plate.candidates      # NLTK names plate.n.01 by its first lemma


def test_verb_sense_comes_with_its_action_concept(untrained):
    ins = untrained.annotate(_instr("place", ["cup"], [("on", "table")]))
    assert ins.verb.synset == "put.v.01" and ins.action == "PuttingSomethingSomewhere"
    assert ins.preps[0].objects[0].noun.concept == "Table-PieceOfFurniture"


def test_prepositions_steer_the_verb_sense(untrained):
    # the paper's example: "take ... from" is taking something, the disambiguator must not pick a
    # sense whose action never occurs with "from"
    ins = untrained.annotate(_instr("take", ["cup"], [("from", "cupboard")]))
    assert ins.action in ("TakingSomething", "RemovingSomething")


def test_training_on_annotations_changes_the_choice(untrained):
    record = {"instructions": [{"verb": {"lemma": "get", "synset": "bring.v.04"}, "objects": [
        {"lemma": "jug", "synset": "jug.n.01"}], "preps": []}]}
    counts = train([record] * 3)
    assert counts.verb["get"] == {"bring.v.04": 3}
    trained = SenseDisambiguator(untrained.wn, untrained.mapping, untrained.onto, untrained.stats, counts)
    assert trained.annotate(_instr("get", ["jug"])).verb.synset == "bring.v.04"


def test_the_kind_of_thing_acted_on_steers_the_verb_sense(untrained):
    """Two annotated "make" lines of tidying and eight of cooking: with a thing of the house it is tidying, with a
    stuff it is cooking; the same counts decide both ways by the object's kind alone."""
    def made(synset, noun, noun_synset):
        return {"instructions": [{"verb": {"lemma": "make", "synset": synset}, "preps": [],
                                  "objects": [{"lemma": noun, "synset": noun_synset}]}]}
    counts = train([made("make.v.27", "bed", "bed.n.01")] * 2 + [made("make.v.15", "soup", "soup.n.01")] * 8)
    assert counts.verb_object_kind["make"] == {"HouseholdObject": {"make.v.27": 2}, "Stuff": {"make.v.15": 8}}
    trained = SenseDisambiguator(untrained.wn, untrained.mapping, untrained.onto, untrained.stats, counts)
    assert trained.annotate(_instr("make", ["sofa"])).verb.synset == "make.v.27"
    assert trained.annotate(_instr("make", ["gravy"])).verb.synset == "make.v.15"


def test_counts_round_trip_through_the_data_file(tmp_path):
    counts = train([{"instructions": [{"verb": {"lemma": "stir", "synset": "stir.v.01"}, "objects": [],
                                       "preps": [{"prep": "with", "objects": [{"lemma": "spoon", "synset": "spoon.n.01"}]}]}]}])
    path = tmp_path / "counts.json"
    counts.save(path)
    again = SenseCounts.load(path)
    assert again.verb == {"stir": {"stir.v.01": 1}}
    assert again.verb_prep["stir"] == {"with": {"stir.v.01": 1}}
    assert again.noun["spoon"] == {"spoon.n.01": 1}


@pytest.mark.parametrize("verb, keep", [("enjoy", False), ("reflect", False), ("stir", True), ("serve", True)])
def test_bare_verbs_of_feeling_or_thinking_are_no_commands(untrained, verb, keep):
    assert untrained.is_command(untrained.annotate(_instr(verb))) is keep


def test_unknown_word_has_no_candidates(untrained):
    word = untrained.noun("glorpnik")
    assert word.synset is None and word.candidates == ()


@pytest.mark.parametrize("text, preps", [
    ("Rub the wax into the table in small circles.", {("into", ("table",))}),   # a shape is no place
    ("Cut the apple in half.", {("in", ("half",))}),                # a part it ends up in stays
    ("Bring the water to a boil.", {("to", ("boil",))}),            # a state the ontology knows stays
    ("Turn the dial to the highest setting.", {("to", ("setting",))}),
])
def test_a_phrase_whose_landmark_is_abstract_and_no_household_thing_is_no_place(text, preps):
    (ins,), _ = get_importer().instructions(text)
    assert {(p.word, tuple(o.noun.lemma for o in p.objects)) for p in ins.preps} == preps


@pytest.mark.parametrize("text, synset, concept", [
    ("Stir in the grated cheese.", "stir.v.08", "AddingSth"),     # "mix or add by stirring"
    ("Stir the honey in.", "stir.v.08", "AddingSth"),
    ("Stir in a little more salt.", "stir.v.08", "AddingSth"),    # an amount with no number, no place
    ("Stir the soup.", "stir.v.01", "Stirring"),
    ("Whisk in the sugar.", "whisk.v.04", "AddingSth"),      # no sense of "whisk" adds: the mixing one does
    ("Fold in the flour with a spatula.", "fold.v.02", "AddingSth"),
    ("Fold the towel.", "fold.v.01", "Folding"),
])
def test_a_particle_in_without_a_place_is_adding_what_is_worked_in(text, synset, concept):
    (ins,), _ = get_importer().instructions(text)
    assert (ins.verb.synset, ins.action) == (synset, concept)


@pytest.mark.parametrize("text, preps", [
    # the parser hung the spoon on the bowl; a bowl has no spoon: the scooping uses it
    ("Scoop the rice into a bowl with a large spoon.", {("into", ("bowl",)), ("with", ("spoon",))}),
    ("Put the bread in a bag with a zipper.", {("in", ("bag",))}),     # a part of the bag stays its own
    ("Put the rest of the soup in a container with a lid.", {("in", ("container",))}),  # hung on the verb
])
def test_a_tool_hung_on_the_landmark_is_the_action_s_instrument(text, preps):
    (ins,), _ = get_importer().instructions(text)
    assert {(p.word, tuple(o.noun.lemma for o in p.objects)) for p in ins.preps} == preps


def test_a_landmark_that_is_a_kind_of_household_space_is_a_place():
    (ins,), _ = get_importer().instructions("Put the olives in the gaps between the cheeses.")
    assert [p.word for p in ins.preps] == ["in"]


def _noun_counts(lemma: str, synset: str, howtos: int) -> SenseCounts:
    """``lemma`` annotated as ``synset`` in ``howtos`` different how-tos."""
    return train([{"howto": f"howto{n}", "instructions": [{"verb": {"lemma": "hold", "synset": "keep.v.01"}, "preps": [],
                   "objects": [{"lemma": lemma, "synset": synset}]}]} for n in range(howtos)])


def test_one_how_to_with_an_unlinked_sense_does_not_outvote_the_household_sense(untrained):
    # a baster's rubber bulb (bulb.n.03, no household concept) annotated once must not make every
    # later "bulb" one: the light bulb is the household thing; many annotations still win
    once = SenseDisambiguator(untrained.wn, untrained.mapping, untrained.onto, untrained.stats,
                              _noun_counts("bulb", "bulb.n.03", 1))
    bulb = once.noun("bulb")
    assert bulb.synset == "light_bulb.n.01" and bulb.concept == "Lightbulb"
    often = SenseDisambiguator(untrained.wn, untrained.mapping, untrained.onto, untrained.stats,
                               _noun_counts("bulb", "bulb.n.03", 6))
    assert often.noun("bulb").synset == "bulb.n.03"


def test_senses_right_under_household_classes_are_told_apart_by_their_context(untrained):
    # neither sense of "doormat" has a link of its own: weakling.n.01 sits under Person, doormat.n.02
    # under the mat; beside the floor and the door it is the mat, whatever WordNet lists first
    doormat = untrained.noun("doormat", local=("door", "floor", "shake", "vacuum"))
    assert doormat.synset == "doormat.n.02" and doormat.concept is not None


def test_gripping_is_grasping_not_taking():
    """grip.v.01 ("hold fast or firmly") is GraspingSomething: the robot closes its hand on the
    thing where it is; TakingSomething would carry it off (it came through the hypernym before)."""
    (ins,), _ = get_importer().instructions("Grip the handle with both hands.")
    assert (ins.verb.synset, ins.action) == ("grip.v.01", "GraspingSomething")


@pytest.mark.parametrize("text", ["Take the rug outside.", "Take the laundry basket upstairs."])
def test_a_direction_makes_taking_carrying_somewhere(text):
    """"take the rug outside" goes somewhere as "take the rug to the yard" does: bring.v.01, not
    taking it into one's hands (the learned "take ... to" counts answer for the bare direction)."""
    (ins,), _ = get_importer().instructions(text)
    assert (ins.verb.synset, ins.action) == ("bring.v.01", "CarryingWhileLocomoting")


@pytest.mark.parametrize("text, synset, action", [
    ("Make a tomato sauce for the pasta.", "make.v.15", "Making"),     # made from its constituents
    ("Make the bed.", "make.v.27", "ArrangingObjects"),                # put in order
])
def test_making_a_dish_is_no_tidying(text, synset, action):
    (ins,), _ = get_importer().instructions(text)
    assert (ins.verb.synset, ins.action) == (synset, action)


@pytest.mark.parametrize("text, lemma, synset, concept", [
    ("Slide the lint screen out of the dryer.", "screen", "screen.n.05", "Filter"),      # netting in a frame
    ("Buff the toe of the boot.", "toe", "toe.n.02", "PhysicalPartOfObject"),          # the boot's, not a foot's
])
def test_household_parts_named_like_other_things_are_the_household_parts(text, lemma, synset, concept):
    (ins,), _ = get_importer().instructions(text)
    noun = ins.objects[0].noun
    assert (noun.lemma, noun.synset, noun.concept) == (lemma, synset, concept)


@pytest.mark.parametrize("lemma, synset", [("walnut", "walnut.n.01"), ("pecan", "pecan.n.03"),
                                           ("chestnut", "chestnut.n.03"), ("hazelnut", "hazelnut.n.02")])
def test_a_nut_in_a_kitchen_instruction_is_the_food_not_its_tree_or_wood(untrained, lemma, synset):
    """WordNet files the nuts people eat under the plant's fruit, two steps below the Nut-Food link,
    while the tree and the wood sit right under household classes; the edible nuts are linked as
    food now, so "chop the pecans" is no chopping of pecan wood."""
    nut = untrained.noun(lemma, local=("chop", "bowl"))
    assert nut.synset == synset and nut.concept == "Nut-Food"


@pytest.mark.parametrize("text, action", [
    ("Turn the heat down to low.", "ControllingAPhysicalDevice"),   # the heat is set, no device switched on
    ("Reduce the heat to medium.", "ControllingAPhysicalDevice"),
    ("Turn the burner to high.", "TurningOnHeatingDevice"),         # a burner set to a level is switched on
])
def test_setting_the_heat_is_controlling_it_switching_a_burner_to_a_level_turns_it_on(text, action):
    (ins,), _ = get_importer().instructions(text)
    assert ins.action == action


@pytest.mark.parametrize("text, synset, action", [
    ("Break the chocolate into small pieces.", "break.v.05", "SeparatingSomething"),
    ("Break off the tough ends of the asparagus.", "break.v.43", "RemovingSomething"),
    ("Snap off the ends of the beans.", "break.v.43", "RemovingSomething"),
])
def test_breaking_into_pieces_separates_breaking_off_removes_a_piece(text, synset, action):
    (ins,), _ = get_importer().instructions(text)
    assert (ins.verb.synset, ins.action) == (synset, action)


@pytest.mark.parametrize("text, actions", [
    ("Spread the butter over the warm toast.", {"SpreadingOntoSurface"}),   # stuff spread onto a surface
    ("Spread the compost over the soil.", {"SpreadingOntoSurface"}),
    # a sheet opened out or laid on the table, no coat of stuff (the golds split 6 : 9 between the two)
    ("Spread the tablecloth over the table.", {"Unfolding", "PuttingSomethingSomewhere"}),
])
def test_spreading_stuff_coats_a_surface_spreading_a_sheet_lays_it_out(text, actions):
    (ins,), _ = get_importer().instructions(text)
    assert ins.action in actions


@pytest.mark.parametrize("text, synset, action", [
    ("Tighten the loose screw with a screwdriver.", "screw.n.04", "AttachingSomething"),   # no prison guard
    ("Screw the new bulb into the lamp.", "light_bulb.n.01", "AttachingSomething"),
    ("Unscrew the old bulb.", "light_bulb.n.01", "RemovingSomething"),
    ("Screw the lid back on the jar.", "lid.n.02", "ClosingSomething"),                    # a lid closes its jar
])
def test_a_screw_or_bulb_screwed_in_is_attached_a_lid_closes(text, synset, action):
    (ins,), _ = get_importer().instructions(text)
    assert (ins.objects[0].noun.synset, ins.action) == (synset, action)


def test_moving_a_thing_to_the_fridge_puts_it_into_the_refrigerator():
    (ins,), _ = get_importer().instructions("Move the soup to the fridge the night before.")
    assert ins.action == "PuttingIntoARefrigerator"


def test_a_goal_that_is_part_of_the_fridge_puts_the_thing_into_the_refrigerator():
    (ins,), _ = get_importer().instructions("Set the bowl on the middle shelf of the fridge.")
    assert ins.action == "PuttingIntoARefrigerator"


@pytest.mark.parametrize("text, action", [
    ("Brush each pizza crust with some of the tomato sauce.", "ApplyingStuffToSurface"),   # stuff: applied
    ("Brush the crumbs out of the toaster with a pastry brush.", "RemovingSomething"),  # a tool: it sweeps out
])
def test_what_a_verb_is_done_with_stuff_or_a_tool_steers_its_sense(text, action):
    (ins,), _ = get_importer().instructions(text)
    assert ins.action == action


def test_a_quality_wordnet_lacks_is_no_landmark():
    """"for doneness": WordNet has no "doneness"; a word built as a quality names no place or thing."""
    (ins,), _ = get_importer().instructions("Test the cake for doneness with a toothpick.")
    assert [p.word for p in ins.preps] == ["with"]


def test_a_stuff_landmark_never_seen_with_the_verb_counts_as_a_thing():
    """"to the dry cleaner": WordNet's first cleaner is a cleansing agent (stuff); "take ... to" stuff
    was never annotated, "take ... to" a thing was bringing."""
    (ins,), _ = get_importer().instructions("Take the coats to the dry cleaner.")
    assert (ins.verb.synset, ins.action) == ("bring.v.01", "CarryingWhileLocomoting")


@pytest.mark.parametrize("text, action", [
    ("Tighten the nuts with a wrench.", "AttachingSomething"),    # every gold agrees: no closing
    ("Unscrew the hose from the tap.", "RemovingSomething"),
    ("Paint the legs of the chair.", "ApplyingStuffToSurface"),    # not "make a painting"
    ("Sand the surface lightly with sandpaper.", "Polishing"),
    ("Coil the hose into loops.", "RollingSomething"),
    ("Pump up the tire.", "FillingProcess"),
])
def test_household_repair_and_garden_verbs_have_their_actions(text, action):
    (ins,), _ = get_importer().instructions(text)
    assert ins.action == action


@pytest.mark.parametrize("text, lemma, concept", [
    ("Squeeze the caulk into the joint.", "caulk", "Sealant"),
    ("Squeeze the tire with your thumb.", "tire", "PhysicalPartOfObject"),
    ("Lean the bicycle against the wall.", "bicycle", "Vehicle-Household"),
])
def test_things_of_repairs_and_the_garage_map_to_concepts(text, lemma, concept):
    (ins,), _ = get_importer().instructions(text)
    assert (ins.objects[0].noun.lemma, ins.objects[0].noun.concept) == (lemma, concept)


@pytest.mark.parametrize("text, lemma, synset", [
    ("Unscrew the hose from the tap.", "hose", "hose.n.03"),        # a pipe at a tap, no stockings
    ("Open the valve on the tank.", "valve", "valve.n.03"),        # a control, no trumpet valve
])
def test_garden_and_plumbing_nouns_take_their_household_sense(text, lemma, synset):
    (ins,), _ = get_importer().instructions(text)
    assert (ins.objects[0].noun.lemma, ins.objects[0].noun.synset) == (lemma, synset)


@pytest.mark.parametrize("text, lemma, action", [
    ("Take the old faucet apart.", "take_apart", "SeparatingSomething"),       # "apart" is the verb's particle
    ("Loosen the wing nut with the wrench.", "loosen", "SeparatingSomething"),  # comes apart, not open
    ("Open the outdoor tap.", "open", "TurningOnWater"),                        # a tap opened lets water run
    ("Close the tap in the kitchen.", "close", "TurningOffWater"),
    ("Mow the back lawn.", "mow", "Pruning"),
    ("Cut the tall grass by the fence.", "cut", "Pruning"),                     # a living plant cut back
    ("Cut the bread into slices.", "cut", "CuttingInPieces"),                   # food is no plant pruned
    ("Spray the cleaner onto the mirror.", "spray", "Spraying"),                # a jet of droplets
    ("Thread the needle.", "thread", "PuttingSomethingIntoSomething"),
    ("Knock the ice off the scraper.", "knock", "RemovingSomething"),           # knocked off: taken away
    ("Kneel beside the flower bed.", "kneel", "VoluntaryBodyMovement"),
    ("Blanch the beans for 3 minutes.", "blanch", "BoilingFood"),
])
def test_diy_and_garden_actions_are_the_ones_the_golds_agree_on(text, lemma, action):
    (ins, *_), _ = get_importer().instructions(text)
    assert (ins.verb.lemma, ins.action) == (lemma, action)


def test_a_plural_tool_wordnet_lists_under_its_plural_keeps_it():
    """"shears" is a tool; spaCy's lemma "shear" is first a deformation (but "quarters" stay quarters)."""
    (ins,), _ = get_importer().instructions("Take the shears out of the vise.")
    assert (ins.objects[0].noun.lemma, ins.objects[0].noun.concept) == ("shears", "Scissors")
    (cut,), _ = get_importer().instructions("Cut the apple into quarters.")
    assert cut.preps[0].objects[0].noun.lemma == "quarter"


def test_a_sense_seen_with_the_instruction_s_preposition_key_outweighs_the_verb_s_prior(untrained):
    """Eleven settings are puttings (one with no place), two with no place set a device: "set the timer"
    (no place) is setting the device, "set the vase on the shelf" still a putting."""
    def record(synset, obj, preps):
        return {"instructions": [{"verb": {"lemma": "set", "synset": synset}, "objects": [
            {"lemma": obj, "synset": f"{obj}.n.01"}], "preps": preps}]}
    on_shelf = [{"prep": "on", "objects": [{"lemma": "shelf", "synset": "shelf.n.01"}]}]
    counts = train([record("put.v.01", "vase", on_shelf)] * 10 + [record("put.v.01", "lid", [])]
                   + [record("set.v.08", "timer", [])] * 2)
    trained = SenseDisambiguator(untrained.wn, untrained.mapping, untrained.onto, untrained.stats, counts)
    assert trained.annotate(_instr("set", ["timer"])).verb.synset == "set.v.08"
    assert trained.annotate(_instr("set", ["vase"], [("on", "shelf")])).verb.synset == "put.v.01"


def test_a_noun_written_in_the_plural_is_no_substance(untrained):
    """"dry the glasses with a towel": drinking glasses, even where the words around fit the material."""
    assert untrained.noun("glass", ("dry", "towel"), plural=True).synset == "glass.n.02"


@pytest.mark.parametrize("text, lemma, concept", [
    ("Lift the plastic cover off the tap.", "cover", "Covering-Protective"),
    ("Pull the plastic tab off the cartridge.", "tab", "Strip-Piece"),
    ("Wipe the rear window with a dry cloth.", "rear_window", "Window-Household"),
    ("Clean the metal terminal with a dry cloth.", "terminal", "ElectricalConnector"),
    ("Wipe the window frame with a damp sponge.", "window_frame", "Frame-Structure"),
])
def test_household_things_outside_the_kitchen_are_known_to_the_ontology(text, lemma, concept):
    (ins,), _ = get_importer().instructions(text)
    noun = ins.objects[0].noun
    assert (noun.lemma, noun.concept) == (lemma, concept)


def test_by_a_kind_or_a_quality_is_how_things_are_sorted_not_where(parse):
    """"sort the toys by type" (also with the article the telegraphic reading adds); beside a door
    "by" is a place.  ("lift the pot by the handles" names the part held: test_attachment.py.)"""
    from .conftest import core
    (ins,) = parse("Sort the toys by type.")
    assert core(ins) == ("sort", ("toy",), frozenset())
    (placed,) = parse("Stand the umbrella by the door.")
    assert core(placed) == ("stand", ("umbrella",), frozenset({("by", ("door",))}))


def test_a_particle_behind_the_object_is_counted_apart_from_one_beside_the_verb():
    """The golds write "push the lever down" as pushing and "push down the button" as pushing down:
    what they do with a particle behind the object decides that position only."""
    def record(text, lemma):
        return {"text": text, "instructions": [{"verb": {"lemma": lemma, "synset": None}, "objects": [], "preps": []}]}
    counts = train([record("Push the lever down.", "push"), record("Push the bolt down and turn it.", "push"),
                    record("Push down the button.", "push_down")])
    assert counts.phrasal["push_down"] == {"apart": 2, "joined": 1}
    assert counts.phrasal_apart("push_down")
    counts = train([record("Pick the cup up.", "pick_up"), record("Pick the cup up with both hands.", "pick_up")])
    assert counts.phrasal["pick_up"] == {"joined_apart": 2} and not counts.phrasal_apart("pick_up")


def test_the_shipped_counts_keep_a_particle_beside_the_verb_and_drop_one_behind_the_object(parse):
    from .conftest import core
    (behind,) = parse("Push the handle down.")
    (beside,) = parse("Push down the plunger.")
    assert core(behind)[0] == "push" and core(beside)[0] == "push_down"


def test_a_particle_beside_the_verb_that_annotators_keep_apart_stays_a_preposition(parse):
    """"Don't press on the screen" is pressing on a place ("press on" is WordNet's pushing ahead),
    "lift out the guard" lifting (the shipped counts saw both written plain, the particle beside the verb)."""
    from .conftest import core
    (pressed,) = parse("Don't press on the glass panel.")
    assert core(pressed) == ("press", (), frozenset({("on", ("panel",))}))
    (lifted,) = parse("Lift out the wire basket.")
    assert core(lifted)[:2] == ("lift", ("basket",))


def _annotated(lemma, synset, action, times):
    return [{"instructions": [{"verb": {"lemma": lemma, "synset": synset}, "action": action,
                               "objects": [], "preps": []}]}] * times


def _trained_on(records, text):
    """The one instruction of ``text`` read with sense counts learned from ``records`` alone."""
    importer = get_importer()
    saved = importer.senses.counts
    try:
        importer.senses.use_counts(train(records))
        (ins,), _ = importer.instructions(text)
    finally:
        importer.senses.use_counts(saved)
    return ins


@pytest.mark.parametrize("records, expected", [
    (_annotated("take_out", "take_out.v.06", "RemovingSomething", 3), "RemovingSomething"),
    (_annotated("take_out", "take_out.v.06", "RemovingSomething", 2), "RemovingSomething"),
    (_annotated("take_out", "take_out.v.06", "RemovingSomething", 1), "TakingSomething"),    # too few to go by
    (_annotated("take_out", "take_out.v.06", "RemovingSomething", 3)
     + _annotated("take_out", "take_out.v.06", "TakingSomething", 3), "TakingSomething"),    # no usual action
    (_annotated("take_out", "take_out.v.06", "RemovingSomething", 4)
     + _annotated("take_out", "take_out.v.06", "TakingSomething", 3), "RemovingSomething"),  # more than half
])
def test_the_action_annotators_usually_gave_the_verb_in_its_sense_is_its_action(records, expected):
    ins = _trained_on(records, "Take out the rubbish.")
    assert (ins.verb.synset, ins.action) == ("take_out.v.06", expected)


def test_an_action_the_goal_calls_for_outweighs_the_usual_action():
    """Putting milk in the fridge is putting it into a refrigerator, however often "put" was
    annotated as plain putting."""
    ins = _trained_on(_annotated("put", "put.v.01", "PuttingSomethingSomewhere", 5), "Put the milk in the fridge.")
    assert ins.action == "PuttingIntoARefrigerator"


@pytest.mark.parametrize("records, text, expected", [
    # the verb took its sense's first concept (Mixing): what annotators gave that sense is better knowledge
    (_annotated("stir", "stir.v.08", "AddingSth", 3), "Stir the sugar into the water.", "AddingSth"),
    # the objects chose the broader concept: wax is no food, however often melting was melting food
    (_annotated("melt", "melt.v.01", "MeltingFood", 3), "Melt the wax.", "Melting"),
    (_annotated("melt", "melt.v.01", "MeltingFood", 3), "Melt the butter.", "MeltingFood"),
    # the sense's second concept, narrower than its first, is what annotators gave it: watching is observing
    (_annotated("watch", "watch.v.01", "Observing", 3), "Watch the kettle closely.", "Observing"),
    (_annotated("watch", "watch.v.01", "VisualPerception", 3), "Watch the kettle closely.", "VisualPerception"),
])
def test_the_usual_action_among_the_sense_s_own_concepts_unless_the_objects_chose(records, text, expected):
    assert _trained_on(records, text).action == expected


@pytest.mark.parametrize("text, lemma, thing, synset, action", [
    # WordNet's "slip off" (take off with ease) had no action: the command was dropped (a skin
    # slipped off is peeled, the sense's narrower concept, as annotators have it)
    ("When the tomatoes are cool, slip off the skins.", "slip_off", "skin", "slip_off.v.01", "Peeling"),
    # "pull off" (remove by pulling), the sense the golds give, had none: plucking, a pulling, took its place
    ("Pull off the old tape slowly.", "pull_off", "tape", "draw_off.v.01", "RemovingSomething"),
])
def test_slipping_or_pulling_a_thing_off_removes_it(text, lemma, thing, synset, action):
    (ins,), _ = get_importer().instructions(text)
    assert (ins.verb.lemma, [o.noun.lemma for o in ins.objects], ins.verb.synset, ins.action) == (
        lemma, [thing], synset, action)
    assert get_importer().ontology.is_a(action, "RemovingSomething")


@pytest.mark.parametrize("text, synset, action", [
    ("Turn the stool upside down to reach the rungs.", "turn.v.10", "FlippingAnObject"),
    ("Turn the pillowcase inside out before you wash it.", "turn.v.10", "FlippingAnObject"),
    ("Turn the crate the right way up.", "turn.v.10", "FlippingAnObject"),
    ("Turn the knob slowly.", "turn.v.04", "TurningAnObject"),
])
def test_turning_a_thing_upside_down_or_inside_out_flips_it(text, synset, action):
    ins = get_importer().instructions(text)[0][0]
    assert (ins.verb.lemma, ins.verb.synset, ins.action) == ("turn", synset, action)


def test_a_sense_annotators_never_gave_the_verb_takes_the_action_they_gave_it_in_others():
    """"clip the sinker on": the disambiguator's sense (snipping) never occurs among the verb's
    annotations, which attach in every sense they use."""
    ins = _trained_on(_annotated("clip", "clip.v.03", "AttachingSomething", 3), "Clip the sinker onto the line.")
    assert ins.verb.synset != "clip.v.03" and ins.action == "AttachingSomething"


@pytest.mark.parametrize("lemma, concept", [
    ("graze", "Wound"), ("bruise", "Wound"), ("seashell", "Seashell"), ("pond", "BodyOfWater"),
    ("driveway", "Ground-Outdoors"), ("worm", "Invertebrate-Animal"), ("cash", "Money"),
    ("rain", "WeatherCondition"), ("repellent", "Coating-Substance"), ("sawhorse", "Object-SupportingFurniture"),
    ("clarinet", "PhysicalDevice"), ("gesso", "Paint"), ("insulation", "Material-Household"),
])
def test_things_of_first_aid_garden_and_beach_how_tos_have_concepts(untrained, lemma, concept):
    """A graze cleaned, a seashell rinsed in a pond, a car kept out of the rain: each must reach the
    knowledge base as a concept, or the instruction is not imported."""
    assert untrained.noun(lemma).concept == concept
