"""Pronoun resolution: which earlier thing "it" / "them" names, chosen by a small scoring model.

Every thing named before the pronoun is a candidate: each object and landmark of the step's
earlier instructions (a coordinated group of objects or landmarks also as one plural candidate),
the nouns ahead of the pronoun's verb ("When the potatoes are soft, take them out"), what the
previous step acted on and, last of all, what the how-to's title acts on unless the title makes
it ("Plant a Tree ... water it deeply").  A candidate's score adds up

* number: "it" names no plural and no group, "them" no singular (an unknown number is not judged);
* recency: each instruction further back costs; a landmark was named after its object;
* role: the thing acted on is the most salient (centering: "take the cup out of the cupboard and
  put it on the table" is the cup), a subject ahead of the verb next, a group member least;
* selectional fit (``data/coref.tsv``): what the pronoun's verb wants -- "fill it" a container,
  "close it" something that opens, "switch it on" a device, "set it on the stove" no stuff just
  poured into a container ("pour the oil into the pot and set it on the stove": the pot holds
  it); else the ontology's preference for the objects of the verb's action ("drink it": a drink);
  "her" and "him" want an animal or a person;
* absorption: a seasoning just added is part of what it went into ("add the sugar and heat it").

Kinds are ontology classes (the candidate's WordNet senses mapped by ``app.kb.mapping``) or
WordNet synsets (hypernyms of its senses).  The best score wins, a tie goes to the most recent.
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Iterable

from spacy.tokens import Doc, Token

from app.importer import syntax as S
from app.importer.lexicon import PHYSICAL, Lexicon
from app.importer.types import Mention, Obj, Word
from app.kb.mapping import load_mapping
from app.kb.ontology import load_ontology

if TYPE_CHECKING:
    from app.importer.parse import _Instr

PRONOUNS = frozenset({"it", "them"})
ANIMATE_PRONOUNS = frozenset({"her", "him"})    # the pet or the person a how-to handles ("lower her into the basket")
_ANIMATE = ("animal.n.01", "person.n.01")
DEMONSTRATIVES = frozenset({"this", "that", "these", "those"})     # "lift that out as well": a thing in view
SUBSETS = frozenset({"any", "some", "all"})      # "throw away any that are torn": of the things in view
# "wind the rest around the other finger", "trim off any extra": what is left of a thing in view
# (one or several: its number is not judged; "the excess" wiped off is the excess itself)
REMAINDERS = frozenset({"rest", "extra", "remainder"})
# the words ``ObjectBuilder.is_pronoun`` reads as pronouns that name several things ("one": "each one")
PLURAL_PRONOUNS = frozenset({"them", "these", "those", "one", "ones", "both", "each"}) | SUBSETS
_TABLE = Path(__file__).with_name("data") / "coref.tsv"
PLURAL_TAGS = ("NNS", "NNPS")
_CONTAINING = {"in", "into", "inside", "to"}     # "pour the oil into the pot", "add the sugar to the tea"
_COVERING = {"over", "onto", "on"}              # "spread the butter over the corn": on it now
_ABSTRACT = frozenset({"noun.act", "noun.cognition", "noun.communication", "noun.feeling", "noun.motive",
                       "noun.time", "noun.event", "noun.attribute", "noun.state", "noun.relation", "noun.process"})
_UNTOUCHABLE = frozenset({"noun.attribute", "noun.quantity", "noun.phenomenon"})   # (a half or a drop acted on is a thing)
_STUFF = ("FluidTangibleThing", "Granular")
_PARTS_AND_PIECES = ("PhysicalPartOfObject", "Portion", "PieceOfFood", "ShapedPiece", "Strip-Piece", "PortalCovering")
_REMOVING = frozenset({"off", "off_of", "from"})
_REMOVED_STUFF = ("Dirtiness", "LayerOfSubstance", "Ice")   # stuff scraped or knocked off is gone
_COVERS = ("ContainerLid", "WrappingMaterial", "BottleCap")   # put on or taken off a thing (a lid, foil, a cap)
_CLEARING = frozenset({"trim", "skim", "scrape", "blot", "wipe", "brush", "knock", "peel", "shake", "dust", "sweep"})
FILLING = frozenset({"fill", "refill", "fill_up"})      # what takes the shape of its container
_POURING = frozenset({"pour", "ladle", "spoon", "scoop", "scrape", "tip", "drizzle"})
_SOME = frozenset({"little", "bit", "dab", "dollop", "blob"})
_SPREADING = frozenset({"spread", "pour", "drizzle", "brush", "spoon", "smear", "rub", "sprinkle", "scatter"})
# the model's weights: a misfit of the verb outweighs the object's role and two instructions' age
W_NUMBER = 3.0      # "it" for a plural or a group, "them" for a singular
W_AGE = 0.4         # each instruction further back
W_LATER = 0.2       # a landmark is named after its instruction's object
# (what a verb outside the commands acts on is as salient as a command's object, above that verb's
# subject: "if the dog ignores the ball for an hour, take it away" takes the ball)
ROLE = {"object": 1.0, "introduced": 1.0, "subject": 0.9, "named_object": 1.0, "named": 0.7, "named_place": 0.5,
        "landmark": 0.0, "member": 0.0,
        # what the how-to's title acts on ("Plant a Tree": "water it deeply"), never older: it outranks a
        # thing named three commands back ("Undo the strap, step back and wait ... Hang it": the sleeping bag)
        "topic": 0.2,
        "made": -0.3,      # what the title makes, in view once it is being made ("Make a Lasagna": "bake it")
        "animate": -0.3}   # the pet or person last named, for "him"/"her" however far back ("Let him go in")
_UNAGED = frozenset({"topic", "made", "animate"})
_NAMED = frozenset({"named", "named_object", "named_place", "subject", "introduced"})    # roles of words named outside the commands
TOPIC_AGE = 99      # (sorted behind every named thing: a tie goes to the named one)
W_WANT = 2.0        # the verb wants kinds the candidate is none of (coref.tsv) ...
W_AVOID = 2.0       # ... or avoids a kind it is
W_ACTION = 1.0      # the ontology's preference for the objects of the verb's action is missed
W_ABSORBED = 1.5    # a seasoning just added: "add 2 teaspoons of sugar and heat it" heats the milk
_ADDING = frozenset({"add", "sprinkle", "scatter", "stir", "mix", "whisk", "fold", "beat", "dust", "season"})
_WORKING = frozenset({"stir", "mix", "whisk", "fold", "beat"})
REFUSED = frozenset({"use"})       # a negated "use" names tools and stuff kept away from the thing
_SEASONING = "flavorer.n.01"
W_SIDE = 0.5        # a side of a thing ("brush the tops with egg; bake them"): the thing is meant more often
_SIDES = frozenset({"top", "bottom", "side", "front", "back", "underside", "surface", "half", "outside", "inside",
                    "exterior", "interior"})
# the weight of each term of ``Resolver.resolve``'s features (a role's weight is the ROLE above)
WEIGHTS = {**{"role_" + r: w for r, w in ROLE.items()}, "age": -W_AGE, "later": W_LATER, "side": -W_SIDE,
           "number": -W_NUMBER, "want": -W_WANT, "avoid": -W_AVOID, "action": -W_ACTION, "animate": -W_WANT,
           "absorbed": -W_ABSORBED}


@dataclass(frozen=True)
class Candidate:
    objs: tuple[Obj, ...]       # one thing, or a coordinated group
    plural: bool | None         # None: unknown
    role: str                   # a key of ROLE
    age: int                    # instructions back
    content: bool = False       # stuff the step put into something
    absorbed: bool = False      # a seasoning the step added to something


@dataclass(frozen=True)
class Rule:
    verbs: frozenset[str]       # WordNet verb synsets; empty: any verb
    slots: frozenset[str]       # "object" or the prepositions of a pronoun landmark
    needs: frozenset[str]       # prepositions the verb must also have (empty: none)
    wants: tuple[str, ...]
    avoids: tuple[str, ...]


@functools.lru_cache(maxsize=1)
def rules() -> tuple[Rule, ...]:
    """The rows of ``data/coref.tsv``."""
    def words(field: str) -> tuple[str, ...]:
        return () if field in ("-", "*") else tuple(field.split())

    table = []
    for line in _TABLE.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            verbs, slots, needs, wants, avoids = line.split("\t")
            table.append(Rule(frozenset(words(verbs)), frozenset(words(slots)), frozenset(words(needs)),
                              words(wants), words(avoids)))
    return tuple(table)


def substitute_one(tok: Token) -> bool:
    """"a dry one", "the left one", "another one": "one" standing for a noun of a kind in view."""
    return tok.lower_ == "one" and any(c.dep_ == "det" and c.lower_ in ("a", "an", "the", "another")
                                       for c in tok.children)


def _until_clause(verb: Token) -> bool:
    return verb.dep_ == "advcl" and any(c.dep_ == "mark" and c.lower_ == "until" for c in verb.children)


def _introduced(t: Token) -> bool:
    """A thing a leading clause brings in ("if the lamp has a paper shade", "if there is a tray"):
    the object of *have* or *be* with an indefinite article is what the next command is about."""
    return t.dep_ in ("dobj", "attr") and t.head.lemma_ in ("have", "be") \
        and any(c.dep_ == "det" and c.lower_ in ("a", "an", "any", "some") for c in t.children)


class Resolver:
    """Scores the candidates of a pronoun; ``named`` lists the (token, Obj) things among tokens."""

    def __init__(self, lex: Lexicon, named: Callable[[Iterable[Token]], Iterable[tuple[Token, Obj]]]) -> None:
        self.lex = lex
        self.named = named
        self.kinds = functools.lru_cache(maxsize=8192)(self._kinds)
        self.action_wants = functools.lru_cache(maxsize=2048)(self._action_wants)
        self.animate_lemma = functools.lru_cache(maxsize=8192)(self._animate_lemma)
        self.trace: list | None = None     # (pronoun, instruction, [(candidate, features)]) of each resolution, when a list

    def resolve(self, pronoun: Token, b: _Instr, ante: Obj | None) -> tuple[Obj, ...]:
        """The thing(s) ``pronoun`` (an object or landmark of instruction ``b``) refers to."""
        candidates = self.candidates(pronoun, b, ante)
        if not candidates:
            return ()
        # ("a dry one", "the left one": one of the kind; "each one": all of them)
        plural = None if pronoun.lower_ in REMAINDERS or substitute_one(pronoun) and pronoun.head.lower_ != "with" else \
            pronoun.lower_ in PLURAL_PRONOUNS and not substitute_one(pronoun)
        slot = pronoun.head.lower_ if pronoun.dep_ == "pobj" else "object"
        senses = frozenset(s.name() for s in self.lex.wn.synsets(b.lemma, "v")[:2])
        phrases = [c for c in b.verb.children if c.dep_ in ("prep", "prt")]
        # ("bring it to a boil": a need "to=boil" names the landmark too)
        preps = frozenset(c.lower_ for c in phrases) | frozenset(
            f"{c.lower_}={g.lemma_.lower()}" for c in phrases for g in c.children if g.dep_ == "pobj")
        ruled = [r for r in rules() if (not r.verbs or r.verbs & senses) and slot in r.slots
                 and (not r.needs or r.needs & preps)]
        wants = self.action_wants(b.lemma) if slot == "object" and not any(r.verbs for r in ruled) else ()

        filled = any(c.content and c.role == "landmark" for c in candidates)
        animate = pronoun.lower_ in ANIMATE_PRONOUNS
        # ("sprinkle salt over the surface and rub it in": what is worked in is the stuff)
        rubbed_in = b.particle == "in" or b.lemma.endswith("_in") or any(
            c.dep_ in ("prt", "advmod") and c.lower_ == "in" for c in b.verb.children)

        def score(c: Candidate) -> float:
            return round(sum(WEIGHTS[k] * v for k, v in features(c).items()), 6)     # (ties go to the most recent)

        def features(c: Candidate) -> dict[str, float]:
            """The candidate's terms of the scoring model (``WEIGHTS`` weighs them)."""
            f = {"role_" + c.role: 1.0, "age": 0.0 if c.role in _UNAGED else float(c.age),
                 "later": float(c.role == "landmark"),
                 "side": float(any(o.noun.lemma in _SIDES for o in c.objs)),
                 "number": float(None not in (c.plural, plural) and c.plural != plural)}
            want = avoid = 0.0
            for r in ruled:
                if "content" in r.wants:
                    # "fill the carafe with water and pour it ...": what was filled in, when there is any
                    want += float(filled and not c.content)
                elif r.wants and any(self.misses(o, r.wants) for o in c.objs):
                    want += 1.0
                if r.avoids and ("content" in r.avoids and c.content or any(self.is_one(o, r.avoids) for o in c.objs)):
                    avoid += 1.0
            f["want"], f["avoid"] = want, avoid
            f["action"] = float(bool(wants) and any(self.misses(o, wants) for o in c.objs))
            f["animate"] = float(animate and any(self.misses(o, _ANIMATE) for o in c.objs))
            f["absorbed"] = float(c.absorbed and not rubbed_in and not any("content" in r.wants for r in ruled))
            return f

        if self.trace is not None:
            self.trace.append((pronoun, b, [(c, features(c)) for c in candidates]))
        best = max(candidates, key=score)     # max keeps the first (most recent) of equals
        if plural and best.plural is False and ante is not None and ante.mentions:
            # ("take the lid off and let them fry": no thing of the step is "them"; what the step
            # before named is in view again (not for "it": the tagger makes "the lens" a plural))
            best = max(self.candidates(pronoun, b, ante, carried=True), key=score)
        return best.objs

    def candidates(self, pronoun: Token, b: _Instr, ante: Obj | None, carried: bool = False) -> list[Candidate]:
        """The things named before ``pronoun``, most recent first (its own instruction's are no
        candidates: "put a new bag in it" is not the bag); with ``carried``, also those of the step
        before, which the step's last object carries."""
        found: list[Candidate] = []
        # in reading order: the parser may build a later command of the step first ("close the lid,
        # zip the suitcase shut and weigh it": the suitcase, not the lid), and a command read again
        # comes after those behind it ("Fry/NNP them ..., then pour in water": not the water)
        earlier = sorted((x for x in b.earlier if x.offset < b.offset), key=lambda x: x.offset)
        found += self._named_by(earlier)
        # "if you are packing it for lunch, wrap it": a repeated pronoun names what the first did
        sent = pronoun.sent
        first = next((t for t in sent if t.lower_ == pronoun.lower_), pronoun)
        seen = {c.objs[0].noun.lemma for c in found if len(c.objs) == 1}
        # (and the statements of the step before it: "Leftover waffles freeze well; cool them ...")
        said = [t for st in pronoun.doc.sents if st.end <= sent.start and not any(
            x.verb.doc is pronoun.doc and st.start <= x.verb.i < st.end for x in b.earlier) for t in st]
        named = list(self.named(said + list(pronoun.doc[sent.start: min(first.i, b.verb.i)])))
        by_token = {t.i: o for t, o in named}
        for t, o in named:
            if o.noun.lemma not in seen:
                seen.add(o.noun.lemma)
                age = sum(1 for x in b.earlier if x.verb.doc is pronoun.doc and x.verb.i > t.i)
                head = S.coordination_head(t)
                # (a place named there is less salient than a thing: "unroll the mat on the floor ..., don't
                # soak it"; not what "for" or "of" names: "for an over-easy egg, flip it")
                # (what a verb the parse has not built yet acts on outranks what it acts with: "Scrub/advcl the
                # tray with the sponge, rinse/ROOT it": the tray)
                role = "subject" if head.dep_ in ("nsubj", "nsubjpass") else "introduced" if _introduced(head) \
                    else "named_object" if head.dep_ == "dobj" and head.head.pos_ == "VERB" \
                    else "named_place" if head.dep_ == "pobj" and head.head.lower_ in S.SPATIAL_PREPS else "named"
                listed = [by_token[c.i] for c in S.coordinated(head) if c.i in by_token]
                if t.i == head.i and len(listed) > 1:
                    # "if the wood has cracks or holes, fill them": the things named together
                    found.append(Candidate(tuple(listed), True, role, age))
                found.append(Candidate((o,), t.tag_ in PLURAL_TAGS, "member" if len(listed) > 1 else role, age))
        # (the step's last object carries what the step before named: in view only for a command the
        # step has no earlier one before, read again after the later ones: "Fry/NNP them ..., then pour in water")
        own = ante is not None and any(x.objects and x.objects[0].noun.lemma == ante.noun.lemma for x in b.earlier)
        if ante is not None and ante.mentions and (carried or not (own and earlier)):
            # the previous step's things, each as old as its instruction there
            for m in ante.mentions:
                if m.role == "animate":
                    continue
                if m.role in ("topic", "made"):
                    if all(o.noun.lemma not in seen for o in m.objs):
                        found.append(Candidate(m.objs, m.plural, m.role, TOPIC_AGE))
                elif len(m.objs) > 1 or m.objs[0].noun.lemma not in seen:
                    seen.update(o.noun.lemma for o in m.objs if len(m.objs) == 1)
                    found.append(Candidate(m.objs, m.plural, m.role, len(b.earlier) + 1 + m.age, m.content, m.absorbed))
        elif ante is not None and ante.noun.lemma not in seen:
            if ante.group:      # "Wash the apples and the pears. Dry them."
                found.append(Candidate(ante.group, True, "object", len(b.earlier) + 1))
            found.append(Candidate((ante,), None, "object", len(b.earlier) + 1))    # named before all these
        if ante is not None and pronoun.lower_ in ANIMATE_PRONOUNS:
            # (the pet or person named steps before, in view of "him" or "her" whatever came since)
            found += [Candidate(m.objs, m.plural, "animate", TOPIC_AGE) for m in ante.mentions
                      if m.role == "animate" and all(o.noun.lemma not in seen for o in m.objs)]
        # (a thing acted on that WordNet files under a group or a quantity is still a thing: "put
        # the chunks in a pot, cover them")
        # (and a word named outside the commands is a thing only in its usual senses: "when the surface
        # has changed color, take it off the heat" is no color taken off)
        # (nor is a landmark whose usual senses are a quality, an amount or a phenomenon: "take it off
        # the heat", "lengths of dough", "a sweater of the right size")
        found = [c for c in found if all(
            self.lex.physical(o.noun.lemma) and not (c.role in _NAMED and self._abstract(o.noun.lemma, 3))
            and not (c.role in _NAMED | {"landmark"} and self._abstract(o.noun.lemma, 2, _UNTOUCHABLE))
            or not self.lex.has_noun(o.noun.lemma)
            or c.role in ("object", "member") and not self._abstract(o.noun.lemma) for o in c.objs)]
        # (nor a setting turned up or down: "turn the heat down and let it simmer" is no heat simmering)
        found = [c for c in found if not (c.role in ("object", "member") and any(
            self.lex.has_noun(o.noun.lemma) and self._abstract(o.noun.lemma, 2, _UNTOUCHABLE) for o in c.objs))]
        # (nor what a negated "use" refused, however it is named again: "don't use a washing machine")
        refused = {o.noun.lemma for x in b.earlier if x.negated and x.lemma in REFUSED for o in x.objects}
        found = [c for c in found if not all(o.noun.lemma in refused for o in c.objs)]
        return sorted(found, key=lambda c: c.age)

    def _named_by(self, instrs: list[_Instr]) -> list[Candidate]:
        """The things ``instrs`` (in reading order) named, most recent first."""
        found: list[Candidate] = []
        for age, x in enumerate(reversed(instrs)):
            numbers = self._numbers(x.verb.doc)
            said = self._pronoun_number(x)
            # ("knock the ice off the scraper and put it on the floor": the stuff taken off is gone,
            # the thing it was on is what is meant next)
            # (and what is trimmed, skimmed or peeled off a thing is waste: "trim the fat off the beef, wrap it")
            # (also without saying off what: "shake off the extra and toss them in the flour")
            clearing = x.lemma.split("_")[0] in _CLEARING
            removed = bool(x.objects) and (any(w in _REMOVING for w, objs in x.preps if objs) and (all(
                self._stuff(o) or self.is_one(o, _REMOVED_STUFF) for o in x.objects) or clearing)
                or clearing and "off" in (x.particle, x.lemma.partition("_")[2]))
            # ("put the lid on and shake it", "take the foil off and bake it": what a cover put on or taken
            # off covers is what is meant next, not the cover)
            removed = removed or bool(x.objects) and not x.preps and bool({"on", "off"} & {
                x.particle, x.lemma.partition("_")[2]}) and all(self.is_one(o, _COVERS) for o in x.objects)
            for word, objs in reversed(x.preps):
                filling = word == "with" and x.lemma in FILLING     # "fill the pot with water": the water is in it
                role = "object" if removed and word in _REMOVING else "landmark"
                if len(objs) > 1 and word not in ("with", "of"):
                    # "run a cloth over the tables, the dresser and the headboard, then dry them": all of them
                    found.append(Candidate(tuple(objs), True, role, age, filling))
                found += [Candidate((o,), self._plural(o, numbers, said), role, age, filling) for o in reversed(objs)]
            into = any(w in _CONTAINING for w, objs in x.preps if objs)
            # (what is spread, poured or sprinkled over a thing is on it now, stuff or not: butter)
            covered = any(w in _COVERING for w, objs in x.preps if objs)
            onto = x.lemma in _SPREADING and covered
            # ("put a little toothpaste on the brush": a little of something is stuff, on the brush now)
            # (what is poured or ladled into a thing is stuff, whatever its class: "pour the puree into the bag")
            stuff = lambda o: onto or (into or covered) and (   # noqa: E731
                self._stuff(o) or bool(_SOME & set(o.adjectives)) or x.lemma in _POURING)
            # ("don't use hot water or a washing machine, and don't wring it out": what is not used is
            # not handled -- but where it is not used is: "never use sunscreen on babies; keep them ...")
            group = () if x.negated and x.lemma in REFUSED else tuple(x.objects)
            added = [self._seasoning_added(x, o, numbers) for o in group]
            if len(group) > 1:
                found.append(Candidate(group, True, "member" if removed else "object", age, all(map(stuff, group)),
                                       all(added)))
            found += [Candidate((o,), self._plural(o, numbers, said), "member" if len(group) > 1 or removed else "object", age,
                                stuff(o), seasoning) for o, seasoning in zip(group, added)]
        return found

    def topic(self, title: Obj | None, steps: Iterable[str] = (), role: str = "topic") -> Obj | None:
        """The thing a how-to's title acts on (or, with role "made", makes), as the antecedent its
        first step starts from: a referent of every step's pronouns that fit it better than the
        things named lately."""
        if title is None:
            return None
        objs = tuple(o for m in title.mentions if m.role == "object" and len(m.objs) == 1 for o in m.objs)[:1]
        if not objs:
            return None
        plural = next(m.plural for m in title.mentions if m.objs == objs)
        clean = self._as_named(replace(objs[0], group=(), mentions=()), " ".join(steps).lower())
        return replace(clean, mentions=(Mention((clean,), plural, role, 0),))

    def _as_named(self, obj: Obj, text: str) -> Obj:
        """The title's compound as the steps name it: "Cure Green Olives in Brine" whose steps say
        mostly "the olives" ("put them in a bowl" puts the olives there)."""
        *modifiers, head = obj.noun.lemma.split("_")
        if not modifiers or not self.lex.has_noun(head):
            return obj
        # (named in full now and then, by the head mostly: "Bake Chicken Wings ... bake the wings")
        whole = len(re.findall(r"\b" + r"[\s-]".join(map(re.escape, [*modifiers, head])), text))
        # ("wetsuits": the compound written as one word, in which the head is no word of its own)
        closed = len(re.findall(r"\b" + "".join(map(re.escape, [*modifiers, head])), text))
        alone = len(re.findall(rf"\b{re.escape(head)}(?:e?s)?\b", text)) - whole
        whole += closed
        if alone <= whole:
            return obj
        return replace(obj, noun=Word(head, obj.noun.pos, plural=obj.noun.plural))

    def carried(self, ante: Obj | None, tokens: Iterable[Token]) -> tuple[Mention, ...]:
        """What a step hands on besides what its commands named: the title's thing, and the animal or
        person the how-to handles, for a "him" or "her" however many steps later -- the last one the
        step's words name ("Puppies like a den", "...for your puppy to stand up"), else the one handed on."""
        kept = tuple(m for m in ante.mentions if m.role in _UNAGED) if ante is not None else ()
        # (only words that may name one are built: every noun of every step would cost a build each)
        maybe = [t for t in tokens if t.pos_ in ("NOUN", "PROPN", "ADJ")
                 and self.animate_lemma(self.lex.noun_lemma(t.lemma_.lower(), t.lower_))]
        last = next((o for _, o in self.named(maybe) if self.animate(o)), None)     # (named: last first)
        if last is None:
            return kept
        return tuple(m for m in kept if m.role != "animate") + (
            Mention((replace(last, group=(), mentions=()),), None, "animate", 0),)

    def restated(self, ante: Obj, tokens: Iterable[Token]) -> Obj:
        """The antecedent a step without a command hands on: the same things, and the animal or
        person the step's words name."""
        return replace(ante, mentions=tuple(m for m in ante.mentions if m.role not in _UNAGED) + self.carried(ante, tokens))

    def animate(self, obj: Obj) -> bool:
        return self.animate_lemma(obj.noun.lemma)

    def _animate_lemma(self, lemma: str) -> bool:
        """The word's first WordNet sense is an animal or a person ("puppy", "hen", "child")."""
        first = self.lex.wn.synsets(lemma, "n")[:1]
        return any(h.name() in _ANIMATE for s in first for h in s.closure(lambda x: x.hypernyms()))

    def mentions(self, instrs: list[_Instr]) -> tuple[Mention, ...]:
        """What a step's instructions (in reading order) named, for the pronouns of the next step,
        and what their "until" clauses bring about ("stir until a stiff dough forms. Knead it")."""
        clean = lambda o: replace(o, group=(), mentions=())     # noqa: E731
        found = [Mention(tuple(map(clean, c.objs)), c.plural, c.role, c.age, c.content, c.absorbed)
                 for c in self._named_by(instrs)]
        seen = {o.noun.lemma for m in found for o in m.objs}
        for x in instrs:
            for t, o in self.named(t for t in x.verb.subtree if t.dep_ in ("nsubj", "nsubjpass") and _until_clause(t.head)):
                if o.noun.lemma not in seen:
                    seen.add(o.noun.lemma)
                    found.append(Mention((clean(o),), t.tag_ in PLURAL_TAGS, "subject", 0))
            for t in self._until_compounds(x.verb):
                lemma = self.lex.noun_lemma(t.lemma_.lower(), t.lower_)
                if lemma not in seen and self.lex.physical(lemma):
                    seen.add(lemma)
                    found.append(Mention((Obj(Word(lemma, "NOUN")),), None, "subject", 0))
        return tuple(found)

    def _until_compounds(self, verb: Token) -> list[Token]:
        """"until a soft dough/compound forms/NNS/pobj<until": the parser made the clause a noun
        phrase; its first noun is what comes about."""
        return [c for p in verb.subtree if p.dep_ == "prep" and p.lower_ == "until"
                for o in p.children if o.dep_ == "pobj" and o.tag_ == "NNS" and self.lex.inflected_verb(o.lower_)
                for c in o.children if c.dep_ == "compound" and c.i == o.i - 1]

    def _seasoning_added(self, x: _Instr, obj: Obj, numbers: dict[str, bool | None]) -> bool:
        """"add 2 teaspoons of sugar", "sprinkle the salt over it": a seasoning (WordNet's first food
        sense of the word is a flavorer; not "the peppers", a vegetable) added to something."""
        verb = x.lemma.split("_")[0]
        if verb not in _ADDING or numbers.get(obj.noun.lemma) is True:
            return False
        # (a verb that also works a whole adds only into something: "stir in the salt", "whisk the
        # sugar into the eggs"; "stir the sauce" stirs it)
        if verb in _WORKING and not (x.particle == "in" or x.lemma.endswith("_in") or any(
                w in ("in", "into") for w, _ in x.preps) or any(
                c.dep_ == "prt" and c.lower_ == "in" for c in x.verb.children)):
            return False
        food = next((s for s in self.lex.wn.synsets(obj.noun.lemma, "n") if s.lexname() == "noun.food"), None)
        return food is not None and any(h.name() == _SEASONING for h in food.closure(lambda s: s.hypernyms()))

    def _abstract(self, lemma: str, usual: int = 2, kinds: frozenset[str] = _ABSTRACT) -> bool:
        """WordNet's first ``usual`` senses are acts, thoughts, times or states ("a decision", "a
        while"; "a color" in three: the shade of a lamp is a thing in its third)."""
        return all(s.lexname() in kinds for s in self.lex.noun_senses(lemma)[:usual])

    def _kinds(self, lemma: str) -> tuple[tuple[str, ...], frozenset[str]]:
        """(ontology concepts, WordNet synsets with their hypernyms) of the word's usual physical
        senses, WordNet's first three in its order ("mug" is a face before it is a drinking mug; a
        potentiometer is no usual pot)."""
        mapping = load_mapping()
        senses = [s for s in self.lex.noun_senses(lemma) if s.lexname() in PHYSICAL][:3]
        concepts = (mapping.concept_for_synset(s.name(), wordnet=self.lex.wn) for s in senses)
        synsets = {h.name() for s in senses for h in [s, *s.closure(lambda x: x.hypernyms())]}
        return tuple(dict.fromkeys(c for c in concepts if c)), frozenset(synsets)

    @staticmethod
    def _is_a(concepts: Iterable[str], kinds: Iterable[str]) -> bool:
        onto = load_ontology()
        return any(onto.has_class(k) and onto.is_a(c, k) for c in concepts for k in kinds)

    def misses(self, obj: Obj, wants: tuple[str, ...]) -> bool:
        """The thing is known to the ontology and no sense of it is one of ``wants`` (an unknown
        thing fits)."""
        concepts, synsets = self.kinds(obj.noun.lemma)
        return bool(concepts) and not self._is_a(concepts, wants) and not synsets & set(wants)

    def is_one(self, obj: Obj, kinds: tuple[str, ...]) -> bool:
        """The thing's first household sense is one of ``kinds``."""
        return self._is_a(self.kinds(obj.noun.lemma)[0][:1], kinds)

    def _stuff(self, obj: Obj) -> bool:
        """A measured amount ("3 tablespoons of oil") or a fluid or granular stuff ("the water")."""
        measured = obj.quantity is not None and obj.quantity.unit != "piece"
        return measured or self.is_one(obj, _STUFF)

    def _action_wants(self, verb: str) -> tuple[str, ...]:
        """The ontology's object classes for the action of the verb's first sense (empty: none)."""
        senses = self.lex.wn.synsets(verb, "v")
        action = load_mapping().concept_for_synset(senses[0].name(), wordnet=self.lex.wn) if senses else None
        wants = load_ontology().preferences(action)[0] if action else ()
        # (the ontology files parts and pieces under regions, but a lid, a handle or a strip is a
        # thing one puts or lifts like any other: "dip a strip in the paste; lay it across ...")
        return wants + _PARTS_AND_PIECES if "HouseholdObject" in wants else wants

    def _numbers(self, doc: Doc) -> dict[str, bool | None]:
        """Noun lemma -> plural, for the nouns of a parsed piece (None: written both ways)."""
        numbers: dict[str, bool | None] = {}
        for t in doc:
            if t.pos_ in ("NOUN", "PROPN"):
                lemma, plural = self.lex.noun_lemma(t.lemma_.lower(), t.lower_), t.tag_ in PLURAL_TAGS
                if plural and t.lower_ == t.lemma_.lower():
                    numbers[lemma] = None   # "broccoli/NNS": a word with no plural ending is not judged
                    continue
                numbers[lemma] = plural if numbers.get(lemma, plural) == plural else None
        return numbers

    @staticmethod
    def _pronoun_number(x: _Instr) -> bool | None:
        """The number of the pronouns among an instruction's objects and landmarks ("ladle it into
        mugs": singular; None when there are none or both)."""
        named = [t for t in x.verb.children if t.dep_ == "dobj"] + [
            g for p in x.verb.children if p.dep_ == "prep" for g in p.children if g.dep_ == "pobj"]
        words = {t.lower_ for t in named}
        # "fill each one with soup ... and seal it": each thing, one at a time
        single = "it" in words or any(t.lower_ == "one" and any(c.lower_ in ("each", "every") for c in t.children)
                                      for t in named)
        several = bool(words & {"them", "these", "those"})
        return None if single == several else single is False

    @staticmethod
    def _plural(obj: Obj, numbers: dict[str, bool | None], said: bool | None = None) -> bool | None:
        if obj.quantity is not None and obj.quantity.unit == "piece" and obj.quantity.value:
            return obj.quantity.value > 1      # "two slices of toast"
        known = numbers.get(obj.noun.lemma)
        # a thing a pronoun named has the pronoun's number: "ladle it into mugs and garnish each one"
        return said if obj.coref and said is not None and (known is None or said is False) else known
