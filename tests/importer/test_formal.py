"""Formal instructions: action instances, spatial relations, completeness check, failure causes."""
from __future__ import annotations

import pytest

from app.importer.errors import NoInstructionsError
from app.importer.service import StepText, get_importer


@pytest.fixture(scope="module")
def importer():
    return get_importer()


def _one(importer, text, title="Test"):
    formal = importer.import_steps(title, [StepText(text)], require_instructions=False)
    return formal


def test_put_cup_on_table_as_in_the_paper(importer):
    formal = _one(importer, "Place a cup on the table.")
    (put,) = formal.actions
    assert put.concept == "PuttingSomethingSomewhere"
    assert [o.concept for o in put.object_acted_on] == ["DrinkingMug"]
    (rel,) = put.purpose
    assert (rel.relation, rel.figure.id, rel.ground.id, rel.ground.concept) == (
        "on-UnderspecifiedSurface", "cup1", "table1", "Table-PieceOfFurniture")
    assert put.missing_roles == ()


def test_completeness_check_names_the_missing_goal(importer):
    (put,) = _one(importer, "Put the cup.").actions
    assert put.missing_roles == ("purposeOf-Generic",)
    formal = _one(importer, "Put the cup.")
    assert formal.missing == {put.id: ("purposeOf-Generic",)}


def test_action_refined_by_its_goal(importer):
    (put,) = _one(importer, "Put the dirty plates into the dishwasher.").actions
    assert put.concept == "LoadingADishwasher"


def test_source_amount_and_duration_roles(importer):
    formal = importer.import_steps("Tea", [StepText("Take the milk from the refrigerator."),
                                           StepText("Add 200 ml of milk to the tea."),
                                           StepText("Wait for 5 minutes.")])
    take, add, wait = formal.actions
    assert [o.concept for o in take.from_location] == ["Refrigerator"]
    assert [(q.value, q.unit) for q in add.amounts] == [(200.0, "milliliter")]
    assert (wait.concept, wait.duration.value, wait.missing_roles) == ("Waiting", 5.0, ())
    # the same milk in both steps is one instance
    assert take.object_acted_on[0].id == add.object_acted_on[0].id == "milk1"


def test_part_of_nesting(importer):
    (put,) = _one(importer, "Place the napkin to the left of the center of the place mat.").actions
    (rel,) = put.purpose
    assert rel.relation == "toTheLeftOf"
    assert rel.ground.lemma == "center" and rel.ground.part_of.lemma == "place_mat"


def test_failure_for_a_word_wordnet_does_not_know(importer):
    formal = _one(importer, "Put the glorpnik on the table.")
    assert [f.kind for f in formal.failures] == ["missing_wordnet_entry"]
    assert "glorpnik" in formal.failures[0].detail


def test_task_from_the_title(importer):
    formal = importer.import_steps("How to Set a Table", [StepText("Place the plate on the table.")])
    assert formal.task in ("SettingATable", "ArrangingObjects", "PuttingSomethingSomewhere")
    assert [o.lemma for o in formal.task_args] == ["table"]
    # the table of the title and of the step is the same instance
    assert formal.actions[0].purpose[0].ground.id == formal.task_args[0].id


def test_no_instruction_at_all_is_an_error(importer):
    with pytest.raises(NoInstructionsError, match="no English instruction"):
        importer.import_steps("Notes", [StepText("The weather was nice."), StepText("Il fait beau.")])


def test_a_command_that_was_not_recognized_is_reported(importer):
    formal = importer.import_steps("T", [StepText("Put the cup on the table."),
                                         StepText("Make sure the pan is hot.")])
    assert [(f.kind, f.step_index) for f in formal.failures] == [("not_recognized", 2)]


@pytest.mark.parametrize("text, concept", [
    ("Heat up the grill.", "Preheating"),              # a heating device, no food: getting it hot
    ("Heat the oil in a skillet.", "HeatingFood"),
    ("Store the leftovers in the fridge.", "Storing"),  # storing stays storing; a plain putting is refined
    ("Put the leftovers in the fridge.", "PuttingIntoARefrigerator"),
    ("Cover the grill.", "ClosingSomething"),
    ("Let the fish cook.", "CookingFood"),             # the small clause's verb of making names the action
])
def test_objects_and_complements_refine_the_action(importer, text, concept):
    (action,) = _one(importer, text).actions
    assert action.concept == concept


@pytest.mark.parametrize("text, concept", [
    # the preposition says whether something is poured into or onto
    ("Pour the batter into the cake pan.", "PouringSomethingInto"),   # a pan is no surface poured onto
    ("Pour the milk into the coffee.", "PouringSomethingInto"),
    ("Pour the dressing over the salad.", "PouringSomethingOnto"),
    ("Pour some water onto the soil.", "PouringSomethingOnto"),
    # a verb sense without a link takes its hypernym's action
    ("Buff the table with a soft cloth.", "Polishing"),       # buff.v.02 is a way of polish.v.01
    ("Tap the jar on the counter.", "TouchingSomething"),     # tap.v.03 -> strike.v.01 -> touch.v.01
    # ... but a resulting state still names the action of an unlinked verb
    ("Pat the potatoes dry with a paper towel.", "Drying"),
    # household actions of the KB
    ("Remove the pits from the cherries.", "RemovingCoreOrPit"),   # a pit or a core taken out of a fruit
    ("Remove the stems from the cherries.", "RemovingSomething"),
    ("Avoid bleach.", "AvoidingSomething"),
    ("Roll up the towel.", "RollingSomething"),
    # setting and running devices
    ("Set the timer for three minutes.", "ControllingAPhysicalDevice"),   # set.v.08: set to a position
    ("Set the plate on the table.", "PuttingSomethingSomewhere"),
    ("Run the blender for 30 seconds.", "OperatingAHouseholdAppliance"),
    # covering a container closes it, with its lid if anything; with foil or a towel it is covered
    ("Cover the pot.", "ClosingSomething"),
    ("Cover the pan with a lid.", "ClosingSomething"),
    ("Cover the bowl with plastic wrap.", "CoveringSomething"),
    # pulling something out of or off something takes it away from there
    ("Pull the bag out of the bin.", "RemovingSomething"),
    ("Pull the chair toward the table.", "PullingAnObject"),
    # tableware is dried as dishes, a pan just dried
    ("Dry the glasses with a towel.", "DryingDishes"),
    ("Dry the skillet with a towel.", "Drying"),
    # a particle "out" (no phrasal verb, no goal) takes a thing out of where it was
    ("Gently slide the plant out.", "RemovingSomething"),
    ("Slide the tray into the oven.", "PuttingSomethingSomewhere"),
    ("Hang the rag out to dry.", "Hanging-Putting"),
    # ... as does one lifted or poured out or off
    ("Lift the rack out carefully.", "RemovingSomething"),
    ("Lift the crate onto the shelf.", "LiftingAnObject"),
    ("Pour the cooking water off.", "RemovingSomething"),
    ("Pour the soup into the bowls.", "PouringSomethingInto"),
    ("Drape the towel over the line.", "PuttingSomethingSomewhere"),    # drape.v.02: place casually
    # keep.v.01 is holding where the verb says hold
    ("Hold the jar under warm water.", "HoldingAnObject"),
    ("Keep the lid closed.", "MaintainingCondition"),
    # kept in a fridge, a jar, a drawer: stored there; kept in a room or warm in an oven: not
    ("Keep the pesto in a jar for up to a week.", "Storing"),
    ("Keep the batteries in a drawer.", "Storing"),
    ("Keep the puppy in the kitchen.", "MaintainingCondition"),
    ("Keep the pancakes warm in the oven.", "MaintainingCondition"),
    # a hand run over a thing touches it; a knife or a cord run along a way is put there
    ("Run your fingers over the fabric.", "TouchingSomething"),
    ("Run a palette knife around the rim of the tin.", "PuttingSomethingSomewhere"),
    ("Run the cord behind the desk.", "PuttingSomethingSomewhere"),
    ("Run the vacuum cleaner over the carpet.", "Vacuuming"),
    # a food boiled is cooked; a liquid boiled is only brought to the boil
    ("Boil the eggs for 8 minutes.", "BoilingFood"),
    ("Boil the syrup for 5 minutes.", "Boiling"),
])
def test_the_action_concept_of_household_commands(importer, text, concept):
    (action,) = _one(importer, text).actions
    assert action.concept == concept


@pytest.mark.parametrize("text, action", [
    ("Melt the wax in a double boiler.", "Melting"),             # no food: the state of matter changes
    ("Melt the butter in a small pan.", "MeltingFood"),
    ("Melt the cubes over low heat.", "MeltingFood"),            # pieces of food are food
    ("Heat the wax slowly.", "HeatingProcess"),
    ("Warm the milk in a saucepan.", "HeatingFood"),
    ("Warm a portion in the microwave.", "HeatingFood"),
])
def test_heating_or_melting_is_food_preparation_only_for_food(importer, text, action):
    (ins,), _ = importer.instructions(text)
    assert ins.action == action


@pytest.mark.parametrize("text", [
    "Tape the paper template to the board.",
    "Cut out the shapes and lay them on the tray.",
    "Shake the tent out and roll it up.",
    "Squeeze two drops of resin onto the chip.",
    "Sand each slat of the bench and read the manual.",
    "Lift the meat off the carcass.",
    # a frame, a map, a height, turf, the animals a household keeps, a step of the how-to
    "Screw the legs to the frame.",
    "Fold the map and put it in the glove compartment.",
    "Set the chair to the right height.",
    "Water the turf every morning.",
    "Feed the goat and the hens in the morning.",
    "If the stain stays, repeat steps 2 to 4.",
])
def test_things_of_crafts_and_outdoors_are_imported_into_the_knowledge_base(text):
    """A template, cut-out shapes, a tent, resin: every object and landmark maps to a concept, so the
    instruction reaches the knowledge base (no missing concept mapping)."""
    instrs, _ = get_importer().instructions(text)
    assert instrs and all(o.noun.concept for i in instrs for o in [*i.objects, *(x for p in i.preps for x in p.objects)])


@pytest.mark.parametrize("text, action", [
    ("Braid the three ropes loosely.", "ShapingSomething"),
    ("Tease the knots apart with your fingers.", "SeparatingSomething"),
    ("Save the cooking water for the sauce.", "Storing"),
    ("Start the engine again.", "TurningOnPoweredDevice"),
    ("Level the soil with a rake.", "ShapingSomething"),
    ("Throw in the bean sprouts.", "AddingSth"),
])
def test_verb_senses_the_golds_gave_an_action_now_have_one(text, action):
    (ins,), _ = get_importer().instructions(text)
    assert ins.action == action


@pytest.mark.parametrize("text, action", [
    # wrapping a box or a dish is wrapping it; only covering a pot or a grill closes it
    ("Wrap the shoebox in gift paper.", "Wrapping"),
    ("Wrap the casserole dish in plastic wrap.", "Wrapping"),
    # laundry is dried as laundry in a dryer or on a clothesline; boots left to dry are dried
    ("Dry the sheets in the dryer.", "DryingLaundry"),
    ("Let the boots dry by the door overnight.", "Drying"),
    ("Dry the sweater flat on a towel.", "Drying"),
    # oiling a grill greases it (the sense's hypernym "cover" made it closing the grill)
    ("Oil the grill before you light it.", "Greasing"),
    # centering a thing puts it in its intended position
    ("Center the frame on the wall.", "LocatingInIntendedPosition"),
    # a heating device lit is turned on, anything else lit is set burning
    ("Light the barbecue grill and close the lid.", "TurningOnHeatingDevice"),
    ("Light the gas burner under the kettle.", "TurningOnHeatingDevice"),
    ("Light the candles on the cake.", "CausingToBeInACertainCondition"),
])
def test_refinements_that_misfired_on_household_things(text, action):
    ins = get_importer().instructions(text)[0][0]
    assert ins.action == action
