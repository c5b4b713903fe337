# The apartment of the table-setting experiments (paper 001, Fig. 16): a kitchen (storage, stove,
# sink, refrigerator, the *kitchen table*) and a living room behind a doorway (the *living-room
# table*).  This scene sets the kitchen table; living_room.yaml extends it to set the other one.
#
# Frame: metres, x east, y north, z up; the floor is z = 0.  Every piece of furniture has its
# *front* on its local -y side (a cupboard opens towards local -y, a chair's sitter faces local -y);
# yaw (degrees) turns the local frame.  Furniture sizes are part of the scene; object sizes come
# from the ontology class (app.kb), never from here.  Objects stand on a `support` surface
# (furniture id, `id.shelf-N` of a cupboard, `id.drawer` of a drawer unit, or another object)
# at `at` = [dx, dy] in the support's frame.
name: kitchen
bounds: [0.0, 0.0, 10.0, 6.0]
dining_table: kitchen-table
robot_start: {x: 3.0, y: 4.2, yaw: 90}
rooms:
  - {id: kitchen, rect: [0.0, 0.0, 5.55, 6.0]}
  - {id: living-room, rect: [5.55, 0.0, 10.0, 6.0]}

walls:
  - {id: wall-south, from: [-0.1, -0.05], to: [10.1, -0.05]}
  - {id: wall-north, from: [-0.1, 6.05], to: [10.1, 6.05]}
  - {id: wall-west, from: [-0.05, 0.0], to: [-0.05, 6.0]}
  - {id: wall-east, from: [10.05, 0.0], to: [10.05, 6.0]}
  - {id: wall-kitchen-living-1, from: [5.55, 0.0], to: [5.55, 2.2]}
  - {id: wall-kitchen-living-2, from: [5.55, 3.6], to: [5.55, 6.0]}

furniture:
  - {id: drawer-unit, class: Drawer, kind: drawer, center: [0.4, 5.7], size: [0.7, 0.6, 0.9],
     drawer: {bottom: 0.72, height: 0.14, travel: 0.4}}
  - {id: counter, class: CounterTop, kind: block, center: [1.45, 5.7], size: [1.4, 0.6, 0.9]}
  - {id: sink, class: Sink, kind: block, center: [2.55, 5.7], size: [0.8, 0.6, 0.9]}
  - {id: stove, class: CookingRange, kind: block, center: [3.3, 5.7], size: [0.7, 0.6, 0.9], device: true}
  - {id: cupboard, class: Cupboard, kind: cupboard, center: [4.15, 5.75], size: [0.9, 0.5, 1.3],
     shelves: [0.45, 0.85], door: {hinge: east}}
  - {id: refrigerator, class: Refrigerator, kind: block, center: [5.05, 5.67], size: [0.7, 0.65, 1.8],
     device: true}
  - {id: kitchen-table, class: KitchenTable, kind: table, center: [2.4, 2.6], size: [1.2, 0.8, 0.75]}
  # chairs stand pulled out a little: the semantic map (belief) does not contain them
  - {id: kitchen-chair-0, class: Chair-PieceOfFurniture, kind: chair, center: [2.4, 1.95], yaw: 180, size: [0.45, 0.45, 0.9], movable: true}
  - {id: kitchen-chair-1, class: Chair-PieceOfFurniture, kind: chair, center: [3.25, 2.6], yaw: 270, size: [0.45, 0.45, 0.9], movable: true}
  - {id: kitchen-chair-2, class: Chair-PieceOfFurniture, kind: chair, center: [2.4, 3.25], yaw: 0, size: [0.45, 0.45, 0.9], movable: true}
  - {id: kitchen-chair-3, class: Chair-PieceOfFurniture, kind: chair, center: [1.55, 2.6], yaw: 90, size: [0.45, 0.45, 0.9], movable: true}
  - {id: living-room-table, class: DiningRoomTable, kind: table, center: [7.8, 3.0], size: [1.4, 0.9, 0.74]}
  - {id: living-chair-0, class: Chair-PieceOfFurniture, kind: chair, center: [7.8, 2.3], yaw: 180, size: [0.45, 0.45, 0.9], movable: true}
  - {id: living-chair-1, class: Chair-PieceOfFurniture, kind: chair, center: [8.75, 3.0], yaw: 270, size: [0.45, 0.45, 0.9], movable: true}
  - {id: living-chair-2, class: Chair-PieceOfFurniture, kind: chair, center: [7.8, 3.7], yaw: 0, size: [0.45, 0.45, 0.9], movable: true}
  - {id: living-chair-3, class: Chair-PieceOfFurniture, kind: chair, center: [6.85, 3.0], yaw: 90, size: [0.45, 0.45, 0.9], movable: true}
  - {id: sideboard, class: Sideboard, kind: block, center: [7.8, 5.72], size: [1.6, 0.5, 0.85]}

# four seats per table (Seat0..Seat3 as in the ProbCog table-setting model), each with its chair
seats:
  kitchen-table:
    - {name: Seat0, chair: kitchen-chair-0}
    - {name: Seat1, chair: kitchen-chair-1}
    - {name: Seat2, chair: kitchen-chair-2}
    - {name: Seat3, chair: kitchen-chair-3}
  living-room-table:
    - {name: Seat0, chair: living-chair-0}
    - {name: Seat1, chair: living-chair-1}
    - {name: Seat2, chair: living-chair-2}
    - {name: Seat3, chair: living-chair-3}

objects:
  # counter: place mats and napkins in stacks, the tray, the pancake mix
  - {id: placemat-0, class: PlaceMat, support: counter, at: [-0.42, 0.02]}
  - {id: placemat-1, class: PlaceMat, support: placemat-0}
  - {id: placemat-2, class: PlaceMat, support: placemat-1}
  - {id: placemat-3, class: PlaceMat, support: placemat-2}
  - {id: napkin-0, class: Napkin, support: counter, at: [0.0, 0.05]}
  - {id: napkin-1, class: Napkin, support: napkin-0}
  - {id: napkin-2, class: Napkin, support: napkin-1}
  - {id: napkin-3, class: Napkin, support: napkin-2}
  - {id: tray-0, class: Tray, support: counter, at: [0.4, 0.0]}
  - {id: pancake-mix-0, class: PancakeMix, support: counter, at: [-0.1, -0.2]}
  # sink: one place setting left to dry after washing up
  - {id: plate-4, class: DinnerPlate, support: sink, at: [-0.2, 0.0]}
  - {id: cup-4, class: DrinkingMug, support: sink, at: [0.33, 0.05]}
  - {id: fork-4, class: DinnerFork, support: sink, at: [0.18, -0.02]}
  - {id: knife-4, class: TableKnife, support: sink, at: [0.18, -0.1]}
  - {id: spoon-4, class: Spoon-SilverwarePiece, support: sink, at: [0.18, -0.2]}
  # stove: pot and pan
  - {id: pot-0, class: StoveTopCookingPot, support: stove, at: [-0.16, 0.1]}
  - {id: pan-0, class: OmelettePan, support: stove, at: [0.16, -0.1]}
  # cupboard, lower shelf: plates and bowls stacked; upper shelf: cups and glasses
  - {id: plate-0, class: DinnerPlate, support: cupboard.shelf-0, at: [-0.2, 0.0]}
  - {id: plate-1, class: DinnerPlate, support: plate-0}
  - {id: plate-2, class: DinnerPlate, support: plate-1}
  - {id: plate-3, class: DinnerPlate, support: plate-2}
  - {id: bowl-0, class: Bowl-Eating, support: cupboard.shelf-0, at: [0.2, 0.0]}
  - {id: bowl-1, class: Bowl-Eating, support: bowl-0}
  - {id: cup-0, class: DrinkingMug, support: cupboard.shelf-1, at: [-0.34, -0.1]}
  - {id: cup-1, class: DrinkingMug, support: cupboard.shelf-1, at: [-0.22, -0.1]}
  - {id: cup-2, class: DrinkingMug, support: cupboard.shelf-1, at: [-0.10, -0.1]}
  - {id: cup-3, class: DrinkingMug, support: cupboard.shelf-1, at: [0.02, -0.1]}
  - {id: glass-0, class: DrinkingGlass, support: cupboard.shelf-1, at: [0.14, -0.1]}
  - {id: glass-1, class: DrinkingGlass, support: cupboard.shelf-1, at: [0.24, -0.1]}
  - {id: glass-2, class: DrinkingGlass, support: cupboard.shelf-1, at: [0.34, -0.1]}
  - {id: glass-3, class: DrinkingGlass, support: cupboard.shelf-1, at: [0.24, 0.08]}
  # cutlery drawer: lying along the drawer's depth (yaw 90)
  - {id: fork-0, class: DinnerFork, support: drawer-unit.drawer, at: [-0.27, 0.0], yaw: 90}
  - {id: fork-1, class: DinnerFork, support: drawer-unit.drawer, at: [-0.23, 0.0], yaw: 90}
  - {id: fork-2, class: DinnerFork, support: drawer-unit.drawer, at: [-0.19, 0.0], yaw: 90}
  - {id: fork-3, class: DinnerFork, support: drawer-unit.drawer, at: [-0.15, 0.0], yaw: 90}
  - {id: knife-0, class: TableKnife, support: drawer-unit.drawer, at: [-0.06, 0.0], yaw: 90}
  - {id: knife-1, class: TableKnife, support: drawer-unit.drawer, at: [-0.02, 0.0], yaw: 90}
  - {id: knife-2, class: TableKnife, support: drawer-unit.drawer, at: [0.02, 0.0], yaw: 90}
  - {id: knife-3, class: TableKnife, support: drawer-unit.drawer, at: [0.06, 0.0], yaw: 90}
  - {id: spoon-0, class: Spoon-SilverwarePiece, support: drawer-unit.drawer, at: [0.15, 0.0], yaw: 90}
  - {id: spoon-1, class: Spoon-SilverwarePiece, support: drawer-unit.drawer, at: [0.19, 0.0], yaw: 90}
  - {id: spoon-2, class: Spoon-SilverwarePiece, support: drawer-unit.drawer, at: [0.23, 0.0], yaw: 90}
  - {id: spoon-3, class: Spoon-SilverwarePiece, support: drawer-unit.drawer, at: [0.27, 0.0], yaw: 90}
