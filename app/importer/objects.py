"""Objects (paper 001, sec. 3.1): ``Obj(noun, adjectives, preps, quantity)`` built bottom-up from a
noun token -- "400 ml of milk" is milk with an amount, "the center of the place mat" nests."""
from __future__ import annotations

import re
from dataclasses import replace
from typing import Iterator

from spacy.tokens import Token

from app.importer import quantity as Q
from app.importer import syntax as S
from app.importer.coref import ANIMATE_PRONOUNS, DEMONSTRATIVES, PRONOUNS, REMAINDERS, SUBSETS, Resolver, substitute_one
from app.importer.lexicon import Lexicon
from app.importer.types import Obj, Prep, Word



_THOUGHTS = frozenset({"noun.cognition", "noun.communication", "noun.feeling", "noun.motive"})
_STUFFS = frozenset({"noun.food", "noun.substance"})    # "a layer of frosting", "a spoonful of filling"
_WORDLIKE = re.compile(r"[A-Za-z][A-Za-z' -]*")


class ObjectBuilder:
    """Builds ``Obj`` values; a pronoun becomes a copy of its antecedent (``coref.py``) marked ``coref``."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lex = lexicon
        self.coref = Resolver(lexicon, self.named)

    def is_pronoun(self, tok: Token) -> bool:
        """"it", "them"; a demonstrative standing alone for a thing ("remove those too"; not a fact:
        "keep that in mind"); "each one" and "any that ..." of a plural thing in view ("roll up the
        cords and fasten each one", "throw away any that are torn", "halve any large ones")."""
        if tok.lower_ in PRONOUNS:
            return True
        if tok.lower_ in ANIMATE_PRONOUNS:
            # "lower her into the basket", "hold her/nsubj close" (an accusative), not "her/poss head"
            return tok.dep_ in ("dobj", "pobj", "nsubj", "nsubjpass")
        if tok.dep_ not in ("dobj", "pobj"):
            return False
        if tok.lower_ == "one":
            # "each one"; "a dry one", "the left one": another of the kind in view
            # (and a bare "one" acted on: "cut the lime into wedges and serve one with each plate")
            return any(c.dep_ == "det" and c.lower_ in ("each", "every") for c in tok.children) or (
                substitute_one(tok) and any(c.dep_ == "amod" for c in tok.children)) or (
                tok.dep_ == "dobj" and tok.head.pos_ == "VERB" and not list(tok.children))
        if tok.lower_ in REMAINDERS:
            # "fold the rest", "shake off the extra" (not "the rest of the sauce", a noun phrase)
            return tok.dep_ == "dobj" and tok.pos_ in ("NOUN", "ADJ") and not any(
                c.dep_ in ("prep", "compound", "amod", "relcl", "acl") for c in tok.children)
        if tok.lower_ == "ones":
            return True     # "halve any very large ones": of the things in view
        if tok.tag_ != "DT":
            return False
        if tok.lower_ == "each":
            # "take the tools out and scrub each with steel wool": every one of the things in view
            return tok.dep_ == "dobj" and not any(c.dep_ == "prep" and c.lower_ == "of" for c in tok.children)
        if tok.lower_ == "both":
            # "hold both in boiling water" (not "both of them", a part of what the pronoun names)
            return not any(c.dep_ == "prep" and c.lower_ == "of" for c in tok.children)
        if tok.lower_ in SUBSETS:
            return any(c.dep_ == "relcl" for c in tok.children)
        if tok.lower_ not in DEMONSTRATIVES or any(c.dep_ in ("prep", "acl") for c in tok.children) \
                or tok.lower_ in ("this", "that") and any(c.dep_ == "relcl" for c in tok.children):
            return False
        landmarks = (o for p in tok.head.children if p.dep_ == "prep" for o in p.children if o.dep_ == "pobj")
        return not any((senses := self.lex.wn.synsets(o.lemma_.lower(), "n")) and senses[0].lexname() in _THOUGHTS
                       for o in landmarks)

    def _misread_noun(self, tok: Token) -> bool:
        """A noun the tagger took for a verb where only a noun can stand: "in preheated oven/VBN",
        "with Mozzarella and Fontina cheeses/VBZ", "of fresh bedding/VBG" (but "for cooking/VBG" is
        an activity)."""
        if tok.pos_ == "AUX" and tok.dep_ in ("dobj", "pobj") and self.lex.has_noun(tok.lower_):
            return any(c.dep_ == "det" for c in tok.children)     # "Shake the can/MD/dobj well"
        if tok.pos_ != "VERB" or not self.lex.has_noun(tok.lower_):
            return False
        if tok.tag_ == "VBG":   # "of fresh bedding/VBG": with an article or adjective it is the noun
            if tok.dep_ in ("pobj", "dobj") and any(c.dep_ in ("det", "amod", "poss") for c in tok.children):
                return True
            # "a thin layer of frosting/VBG": a stuff a portion is of, no activity ("the end of cooking")
            return tok.dep_ in ("pobj", "pcomp") and tok.head.lower_ == "of" and tok.head.head.pos_ == "NOUN" \
                and not any(c.dep_ in ("dobj", "nsubj", "advmod") for c in tok.children) \
                and any(s.lexname() in _STUFFS for s in self.lex.wn.synsets(tok.lower_, "n")[:2])
        return tok.dep_ == "pobj" or tok.dep_ == "dobj" and not self.lex.has_verb(tok.lower_) \
            or S.plural_taken_for_verb(tok, self.lex) or tok.dep_ == "conj" and S.plural_conjunct(tok.head, tok) \
            or tok.dep_ in ("acl", "dobj", "advcl", "xcomp") and tok.i > 0 and tok.doc[tok.i - 1].lower_ in S.POSITIONS   # "the bottom flap/VBN"

    def build(self, tok: Token, ante: Obj | None, depth: int = 0) -> tuple[Obj | None, set[int]]:
        """``Obj(noun, adjectives, preps, quantity)`` for a noun token, following "400 ml of milk"."""
        if self.is_pronoun(tok):
            return (replace(ante, coref=True, quantity=None, group=(), mentions=()) if ante is not None else None), set()
        of = next((c for c in tok.children if c.dep_ == "prep" and c.lower_ == "of"), None)
        inner = next((c for c in of.children if c.dep_ in ("pobj", "pcomp")), None) if of is not None else None
        if inner is not None and tok.pos_ in ("ADJ", "DET", "PRON") and (
                not self.lex.has_noun(tok.lower_) or self.lex.tagged_count(tok.lower_, "n") < self.lex.tagged_count(tok.lower_, "a")):
            return self.build(inner, ante, depth + 1)   # "most of the fat", "some of the water"
        if tok.pos_ == "ADV" and not (tok.tag_ == "RBR" and self.lex.has_noun(tok.lower_)):
            # "in half/amod diagonally/pobj": the noun is the one the parser hung below (but "glass
            # cleaner/RBR" is a cleaner: a comparative that is a noun heads its phrase)
            below = next((c for c in tok.children if c.dep_ in ("compound", "amod", "nmod") and c.pos_ in ("NOUN", "PROPN")), None)
            low = tok.lower_
            if below is not None or not self.lex.has_noun(tok.lemma_.lower()) or (
                    self.lex.tagged_count(low, "r") > self.lex.tagged_count(low, "n")    # "don't use too much"
                    and not any(c.dep_ == "det" for c in tok.children)):     # (but "iron the back/RB")
                return self.build(below, ante, depth + 1) if below is not None else (None, set())
        if Q.glued(tok) is None and (tok.pos_ in ("PRON", "DET", "VERB", "AUX", "ADP", "SCONJ", "PUNCT", "NUM", "X", "SYM")
                                     and not self._misread_noun(tok)
                                     or not _WORDLIKE.fullmatch(tok.text) or depth > 4):
            head = next((c for c in tok.children if c.dep_ == "compound" and c.pos_ in ("NOUN", "PROPN")), None)
            if head is None:
                return None, set()
            return self.build(head, ante, depth + 1)
        taken = _noun_taken_for_comparative(tok, self.lex)
        if taken is not None:
            return self.build(taken, ante, depth + 1)
        # ("cleaner": lemma "clean"; but a word WordNet lacks that is built as a noun heads its phrase:
        # "a heat protectant")
        if not self.lex.has_noun(tok.lemma_.lower()) and not self.lex.has_noun(tok.lower_) \
                and not (tok.tag_ in ("NN", "NNS") and tok.lower_.rstrip("s").endswith(_NOUN_ENDINGS)):
            head = next((c for c in tok.children if c.dep_ == "compound" and c.pos_ in ("NOUN", "PROPN")), None)
            if head is not None and tok.tag_ == "NNS" and tok.lower_.endswith("s") and self.lex.wn.morphy(tok.lower_, "v"):
                return None, set()  # "or the meat/compound toughens/NNS": a clause, the verb no noun
            if head is not None:
                return self.build(head, ante, depth + 1)
        unit, glued = Q.unit_of(tok), Q.glued(tok)
        if inner is not None and (glued or (unit and unit.kind in ("amount", "indefinite")) or Q.number_value(tok)):
            obj, qtoks = self.build(inner, ante, depth + 1)
            if obj is None:
                return None, set()
            if unit is not None and unit.kind == "indefinite" or Q.vague(tok):
                return obj, qtoks       # "a lot of water", "a few drops of soap": no amount
            if glued is not None:
                amount = replace(glued, of=obj.noun.lemma)
            elif unit is not None:
                counted = Q.count_of(tok, allow_article=True)
                amount = Q.quant(*(counted or (1.0, None)), unit.name, obj.noun.lemma)
            else:   # "a couple of drops of oil": the number word heads
                amount = obj.quantity and replace(obj.quantity, value=Q.number_value(tok))
            return replace(obj, quantity=amount or obj.quantity), qtoks | {tok.i}
        # (a noun in -ing is its own lemma: "bedding", not spaCy's verb lemma "bed"; and a noun in
        # -est or -er the tagger made a superlative or comparative: "the zest/JJS" is no "z")
        own = tok.tag_ == "VBG" or tok.tag_ in ("JJS", "JJR") and self.lex.has_noun(tok.lower_) and not (
            self.lex.wn.synsets(tok.lower_, "a") or self.lex.wn.synsets(tok.lower_, "s"))
        lemma = self.lex.noun_lemma(tok.lower_ if own else tok.lemma_.lower(), tok.lower_)
        glued = _glued_head(tok, self.lex)
        if glued is not None:   # "the door rack/VB": the rack, of the door
            modifier, lemma = lemma, self.lex.noun_lemma(glued.lower_, glued.lower_)
        counted = Q.count_of(tok, allow_article=False)
        amount = Q.quant(counted[0], counted[1], "piece", lemma) if counted and not unit else None
        if counted and unit and unit.kind == "amount":
            amount = Q.quant(counted[0], counted[1], unit.name, lemma)
        adjectives = tuple(c.lemma_.lower() for c in tok.children
                           if c.dep_ in ("amod", "compound") and c.pos_ in ("ADJ", "NOUN", "PROPN", "VERB"))
        adjectives += (modifier,) if glued is not None else ()
        preps = []
        for p in tok.children:
            if p.dep_ == "prep" and not S.absolute_with(p):     # "a cupboard with a paper towel inside"
                word, landmarks, kind = S.prep_parts(p, self.lex)
                objs = tuple(o for o in (self.build(lm, ante, depth + 1)[0] for lm in landmarks) if o is not None)
                if kind == "spatial" and objs:
                    preps.append(Prep(word, objs))
        plural = tok.tag_ in ("NNS", "NNPS") and tok.lower_ != lemma
        return Obj(Word(lemma, "NOUN", plural=plural), adjectives, tuple(preps), amount), ({tok.i} if amount else set())

    def build_all(self, tok: Token, b, ante: Obj | None, place: bool = False) -> list[tuple[Obj, set[int]]]:
        """``build`` for an object or landmark of instruction ``b`` that may be a pronoun: that
        resolves to the thing(s) ``coref.py`` scores best ("wash them": the shelves and the drawers).
        ``place``: the landmark of a place, where "a glass of coffee" is the glass."""
        pair = _other_of_pair(tok)
        if pair is not None:    # "hold the base with one hand and lift the arm with the other": the other hand
            obj, _ = self.build(pair, None)
            if obj is not None:
                return [(replace(obj, coref=True, adjectives=(), preps=(), quantity=None, group=(), mentions=()), set())]
        if self.is_pronoun(tok):
            # ("with the other one": the other of a pair named before, as "it" would name it)
            # ("buff the screen with a dry one": a tool is no other of the thing worked on; the cloth
            # named before is meant)
            # (only a described thing sets the kind: "push the skewer into the softest one" names none
            # of the skewers but one of the eyes found before)
            kind = next((o for o in reversed(b.objects) if o.noun.lemma), None) if substitute_one(tok) and not any(
                c.lower_ == "other" for c in tok.children) and tok.head.lower_ != "with" else None
            if kind is not None and not (kind.adjectives or kind.coref):
                kind = None
            if kind is not None:    # "fold the right corner over the left one": another of the kind just named
                return [(replace(kind, coref=True, adjectives=(), preps=(), quantity=None, group=(), mentions=()), set())]
            return [(replace(o, coref=True, quantity=None, group=(), mentions=()), set()) for o in self.coref.resolve(tok, b, ante)]
        part = _part_of_pronoun(tok)
        if part is not None and self.lex.quantifier_head(tok):
            # "scoop most of it into a can": a part of what the pronoun names, scored as the pronoun is
            return [(replace(o, coref=True, quantity=None, group=(), mentions=()), set()) for o in self.coref.resolve(part, b, ante)]
        # ("into 3/4 cup of warm water": a number makes the cup a measure, and the water the place)
        if place and self.lex.is_container(tok.lemma_.lower()) and Q.unit_of(tok) is not None \
                and Q.count_of(tok, allow_article=False) is None:
            return [(Obj(Word(self.lex.noun_lemma(tok.lemma_.lower(), tok.lower_), "NOUN")), set())]
        obj, qtoks = self.build(tok, b.prior or ante)   # "the bottom of it": the previous instruction's object
        return [] if obj is None else [(obj, qtoks)]

    def named(self, tokens) -> Iterator[tuple[Token, Obj]]:
        """The physical things named among ``tokens`` (subjects, objects, landmarks), last first."""
        for t in reversed(list(tokens)):
            # (every noun of a list: "cracks or holes/conj")
            head = S.coordination_head(t)
            if head.dep_ == "pobj" and self.lex.circumstantial(head.head.lower_, head):
                continue    # "lay them in a single layer and put it in the freezer": a manner names no thing
            if t.pos_ in ("NOUN", "PROPN", "ADJ") and head.dep_ in ("nsubj", "nsubjpass", "dobj", "pobj", "attr"):
                obj, _ = self.build(t, None)
                if obj is not None and (self.lex.physical(obj.noun.lemma) or not self.lex.has_noun(obj.noun.lemma)):
                    yield t, obj

    def mentioned(self, tokens) -> Obj | None:
        """The last thing named among ``tokens`` ("When the grill is hot, lay the fillets on it")."""
        return next((obj for _, obj in self.named(tokens)), None)


_NOUN_ENDINGS = ("ant", "ent", "ist", "ion", "ness", "ment", "ity", "izer", "iser")


def _part_of_pronoun(tok: Token) -> Token | None:
    """The pronoun of "most of it", "half of them", "some of it", else None."""
    of = next((c for c in tok.children if c.dep_ == "prep" and c.lower_ == "of"), None)
    inner = next((c for c in of.children if c.dep_ == "pobj"), None) if of is not None else None
    return inner if inner is not None and inner.lower_ in ("it", "them") else None


def _other_of_pair(tok: Token) -> Token | None:
    """"the other" (or "the other one") standing for a noun, after "one <noun>" earlier in the
    step: that noun ("with one hand ... with the other")."""
    if tok.lower_ not in ("other", "one") or not any(c.lower_ == "the" for c in tok.children):
        return None
    if tok.lower_ == "one" and not any(c.lower_ == "other" for c in tok.children):
        return None
    return next((t for t in reversed(tok.doc[:tok.i]) if t.pos_ == "NOUN"
                 and any(c.lower_ == "one" and c.dep_ in ("nummod", "det") for c in t.children)), None)


def _glued_head(tok: Token, lex) -> Token | None:
    """The word right behind ``tok`` when it is the head of ``tok``'s noun phrase that the parser
    took for a coordinated verb ("on the door rack/VB")."""
    nxt = tok.doc[tok.i + 1] if tok.i + 1 < len(tok.doc) else None
    return nxt if nxt is not None and S.noun_taken_for_verb(nxt, lex) else None


def _noun_taken_for_comparative(tok: Token, lex) -> Token | None:
    """"Stand the decanter/JJR/amod upside/dobj down": a noun in -er the tagger made a comparative
    modifying the first word of "upside down" or "inside out"; the thing is the noun."""
    nxt = tok.doc[tok.i + 1] if tok.i + 1 < len(tok.doc) else None
    if nxt is None or nxt.pos_ not in ("ADV", "ADP") or nxt.lower_ not in ("down", "out"):
        return None
    return next((c for c in tok.children if c.dep_ == "amod" and c.tag_ == "JJR" and lex.has_noun(c.lower_)
                 and not lex.wn.synsets(c.lower_, "a") and not lex.wn.synsets(c.lower_, "s")), None)
