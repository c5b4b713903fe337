"""What the clause behind an instruction's object says of it (``Instr.complement``).

Some commands name their action not with the verb but with a word behind the object:

* a causative verb with a small clause ("let the potatoes cool", "allow the syrup to thicken"): the
  thing is the small clause's subject and the event is its verb -- "let" only lets it happen;
* a resulting state ("pat the potatoes dry", "wipe it dry"): the adjective says what the action
  achieves, which names the action where the verb names none the robot knows ("pat");
* an embedded question ("check if the potatoes are done", "see whether the oven is hot"): the
  verb has no object, the clause is what is found out.

The complement's ``pos`` tells the three apart: VERB, ADJ, and SCONJ for a question (the tag of the
"if" that heads it), whose lemma is the question's predicate ("done").

The parser only records the word; ``formal.py`` decides whether it names the action.
"""
from __future__ import annotations

from spacy.tokens import Token

from app.importer import syntax as S
from app.importer.lexicon import Lexicon
from app.importer.types import Word

CAUSATIVES = {"let", "allow", "leave", "have", "make", "keep"}   # "let them cool for 5 minutes"
SMALL_SUBJECTS = {"nsubj", "npadvmod", "compound"}    # "pat the chicken/npadvmod dry", "let the milk/compound boil"
_QUESTION_MARKS = {"if", "whether"}
_CHECKING = {"check", "test", "verify", "confirm"}    # verbs that find out whether what "that" says holds
LETTING = frozenset({"let", "allow", "leave"})    # a causative that may drop its object: "allow to cool"
CONTINUING = frozenset({"keep", "continue"})    # "keep stirring": keeping on, in the action the gerund names
STOPPING = frozenset({"stop"})      # "stop stirring once it boils": the stopping is the action


def small_clause(verb: Token, lemma: str, lex: Lexicon) -> Token | None:
    """The head of the small clause right behind the verb whose subject is the thing acted on: "let
    the dough rest", "pat the chicken dry" ("pat the fish dry/VB": a word WordNet knows as an
    adjective is that state, whatever its tag)."""
    return next((c for c in verb.children if (c.dep_ in ("ccomp", "xcomp") and lemma in CAUSATIVES
                                              or c.dep_ in ("ccomp", "xcomp", "amod", "acomp", "oprd", "relcl")
                                              and (c.pos_ == "ADJ" or lex.has_adjective(c.lower_)))
                 and any(s.dep_ in SMALL_SUBJECTS and _right_behind(verb, s) for s in c.children)), None)


def _right_behind(verb: Token, subject: Token) -> bool:
    """The subject's phrase starts right behind the verb ("let the/det<boil milk/compound boil")."""
    return all(t.pos_ == "DET" for t in verb.doc[verb.i + 1:subject.left_edge.i]) and subject.left_edge.i > verb.i


def let_go(verb: Token, lemma: str) -> Token | None:
    """"Don't let go yet", "let go of the rope": the "go" of WordNet's *let go* (release), which
    lets no thing go anywhere."""
    if lemma != "let" or any(c.dep_ == "dobj" for c in verb.children):
        return None
    return next((c for c in verb.children if c.dep_ in ("xcomp", "ccomp") and c.lower_ == "go" and c.i == verb.i + 1), None)


def let_aux_go(verb: Token, lemma: str) -> bool:
    """"Let/aux go/ROOT as soon as it bites": the parser's "let's go", WordNet's *let go* too."""
    return lemma == "go" and any(c.dep_ == "aux" and c.lower_ == "let" and c.i == verb.i - 1 for c in verb.children)


def let_clause(verb: Token, lemma: str, lex: Lexicon) -> Token | None:
    """"allow to stand for 15 minutes", "leave to marinate": the verb of what a causative with no
    object lets happen (to the thing in view); "leave the filters to soak": of what it lets happen
    to its object, an infinitive right behind it."""
    if lemma not in LETTING:
        return None
    objects = [c for c in verb.children if c.dep_ == "dobj"]
    if objects:
        end = max(o.right_edge.i for o in objects)
        return next((c for c in verb.children if c.dep_ in ("xcomp", "advcl") and c.pos_ == "VERB" and c.i == end + 2
                     and verb.doc[end + 1].lower_ == "to" and lex.is_base_verb(c.lower_)
                     and not any(s.dep_ in ("nsubj", "nsubjpass", "dobj") for s in c.children)), None)
    # ("let cool/JJ in the pan": the tagger's adjective is the base-form verb)
    return next((c for c in verb.children if (c.dep_ in ("xcomp", "advcl", "ccomp") and c.pos_ == "VERB"
                                              or c.dep_ in ("acomp", "oprd") and c.i == verb.i + 1)
                 and c.i > verb.i and lex.is_base_verb(c.lower_)
                 and not any(s.dep_ in ("nsubj", "nsubjpass") for s in c.children)), None)


def continued(verb: Token, lemma: str) -> Token | None:
    """"keep stirring for 2 minutes", "keep adding lemons until the jar is full": the gerund a verb
    of continuing governs, which has no object of its own (the golds annotate the command as *keep*,
    its action as the gerund's, the gerund's objects and phrases as the command's)."""
    if lemma not in CONTINUING or any(c.dep_ == "dobj" for c in verb.children):
        return None
    # ("continue stirring the sauce" stirs the sauce: only "keep" takes the gerund's object, as the
    # golds have it four times of four)
    return next((c for c in verb.children if c.dep_ == "xcomp" and c.tag_ == "VBG" and c.i > verb.i
                 and (lemma == "keep" or not any(g.dep_ == "dobj" and not S.how_often(g) for g in c.children))), None)


def complement(verb: Token, lemma: str, small: Token | None, lex: Lexicon) -> Word | None:
    """The word the clause behind the object says of it (module docstring), or None."""
    happening = _verb_ending_object(verb, lemma, small, lex)
    if happening is not None:
        return Word(happening.lower_, "VERB")     # "let the stock/compound simmer/NN": simmering
    if small is not None:
        if lemma in CAUSATIVES and small.dep_ in ("ccomp", "xcomp") and lex.is_base_verb(small.lower_):
            return Word(small.lower_, "VERB")   # "let the syrup cool/JJ": a bare infinitive behind "let"
        return Word(small.lower_, "ADJ")
    for c in verb.children:
        # "wipe the sink dry/oprd": a state behind the object (not "set the pie aside to cool", a purpose)
        if c.dep_ in ("oprd", "acomp") and c.pos_ == "ADJ" and c.i > verb.i and lex.has_adjective(c.lower_) \
                and any(d.dep_ == "dobj" and d.i < c.i for d in verb.children):
            return Word(c.lower_, "ADJ")
        if c.dep_ in ("ccomp", "xcomp") and c.pos_ == "VERB" and lex.has_adjective(c.lower_) \
                and not any(s.dep_ in SMALL_SUBJECTS or s.dep_ == "dobj" for s in c.children) \
                and any(d.dep_ == "dobj" and d.right_edge.i == c.i - 1 for d in verb.children):
            return Word(c.lower_, "ADJ")    # "pat them dry/VBP/ccomp with paper towels": the state, tagged a verb
        if c.dep_ == "conj" and c.pos_ == "VERB" and S.resulting_state_conj(c, lex):
            return Word(c.lower_, "ADJ")    # "tie the bag shut/VBD"
        if c.dep_ == "dobj" and c.pos_ == "NOUN" and lex.resulting_state(c) \
                and any(d.dep_ == "compound" and d.i == c.i - 1 for d in c.children):
            return Word(c.lower_, "ADJ")    # "wipe the counter/compound dry/dobj"
    let = let_clause(verb, lemma, lex)
    if let is not None:
        return Word(let.lower_, "VERB")
    kept = continued(verb, lemma)
    if kept is not None:
        return Word(kept.lemma_.lower(), "VERB")
    asked = question(verb, lemma, lex)     # "check if they are done": tagged as its "if", a subordinator
    return Word(asked.lemma_.lower(), "SCONJ") if asked is not None else None


def _verb_ending_object(verb: Token, lemma: str, small: Token | None, lex: Lexicon) -> Token | None:
    """The object (or small-clause subject) of "let" or "make" that is a base verb behind the noun it
    is the action of (``syntax.verb_ending_compound``)."""
    if lemma not in ("let", "make"):
        return None
    heads = [c for c in verb.children if c.dep_ == "dobj"]
    heads += [s for s in small.children if s.dep_ in SMALL_SUBJECTS] if small is not None else []
    return next((h for h in heads if S.verb_ending_compound(h, lex) is not None), None)


def question(verb: Token, lemma: str, lex: Lexicon) -> Token | None:
    """The embedded question a verb with no object asks ("check if/whether the rice is cooked"),
    which the parser may have taken for a condition (advcl) when the verb can take a clause."""
    if any(c.dep_ == "dobj" for c in verb.children):
        return None     # "check the oven if it is hot": a condition
    marks = _QUESTION_MARKS | ({"that"} if lemma in _CHECKING else set())     # "check that the pasta is hot"
    return next((c for c in verb.children if (c.dep_ == "ccomp" or c.dep_ == "advcl" and lex.takes_clause(lemma))
                 and any(m.dep_ == "mark" and m.lower_ in marks for m in c.children)
                 and any(s.dep_ in ("nsubj", "nsubjpass", "expl") for s in c.children)), None)   # not "repeat if necessary"
