# Goal -> the goal method (generic plan) that achieves it; the names are expansion functions
# registered in app.planlib.methods.  Keys: "<Goal>/<Occasion>" ("Achieve/Not/IsOpen" for negated
# occasions), "Perceive", "Perform/<action type>".
Achieve/Loc:                transport      # fetch the object, go where the location can be reached, put it down
Achieve/ObjectInHand:       fetch          # find the object, reach it, pick it up with a free arm
Achieve/IsOpen:             open
Achieve/Not/IsOpen:         close
Achieve/SwitchedOn:         switch-on
Achieve/Not/SwitchedOn:     switch-off
Achieve/Contains:           fill           # the concept table selects "pour" for pouring concepts
Perceive:                   find           # go where the object is likely visible, perceive it
Perform/stirring:           stir
Perform/flipping:           flip
Perform/waiting:            wait
