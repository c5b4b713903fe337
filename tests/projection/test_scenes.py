"""Scenes are data files; they load with the ontology's sizes, and bad ones say what is wrong."""
from __future__ import annotations

import pytest

from app.projection.errors import (ObjectDoesNotFitError, SceneFormatError, UnknownObjectClassError,
                                   UnknownSceneError)
from app.projection.kbview import ontology
from app.projection.layout import build_layout, load_layout
from app.projection.scene import load_scene_file, scene_names

from .conftest import FIXTURES

REQUIRED_FURNITURE = {"CounterTop", "Cupboard", "Drawer", "CookingRange", "Sink", "Refrigerator", "KitchenTable",
                      "Chair-PieceOfFurniture"}
REQUIRED_OBJECTS = {"PlaceMat", "Napkin", "DinnerPlate", "DrinkingMug", "DrinkingGlass", "Bowl-Eating",
                    "DinnerFork", "TableKnife", "Spoon-SilverwarePiece", "Tray", "StoveTopCookingPot",
                    "OmelettePan", "PancakeMix"}


def test_shipped_scenes_and_both_tables_with_four_seated_chairs():
    assert {"kitchen", "living-room"} <= set(scene_names())
    for name, table in (("kitchen", "kitchen-table"), ("living-room", "living-room-table")):
        layout = load_layout(name)
        spec = layout.spec
        assert spec.dining_table == table
        seats = spec.seats_of()
        assert [s.name for s in seats] == ["Seat0", "Seat1", "Seat2", "Seat3"]
        assert all(spec.furniture_by_id(s.chair).kind == "chair" for s in seats)
        assert REQUIRED_FURNITURE <= {f.cls for f in spec.furniture}
        assert REQUIRED_OBJECTS <= {o.cls for o in layout.objects.values()}


def test_objects_have_the_ontology_sizes_and_stand_on_their_supports():
    layout = load_layout("kitchen")
    onto = ontology()
    for o in layout.objects.values():
        assert onto.has_class(o.cls)
        assert o.geom.size == pytest.approx(onto.physical(o.cls).size)
    plates = sorted((o for o in layout.objects.values() if o.support.startswith(("plate-", "cupboard.shelf-0"))
                     and o.cls == "DinnerPlate"), key=lambda o: o.pose[2])
    h = onto.physical("DinnerPlate").size[2]
    # the stack of four plates on the lower shelf (interior bottom at 0.45 m)
    assert [round(p.pose[2], 4) for p in plates] == [round(0.45 + h * (k + 0.5), 4) for k in range(4)]


def test_unknown_scene_names_the_known_ones():
    with pytest.raises(UnknownSceneError) as err:
        load_layout("moon-base")
    assert "moon-base" in str(err.value) and "kitchen" in str(err.value)
    assert load_layout("living_room").name == "living-room"       # '_' and '-' name the same scene


@pytest.mark.parametrize("fixture, error, words", [
    ("overlapping_cups.yaml", ObjectDoesNotFitError, ["mug-a", "mug-b", "overlap"]),
    ("plate_off_counter.yaml", ObjectDoesNotFitError, ["plate-x", "sticks out", "counter"]),
    ("too_tall_for_shelf.yaml", ObjectDoesNotFitError, ["pot-c", "ceiling"]),
    ("unknown_class.yaml", UnknownObjectClassError, ["gadget-0", "FluxCapacitor"]),
    ("missing_field.yaml", SceneFormatError, ["table-x", "size", "missing"]),
])
def test_bad_scenes_get_a_clear_error(fixture, error, words):
    with pytest.raises(error) as err:
        build_layout(load_scene_file(FIXTURES / "projection" / fixture))
    for w in words:
        assert w in str(err.value)
