# The "defaults" stage of plan completion (app/planlib/complete.py): rules that fill what the
# instructions leave implicit from the discourse context of the plan, applied in this order.
# Each rule names the kind of gap it fills (`fills`, a condition over designator structure), the
# sources it tries in order, and the explanation recorded with every fill.  probcog's fills
# (likely-let: who sits where, which utensils) are a separate stage; none of these guess silently.
rules:
  - name: region-landmark-from-discourse
    fills: region-of            # (a location (region R) (of ?missing-of)) inside a placement goal
    role: of
    sources: [preceding-region-landmark, task-argument]
    explanation: >-
      "the {region}" names no object; it is read as the {region} of {value}, the landmark of
      {source}
  - name: bare-direction-landmark
    fills: bare-direction       # a relation to a direction (an object of a Side concept) with no landmark
    role: landmark
    sources: [same-designator-landmark, preceding-placed-object]
    explanation: >-
      "{direction}" gives a direction but no landmark; it is read as {relation} {value}, {source}

# Direction concepts (ontology subclasses of kr:Side) -> the spatial relation a bare direction
# stands for; a concept that is not listed is looked up through its ontology superclasses.
directions:
  RightSide: toTheRightOf
  LeftSide: toTheLeftOf
  FrontSide: inFrontOf-Generally
  BackSide: behind-Generally
  TopSide: aboveOf
  BottomSide: belowOf
