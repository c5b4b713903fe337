# Nouns that name a region of an object rather than an object ("the center of the place mat",
# "the top right corner"): they become location designators (region ... of ...), not objects.
regions: [center, centre, middle, side, corner, edge, top, bottom, front, back, end, rim, half, surface, part]
