# Action concept (KnowRob/Cyc, as the importer produces it) -> the goal its instruction becomes.
#   goal:   which goal builder of app.planlib.generate turns the action's roles into a goal
#             place       Achieve(Loc(object, <purposeOf-Generic location>))
#             hold        Achieve(ObjectInHand(object))
#             open/close  Achieve(IsOpen(object)) / Achieve(Not(IsOpen(object)))
#             switch-on/switch-off  Achieve(SwitchedOn(device)) / Achieve(Not(SwitchedOn(device)))
#             fill        Achieve(Contains(object, <content>, amount))       (fill the pot with water)
#             pour        Achieve(Contains(<target>, object, amount))        (pour the milk into the bowl)
#             perceive    Perceive(object)
#             perform     Perform(an action (type <action>) ...) with the action's roles
#   method: the goal method (data/methods.yaml names) when not the default for the goal
#   action: the action type of a `perform` goal
#   needs_object: false when a `perform` action has no object (waiting)
#   goal: none marks a concept the library knowingly has no method for (its superclass would be wrong)
# Concepts not listed are looked up through their ontology superclasses (app.kb), else they become
# a Perform goal without a method, tagged "no-method": an explicit gap, never a guess.
PuttingSomethingSomewhere: {goal: place}
PuttingIntoARefrigerator:  {goal: place}
ServingFoodOrDrink:        {goal: place}
CarryingWhileLocomoting:   {goal: place}
LoadingADishwasher:        {goal: place}
TakingSomething:           {goal: hold}
RemovingSomething:         {goal: hold}
LiftingAnObject:           {goal: hold}
Collecting:                {goal: hold}
OpeningSomething:          {goal: open}
ClosingSomething:          {goal: close}
TurningOnPoweredDevice:    {goal: switch-on}
TurningOnHeatingDevice:    {goal: switch-on}
PluggingInAPowerCord:      {goal: switch-on}
TurningOffPoweredDevice:   {goal: switch-off}
TurningOffHeatingDevice:   {goal: switch-off}
UnpluggingAPowerCord:      {goal: switch-off}
FillingProcess:            {goal: fill}
PouringSomethingInto:      {goal: pour, method: pour}
AddingSth:                 {goal: pour, method: pour}
Draining:                  {goal: pour, method: pour}
VisualPerception:          {goal: perceive}
SelectingSomething:        {goal: perceive}
CheckingWhetherConditionObtains: {goal: perceive}
Stirring:                  {goal: perform, action: stirring}
Shaking:                   {goal: perform, action: stirring}
FlippingAnObject:          {goal: perform, action: flipping}
TurningAnObject:           {goal: perform, action: flipping}
Waiting:                   {goal: perform, action: waiting, needs_object: false}
Boiling:                   {goal: perform, action: waiting}
BoilingFood:               {goal: perform, action: waiting}
Steeping:                  {goal: perform, action: waiting}
LeavingAsIs:               {goal: perform, action: waiting, needs_object: false}
Cleaning:                  {goal: none}               # kb: a RemovingSomething, but not a pick-up
