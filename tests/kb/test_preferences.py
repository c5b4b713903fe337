"""Selectional preferences, context words and the coverage links of the household ontology."""
from __future__ import annotations

import pytest


def test_preferences_are_inherited_and_an_empty_entry_stops_them(onto) -> None:
    objects, goals = onto.preferences("CarryingWhileLocomoting")     # from TransportationEvent
    assert "HouseholdObject" in objects and "HouseholdRegion" in goals
    assert onto.preferences("IntrinsicStateChangeEvent") == ((), ("HouseholdQuantity",))
    assert onto.preferences("TurningOnPoweredDevice") == ((), ())      # ChangingDeviceState: {}
    assert onto.preferences("Cleaning") == ((), ())                    # nothing declared


def test_preference_fit_counts_only_misfits(onto) -> None:
    # bringing something to a table is no change of state; bringing it to a boil is
    assert onto.preference_fit("CausingToBeInACertainCondition", ["Water"], ["Table-PieceOfFurniture"]) == -1.0
    assert onto.preference_fit("CausingToBeInACertainCondition", ["Water"], ["BoilingPoint"]) == 0.0
    assert onto.preference_fit("DrinkingEvent", ["CoffeeBeans"]) == -1.0
    assert onto.preference_fit("DrinkingEvent", ["Coffee-Beverage"]) == 0.0
    assert onto.preference_fit("DrinkingEvent", [None]) == 0.0         # an unknown filler says nothing
    # two slots judged: the object fits, the goal does not
    assert onto.preference_fit("CarryingWhileLocomoting", ["DrinkingMug"], ["BoilingPoint"]) == -0.5


def test_context_words_belong_to_their_own_class_only(onto) -> None:
    assert "soil" in onto.context_words("Flowerpot").split()
    assert "stove" in onto.context_words("StoveTopCookingPot").split()
    assert onto.context_words("Teapot") == ""                          # HotBeveragePot's are not inherited


@pytest.mark.parametrize("synset, concept", [
    ("pot.n.04", "Flowerpot"), ("cat.n.01", "HouseCat"), ("keyboard.n.01", "ComputerKeyboard"),
    ("turn_down.v.05", "ControllingAPhysicalDevice"), ("allow.v.04", "PuttingSomethingSomewhere"),
])
def test_coverage_links(mapping, synset, concept) -> None:
    assert mapping.concepts_for_synset(synset)[0] == concept


def test_category_links_reach_unlisted_things_through_their_hypernyms(mapping, onto, wordnet) -> None:
    # no row of their own: a razor is a kind of tool, a printer a machine, a child a person
    for synset, concept in (("printer.n.03", "MechanicalDevice"), ("child.n.01", "Person"),
                            ("toothbrush.n.01", "Brush-Cleaning")):
        assert mapping.concept_for_synset(synset, wordnet=wordnet) == concept
        assert onto.is_household(concept)


def test_people_and_pets_are_household_agents(onto) -> None:
    assert onto.is_a("Person", "HouseholdAgent") and onto.is_a("HouseCat", "HouseholdAgent")
    assert not onto.is_a("Person", "HouseholdObject")
