# Ontology class -> VirtualHome object class (names as they occur in VirtualHome's crowd-sourced
# programs, xavierpuigf/virtualhome).  VirtualHome has no drawers in its programs: a drawer is a
# kitchen_cabinet there.  Classes not listed fall back to their superclasses (app.kb), then to the
# designator's lemma, then to the class name's words joined with "_".
classes:
  DrinkingMug: cup
  Cup: cup
  DrinkingGlass: drinking_glass
  DinnerPlate: plate
  Plate: plate
  Bowl-Eating: bowl
  Fork-SilverwarePiece: fork
  TableKnife: knife
  Knife: knife
  Spoon-SilverwarePiece: spoon
  Spoon: spoon
  PlaceMat: placemat
  Napkin: napkin
  Table-PieceOfFurniture: table
  KitchenTable: table
  Chair-PieceOfFurniture: chair
  Cupboard: cupboard
  Drawer: kitchen_cabinet
  Refrigerator: fridge
  Stove: stove
  Oven: oven
  CookingPot: cookingpot
  FryingPan: fryingpan
  Sink: sink
  Faucet: faucet
  Water: water
  Milk: milk
  Toaster: toaster
  Microwave: microwave
  CoffeeMaker: coffe_maker
  Dishwasher: dishwasher
  Spatula: spatula
# plan action -> VirtualHome action (script syntax "[Action] <obj> (n) [<obj2> (m)]")
actions:
  navigate: Walk
  perceive: Find
  pick-up: Grab
  put-down: PutBack
  open: Open
  close: Close
  turn-on: SwitchOn
  turn-off: SwitchOff
  pour: Pour
  fill: Pour
  stir: Stir
  wait: Wait
