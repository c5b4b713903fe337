# Structure of cogito's default table-setting BLN (no parameters: make_default_model.py learns them).
# Who takes part depends on the person and the meal; where a person sits on the person and the seat;
# what a person eats on the person and the meal; which utensils serve a food on the food and the
# meal (place mats at dinner); a person
# uses a utensil if any food they eat needs it (an OR over foods). Hard constraints: a seat holds at
# most one person, and every participant sits at exactly one seat.
format: cogito-bln/1
name: table_setting
description: >-
  cogito's default table-setting model: participation, seating, food and utensils of a household's
  meals, learned from the invented observations in table_setting_observations.yaml (see README.md).
domains:
  person: []
  meal: []
  seat: [Seat0, Seat1, Seat2, Seat3]
  utensil: [Plate, Cup, Bowl, Knife, Fork, Spoon, Glass, Napkin, PlaceMat]
  food: [Bread, Cereals, Eggs, Fruit, Soup, Pasta, Salad, Meat, Coffee, Tea, Juice, Water]
  personName: [Anna, Bert, Charly, Dorothy, Emily, Frank]
  mealType: [Breakfast, Lunch, Dinner]
predicates:
  name: {args: [person], range: personName}
  mealT: {args: [meal], range: mealType}
  takesPartIn: {args: [person, meal]}
  sitsAtIn: {args: [person, seat, meal]}
  consumesAnyIn: {args: [person, food, meal]}
  usesForIn: {args: [person, utensil, food, meal]}
  usesAnyIn: {args: [person, utensil, meal]}
fragments:
  - child: name(p)
  - child: mealT(m)
  - child: takesPartIn(p, m)
    parents: ["name(p)", "mealT(m)"]
  - child: sitsAtIn(p, pl, m)
    parents: ["name(p)", pl, "takesPartIn(p, m)"]
  - child: consumesAnyIn(p, f, m)
    parents: ["name(p)", "mealT(m)", f, "takesPartIn(p, m)"]
  - child: usesForIn(p, u, f, m)
    parents: ["consumesAnyIn(p, f, m)", u, f, "mealT(m)"]
aggregators:
  - {child: "usesAnyIn(p, u, m)", function: OR, over: [f], parent: "usesForIn(p, u, f, m)"}
constraints:
  - "sitsAtIn(p, pl, m) ^ sitsAtIn(p2, pl, m) => p = p2"
  - "takesPartIn(p, m) => (EXIST pl (sitsAtIn(p, pl, m) ^ !(EXIST pl2 (sitsAtIn(p, pl2, m) ^ pl != pl2))))"
  - "sitsAtIn(p, pl, m) => takesPartIn(p, m)"
