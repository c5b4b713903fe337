# Spatial relations (KnowRob/Cyc names, as app.kb maps prepositions to them) -> how cogito
# renders them: an English phrase (logs, explanations, tests) and a CRAM-style keyword
# (s-expression export).  Unknown relations fall back to their camelCase words.
toTheLeftOf:             {phrase: "left of", keyword: left-of}
toTheRightOf:            {phrase: "right of", keyword: right-of}
toTheSideOf:             {phrase: "on the side of", keyword: side-of}
inFrontOf-Generally:     {phrase: "in front of", keyword: in-front-of}
behind-Generally:        {phrase: "behind", keyword: behind}
inCenterOf:              {phrase: "in the center of", keyword: center-of}
near:                    {phrase: "next to", keyword: near}
nextTo:                  {phrase: "next to", keyword: next-to}
on-Physical:             {phrase: "on", keyword: "on"}
on-UnderspecifiedSurface: {phrase: "on", keyword: "on"}
in-ContGeneric:          {phrase: "in", keyword: in}
in-UnderspecifiedContainer: {phrase: "in", keyword: in}
aboveOf:                 {phrase: "above", keyword: above}
belowOf:                 {phrase: "below", keyword: below}
at-UnderspecifiedLocation: {phrase: "at", keyword: at}
to-UnderspecifiedLocation: {phrase: "to", keyword: to}
place-setting-of:        {phrase: "at the place setting of", keyword: place-setting-of}
across-Generally:        {phrase: "across", keyword: across}
around-Generally:        {phrase: "around", keyword: around}
between-Generally:       {phrase: "between", keyword: between}
upTo-Level:              {phrase: "up to", keyword: up-to}
fromLocation:            {phrase: "from", keyword: from}
