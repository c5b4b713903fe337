# The default table-setting plan (paper 001 §6.2): what one place setting holds, in the order the
# items are brought (one per trip), where each is stored, and where it goes.  Locations are
# relations to the seat (the person's frame) and to items placed before, so the plate comes first.
# Class names are the ontology's (app/kb); the concrete scene (poses) is the projection's.
table: {type: Table-PieceOfFurniture}
storage:
  cupboard: {type: Cupboard}
  drawer: {type: Drawer}
items:
  - name: plate
    type: DinnerPlate
    storage: cupboard
    location: [[on-UnderspecifiedSurface, table], [inFrontOf-Generally, seat]]
  - name: cup
    type: Cup
    storage: cupboard
    location: [[on-UnderspecifiedSurface, table], [behind-Generally, plate], [toTheRightOf, plate]]
  - name: knife
    type: TableKnife
    storage: drawer
    location: [[on-UnderspecifiedSurface, table], [toTheRightOf, plate]]
  - name: fork
    type: Fork-SilverwarePiece
    storage: drawer
    location: [[on-UnderspecifiedSurface, table], [toTheLeftOf, plate]]
  - name: spoon
    type: Spoon-SilverwarePiece
    storage: drawer
    location: [[on-UnderspecifiedSurface, table], [toTheRightOf, knife]]
