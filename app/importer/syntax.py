"""Dependency-tree helpers of the semantic parser: coordination, complex prepositions,
parentheticals and clause boundaries -- the syntax, with no WordNet senses or ontology."""
from __future__ import annotations

import re
from dataclasses import replace

from spacy.tokens import Token

from app.importer import quantity as Q
from app.importer.lexicon import DIRECTIONS, PHYSICAL, Lexicon

PAREN = re.compile(r"\(([^()]*)\)")
_DIMENSIONS = frozenset({"deep", "thick", "long", "wide", "high", "tall", "apart"})    # "2 inches deep"
_DIMENSION_NOUNS = frozenset({"depth", "height", "thickness", "width", "length"})    # "to a depth of 3 inches"
_AMOUNT_GOES_ON = re.compile(r"(?:of|" + "|".join(sorted(_DIMENSIONS)) + r")\b")
# ", stems down", ", skin side down": how the thing lies, an absolute phrase the small model reads
# as a clause with its own verb ("stems/VBZ"); cut like an aside (and no command of its own)
POSE = re.compile(r",\s+(?:the\s+)?[A-Za-z]+(?:\s+side)?\s+(?:down|up)(?=\s*(?:[.;,]|$))|(?<=[a-z])\s+face\s+(?:down|up)\b"
                  r"|(?<=[a-z])\s+(?:skin|breast|cut|flat|seam|fat|shiny|right|wrong|dull)\s+side\s+(?:down|up)\b")
CONDITION_MARKS = {"if", "when", "once", "until", "after", "before", "as", "while", "whenever", "unless",
                   "for"}   # "wait for the water to boil"
NEXT_HEADS = {"next", "close", "near", "adjacent", "away"}     # "next to", "away from": a head the parser splits off
GOAL_PREPS = {"in", "into", "on", "onto", "to"}
POSITIONS = {"top", "bottom", "side", "front", "back", "left", "right", "upper", "lower", "inner", "outer"}
LOCATIVE_PREPS = {"in", "inside", "on", "under", "beneath", "near", "behind", "at", "by", "next_to", "inside_of",
                  "above", "below", "beside", "underneath", "around"}
STATIC_PREPS = {"under", "beneath", "below", "underneath", "behind", "inside", "beside", "near", "next", "above"}
SPATIAL_PREPS = GOAL_PREPS | LOCATIVE_PREPS | NEXT_HEADS | {"into", "onto", "over", "above", "below", "beside", "from",
                                                          "off", "out", "outside", "underneath", "between", "across"}
PARTICLE_ADVERBS = {"back", "away", "aside", "apart", "out", "up", "down", "over", "off", "in", "on", "alone"}
# ("turn it back on", "take it apart", "leave the brim alone")
# "with the skin side down", "with the lid on": a state of the thing named, no instrument or partner
ABSOLUTE_STATES = {"down", "up", "open", "closed", "shut", "off", "on", "facing", "out", "inside",
                   "upside", "still", "together", "underneath", "apart", "upright"}
# "with the headlights 25 feet away/advmod<headlights": where the thing is, said of its noun
_ABSOLUTE_ADVERBS = frozenset({"away", "upside", "inside", "outside", "underneath", "together", "apart", "ahead"})
STUFF_PREPS = SPATIAL_PREPS | {"with"}     # phrases a measured or contained stuff hands to its action


def prep_parts(p: Token, lex: Lexicon) -> tuple[str, list[Token], str]:
    """(preposition, landmark tokens, kind) with complex prepositions joined: "in front of"."""
    pobj = next((c for c in p.children if c.dep_ == "pobj"), None)
    if pobj is None:
        pobj = next((c for c in p.children if c.dep_ == "pcomp" and c.pos_ == "NOUN"), None)
    if pobj is None and p.lower_ in _NOUN_PREPS:
        # "with potting/VBG soil/dobj": a participle and the noun right behind it are a noun phrase
        # ("with citrus/nsubj seasoning/VBG salt/dobj": a compound noun read as a clause)
        pobj = next((d for c in p.children if c.dep_ == "pcomp" and c.tag_ == "VBG"
                     and (c.i == p.i + 1 or c.i == p.i + 2 and any(n.dep_ in ("nsubj", "compound") and n.i == p.i + 1 for n in c.children))
                     for d in c.children if d.dep_ == "dobj" and d.i == c.i + 1
                     and all(n.dep_ in ("dobj", "nsubj", "compound", "prep", "cc", "conj") for n in c.children)
                     and sum(n.dep_ not in ("prep", "cc", "conj") for n in c.children) == (1 if c.i == p.i + 1 else 2)), None)
    if pobj is not None:
        of = next((c for c in pobj.children if c.dep_ == "prep" and c.lower_ == "of"), None)
        if of is not None:
            det = [c.lower_ for c in pobj.children if c.dep_ == "det" and c.i < pobj.i]
            for words in ([p.lower_, *det, pobj.lower_, "of"], [p.lower_, pobj.lower_, "of"]):
                kind = lex.complex_preposition(" ".join(words))
                if kind:
                    inner = next((c for c in of.children if c.dep_ in ("pobj", "pcomp")), None)
                    return lex.preposition_name("_".join(words)), coordinated(inner) if inner is not None else [], kind
    # ("close the doors to the outside": the verb "close" with its object is no "close to")
    if p.head.lower_ in NEXT_HEADS and not (p.head.pos_ == "VERB" and any(c.dep_ == "dobj" for c in p.head.children)):
        kind = lex.complex_preposition(f"{p.head.lower_} {p.lower_}")
        if kind:
            return lex.preposition_name(f"{p.head.lower_}_{p.lower_}"), coordinated(pobj) if pobj is not None else [], kind
    if pobj is None:
        inner = next((c for c in p.children if c.dep_ == "prep"), None)
        if inner is not None:
            kind = lex.complex_preposition(f"{p.lower_} {inner.lower_}")
            if kind:
                target = next((c for c in inner.children if c.dep_ == "pobj"), None)
                return lex.preposition_name(f"{p.lower_}_{inner.lower_}"), coordinated(target) if target is not None else [], kind
        # "microwave it on high/JJ/amod": a word the tagger read as an adjective, alone behind the
        # preposition, is the setting named by its noun
        bare = next((c for c in p.children if c.dep_ in ("amod", "acomp", "advmod") and c.pos_ in ("ADJ", "ADV")
                     and c.i == p.i + 1 and not list(c.children) and lex.has_noun(c.lower_)), None)
        return p.lower_, [bare] if bare is not None else [], "spatial"
    # ("to the shelf/compound upright/NN", "in half/amod crosswise/NN": a word seldom a noun, behind
    # the noun that is the landmark)
    low = pobj.lower_
    manner = pobj.pos_ in ("NOUN", "PROPN") and (lex.has_adverb(low) or lex.has_adjective(low)) and (
        not lex.has_noun(low) or lex.tagged_count(low, "n") == 0 < lex.tagged_count(low, "r") + lex.tagged_count(low, "a"))
    if manner and any(c.dep_ in ("compound", "amod") and c.i == pobj.i - 1 and lex.has_noun(c.lower_) for c in pobj.children):
        pobj = next(c for c in pobj.children if c.dep_ in ("compound", "amod") and c.i == pobj.i - 1)
    elif pobj.pos_ in ("ADV", "ADJ") and not lex.has_noun(pobj.lower_):
        # "cut it in half/advmod diagonally/pobj", "fold it in half/RB twice/RB": the parser took
        # the adverb behind for the landmark
        below = next((c for c in pobj.children if (c.pos_ in ("NOUN", "PROPN") or lex.has_noun(c.lower_))
                      and c.i < pobj.i), None)
        pobj = below if below is not None else pobj
    return p.lower_, coordinated(noun_head(pobj, lex)), lex.complex_preposition(p.lower_) or "spatial"


_NOUN_PREPS = frozenset({"with", "in", "into", "on", "onto", "over", "under"})   # not "by wiping the surface"


def heads_complex_preposition(tok: Token, lex: Lexicon) -> bool:
    """ "away/advmod from/prep the edge": the word and a preposition below it are one preposition."""
    return any(c.dep_ == "prep" and lex.complex_preposition(f"{tok.lower_} {c.lower_}") for c in tok.children)


_TIME_COUNTS = frozenset({"whole", "entire", "every", "each", "same", "more", "few", "several", "many", "first", "next", "last"})


def noun_by_noun(p: Token) -> bool:
    """"Lay them side by side", "curl it section by section", "one by one": a noun repeated around
    "by" says how the action proceeds, no place."""
    pobj = next((c for c in p.children if c.dep_ == "pobj"), None)
    return p.lower_ == "by" and p.i > 0 and pobj is not None and pobj.i == p.i + 1 \
        and pobj.lower_ == p.doc[p.i - 1].lower_


def how_often(tok: Token) -> bool:
    """"Three times", "two or three more times", "the whole time", "a couple of times": how often or
    how long, no thing."""
    if any(c.dep_ == "prep" and c.lower_ == "of" and any(g.dep_ == "pobj" and g.lower_ == "times" for g in c.children)
           for c in tok.children):
        return True     # the count heads, the times hang below "of"
    return tok.lemma_.lower() == "time" and any(
        c.dep_ in ("nummod", "amod", "det", "advmod") and (c.like_num or c.lower_ in _TIME_COUNTS) for c in tok.children)


def clause_behind_comma(verb: Token) -> bool:
    """", and clip or pin the edges": behind a comma and a conjunction, a verb with an object of its
    own or of the verb coordinated with it opens a clause."""
    doc = verb.doc
    if verb.i < 2 or doc[verb.i - 1].dep_ != "cc" or doc[verb.i - 2].text != ",":
        return False
    return any(c.dep_ == "dobj" for c in verb.children) or any(
        c.dep_ == "conj" and c.pos_ == "VERB" and any(g.dep_ == "dobj" for g in c.children) for c in verb.children)


def hyphen_partner(verb: Token, lemma: str, lex: Lexicon) -> Token | None:
    """The word behind the verb's hyphen when WordNet has the two as one verb ("stir-fry": stir_fry)."""
    doc = verb.doc
    if verb.i + 2 >= len(doc) or doc[verb.i + 1].text != "-" or verb.whitespace_ or doc[verb.i + 1].whitespace_:
        return None
    word = doc[verb.i + 2]
    return word if word.is_alpha and lex.has_verb(f"{lemma}_{word.lower_}") else None


def past_read_for_base(tok: Token) -> bool:
    """"..., then lay/VBD it flat", "mow the grass, lay/VBD/ROOT the cardboard over it": a past
    behind its own "then", or a root past with no subject, is a base form the tagger misread."""
    if tok.i > 0 and tok.doc[tok.i - 1].lower_ == "then" and tok.doc[tok.i - 1].head.i == tok.i:
        return True
    return tok.dep_ == "ROOT" and tok.tag_ == "VBD" and not any(
        c.dep_ in ("nsubj", "nsubjpass", "expl", "csubj") for c in tok.children)


def clause_initial(tok: Token) -> bool:
    """``tok`` opens its sentence but for discourse openers ("Next, lay ...", "Then put ...")."""
    return all(t.pos_ in ("ADV", "PUNCT", "CCONJ", "INTJ") for t in tok.sent[: tok.i - tok.sent.start])


def elliptic_condition(p: Token) -> bool:
    """ "When in doubt, throw it out": a prepositional phrase that is a shortened condition (but
    "wrap the floss once around each nail" says how often, unless a comma closes the phrase: "once
    in the pan, stir it")."""
    marks = [c for c in p.children if c.dep_ in ("advmod", "mark") and c.lower_ in CONDITION_MARKS and c.i < p.i]
    if marks and all(m.lower_ == "once" for m in marks):
        after = p.right_edge.i + 1
        return p.i < p.head.i or after < len(p.doc) and p.doc[after].text == ","
    return bool(marks)


def noun_head(tok: Token, lex: Lexicon) -> Token:
    """ "in a nonstick frying pan" parsed as nonstick + acl "frying pan": a noun cannot head a
    clause, so the noun right behind is the phrase's head and the first word its modifier ("the
    cushions indoors/appos" is no kind of indoors)."""
    return next((c for c in tok.children if c.dep_ in ("acl", "appos") and c.pos_ in ("NOUN", "PROPN")
                 and c.i == tok.i + 1 and not any(g.dep_ == "det" for g in c.children)
                 and not lex.adverb_only(c)), tok)


def noun_before_particle(dobj: Token, lex: Lexicon) -> Token | None:
    """"Pull the dipstick/JJ/amod out/dobj": a word the small model does not know, read as an
    adjective of the particle behind it.  When WordNet knows it only as a noun, it is the object
    (and the particle the verb's); the noun, else None."""
    if dobj.lower_ not in PARTICLE_ADVERBS:
        return None
    return next((c for c in dobj.children if c.dep_ == "amod" and c.i == dobj.i - 1 and c.is_alpha
                 and lex.has_noun(c.lower_) and not lex.has_adjective(c.lower_)), None)


_LENGTHS = frozenset({"inch", "foot", "yard", "millimeter", "centimeter", "meter"})
_SIZE_NOUNS = frozenset({"size", "length", "width", "thickness", "shape"})


def verb_ending_compound(noun: Token, lex: Lexicon) -> Token | None:
    """"let the sauce/compound bubble/NN gently", "let the batter/amod rest/NN": behind "let" or "make",
    a singular noun that is a base verb with a noun right before it is that noun's action; the noun
    is the thing, else None.  A food is no action: "make caramel sauce" makes the sauce."""
    if noun.tag_ != "NN" or not lex.is_base_verb(noun.lower_) or lex.named_compound(f"{noun.doc[noun.i - 1].lower_}_{noun.lower_}"):
        return None
    senses = lex.noun_senses(noun.lower_)
    if senses and senses[0].lexname() == "noun.food":
        return None
    return next((c for c in noun.children if c.dep_ in ("compound", "amod") and c.i == noun.i - 1 and c.pos_ == "NOUN"), None)


def _numbered_length(tok: Token) -> bool:
    """A length unit a number before it counts ("12 inches", "about 5 feet")."""
    unit = Q.unit_of(tok)
    return unit is not None and unit.name in _LENGTHS and any(c.like_num for c in tok.subtree if c.i < tok.i)


def distance_measure(tok: Token) -> bool:
    """"hold the wand about 12 inches/dobj from the surface": how far from a place, an amount; "break off
    pieces the size/dobj of a golf ball": how big, a comparison -- neither a second thing."""
    if _numbered_length(tok):
        return any(c.dep_ == "prep" and c.lower_ == "from" or c.dep_ == "advmod" and c.lower_ in ("away", "apart")
                   for c in tok.children)
    return tok.lemma_.lower() in _SIZE_NOUNS and any(c.dep_ == "det" and c.lower_ == "the" for c in tok.children) \
        and any(c.dep_ == "prep" and c.lower_ == "of" for c in tok.children)


def counted_length(tok: Token) -> bool:
    """"at about 5 feet (1.5 m)", "between 5 and 10 feet": a number of a length unit with no stuff
    behind "of" -- how high or how far, no landmark."""
    return _numbered_length(tok) and not any(c.dep_ == "prep" and c.lower_ == "of" for c in tok.children)


def target_measure(tok: Token) -> bool:
    """"trim the wick to/quantmod 1/4 inch/dobj": the length it is cut to, an amount."""
    unit = Q.unit_of(tok)
    return unit is not None and unit.kind == "amount" and any(c.dep_ == "nummod" for c in tok.children) \
        and any(c.lower_ == "to" and c.i < tok.i for c in tok.subtree)


def dimension_measure(p: Token) -> Token | None:
    """"to a depth of about 3 inches (7-8 cm)": the measure a phrase of a dimension gives (no place)."""
    lm = next((c for c in p.children if c.dep_ == "pobj"), None)
    if p.lower_ != "to" or lm is None or lm.lemma_.lower() not in _DIMENSION_NOUNS:
        return None
    of = next((c for c in lm.children if c.dep_ == "prep" and c.lower_ == "of"), None)
    return next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None


def dimension(tok: Token) -> bool:
    """"spread mulch 2 inches/dobj (5 cm) deep": a measure followed by the dimension it gives (an
    amount in parentheses between) says how deep, it is no thing acted on."""
    unit = Q.unit_of(tok)
    if unit is None or unit.kind != "amount" or not any(c.dep_ == "nummod" for c in tok.children):
        return False
    k, depth = tok.i + 1, 0
    while k < len(tok.doc) and (depth or tok.doc[k].text == "("):
        depth += {"(": 1, ")": -1}.get(tok.doc[k].text, 0)
        k += 1
    return k < len(tok.doc) and tok.doc[k].lower_ in _DIMENSIONS


def facing(tok: Token) -> bool:
    """ "bark side up", "skin side down": a side and the way it faces, which says how a thing lies."""
    nxt = tok.doc[tok.i + 1] if tok.i + 1 < len(tok.doc) else None
    return tok.lower_ == "side" and nxt is not None and nxt.lower_ in ("up", "down")


def object_head(dobj: Token, verb: Token, lex: Lexicon) -> Token:
    """The noun a direct object is about: "a nonstick/dobj frying pan/acl" (``noun_head``); "shake the
    bottle/nsubj head/VB,dobj down": a verb cannot be the object, the noun the parser made its
    subject right behind the command is; "wipe the counter/compound dry/dobj": an adjective heads no
    object, the noun before it does (complements.py keeps the state)."""
    nxt = dobj.doc[dobj.i + 1] if dobj.i + 1 < len(dobj.doc) else None
    if facing(dobj):
        # "stack the firewood/compound bark/compound side up": the firewood, lying bark side up
        first = min((t for t in dobj.subtree if t.i < dobj.i - 1 and t.pos_ in ("NOUN", "PROPN")
                     and t.dep_ == "compound"), key=lambda t: t.i, default=None)
        if first is not None:
            return first
    noun = noun_before_particle(dobj, lex)
    if noun is not None:
        return noun
    if dobj.lower_ in POSITIONS and nxt is not None and nxt.pos_ == "VERB" and nxt.dep_ in ("acl", "dobj", "advcl", "xcomp") \
            and lex.has_noun(nxt.lower_):
        return nxt      # "fold the bottom/dobj flap/VBN up": the position names which flap
    if dobj.pos_ == "NOUN" and lex.adjective_like(dobj, alone=False):
        # ("lay a napkin/amod flat/appos": a noun the parser made a modifier is the thing, even
        # when the state also names one)
        # ("hold a wrapper/compound flat", "pinch the top/JJ,amod shut": a state the corpus uses
        # mostly as an adjective, behind a word it uses mostly as a noun)
        # (not a part: "press an orange half onto the cone" presses the half)
        used = lex.adjective_over_noun(dobj.lower_) > 0 and lex.lexnames(dobj.lower_, top=1) != ["noun.quantity"]
        before = next((c for c in dobj.children if c.i == dobj.i - 1 and (
            c.pos_ in ("NOUN", "PROPN") and (c.dep_ == "compound" and (used or lex.resulting_state(dobj))
                                             or c.dep_ == "amod")
            or c.pos_ == "ADJ" and c.dep_ == "amod" and used and lex.adjective_over_noun(c.lower_) < 0)), None)
        if before is not None:
            return before
    if dobj.tag_ in ("JJS", "JJR") and not (dobj.tag_ == "JJR" and lex.has_noun(dobj.lower_)
                                           and not any(c.dep_ == "prep" for c in dobj.children)):
        # "pull off the leaf/compound closest/dobj to the end": the noun before the superlative (but
        # "a drain/compound cleaner/JJR" is a cleaner: a comparative that is a noun heads its phrase)
        before = next((c for c in dobj.children if c.dep_ == "compound" and c.i == dobj.i - 1
                       and c.pos_ in ("NOUN", "PROPN")), None)
        if before is not None:
            return before
    if dobj.tag_ == "NN" and (lex.tagged_count(dobj.lower_, "r") >= 10 * max(1, lex.tagged_count(dobj.lower_, "n"))
                              or dobj.lower_ == "round"):
        # "stir the eggnog/compound well/NN": a word used ten times as often as an adverb says how
        # ("wipe the record/compound round/NN in a circle": which way, as "swirl the pot round")
        before = next((c for c in dobj.children if c.dep_ == "compound" and c.i == dobj.i - 1 and c.pos_ in ("NOUN", "PROPN")), None)
        if before is not None:
            return before
    if dobj.pos_ in ("VERB", "AUX"):
        subject = next((c for c in dobj.children if c.dep_ == "nsubj" and c.pos_ in ("NOUN", "PROPN")
                        and c.left_edge.i == verb.i + 1), None)
        if subject is not None:
            return subject
    return noun_head(dobj, lex)


def split_parentheticals(text: str) -> tuple[str, list[tuple[int, str]], list[tuple[int, int]]]:
    """The text without its "(...)" asides, each aside with its offset in that text, and the
    removed spans as (offset in the new text, characters removed)."""
    out, asides, removed, pos, shift = [], [], [], 0, 0
    found = sorted([*PAREN.finditer(text), *POSE.finditer(text)], key=lambda m: m.start())
    for m in found:
        if m.start() < pos:
            continue
        out.append(text[pos:m.start()])
        offset = m.start() - shift
        if m.re is PAREN:
            asides.append((offset, m.group(1).strip()))
        # "1 cup (240 ml) of water": between two spaces the aside goes whole (two spaces in a row
        # are a token of their own, which the small model attaches anywhere); else a space stands in
        spaced = m.start() > 0 and text[m.start() - 1] == " " and m.end() < len(text) and text[m.end()] == " "
        # (inside an amount -- "3 tablespoons (45 ml) of soy sauce", "8 inches (20 cm) deep" -- the space
        # behind goes too: the run of two would part the amount from its stuff; elsewhere it stays, a
        # mark where the clause may end: "add the milk (up to the line) shake the bottle")
        joined = spaced and _AMOUNT_GOES_ON.match(text, m.end() + 1) is not None
        gone = m.end() - m.start() + (1 if joined else 0 if spaced else -1)
        removed.append((offset, gone))
        shift += gone
        out.append("" if spaced else " ")
        pos = m.end() + (1 if joined else 0)
    out.append(text[pos:])
    return "".join(out), [(o, a) for o, a in asides if a], removed


def original_offset(offset: int, removed: list[tuple[int, int]]) -> int:
    return offset + sum(n for at, n in removed if at < offset)


def coordination_head(tok: Token) -> Token:
    """The first noun of the list ``tok`` is in (``tok`` itself when it is in none)."""
    while tok.dep_ == "conj" and tok.head.i != tok.i:
        tok = tok.head
    return tok


def landmark_list_tail(noun: Token, verb: Token) -> bool:
    """"brush the snow off the roof, the hood/appos<snow and the trunk", "wipe the crumbs off the
    table, the chairs/dobj and the bench": the rest of a landmark list behind a comma, which the
    parser hung on the verb or on its object.  A list closed by its own conjunct, right behind the
    landmark of one of the verb's phrases."""
    if noun.dep_ not in ("dobj", "appos") or noun.pos_ not in ("NOUN", "PROPN") or noun.left_edge.i < 2:
        return False
    doc = noun.doc
    if doc[noun.left_edge.i - 1].text != "," or not any(c.dep_ == "conj" and c.pos_ in ("NOUN", "PROPN") for c in noun.children):
        return False
    before = doc[noun.left_edge.i - 2]
    return any(p.dep_ == "prep" and p.i < noun.i and any(o.dep_ == "pobj" and o.right_edge.i == before.i for o in p.children)
               for p in verb.children)


def coordinated(tok: Token, stop: frozenset[int] | set[int] = frozenset()) -> list[Token]:
    """A noun and the nouns coordinated with it ("the tea, the milk and the sugar"), but none from
    ``stop`` on (the second object of a gapped clause)."""
    out, stack, skip = [], [tok], set(stop)
    while stack:
        t = stack.pop(0)
        if t.i in skip:
            continue
        out.append(t)
        listed = [c for c in t.children if c.dep_ == "appos" and c.pos_ == "NOUN" and c.i > t.i
                  and c.doc[c.left_edge.i - 1].text == "," and not landmark_list_tail(c, t.head)]
        # ("the yolk, the mustard/appos, half/appos of the juice and a pinch/conj of salt": every
        # apposition of a list that goes on to its conjunct is an item)
        a_list = any(_amount_item(c) or any(g.dep_ == "conj" and g.pos_ == "NOUN" for g in c.children) for c in listed)
        for c in t.children:
            if c.dep_ == "conj" and (c.pos_ not in ("VERB", "AUX", "CCONJ", "PUNCT", "SCONJ", "X", "NUM")
                                     or plural_conjunct(t, c)):
                stack.append(c)
            elif c in listed and (_amount_item(c) or any(g.dep_ == "conj" and g.pos_ == "NOUN" for g in c.children)
                                  or a_list and len(listed) > 1):
                # ("the seat, the lid/appos and the base/conj": a list, not an apposition)
                stack.append(c)     # "2 cups of water, 1/4 cup/appos of vinegar and ...": a list of amounts
            elif c.dep_ in ("nmod", "compound") and c.i < t.i and any(g.dep_ == "cc" for g in c.children) \
                    and any(g.dep_ == "conj" and g.pos_ == "ADJ" and g.i < t.i for g in c.children):
                # "over pie/nmod or fresh/conj berries": the parser hung the first alternative on the
                # second's head (not "salt and pepper/NOUN shakers", a compound of two nouns)
                stack.append(c)
                skip.update(g.i for g in c.children if g.dep_ == "conj" and g.pos_ == "ADJ")
            elif c.dep_ == "nmod" and c.i < t.i and any(g.dep_ == "conj" for g in c.children) \
                    and any(g.text == "," for g in c.subtree):   # not "a marble or granite counter"
                stack.append(c)    # "butter, jelly, jam, cheese spread": a list the parser hung as nmod
            elif c.dep_ == "nmod" and c.pos_ == "NOUN" and c.i < t.i and " " in t.text and not any(
                    g.dep_ == "conj" for g in c.children) and any(g.dep_ == "cc" and g.i == t.i - 1 for g in c.children):
                # "a clean towel/nmod or paper towels": the alternative's conjunct went into the compound
                stack.append(c)
        stack += [c for c in _stuff_conjuncts(t) if c.i not in stop]
        stack += _split_list(t) if t is tok else []
    return sorted(out, key=lambda t: t.i)


def plural_conjunct(noun: Token, c: Token) -> bool:
    """"Hang shirts and tops/VBZ upside down": a plural behind "and" that the parser made a verb of
    its own, with no subject, object or auxiliary (an imperative never has a verb in -s)."""
    return noun.pos_ == "NOUN" and c.tag_ == "VBZ" and c.lower_.endswith("s") \
        and c.doc[c.i - 1].pos_ == "CCONJ" and not any(g.dep_ in ("nsubj", "dobj", "aux", "neg") for g in c.children)


def _split_list(tok: Token) -> list[Token]:
    """"over the walls/pobj, the floor/npadvmod and the inside": the rest of a list of landmarks
    the parser hung on the verb behind a comma."""
    if not (tok.dep_ == "pobj" and tok.head.dep_ == "prep" or tok.dep_ == "dobj"):
        return []
    doc, end = tok.doc, tok.right_edge.i
    if end + 2 >= len(doc) or doc[end + 1].text != ",":
        return []
    # ("move the toaster/dobj, the kettle/npadvmod and anything else": a list of objects too)
    verb = tok.head if tok.dep_ == "dobj" else tok.head.head
    return [c for c in verb.children if c.dep_ == "npadvmod" and c.pos_ in ("NOUN", "PROPN")
            and c.left_edge.i == end + 2 and any(g.dep_ == "conj" for g in c.children)]


def _stuff_conjuncts(tok: Token) -> list[Token]:
    """Amounts coordinated under the stuff of an amount phrase: "1 teaspoon of baking soda and a
    pinch/conj of salt" lists the pinch beside the teaspoon (also below "baking/VBG soda/dobj")."""
    inner = content(tok)
    if inner is tok:
        return []
    stuffs = [inner] + [c for c in inner.children if c.dep_ == "dobj" and inner.tag_ == "VBG"]
    # ("equal parts of vinegar and water": an amount of no measure holds every stuff listed; "1 cup
    # of flour and sugar" may be a cup of flour beside the sugar, so only another amount is listed)
    unit = Q.unit_of(tok)
    every = unit is not None and unit.kind == "indefinite"
    # ("1 cup of frozen strawberries or mixed berries": alternatives are both the amount's stuff)
    return [c for s in stuffs for c in s.children if c.dep_ == "conj" and c.pos_ in ("NOUN", "PROPN")
            and (every or _amount_item(c) or any(g.dep_ == "det" for g in c.children)   # "... and the banana"
                 or any(g.dep_ == "cc" and g.lower_ == "or" for g in s.children))]


def amount_item(tok: Token) -> bool:
    return _amount_item(tok)


def _amount_item(tok: Token) -> bool:
    """An amount of something: "1/4 cup of vinegar", "a few drops of soap"."""
    return any(g.dep_ == "prep" and g.lower_ == "of" for g in tok.children) and (
        Q.unit_of(tok) is not None or Q.number_value(tok) is not None
        or any(g.dep_ in ("nummod", "quantmod") for g in tok.children))


def content(tok: Token) -> Token:
    """The stuff an amount phrase is about: "a pinch of baking soda" -> "baking soda"."""
    for _ in range(4):
        of = next((c for c in tok.children if c.dep_ == "prep" and c.lower_ == "of"), None)
        inner = next((c for c in of.children if c.dep_ in ("pobj", "pcomp")), None) if of is not None else None
        if inner is None or not (Q.unit_of(tok) or Q.glued(tok) or Q.number_value(tok) is not None):
            return tok
        tok = inner
    return tok


def contained(tok: Token, lex: Lexicon) -> Token:
    """The stuff a container or an amount holds ("a box of baking soda", "a pinch of salt"), else
    ``tok``: a place or a partner phrase hung on that stuff is the action's, not the stuff's."""
    stuff = content(tok)
    if stuff.i != tok.i:
        return stuff
    of = next((c for c in tok.children if c.dep_ == "prep" and c.lower_ == "of"), None)
    inner = next((c for c in of.children if c.dep_ in ("pobj", "pcomp")), None) if of is not None else None
    return inner if inner is not None and lex.is_substance(inner.lemma_.lower()) and lex.physical(tok.lemma_.lower()) else tok


def behind_fixed_object(p: Token, verb: Token, lex: Lexicon) -> bool:
    """``p`` stands right behind the last of the verb's objects, which is a thing fixed in the house
    ("the floor under the sofa", "the wall behind the stove"): a fixed thing is not taken anywhere,
    so a static place behind it says which one it is."""
    start = p.head.i if p.head.lower_ in NEXT_HEADS else p.i
    noun = verb.doc[start - 1] if start > 0 else None
    if noun is None or noun.pos_ not in ("NOUN", "PROPN"):
        return False
    listed = noun.dep_ == "dobj" and noun.head.i == verb.i or noun.dep_ == "conj" and (
        noun.head.dep_ in ("dobj", "conj") or noun.head.i == verb.i)
    # (a stuff is no place a fixed thing is at: "rinse the screen under running water")
    pobj = next((c for c in p.children if c.dep_ == "pobj"), None)
    if pobj is not None and lex.is_substance(lex.noun_lemma(pobj.lemma_.lower(), pobj.lower_)):
        return False
    return listed and lex.fixed_in_place(lex.noun_lemma(noun.lemma_.lower(), noun.lower_))


def modifies_landmark(goal: Token, p: Token) -> bool:
    """ "into the small box inside the lid": a locative right behind a goal's landmark describes
    that landmark, not a second goal of the action."""
    end = max(t.i for t in goal.subtree)
    # ("off the shelf under the mirror", "over the floor under the fan": a static place behind a
    # source or a path describes its landmark too)
    # ("serve it with the juices from the pan": which juices)
    return p.i == end + 1 and (goal.lower_ in GOAL_PREPS and p.lower_ in LOCATIVE_PREPS
                               or goal.lower_ == "with" and p.lower_ == "from"
                               or goal.lower_ in ("off", "from", "over", "across") and p.lower_ in STATIC_PREPS)


def after_verb_or_object(verb: Token, tok: Token) -> bool:
    """``tok`` follows the verb or its direct object at once: the place of a particle ("put them
    away", "put the toaster and the kettle back")."""
    objects = {t.i for c in verb.children if c.dep_ == "dobj" for t in c.subtree}
    # "plug the fridge back in": another particle may stand between, and so may "right" ("turn the heat
    # right down"; but "pull it all the way out" pulls it, as the golds have it)
    doc = verb.doc
    far = {i for i in range(verb.i + 1, tok.i) if doc[i].lower_ in ("right", "straight")}
    return tok.i > verb.i and all(i in objects or i in far or doc[i].lower_ in PARTICLE_ADVERBS for i in range(verb.i + 1, tok.i))


def after_participle(verb: Token, participle: Token) -> bool:
    """A base-form verb with no subject of its own behind a comma (and "then"), below a participle
    clause: "saving the juice, then cut the pepper" (a participle's own list has no base form)."""
    base = verb.tag_ == "VB" or verb.tag_ in ("VBD", "VBN") and verb.lower_ == verb.lemma_.lower()
    if verb.i < participle.i or verb.dep_ not in ("dep", "conj", "parataxis", "advcl", "ccomp") or not base \
            or any(c.dep_ in ("nsubj", "nsubjpass", "aux", "mark", "expl") and c.lower_ not in ("do", "n't") for c in verb.children):
        return False
    j = verb.i - 1
    while j > participle.i and (verb.doc[j].lower_ in ("then", "never", "n't", "do", "not") or verb.doc[j].pos_ == "ADV"):
        j -= 1
    return verb.doc[j].text == ","


def new_clause(verb: Token) -> bool:
    """A verb the parser hung as ``dep`` starts a clause of its own only behind a punctuation mark, a
    conjunction, "then" or a removed parenthetical ("it is done; serve it"), not in "this helps the
    bread stay" or "turn the pot a quarter turn"."""
    first = next((t for t in verb.subtree if not t.is_punct), verb)     # the comma may hang on the verb
    before = first.i - 1
    return before >= 0 and (verb.doc[before].pos_ in ("PUNCT", "CCONJ", "SPACE") or verb.doc[before].lower_ == "then")


def comma_splice(verb: Token) -> bool:
    """ "The pan is hot, add the oil": a base-form verb with no subject, joined by a bare comma to a
    statement about a thing, is a command of its own (the parser made it a conjunct)."""
    first = next((t for t in verb.subtree if not t.is_punct), verb)
    return (verb.dep_ == "conj" and verb.tag_ == "VB" and first.i > 0 and verb.doc[first.i - 1].text in (",", ";")
            and not any(c.dep_ in ("nsubj", "nsubjpass") for c in verb.children)
            and not any(c.dep_ == "aux" and c.tag_ == "MD" for c in verb.head.children))   # "the oil will ..., help"


def _comma_cue(verb: Token) -> int | None:
    """The index of the word right behind a comma (or semicolon) that opens the verb's clause, past
    adverbs and a negation (", so carefully remove", ", but never snip", ", and don't press"), else None."""
    j = verb.i - 1
    while j > 0 and (verb.doc[j].pos_ == "ADV" and verb.doc[j].lower_ != "so" or verb.doc[j].lower_ in ("do", "n't", "not")):
        j -= 1
    return j if j >= 1 and verb.doc[j - 1].text in (",", ";") else None


def _own_subject_or_auxiliary(verb: Token, do_ok: bool = True) -> bool:
    """The verb has a subject, a subordinator or an auxiliary of its own (with ``do_ok``, the "do" of
    a negation is none: "don't stir"), so it heads a clause of its own, no bare command."""
    return any(c.dep_ in ("nsubj", "nsubjpass", "expl", "mark")
               or c.dep_ == "aux" and not (do_ok and c.lower_ in ("do", "does")) for c in verb.children)


def consequence_command(verb: Token, lex=None) -> bool:
    """ "Unpopped kernels can hurt your teeth, so remove them", "a drop of oil works even better,
    but keep it away from the fabric", "the angle should be 30 degrees, and don't press at all":
    behind ", so" / ", but" / ", and" / ", or" a base-form verb with no subject or auxiliary of its
    own (but the "do" of a negation) is a command drawn from the statement before, whoever that
    statement is about (the statement does not lend it its subject).  With ``lex``, a base verb
    the tagger took for an adjective counts when it has an object ("so warm/JJ it in the microwave")."""
    misread = lex is not None and verb.pos_ == "ADJ" and lex.is_base_verb(verb.lower_) \
        and any(c.dep_ == "dobj" for c in verb.children)
    if verb.dep_ not in ("conj", "ccomp", "advcl") or verb.i < verb.head.i or not (verb.tag_ in ("VB", "VBP") or misread) \
            or _own_subject_or_auxiliary(verb):
        return False
    j = _comma_cue(verb)
    cue = verb.doc[j].lower_ if j is not None else None
    if cue not in ("so", "but", "and", "or"):
        return False
    # (", and" / ", or" only behind a statement: "wash the lid, and dry it" is the command's own list)
    return cue in ("so", "but") or verb.head.tag_ in ("VBZ", "VBD", "MD") or any(
        c.dep_ in ("nsubj", "nsubjpass", "expl") or c.tag_ == "MD" for c in verb.head.children)


def stray_conjunct_command(verb: Token, lex) -> bool:
    """ "keep your knees bent/oprd and plant/conj<bent your poles", "beating/advcl well after each one,
    and grate/conj<beating in the zest": a base-form verb right behind "and" with an object or a phrase
    of its own and no subject or auxiliary, that the parser joined to a command's complement or to its
    participle, is a command of its own."""
    if verb.dep_ != "conj" or verb.tag_ != "VB" or verb.i < 1 or verb.doc[verb.i - 1].lower_ not in ("and", "then") \
            or not lex.is_base_verb(verb.lower_) or verb.head.i > verb.i:
        return False
    head = verb.head
    if not (head.pos_ == "ADJ" and head.dep_ == "oprd" or head.tag_ == "VBG" and head.dep_ in ("advcl", "xcomp")):
        return False
    if _own_subject_or_auxiliary(verb, do_ok=False):
        return False
    kids = list(verb.children)
    # (behind an adjective, a word more often a noun needs an object with its article: "plant/VB your poles")
    return any(c.dep_ == "dobj" and (c.pos_ == "PRON" or any(d.dep_ in ("det", "poss") for d in c.children)) for c in kids) \
        or (head.tag_ == "VBG" or not lex.mostly_noun(verb.lower_)) and any(c.dep_ in ("dobj", "prt", "prep") for c in kids)


def negated_behind_comma(verb: Token) -> bool:
    """ "do that 2 or 3 times, never stir/advcl it with a spoon", "..., and dont fold/conj it up": a
    base form behind a comma and a negation, with no subject or auxiliary of its own but the "do" of
    the negation, is a command of its own (a prohibition), however the parser hung it."""
    if verb.dep_ not in ("conj", "advcl", "ccomp", "dep", "parataxis") or verb.i < verb.head.i or verb.tag_ != "VB" \
            or _own_subject_or_auxiliary(verb):
        return False
    j = verb.i - 1
    while j > 0 and verb.doc[j].lower_ in _NEGATING | {"and", "but", "or"}:
        j -= 1
    between = {t.lower_ for t in verb.doc[j + 1:verb.i]}
    return verb.doc[j].text == "," and bool(between & {"n't", "nt", "not", "never"})


def consequence_root(verb: Token) -> bool:
    """ "They stay very hot inside, so cut/VBD,ROOT them in half": the parser made the command the
    root and the statement before ", so" / ", but" its clausal complement; the command is drawn from
    the statement whoever it is about ("they" are the peppers, no narrator)."""
    base = verb.tag_ in ("VB", "VBP") or verb.tag_ in ("VBD", "VBN") and verb.lower_ == verb.lemma_.lower()
    if verb.dep_ != "ROOT" or not base or any(c.dep_ in ("nsubj", "nsubjpass", "expl", "mark", "aux") and c.lower_ not in ("do", "does")
                                              for c in verb.children):
        return False
    j = _comma_cue(verb)
    return j is not None and verb.doc[j].lower_ in ("so", "but") and any(
        c.dep_ in ("ccomp", "advcl") and c.i < j and any(g.dep_ in ("nsubj", "nsubjpass", "expl") for g in c.children)
        for c in verb.children)


def run_on_command(verb: Token) -> bool:
    """ "add 400ml of milk (up to the line) shake the bottle": a base-form verb behind a comma, a
    conjunction or a removed parenthetical that the parser made the complement of the command
    before it, with no "to" or subject of its own, is a command of its own (so is one it made an
    adverbial clause: "empty all the pockets, close/advcl the zippers and fasten the buttons")."""
    return (verb.dep_ in ("xcomp", "ccomp", "advcl") and verb.tag_ in ("VB", "VBP") and verb.i > verb.head.i and new_clause(verb)
            and not any(c.dep_ in ("aux", "mark", "nsubj", "nsubjpass") for c in verb.children))


def leading_command(verb: Token) -> bool:
    """ "Sweep the floor, then mop it": a base-form verb opening the sentence that the parser made an
    adverbial clause of the next one, with no subordinator ("if", "when", "to") of its own."""
    # ("Screw/VBD the nuts back on, then tighten them": a past tag on a word spelled as its base form)
    base = verb.tag_ == "VB" or verb.tag_ in ("VBD", "VBN") and verb.lower_ == verb.lemma_.lower()
    # (behind the cue too: "Please park/advcl<switch on level ground, switch off the engine")
    return (verb.dep_ == "advcl" and base and clause_initial(verb) and verb.i < verb.head.i
            and not any(c.dep_ in ("mark", "aux", "nsubj") for c in verb.children))


def main_after_subordinate(verb: Token) -> bool:
    """ "Once the water boils, lower the eggs": the parser joined the main clause to the subordinate
    one ("once", "if", "when") as a conjunct; behind the comma it is the command."""
    head = verb.head
    return (head.dep_ == "ROOT" and verb.i > head.i and verb.left_edge.i > 0 and verb.doc[verb.left_edge.i - 1].text == ","
            and any(c.dep_ == "mark" and c.lower_ in CONDITION_MARKS for c in head.children))


def conditioned_conjunct(verb: Token, lex) -> bool:
    """"..., the dough is ready, and if it sinks, beat/VBD/conj it": a base verb joined to a statement,
    with no subject and its own condition right before it behind a comma, is a command."""
    if verb.dep_ != "conj" or verb.i < 1 or verb.doc[verb.i - 1].text != "," or not lex.is_base_verb(verb.lower_) \
            or any(c.dep_ in ("nsubj", "nsubjpass", "expl", "aux") for c in verb.children):
        return False
    return any(c.dep_ == "advcl" and c.i < verb.i and any(g.dep_ == "mark" and g.lower_ in CONDITION_MARKS for g in c.children)
               for c in verb.children)


_NEGATING = frozenset({"do", "does", "n't", "nt", "not", "never"})


def comma_before(subject: Token, verb: Token) -> bool:
    """ "When the timer rings, take ...": no comma parts a subject from its verb, so a "subject"
    ending in a comma right before the verb is the rest of a subordinate clause."""
    end = subject.right_edge.i - (subject.right_edge.text in (",", ":"))    # (the comma or colon may hang on the subject)
    # (", then pour ...", "... in cuts, so wear gloves": "then" or "so" may stand between the comma and the verb)
    gap = 3 if end + 2 < len(verb.doc) and verb.doc[end + 2].lower_ in ("then", "so") else 2
    # (", dont stir/ROOT it at all": a command before the negated one, which the parser made its
    # clausal subject -- "clip/csubj the thermometer to the side and heat the syrup")
    if subject.dep_ == "csubj" and subject.tag_ == "VB" and subject.left_edge.i == verb.sent.start \
            and verb.doc[end + 1].text == "," and all(t.lower_ in _NEGATING for t in verb.doc[end + 2:verb.i]):
        return True
    # (a subject whose subtree runs past the verb, in a broken parse, ends in no comma before it)
    if subject.i < verb.i and end + 2 == verb.i and verb.doc[end + 1].text == ":" and subject.tag_ == "VB":
        return True     # ("Backflush/VB,nsubj the filter: fill the syringe": a command and its steps, no subject)
    if not (subject.i < verb.i and end + gap == verb.i and verb.doc[end + 1].text == ","):
        return False
    # ("Tip in the lentils, the tomatoes/nsubj and the stock, bring ...": the rest of a list of things)
    # ("park/NN,nsubj on level ground, switch off the engine": a phrase opening the sentence that a
    # comma parts from the verb is a command the tagger missed, no subject)
    # ("Every few minutes/nsubj, walk to one end": how often, no subject)
    every = any(c.dep_ == "det" and c.lower_ in ("every", "each") for c in subject.children) or (
        Q.unit_of(subject) is not None and Q.unit_of(subject).kind == "time")
    # ("first the dry clean, put/VBD the record on": no subject is parted from a verb spelled as its base form)
    base = verb.tag_ == "VBD" and verb.lower_ == verb.lemma_.lower()
    return every or base and subject.pos_ in ("NOUN", "PROPN") \
        or any(t.lower_ in CONDITION_MARKS or t.tag_ == "WRB" for t in verb.sent[: subject.left_edge.i - verb.sent.start]) \
        or subject.left_edge.i > verb.sent.start and verb.doc[subject.left_edge.i - 1].text == "," \
        or subject.left_edge.i == verb.sent.start and any(c.dep_ == "prep" for c in subject.children)


def listed_as_subject(verb: Token, dobjs: list[Token]) -> Token | None:
    """"Put the cabbage, the carrots/nsubj<sprinkle and the onion in the bowl, sprinkle ...": the
    rest of the object list, which the parser made the subject of the command behind it."""
    if verb.dep_ != "advcl" or verb.head.i < verb.i or not dobjs:
        return None
    last = max(d.right_edge.i for d in dobjs)
    if last + 2 >= len(verb.doc) or verb.doc[last + 1].text != ",":
        return None
    subject = next((c for c in verb.head.children if c.dep_ == "nsubj" and c.left_edge.i == last + 2
                    and c.pos_ in ("NOUN", "PROPN")), None)
    return subject if subject is not None and comma_before(subject, verb.head) else None


def inside_clause(tok: Token, verb: Token) -> bool:
    """True when ``tok`` sits in a clause of its own under ``verb`` (not the verb's own phrase)."""
    t = tok
    while t.i != verb.i and t.head.i != t.i:
        if t.dep_ in ("advcl", "relcl", "ccomp", "xcomp", "acl", "conj", "dep", "parataxis", "pcomp") and t.pos_ in ("VERB", "AUX"):
            return True
        t = t.head
    return False


def condition_of(verb: Token) -> str | None:
    for c in verb.children:
        if c.dep_ == "advcl" and any(m.lower_ in CONDITION_MARKS for m in c.children if m.dep_ in ("mark", "advmod")):
            return " ".join(t.text for t in c.subtree)
    return None


def names_no_thing(p: Token, lex: Lexicon) -> bool:
    """The phrase's landmarks are no things ("over medium heat", "to a boil"): it cannot describe a
    place of the landmark it hangs on, so it belongs to the action."""
    _, landmarks, _ = prep_parts(p, lex)
    names = [lex.lexnames(lex.noun_lemma(t.lemma_.lower(), t.lower_), top=1) for t in landmarks]
    return bool(landmarks) and all(n and n[0] not in PHYSICAL for n in names)


def share_objects(instructions: list) -> None:
    """"Peel and slice the carrots": two verbs joined by a conjunction share the object."""
    ordered = sorted(instructions, key=lambda b: b.verb.i)
    for a, b in zip(ordered, ordered[1:]):
        between = a.verb.doc[a.verb.i + 1:b.verb.i]
        if not a.objects and not a.preps and b.objects and b.verb.head.i == a.verb.i and b.verb.dep_ == "conj" \
                and all(t.pos_ in ("CCONJ", "PUNCT") for t in between) and not _more_of(b.verb):
            a.objects = [replace(o, quantity=None) for o in b.objects]
            if [t.lower_ for t in between] == ["or"]:
                # "tear or slice the flesh into strips": two ways of one action share its phrases
                a.preps = [(w, list(objs)) for w, objs in b.preps]


def _more_of(verb: Token) -> bool:
    """"Taste and add more salt": what the second verb adds more of is not what the first acts on."""
    return any(c.lower_ in ("more", "extra", "less") for d in verb.children if d.dep_ == "dobj" for c in d.children)


def gapped(verb: Token, dobjs: list[Token], preps: list[Token]) -> list[tuple[Token, list[Token]]]:
    """ "Put the cups in the top rack and the plates in the bottom rack": behind the verb's object and
    its first phrase, a coordinated noun with a phrase of the same kind is the object of a second
    instruction whose verb is left out (gapping).  The parser hangs that noun on the first landmark,
    the object or the verb, and its phrase on the noun or the verb.  Returns (noun, its phrases)."""
    if not dobjs:
        return []
    first = min((p for p in preps if p.i > dobjs[0].i), key=lambda p: p.i, default=None)
    if first is None:
        return []
    candidates = [c for c in first.subtree if c.dep_ == "conj" and c.pos_ in ("NOUN", "PROPN") and c.head.pos_ in ("NOUN", "PROPN")]
    candidates += [c for h in [verb, *dobjs] for c in h.children if c.dep_ == "conj" and c.pos_ in ("NOUN", "PROPN") and c.i > first.i]
    out: list[tuple[Token, list[Token]]] = []
    for noun in sorted(candidates, key=lambda c: c.i):
        own = [p for p in noun.children if p.dep_ == "prep" and p.lower_ != "of"]
        own += [p for a in noun.children if a.dep_ == "advmod" and a.lower_ in NEXT_HEADS for p in a.children if p.dep_ == "prep"]
        nxt = min((c.i for c in candidates if c.i > noun.i), default=len(noun.doc))
        own = own or [p for p in preps if noun.i < p.i < nxt and p.i != first.i]
        determined = lambda t: any(c.dep_ in ("det", "poss", "nummod") for c in t.children)    # noqa: E731
        cc = max((c for c in noun.head.children if c.dep_ == "cc" and c.i < noun.i), key=lambda c: c.i, default=None)
        if cc is not None and cc.lower_ == "or":
            continue    # "heat the oil in a wok or a large pan over high heat": another landmark, no object
        if determined(dobjs[0]) and not determined(noun):
            continue    # "transfer the chickpeas to a processor and pulse into ...": no object like the first
        # ("over the steps and the slope by the garage": a second landmark, "by" says which slope)
        inside = noun.i in {t.i for t in first.subtree}
        if inside and own and own[0].lower_ != first.lower_ and own[0].lower_ not in GOAL_PREPS | {"into", "onto"}:
            continue
        if own and _parallel(first, own[0]) and not any(noun.i in {t.i for t in n.subtree} for n, _ in out):
            out.append((noun, own))
    return out


def _parallel(a: Token, b: Token) -> bool:
    """Two phrases of one kind: the same preposition, or two places ("in the rack", "on the shelf")."""
    word = lambda p: p.head.lower_ if p.head.lower_ in NEXT_HEADS else p.lower_    # noqa: E731
    return word(a) == word(b) or (word(a) in SPATIAL_PREPS and word(b) in SPATIAL_PREPS)


# the side a thing is turned to, as written behind the verb's object ("turn the stool upside down",
# "turn the jeans inside out", "turn the bag right side out", "turn the bike the right way up")
_POSTURE_WORDS = {("upside", "down"): "upside_down", ("inside", "out"): "inside_out",
                  ("right", "side", "up"): "right_side_up", ("right", "side", "out"): "right_side_out",
                  ("wrong", "side", "out"): "wrong_side_out", ("right", "way", "up"): "right_way_up",
                  ("right", "way", "out"): "right_way_out", ("right", "way", "round"): "right_way_round"}


def posture(verb: Token) -> str | None:
    """The side the verb's command turns its thing to, written behind the verb in its own clause
    (not in a later command joined to it: "wash the jar and stand it upside down")."""
    clauses = {c.i for c in verb.subtree if c.i != verb.i and c.pos_ in ("VERB", "AUX")
               and c.dep_ in ("conj", "advcl", "ccomp", "xcomp", "relcl", "acl", "parataxis")}
    words = [t.lower_ for t in outside([t for t in verb.subtree if t.i > verb.i], clauses)]
    for n in (3, 2):
        for i in range(len(words) - n + 1):
            if tuple(words[i:i + n]) in _POSTURE_WORDS:
                return _POSTURE_WORDS[tuple(words[i:i + n])]
    return None


def outside(tokens: list[Token], stop: set[int]) -> list[Token]:
    """The tokens that are not in (nor under) a token of ``stop``."""
    return [t for t in tokens if t.i not in stop and not any(a.i in stop for a in t.ancestors)]


# where the thing's part points in an absolute "with" ("with the sauce on the side" stays a partner)
_POSE_PREPS = frozenset({"along", "at", "facing", "toward", "towards", "against", "between"})
_PART_PREPS = frozenset({"under", "above", "below", "beneath"})   # "with the nodes under the water"
_SIDE_PREPS = frozenset({"on", "over", "inside", "underneath"})   # "with its terminals on the same sides"


def _on_the_side(prep: Token) -> bool:
    """"with the sauce on the side": served beside it, a partner of the action."""
    return prep.lower_ == "on" and any(g.dep_ == "pobj" and g.lower_ == "side" and [c.lower_ for c in g.children] == ["the"]
                                       for g in prep.children)


def _when(tok: Token) -> bool:
    """A word of time or sequence ("at the end", "at first"): no place a part points to."""
    return tok.lower_ in ("end", "beginning", "start", "first", "last", "least", "once", "time", "moment")


def absolute_with(p: Token) -> bool:
    """"with the skin side down": the phrase says how the thing lies, the word right after its
    noun naming the state (and no landmark of its own)."""
    if p.lower_ != "with":
        return False
    pobj = next((c for c in p.children if c.dep_ == "pobj"), None)
    doc = pobj.doc if pobj is not None else None
    if pobj is not None and any(c.dep_ == "prep" and c.lower_ in _POSE_PREPS and c.i == pobj.i + 1
                                and not any(_when(g) or g.lower_ == "temperature" for g in c.children if g.dep_ == "pobj")
                                for c in pobj.children):
        # "with the seam along the edge", "with the opening at the foot of the bed" (not "with
        # water at room temperature": a stuff's temperature)
        return True
    if pobj is not None and any(c.dep_ == "det" and c.lower_ == "the" or c.dep_ == "poss" for c in pobj.children) \
            and any(c.dep_ == "prep" and c.lower_ in _PART_PREPS | _SIDE_PREPS and c.i == pobj.i + 1 and not _on_the_side(c)
                    for c in pobj.children):
        # "with the nodes under the water", "with its terminals on the same sides": where its parts go
        # (but "with a cloth under the tap")
        return True
    if pobj is not None and p.i > 0 and doc[p.i - 1].text == "," and any(
            c.dep_ == "prep" and c.lower_ in SPATIAL_PREPS | _PART_PREPS and c.i > pobj.i for c in pobj.children):
        # "serve the water over ice, with a slice of lemon on the rim", "lay the guitar on a table, with a
        # towel under the neck": how it looks
        return True
    if pobj is not None and any(_posed(a) for n in [pobj, *of_chain(pobj)] for a in n.children if a.dep_ == "acl"):
        # "with the bevelled edge of its blade facing up", "with a little coriander scattered on top"
        return True
    if pobj is not None and any(c.dep_ in ("det", "poss") and c.lower_ != "a" for c in pobj.children) and any(
            a.dep_ == "acl" and a.tag_ == "VBG" and a.i == pobj.i + 1 for a in pobj.children):
        return True     # "with the tube running down the inside of the arm": the thing named, doing it
    if pobj is not None and pobj.tag_ == "JJ" and any(c.dep_ in ("compound", "nsubj") for c in pobj.children):
        return True     # "let it dry with the lid/compound open/JJ/pobj": the parser made the state the landmark
    if pobj is not None and any(c.dep_ == "advmod" and c.lower_ in _ABSOLUTE_ADVERBS and c.i > pobj.i
                                and not any(t.is_punct for t in doc[pobj.i:c.i]) for c in pobj.children):
        return True     # (not "pat it dry with paper towels, inside and out": the thing's inside)
    if pobj is not None and any(c.dep_ == "det" and c.lower_ == "no" for c in pobj.children):
        return True     # "a smooth ball with no cracks", "a cycle with no prewash": what the thing lacks
    if pobj is None or pobj.i + 1 >= len(doc) or doc[pobj.i + 1].lower_ not in ABSOLUTE_STATES:
        return False
    after = doc[pobj.i + 2] if pobj.i + 2 < len(doc) else None     # "with the sauce on the side" is a place
    if doc[pobj.i + 1].lower_ == "still" and after is not None and (after.pos_ == "ADJ" or after.lower_ in ABSOLUTE_STATES):
        return True     # "with the zip still open"
    if after is not None and Lexicon.complex_preposition(f"{doc[pobj.i + 1].lower_} {after.lower_}"):
        return False    # "fill it with hot water up to the line": "up to" is a preposition of its own
    return after is None or not after.is_alpha or after.pos_ in ("CCONJ", "SCONJ", "ADP", "ADV", "PART")


def infinitive_taken_for_landmark(lm: Token, lex) -> bool:
    """"to air/pobj for an hour", "to soak/pobj for 10 minutes": a bare verb behind "to" that a
    duration follows is an infinitive, not a place."""
    doc = lm.doc
    # (not a setting: "set it to LOW for 2 hours")
    if lm.i + 1 >= len(doc) or doc[lm.i + 1].lower_ != "for" or not lex.is_base_verb(lm.lower_) or lex.has_adjective(lm.lower_) \
            or any(c.dep_ in ("det", "poss", "amod", "compound", "nummod") for c in lm.children):
        return False
    return any(c.dep_ == "pobj" and Q.duration(c) is not None for c in doc[lm.i + 1].children)


def _posed(participle: Token) -> bool:
    """A participle that says how a thing lies: "facing up", "turned down", "scattered on top"."""
    if participle.tag_ not in ("VBG", "VBN"):
        return False
    return participle.lower_ == "facing" or any(
        g.dep_ in ("prt", "advmod") and g.lower_ in ("up", "down") or g.dep_ == "prep" and g.lower_ == "on"
        and any(x.dep_ == "pobj" and x.lower_ == "top" for x in g.children) for g in participle.children)


def noun_taken_for_verb(tok: Token, lex) -> bool:
    """A word the parser made a verb coordinated with the command although it follows a noun with
    no conjunction and has no dependents of its own: "put the spices on the door rack/VB" -- the
    head of that noun phrase."""
    if all(c.dep_ == "prep" for c in tok.children) and tok.i > 0 and tok.doc[tok.i - 1].pos_ in ("NOUN", "PROPN") \
            and tok.dep_ in ("oprd", "amod", "acomp", "conj") and tok.pos_ == "ADJ" and tok.doc[tok.i - 1].dep_ == "dobj":
        # "Remove the glass turntable/JJ/oprd", "Fill the water reservoir/JJ/conj with water": no
        # adjective to WordNet, so the head of the phrase (its phrases are the verb's)
        return lex.has_noun(tok.lower_) and not lex.has_adjective(tok.lower_)
    if tok.dep_ == "ROOT" and tok.tag_ == "VBZ" and tok.i > 0 and tok.doc[tok.i - 1].dep_ == "dobj" \
            and all(c.dep_ in ("csubj", "punct") for c in tok.children):
        # ("..., then pick out the bay/dobj stems/VBZ/ROOT.": the last noun, made the verb of the sentence)
        return lex.has_noun(tok.lower_) and lex.wn.morphy(tok.lower_, "n") != tok.lower_
    # ("8 fresh mint/conj leaves/VBZ/conj into a pitcher": a plural noun, its phrase the verb's)
    return tok.dep_ == "conj" and tok.pos_ == "VERB" and tok.i > 0 and lex.has_noun(tok.lower_) \
        and tok.doc[tok.i - 1].pos_ in ("NOUN", "PROPN") and (not list(tok.children) or tok.tag_ == "VBZ" and all(
            c.dep_ == "prep" for c in tok.children) and lex.wn.morphy(tok.lower_, "n") != tok.lower_)


def resulting_state_conj(child: Token, lex) -> bool:
    """"tie the bag shut/VBD/conj": a word WordNet knows as an adjective, right behind the verb's
    object with no conjunction or comma between, is the state the action leaves it in."""
    verb = child.head
    dobj = next((c for c in verb.children if c.dep_ == "dobj" and c.i < child.i), None)
    return child.dep_ == "conj" and dobj is not None and dobj.right_edge.i + 1 == child.i \
        and not any(c.dep_ in ("dobj", "prep", "cc") for c in child.children) and lex.has_adjective(child.lower_)


def bare_range(p: Token, lex) -> Token | None:
    """"wipe it from top to bottom", "from side to side": "from" and "to" with bare singular
    nouns of position say how the action sweeps, not where anything goes (unlike "from table to
    sink").  The "to" of such a "from", else None."""
    def bare(prep: Token | None) -> Token | None:
        pobj = next((c for c in prep.children if c.dep_ == "pobj"), None) if prep is not None else None
        ok = pobj is not None and pobj.tag_ == "NN" and not any(
            c.dep_ in ("det", "poss", "nummod", "amod", "compound") for c in pobj.children)
        return pobj if ok else None
    if p.lower_ != "from":
        return None
    start = bare(p)
    if start is not None:
        # ("in half from/prep<half top to/prep<fold bottom": the parser may hang the "to" anywhere)
        nxt = p.doc[start.i + 1] if start.i + 1 < len(p.doc) else None
        to = nxt if nxt is not None and nxt.lower_ == "to" and nxt.dep_ == "prep" else None
        end = bare(to)
        if end is not None and lex.sweep_nouns(start.lower_, end.lower_):
            return to
    # ("from corner to/aux corner/VB", "from right/RB to left": the parser broke the range; the
    # words say it)
    doc, k = p.doc, p.i
    if k + 3 < len(doc) and doc[k + 2].lower_ == "to" and (k + 4 == len(doc) or doc[k + 4].lower_ != "of") \
            and lex.sweep_nouns(doc[k + 1].lower_, doc[k + 3].lower_):
        return doc[k + 2]
    return None


PLACING_VERBS = frozenset({"put", "place", "set", "lay", "stand"})


def place_particle(verb: Token, lemma: str, prt: Token, lex) -> bool:
    """"Put on drying rack/dobj", "Put in the oven/dobj": a particle "on"/"in" of a verb of placing
    whose object is a place (furniture, an appliance, a rack, a surface) and no amount of
    anything is the preposition of that place ("put on your gloves" puts gloves on)."""
    if lemma not in PLACING_VERBS or prt.lower_ not in ("on", "in", "into", "onto") or prt.i != verb.i + 1:
        return False
    dobj = next((c for c in verb.children if c.dep_ == "dobj" and c.i > prt.i), None)
    if dobj is None or any(c.dep_ in ("nummod", "poss") or c.dep_ == "prep" and c.lower_ == "of" for c in dobj.children):
        return False
    return lex.place_noun(dobj.lemma_.lower())


def example_places(verb: Token) -> set[int]:
    """"sweep the floor, including under the table, around the cabinets, and behind the door":
    the places behind an "including" that lists places are more examples (token indices of their
    prepositions); the sweeping goes nowhere."""
    listing = next((c for c in verb.children if c.lower_ in ("including", "especially") and c.dep_ == "prep"
                    and any(g.dep_ == "prep" for g in c.children)), None)
    if listing is None:
        return set()
    out = set()
    for c in sorted(verb.children, key=lambda t: t.i):
        if c.i > listing.i and c.dep_ == "prep" and c.i > 0 and c.doc[c.i - 1].text == ",":
            out.add(c.i)
            out |= {g.i for g in c.children if g.dep_ == "conj" and g.pos_ == "ADP"}
    return out


def adjective_subject_statement(tok: Token, lex) -> bool:
    """"Wet/VB or damp hair sizzles/NNS on the barrel", "damp soil cuts cleanly": a word that is an
    adjective too (and one joined to it), a bare noun and a verb in -s, whatever the parser made of
    them, are a statement about the noun's thing, no command."""
    doc, k = tok.doc, tok.i
    if not lex.has_adjective(tok.lower_):
        return False
    if k + 2 < len(doc) and doc[k + 1].lower_ in ("or", "and") and lex.has_adjective(doc[k + 2].lower_):
        k += 2
    if k + 2 >= len(doc):
        return False
    noun, said = doc[k + 1], doc[k + 2]
    if noun.tag_ != "NN" or not lex.has_noun(noun.lower_) or not said.lower_.endswith("s") or said.tag_ not in ("NNS", "VBZ"):
        return False
    verb = lex.wn.morphy(said.lower_, "v")
    return verb is not None and verb != said.lower_ and lex.tagged_count(verb, "v") >= max(1, lex.tagged_count(verb, "n"))


def opens_adjective_statement(tok: Token, lex) -> bool:
    """``tok`` opens such a statement (its clause starts with it), or is the adjective joined to
    the one that does ("wet or damp/VB hair sizzles")."""
    doc = tok.doc
    before = doc[tok.i - 1] if tok.i > tok.sent.start else None
    if (before is None or before.is_punct or before.lower_ in ("and", "but")) and adjective_subject_statement(tok, lex):
        return True
    return before is not None and before.lower_ in ("or", "and") and tok.i - 2 >= tok.sent.start \
        and opens_adjective_statement(doc[tok.i - 2], lex)


def plural_taken_for_verb(tok: Token, lex) -> bool:
    """"Put the fruit and 8 fresh mint/nsubj leaves/VBZ/conj into a pitcher": a plural noun behind
    "and" that the parser made a verb with the noun before it as its subject (or a clause right
    behind a command: "tear the basil/nsubj leaves/VBZ/ccomp over the top")."""
    if tok.dep_ not in ("conj", "ccomp") or tok.tag_ != "VBZ" or not lex.has_noun(tok.lower_) \
            or lex.wn.morphy(tok.lower_, "n") == tok.lower_:
        return False
    subject = next((c for c in tok.children if c.dep_ == "nsubj"), None)
    if subject is None or subject.pos_ != "NOUN" or subject.i != tok.i - 1 or any(c.dep_ == "dobj" for c in tok.children):
        return False
    if tok.dep_ == "ccomp":
        return tok.head.tag_ == "VB" and subject.left_edge.i in (tok.head.i + 1, tok.head.i + 2) \
            and all(t.dep_ in ("det", "amod", "compound", "nummod", "poss") for t in tok.doc[tok.head.i + 1:subject.i]) \
            and not any(c.dep_ in ("aux", "mark", "neg") for c in tok.children)
    # (not a verb with its predicate: "until the top puffs and the middle feels/VBZ/conj soft/acomp", nor
    # with a particle: "or the oil cools/VBZ down"; nor the consequence behind ", or": "or the filling runs out")
    joint = tok.doc[subject.left_edge.i - 1]
    return joint.pos_ == "CCONJ" and not any(c.dep_ in ("acomp", "attr", "oprd", "prt") for c in tok.children) \
        and not (joint.lower_ == "or" and joint.i > 0 and tok.doc[joint.i - 1].text == ",")



_PLACE_ADVERBS = frozenset({"elsewhere", "here", "there", "somewhere", "outside", "inside", "upstairs", "downstairs"})
_WHERE_VERBS = frozenset({"be", "sit", "lie", "stand", "belong", "stay", "remain", "live", "go", "hang",
                          "stick", "cling", "adhere", "rest", "collect", "gather"})   # ("that sticks to the pan": where it is)


_LIFTED_GOALS = {"over", "across", "under", "around"}


def tool_in_object_clause(dobjs: list[Token], lex: Lexicon) -> Token | None:
    """"wipe off any wax that is still sitting on the surface with the cloth": a "with" of a made
    thing that closes the object's relative clause, whose verb uses no tool of its own (a state or a
    motion of the thing: "sits", "squeezes out"), is the action's tool."""
    for clause in (t for d in dobjs for t in d.children if t.dep_ == "relcl" and t.pos_ in ("VERB", "AUX")):
        if any(c.dep_ in ("dobj", "dative") for c in clause.children) or clause.lemma_.lower() in ("fill", "cover", "come"):
            continue    # ("the pan you filled with water", "the one that came with it")
        phrases = [c for c in clause.children if c.dep_ in ("prep", "dobj", "advmod", "xcomp", "ccomp")]
        tool = phrases[-1] if phrases and phrases[-1].dep_ == "prep" and phrases[-1].lower_ == "with" else None
        pobj = next((g for g in tool.children if g.dep_ == "pobj"), None) if tool is not None else None
        if pobj is not None and lex.artifact(lex.noun_lemma(pobj.lemma_.lower(), pobj.lower_)) \
                and not lex.is_substance(pobj.lemma_.lower()):
            return tool
    return None


def tool_closing_phrase(verb: Token, dobjs: list[Token], preps: list[Token], lex: Lexicon) -> Token | None:
    """"write the date on the battery with/prep<battery the marker", "pull out any scraps stuck under
    the heads with/prep<stuck the pliers": a "with" of a made thing that closes the verb's phrase
    but hangs on the object, on a landmark or on the object's participle is the action's tool."""
    def phrase_of_verb(t: Token) -> bool:     # hung on the verb's object or phrases, in no clause of its own
        while t.head.i != verb.i:
            # (a participle only of the object: "a tray lined with a towel" says which tray)
            if t.dep_ not in ("prep", "pobj", "conj", "acl") or t.head.i == t.i or t.dep_ == "acl" and (
                    t.tag_ != "VBN" or t.head.dep_ != "dobj"):
                return False
            t = t.head
        return t.dep_ in ("dobj", "prep") and any(t.i == x.i for x in (preps if t.dep_ == "prep" else dobjs))

    # (not behind a verb that takes a thing somewhere: "put the bread in a bag with a zipper" says which bag)
    placing = lex.takes_place(verb.lemma_.lower())
    for w in (t for t in verb.subtree if t.dep_ == "prep" and t.lower_ == "with" and t.head.pos_ in ("NOUN", "PROPN", "VERB")
              and t.head.i != verb.i and phrase_of_verb(t.head) and not (placing and t.head.dep_ == "pobj")):
        pobj = next((g for g in w.children if g.dep_ == "pobj"), None)
        end = w.right_edge.i + 1
        closes = end >= len(verb.doc) or verb.doc[end].is_punct or verb.doc[end].pos_ == "CCONJ"
        if pobj is not None and closes and lex.artifact(lex.noun_lemma(pobj.lemma_.lower(), pobj.lower_)) \
                and not lex.is_substance(pobj.lemma_.lower()) and not any(g.dep_ == "prep" for g in pobj.children):
            return w
    return None


def goal_in_object_clause(verb: Token, dobjs: list[Token]) -> Token | None:
    """"Put any toys your child has outgrown in a box", "carry the cups that don't belong in the room
    back to the kitchen": the goal of a placing verb that the parser hung in a relative clause of its
    object.  It is the clause's last goal phrase; a clause that says where the thing is now ("that
    are on the floor") keeps a single phrase as its own."""
    if not dobjs:
        return None
    end = max(d.i for d in dobjs)
    clauses = [t for d in dobjs for t in d.subtree if t.dep_ in ("relcl", "acl") and t.pos_ in ("VERB", "AUX")]
    clauses += [c for c in verb.children if c.dep_ == "advcl" and c.i > end
                and any(g.dep_ == "nsubj" and g.tag_ == "WDT" for g in c.children)]    # "... that still smells/advcl"
    # (a clause set off by a comma comments on the thing: "use a pencil, which smudges in the machines")
    clauses = [c for c in clauses if not any(
        g.dep_ in ("nsubj", "nsubjpass") and g.lower_ == "which" and g.i > 0 and c.doc[g.i - 1].text == ","
        for g in c.children)]
    for clause in clauses:
        # ("furniture that stands in front of the baseboards away/advmod from the wall": away from it)
        # ("lay the leaf you saved over the strips": a placing verb's "over", "across", "under", "around" too)
        goals = [t for t in clause.subtree if t.dep_ == "prep" and (t.lower_ in GOAL_PREPS | _LIFTED_GOALS or t.lower_ == "from"
                                                                    and t.head.lower_ == "away" and t.head.dep_ == "advmod")
                 and t.i > clause.i and any(g.dep_ == "pobj" for g in t.children) and not inside_clause(t, clause)]
        if goals and (len(goals) > 1 or clause.lemma_ not in _WHERE_VERBS or any(
                c.dep_ == "advmod" and c.lower_ in _PLACE_ADVERBS and c.i < goals[-1].i for c in clause.children)):
            return goals[-1]    # ("the things that belong elsewhere to their rooms": the clause has its place)
    return None


def bare_adverb(p: Token, lm: Token, lex: Lexicon) -> bool:
    """"Sprinkle the cheese on top", "hold it in place": a bare noun that makes an adverb with its
    preposition is no landmark."""
    return lm.head.i == p.i and lm.pos_ == "NOUN" and not any(c.dep_ in ("det", "poss", "prep", "amod", "compound", "nummod") for c in lm.children) \
        and lex.adverb_phrase(p.lower_, lm.lower_)


def bare_state(lm: Token, lex: Lexicon) -> bool:
    """"screw it on/prep tight/JJ,pobj": an adjective WordNet has no noun for, alone behind the
    preposition, is the state the thing ends in (the preposition a particle), no landmark."""
    return lm.pos_ == "ADJ" and not lex.has_noun(lm.lower_) and not any(
        c.dep_ in ("det", "poss", "nummod", "compound") for c in lm.children)


def reciprocal(tok: Token) -> bool:
    """"each other", "one another": the things acted on themselves, no landmark of their own."""
    near = {c.lower_ for c in tok.children if abs(c.i - tok.i) == 1}
    return tok.lower_ in ("other", "another") and bool(near & {"each", "one"}) or tok.lower_ == "one" and "another" in near


def clause_cut(verb: Token) -> int:
    """Where a clause the parser did not see as one begins: "... in a bag in case/pobj a bottle
    leaks/dobj" (a conjunction WordNet has as an adverb of two words), a colon behind the verb's object
    or phrase; the sentence's end if none."""
    for t in verb.subtree:
        if t.i > verb.i and t.dep_ == "pobj" and t.head.lower_ == "in" and t.lower_ == "case" and not list(t.children):
            return t.i
        # "sort everything into piles: things you use, things that belong elsewhere": a list behind
        # a colon, once the verb has its object or phrase, says what they are
        if t.i > verb.i and t.text == ":" and any(c.dep_ in ("dobj", "prep") and c.i < t.i for c in verb.children):
            return t.i
    return len(verb.doc)


def to_taste(tok: Token) -> bool:
    """"to taste": how much, an idiom and no action (a verb coordinated with it is a command)."""
    return tok.lemma_.lower() == "taste" and tok.pos_ == "VERB" and any(c.lower_ == "to" for c in tok.children) \
        and not any(c.dep_ == "dobj" for c in tok.children)


_REASONS = frozenset({"because", "since", "as"})     # a clause that explains; its verbs are its own


def command_in_clause(d: Token, command: Token, lex) -> bool:
    """``d`` is a base-form verb with an object and no subject, coordinated ("and") with a verb of
    a clause below ``command`` (a relative, adverbial or resulting-state clause)."""
    # ("turning it counterclockwise, and unscrew/JJ the stem": a base verb with an object, whatever its tag)
    misread = d.pos_ in ("ADJ", "NOUN", "PROPN") and any(c.dep_ == "dobj" for c in d.children)
    if d.dep_ != "conj" or not (d.pos_ == "VERB" or misread) or not lex.is_base_verb(d.lower_) or d.head.i == command.i:
        return False
    # ("let them dry and brush on/prep a coat of varnish": a particle read as a preposition)
    particle = d.i + 1 < len(d.doc) and d.doc[d.i + 1].dep_ == "prep" and d.doc[d.i + 1].head.i == d.i \
        and lex.phrasal(f"{d.lower_}_{d.doc[d.i + 1].lower_}", learned=False)
    # ("until small bubbles rise and don't let/conj<rise the wine boil", "once the water has cooked away
    # and let/conj<cooked them fry": the clause "let" takes stands for its object)
    let = d.lemma_.lower() == "let" and any(c.dep_ == "ccomp" for c in d.children)
    if any(c.dep_ in ("nsubj", "nsubjpass", "auxpass") or c.dep_ == "aux" and c.lower_ != "do" for c in d.children) \
            or not (particle or let or any(c.dep_ == "dobj" for c in d.children)):
        return False
    j = d.i - 1
    while j > 0 and d.doc[j].lower_ in ("never", "not", "n't", "do", "always"):
        j -= 1      # ("..., and never use/conj<go indoor lights on an outdoor tree")
    if d.doc[j].lower_ not in ("and", "or", "then"):
        return False
    comma = d.doc[j - 1].text == ","
    head = d.head
    # ("wrap any ears you don't eat in foil and keep them in the fridge": a relative clause has its
    # object in the gap, so a verb behind it with a pronoun object of its own is the next command)
    back = head.dep_ == "relcl" and any(c.dep_ == "dobj" and c.lower_ in ("it", "them") for c in d.children)
    # (but a clause of time is done with its one verb: "wear gloves while you mix and keep the balls away
    # from children", "take the ham out 2 hours before you bake it and heat the oven")
    timed = any(c.dep_ == "mark" and c.lower_ in ("while", "before", "after") for c in head.children)
    if not back and not timed and not (comma and j < d.i - 1) and any(
            c.dep_ == "nsubj" and c.lower_ in ("you", "we", "i") for c in head.children):
        return False    # "if you treat them gently and keep them dry": the reader's, in the same clause
    # ("as soon as the cycle ends/VBZ and shake/VB each one": a base form shares no subject of a
    # verb that agrees with "it", so the clause has ended)
    agrees = head.tag_ == "VBZ" and d.tag_ == "VB" and not any(c.dep_ == "aux" for c in head.children)
    if not comma and not agrees and (any(c.dep_ == "mark" and c.lower_ in _REASONS for c in head.children)
                                     or any(c.dep_ == "aux" and c.tag_ == "MD" for c in head.children)):
        return False    # "because it can soak into the wall and swell the wood": the reason goes on
    return head.pos_ in ("VERB", "AUX", "ADJ") and head.dep_ in ("advcl", "relcl", "ccomp", "acl") \
        and not inside_clause(head.head, command) and head.head.i in (command.i, *(t.i for t in command.subtree))


def of_chain(tok: Token) -> list[Token]:
    """The nouns below ``tok`` through "of" ("the blades of a pair of scissors": pair, scissors)."""
    chain, t = [], tok
    while len(chain) < 4:
        of = next((c for c in t.children if c.dep_ == "prep" and c.lower_ == "of"), None)
        t = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
        if t is None:
            return chain
        chain.append(t)
    return chain


def verb_taken_for_noun(d: Token, lex) -> bool:
    """"Put the basil in a food processor and pulse/NN/conj until ...": a bare word behind "and",
    coordinated with a noun, that is a verb's base form and is followed by "until" or "for" (how
    long), is the next command."""
    if d.dep_ != "conj" or d.pos_ != "NOUN" or d.tag_ != "NN" or list(d.children) or d.i + 1 >= len(d.doc):
        return False
    # (not a further thing of the list, of the kind of the one before: "add the lemons and salt until ...")
    return d.doc[d.i - 1].lower_ == "and" and d.doc[d.i + 1].lower_ in ("until", "for") and lex.is_base_verb(d.lower_) \
        and not (lex.same_kind(d, d.head) and lex.mostly_noun(d.lower_))
