"""Reading a step sentence by sentence and clause by clause, where the small spaCy model fails.

``parse.py`` turns one parsed sentence into instructions; this module decides what text is parsed
as a sentence, and parses it again when the first parse missed the command:

* an imperative the tagger took for a noun or adjective ("Place/NN utensils/VBZ on table",
  "Boil/NNP water on stove") is parsed again behind "Please", which the model has seen before
  countless imperatives ("Please place utensils on table": place/VB); so is a command behind a
  leading clause ("When the cycle is done, remove ...");
* a run of commands the parser folded into one noun phrase ("walk to the fridge, open the door";
  "put it in the pan and cook") is cut where a new command starts, and each piece parsed alone;
* a heading label ("Step 2:", "Barbecue marinade:") is no part of the command behind it, and a
  question ("Why not add some honey?") gives no command;
* parentheticals are parsed on their own and attached where they belong (an amount "(480 ml)" to
  its instruction, an aside "(then plug it in)" as an instruction of its own).

Character offsets: every piece parsed alone is a :class:`spacy.tokens.Doc` of its own; an
instruction's ``delta`` maps its document's offsets to the step's text (offset = idx + delta).
"""
from __future__ import annotations

import functools
import re
import unicodedata
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Callable

from spacy.tokens import Doc, Span, Token

from app.importer import quantity as Q
from app.importer import syntax as S
from app.importer.lexicon import PHYSICAL, read_words
from app.importer.verbs import NARRATORS
from app.importer.articles import Articled, articled
from app.importer.coref import FILLING
from app.importer.prepare import prepare_doc

if TYPE_CHECKING:
    from app.importer.parse import SemanticParser, StepParse, _Instr
    from app.importer.types import Obj

MAX_STEP_CHARS = 5000
PROMPT = "Please "      # an imperative cue the tagger knows: "Please place/VB utensils on the table"
_MODAL_CUE = "You should "   # a verb reading after a modal: "You should flush/VB"
_CONNECTORS = {",", ";", "and", "or", "then", "&"}
_MID_CONDITIONS = frozenset({"if", "when", "once"})
_LETTING = frozenset({"let", "allow"})     # "let it cool and repeat": the thing does the first, the reader the next
_OPENERS = ("ADV", "PUNCT", "CCONJ", "INTJ", "SPACE")
_LABELS_PATH = Path(__file__).with_name("data") / "line_labels.txt"
_BULLET = re.compile("^(\\s*)[\u2022\u25e6\u25aa\u25cf\u25cb\u25a0\u2023\u2043\u2219\u00b7\u25ba\u25b6\u27a4\u2713\u2714]")  # bullets: • ◦ ▪ ● ...
_SPACED_DASH = re.compile(r"(?<=[^\d\s]) [-–—] (?=[^\d\s])")    # not "3 - 4 minutes"
_CLAUSES = {"advcl", "xcomp", "ccomp", "relcl", "acl", "pcomp", "csubj"}
# prepositions a leading phrase opens with (not a subordinator: "if it leans loosen it" is no noun phrase)
_LEADING_PREPS = frozenset({"for", "after", "before", "during", "in", "on", "at", "with", "without", "by", "from",
                            "within", "over", "under"})


def read_step(parser: SemanticParser, text: str, antecedent: Obj | None, title: bool = False) -> StepParse:
    from app.importer.parse import StepParse

    text = _plain_letters(text[:MAX_STEP_CHARS])    # a "step" longer than this is page text, not a command
    text = _BULLET.sub(r"\1-", text)     # "• Lift out the cutter": a list mark, read as the dash it is
    # "Rinse the cups - don't use soap", "Stir the soup; it burns easily": two sentences (same length)
    text = _SPACED_DASH.sub(" . ", text).replace("; ", ". ")
    # temperatures ("to 400 degrees F (200 degrees C)") derail the parse: read them off the text,
    # blank them out (offsets stay) and give them to the instruction they follow
    text, temperatures = Q.blank_temperatures(text)
    text, levels = Q.blank_fill_levels(text)      # (like temperatures: "fill the pot about 3/4 full with water")
    temperatures = sorted(temperatures + levels, key=lambda x: x[0])
    text, alternatives = _blank_alternatives(text, parser.lex)
    # the run of blanks where a temperature was is a token of its own that derails the parse of what
    # follows ("preheat your oven ... and line a tin"): one space, the others mapped back
    text, squeezed = _squeeze_blanks(text, [o for o, _ in temperatures] + alternatives)
    main, asides, removed = S.split_parentheticals(text)
    built: list[_Instr] = []
    ante = antecedent
    doc = prepare_doc(parser.nlp, parser.lex, main)
    if _advice_label(doc) or not title and (_title_line(main) or _list_heading(main) or _capital_heading(main)):
        # "Tip: use a timer", "Ingredients: flour, eggs, milk"; "Sheet Pan Nachos": a title among the
        # steps (the how-to's own title is read for the task it names: "Set a Table")
        return StepParse((), antecedent)
    label = heading_label(doc, parser.lex)
    if label is None:
        label = list_number(main, parser.lex)
    while label is not None and label < len(main) and main[label].isspace():
        label += 1      # (a leading space is a token the small model attaches anywhere)
    sentences = list(doc.sents) if label is None else _piece_sents(parser, main[label:])
    for sent in sentences:
        ante = _clause(parser, sent, 0 if label is None else label, built, ante)
    for offset, aside in asides:
        ante = _aside(parser, aside, offset, built, ante)
    built.sort(key=lambda b: b.offset)
    _resolve_summary_forward(built, parser.lex)
    coref = parser.objects.coref
    if ante is not None and ante is not antecedent:
        ante = replace(ante, mentions=coref.mentions(built) + coref.carried(antecedent, doc))
    elif ante is not None:      # (a step with no command may still name the pet: "Puppies like a small den")
        ante = coref.restated(ante, doc)
    for offset, amount in temperatures:
        host = [b for b in built if S.original_offset(S.original_offset(b.offset, removed), squeezed) < offset]
        if host:
            host[-1].quantities.append(amount)
    return StepParse(tuple(b.freeze() for b in built), ante)


def _resolve_summary_forward(built: list[_Instr], lex) -> None:
    """"9. Keep them warm. Stack the cooked tortillas in a towel ...": a step's short first sentence
    sums up what its details do, so its pronoun names the thing its details name next."""
    if not built:
        return
    doc = built[0].verb.doc
    sents = list(doc.sents)
    if len(sents) < 2 or len([t for t in sents[0] if t.is_alpha]) > 6:
        return
    first, rest = sents[0], [b for b in built if b.verb.doc is doc and b.verb.i >= sents[1].start]
    for b in built:
        if b.verb.doc is not doc or not first.start <= b.verb.i < first.end:
            continue
        # (the object, or the subject of the small clause behind "let": "Let them dry in the oven")
        pronouns = [t for t in first if t.lower_ in ("it", "them") and (
            t.dep_ == "dobj" and t.head.i == b.verb.i or t.dep_ == "nsubj" and t.head.head.i == b.verb.i and t.head.i != b.verb.i)]
        if len(pronouns) != 1 or not (len(b.objects) == 1 and b.objects[0].coref):
            continue
        plural = pronouns[0].lower_ == "them"
        # (a thing: "slide it between two teeth. Use a slow motion" is no motion slid; and one with a
        # shape of its own where the summary fills it: "fill it with soil. Shovel in the topsoil" fills
        # no topsoil, while "Let it rise. Put the dough in a bowl" lets the dough rise)
        # (a stuff only when the details name all of it: "Put the dough", not "add a pinch of sugar" or
        # "pour 2 gallons of water", which are portions; nor what the summary verb is: "Water it")
        later = next((o for x in rest for o in x.objects if not o.coref and o.noun.plural == plural
                      and lex.physical(o.noun.lemma) and o.noun.lemma != b.lemma and (
                          plural or not lex.is_substance(o.noun.lemma)
                          or b.lemma not in FILLING and _all_of(o, doc, sents[1].start))), None)
        if later is not None:
            b.objects[0] = replace(later, coref=True)


def _all_of(obj: Obj, doc, start: int) -> bool:
    """Whether a stuff is named whole ("the dough", "your sauce") after token ``start``."""
    head = obj.noun.lemma.rsplit("_", 1)[-1]
    return any(t.lemma_.lower() == head and t.pos_ in ("NOUN", "PROPN") and any(
        c.dep_ == "poss" or c.dep_ == "det" and c.lower_ in ("the", "this", "that") for c in t.children)
        for t in doc[start:])


_ALTERNATIVE = re.compile(r"(?i)\b(\w+)\s+(?:instead\s+of|rather\s+than)\s+(?:(?:a|an|the|some)\s+)?(\w+)[^,.;:!?()]*")


_REASON = re.compile(r"(?i),\s*because\b[^.;:!?()]*?(?=,\s*(?:and|then)\b|[.;:!?()]|$)")


_OPTIONAL = re.compile(r"(?i),\s*if\s+(?:you\s+(?:like|wish|want|prefer)|desired|needed|necessary|preferred)\s*,")
# "line it with cheesecloth if you have some and ladle ...": whether the reader owns the thing, no clause
# the next command belongs to
_IF_OWNED = re.compile(r"(?i),?\s+if\s+you\s+have\s+(?:one|some|any|it|them)(?=\s+(?:and|or|then)\b|\s*[,.;:!?)]|\s*$)")


def _blank_alternatives(text: str, lex) -> tuple[str, list[int]]:
    """"Toss the seeds with sugar instead of salt", "use a cloth rather than a brush": the thing
    not to use is no object, tool or place of the command.  The phrase is blanked out up to the
    next punctuation (offsets stay; the blanks' offsets are returned).  Two adjectives compared
    ("warm rather than hot water") are kept: the noun behind them is the command's."""
    out, where = text, []
    for m in _ALTERNATIVE.finditer(text):
        before, after = m.group(1).lower(), m.group(2).lower()
        if lex.has_adjective(before) and lex.has_adjective(after) and not lex.wn.synsets(before, "n"):
            continue
        start = m.start(0) + len(m.group(1))
        out = out[:start] + " " * (m.end() - start) + out[m.end():]
        where.append(start + 1)
    # "never use the wrench on it, because its threads crack and hand-tight is enough": a reason
    # commands nothing, and the small model may make its verb the sentence's root
    for m in _REASON.finditer(out):
        # (a reason that ends the text ends the sentence: "never fill a damp feeder, because ...")
        end = "." if m.end() == len(out) else " "
        out = out[:m.start()] + end + " " * (m.end() - m.start() - 1) + out[m.end():]
        where.append(m.start() + 1)
    # "stir in the salt and, if you like, a teaspoon of honey": an aside that leaves the list whole
    for m in [*_OPTIONAL.finditer(out), *_IF_OWNED.finditer(out)]:
        out = out[:m.start()] + " " * (m.end() - m.start()) + out[m.end():]
        where.append(m.start() + 1)
    return out, where


def _squeeze_blanks(text: str, where: list[int]) -> tuple[str, list[tuple[int, int]]]:
    """The runs of spaces that hold one of the offsets ``where`` as one space, and the removed spans
    (offset in the new text, characters removed)."""
    out, removed, pos, shift = [], [], 0, 0
    for m in re.finditer(r" {2,}", text):
        if not any(m.start() <= w < m.end() for w in where):
            continue
        out.append(text[pos:m.start() + 1])
        removed.append((m.start() + 1 - shift, len(m.group()) - 1))
        shift += len(m.group()) - 1
        pos = m.end()
    out.append(text[pos:])
    return "".join(out), removed


def _plain_letters(text: str) -> str:
    """"Sauté", "purée", "flambé": WordNet writes them without accents.  One letter for one, so
    every offset still points into the step's text."""
    def plain(ch: str) -> str:
        if ch.isascii() or not ch.isalpha():
            return ch
        base = unicodedata.normalize("NFKD", ch)
        return base[0] if base[0].isascii() and all(unicodedata.combining(c) for c in base[1:]) else ch
    return "".join(plain(ch) for ch in text)


def _piece_sents(parser: SemanticParser, text: str, prompt: bool = False) -> list[Span]:
    return list(prepare_doc(parser.nlp, parser.lex, text, lowercase_initial=not prompt).sents)


def _clause(parser: SemanticParser, sent: Span, delta: int, built: list[_Instr], ante: Obj | None,
            split: bool = True) -> Obj | None:
    """The instructions of one sentence, cut into commands or parsed again where the parse failed."""
    if sent.text.rstrip().endswith("?"):
        return ante     # "Why not add a little honey?": a question suggests, it does not command
    first = next((t for t in sent if t.pos_ not in _OPENERS), None)
    if first is not None and first.lower_ in NARRATORS and first.dep_ in ("nsubj", "nsubjpass") \
            and not S.consequence_root(sent.root) and not (first.lower_ == "you" and any(
                S.consequence_command(d, parser.lex) and d.head.i == first.head.i for d in sent)):
        # "I walk to the bedroom, then find the computer": a narrative, every verb is told (but "you
        # don't need to peel them, but scrub the skins": the command behind the advice to the reader)
        return ante
    if first is not None and _described_subject(first):
        return ante     # "Batter that sticks to the iron burns ...": a statement about a thing
    if _listed_amount(sent) or _spec_list(sent):
        return ante     # "1 egg, beaten with 1 tablespoon of milk", "Fuel type: unleaded gasoline, 91 octane"
    cut = _statement_cut(sent, parser.lex) if split else None
    if cut is not None:
        # "screw each one in by hand first, it should go in easily": the command and the statement
        # the parser made its root, read apart
        for start, end in ((sent.start_char, cut[0]), (cut[1], sent.end_char)):
            for s in _piece_sents(parser, sent.doc.text[start:end]):
                ante = _clause(parser, s, delta + start, built, ante)
        return ante
    starts = command_starts(sent, parser) if split else []
    if starts:
        pieces = _pieces(sent, starts)
        per_piece = []
        for start, end in pieces:
            n = len(built)
            for s in _piece_sents(parser, sent.doc.text[start:end]):
                ante = _clause(parser, s, delta + start, built, ante, split=False)
            if len(built) == n and not per_piece:
                # "If the fixture has a glass shade, unscrew it": what a leading clause names stays in view
                ante = parser.objects.mentioned(t for t in sent if start <= t.idx < end) or ante
            per_piece.append(built[n:])
        _share_raised_objects(sent.doc, pieces, per_piece)
        _share_negation(sent.doc, pieces, per_piece)
        return ante
    trial = list(built)
    found = _parse(parser, sent, delta, trial, ante)
    stated = _statement(sent, parser.lex)
    if not stated:
        # the same sentence with the articles a telegraphic command dropped: of two readings of its
        # commands (or of none and some), the better-grounded one
        variant = articled(parser.nlp, parser.lex, sent.doc.text[sent.start_char:sent.end_char])
        if variant.changed:
            alt = list(built)
            alt_found = _parse_articled(parser, variant, "", delta + sent.start_char, alt, ante)
            if (len(alt) == len(trial) or len(trial) == len(built)) and \
                    _grounding(alt[len(built):], parser.lex.physical) > _grounding(trial[len(built):], parser.lex.physical) \
                    or _more_commands(trial[len(built):], alt[len(built):], parser.lex.physical, sent):
                trial, found = alt, alt_found
    verb = initial_verb(sent, parser.lex)
    # (found: the command it opens with, or the one that command governs, "begin by washing ...")
    if verb is None or any(b.offset == delta + verb.idx or b.verb.doc is sent.doc and verb in b.verb.ancestors
                           for b in trial[len(built):]):
        if verb is not None and not stated:
            # "Toast/NN the pine nuts/nsubj in a dry frying pan ...": the tagger missed the verb and the
            # parse hung its object elsewhere; behind the cue the whole phrase is the command's (and a
            # found command may lose its list or its place in context: "Stir the ricotta, the egg and ...")
            found = _reread_behind_cue(parser, sent, verb, delta, built, trial, ante) or found
        built[:] = trial
        return found
    if stated:
        built[:] = trial    # "Cast iron pans hold heat well": a statement, whatever its first word
        return found
    # the command the sentence opens with was missed: parse it again behind the imperative cue
    rest = sent.doc.text[verb.idx:sent.end_char]
    rdelta = delta + verb.idx - len(PROMPT)
    retry, again = _behind_cue(parser, sent, verb, delta, built, ante)
    if _accepted(retry[len(built):]):
        built[:] = retry
        return again
    # a telegraphic command ("Place used bulb in trash can"): parse it with its articles restored
    # (not a statement with a modal; and the command must act on a thing: "Butter gives the egg a
    # richer flavor" is no buttering of "gives")
    variant = articled(parser.nlp, parser.lex, rest[0].lower() + rest[1:])
    if variant.changed and not stated:
        retry = list(built)
        again = _parse_articled(parser, variant, PROMPT, rdelta, retry,
                                parser.objects.mentioned(sent.doc[sent.start:verb.i]) or ante)
        if _accepted(retry[len(built):], physical=parser.lex.physical):
            built[:] = retry
            return again
    # (also in a piece of a sentence cut at its later commands: "tip/NN in the rice and the peas, spread them
    # out ... and | stir-fry them")
    cut = _first_piece(parser, sent, verb, delta, built, ante, split)
    if cut is not None:
        built[:], found = cut
        return found
    built[:] = trial
    return found


def _first_piece(parser: SemanticParser, sent: Span, verb: Token, delta: int, built: list[_Instr],
                 ante: Obj | None, split: bool = True) -> tuple[list[_Instr], Obj | None] | None:
    """``built`` plus the commands of the sentence read in two pieces at the first comma behind its
    first command, which the parse of the whole missed and the parse of its piece alone finds
    ("unscrew/RB the pot, take out the funnel ...", "season/NN 1 1/2 lbs of chicken thighs with cajun
    seasoning, cut them ..."); None when the piece alone has no command acting on a thing either."""
    # (at a comma a command follows, not one of a list: "tip in the tomatoes, the thyme and the salt, return ...")
    cut = next((t for t in sent if t.i > verb.i + 1 and t.text in (",", ";", ":") and t.i + 2 < sent.end
                and sent.doc[t.i + 1].is_alpha and parser.lex.is_base_verb(sent.doc[t.i + 1].lower_)), None)
    if cut is None:
        return None
    found = list(built)
    again = ante
    for s in _piece_sents(parser, sent.doc.text[verb.idx:cut.idx]):
        again = _clause(parser, s, delta + verb.idx, found, again, split=False)
    head = next((b for b in found[len(built):] if b.offset == delta + verb.idx), None)
    if head is None or not any(parser.lex.physical(w) for w in _arguments(head)):
        return None
    rest = sent.doc[cut.i + 1:sent.end]
    start = rest[0].idx
    for s in _piece_sents(parser, sent.doc.text[start:sent.end_char]):
        again = _clause(parser, s, delta + start, found, again, split=split)
    return found, again


def _reread_behind_cue(parser: SemanticParser, sent: Span, verb: Token, delta: int, built: list[_Instr],
                       trial: list[_Instr], ante: Obj | None) -> Obj | None:
    """Parse the sentence from its first verb on behind the imperative cue; when that reading finds
    as many commands, grounded on more things, or every command of ``trial`` and more that act on
    things, ``trial`` becomes it (and its antecedent is returned)."""
    retry, again = _behind_cue(parser, sent, verb, delta, built, ante)
    if len(retry) == len(trial) and _accepted(retry[len(built):]) and \
            _grounding(retry[len(built):], parser.lex.physical) > _grounding(trial[len(built):], parser.lex.physical) \
            or _accepted(retry[len(built):]) and _more_commands(trial[len(built):], retry[len(built):], parser.lex.physical, sent):
        trial[:] = retry
        return again
    return None


def _behind_cue(parser: SemanticParser, sent: Span, verb: Token, delta: int, built: list[_Instr],
                ante: Obj | None) -> tuple[list[_Instr], Obj | None]:
    """``built`` plus the commands of the sentence from ``verb`` on, parsed behind "Please", and the
    antecedent after them ("When the grill is hot, lay the fillets on it": what the leading clause
    names stays in view)."""
    rest = sent.doc.text[verb.idx:sent.end_char]
    retry = list(built)
    again = parser.objects.mentioned(sent.doc[sent.start:verb.i]) or ante
    for s in _piece_sents(parser, PROMPT + rest[0].lower() + rest[1:], prompt=True):
        again = _parse(parser, s, delta + verb.idx - len(PROMPT), retry, again)
    return retry, again


def _listed_amount(sent: Span) -> bool:
    """The sentence opens with an amount of a thing, not a list number: a line of an ingredient
    list ("3/4 cup (60 g) of grated Parmesan", "1 egg, beaten"), never a command (every such line of
    the development golds is empty); an amount of time opens a command ("10 minutes later, add ...")."""
    words = [t for t in sent if not t.is_space]
    # (an ordinal is no amount: "first thing, put the shirt in the sink")
    if len(words) < 2 or not words[0].like_num or words[0].tag_ != "CD" and not words[0].text[0].isdigit() \
            or words[1].text in (".", ")", ":") or words[1].tag_ not in ("NN", "NNS", "JJ"):
        return False
    unit = Q.unit_of(words[1])
    return unit is None or unit.kind != "time"


def _spec_list(sent: Span) -> bool:
    """"Pack contents: 4 latches, 4 catches, ...", "Fuel type: unleaded gasoline, 91 octane": a
    two-noun label and a list behind its colon with no verb, which names what there is and commands
    nothing ("Check the manual: most cars take chains" has a verb, and an article in its label)."""
    words = [t for t in sent if not t.is_space]
    if len(words) < 4 or words[2].text != ":" or not all(t.tag_ in ("NN", "NNS", "NNP", "NNPS") for t in words[:2]):
        return False
    rest = words[3:]
    return any(t.text == "," for t in rest) and not any(t.pos_ in ("VERB", "AUX") for t in rest)


def _described_subject(first: Token) -> bool:
    """The sentence opens with a noun and a relative clause in the third person ("Batter that
    sticks ...", "Grease which sits ..."): a statement about that thing, whatever the tagger made
    of the noun (a command puts its object behind the verb: "Remove anything that sticks")."""
    doc = first.doc
    if first.i + 2 >= len(doc) or doc[first.i + 1].lower_ not in ("that", "which") \
            or first.pos_ in ("SCONJ", "ADP", "DET", "PRON", "AUX", "PART") or first.dep_ == "mark":
        return False    # (not "If that fails, spray ...": a condition)
    verb = doc[first.i + 2]
    return verb.tag_ in ("VBZ", "VBD") and verb.lower_ != verb.lemma_.lower()


def _statement(sent: Span, lex) -> bool:
    """The sentence states, with a modal ("Glass shelves can crack ...") or a verb in the third
    person behind its subject ("Dust collects on open shelves"; but "Place/NN utensils/VBZ on
    table": no verb has the form "utensils", and "pillows" is mostly a noun)."""
    def predicate(t: Token) -> bool:
        if t.dep_ != "ROOT" or not t.is_alpha:
            return False
        if t.tag_ == "VBZ":     # "Place pillows/VBZ on bed": pillows is mostly a noun
            # ("Heat/compound sets/VBZ grease for good": a subject the parser made a compound)
            # (not a command the parser made the subject: "Bake/VB/nsubj the cake ..., until a
            # toothpick ... comes/VBZ out clean")
            return lex.inflected_verb(t.lower_) and not lex.mostly_noun(lex.wn.morphy(t.lower_, "v")) \
                and any(c.dep_ == "nsubj" and c.i < t.i and not (c.tag_ == "VB" and any(g.dep_ == "dobj" for g in c.children))
                        or c.dep_ == "compound" and c.i == t.i - 1 == sent.start for c in t.children)
        # "Place mats go/VBP under the plates": a verb agreeing with a plural subject before it
        # ("Flat screens/NNS/compound scratch/VBP easily": a plural subject the parser made a compound)
        # ("..., so they need/VBP a wash once a week": a pronoun in the third person is a subject too)
        # (not a verb the tagger made the subject: "Pat/NNP/nsubj them/dobj dry/VBP": a noun has no object)
        return t.tag_ == "VBP" and not lex.mostly_noun(t.lower_) and any(
            c.dep_ == "nsubj" and (c.pos_ in ("NOUN", "PROPN") or c.lower_ == "they") and c.i < t.i
            and not (lex.is_base_verb(c.lower_) and any(g.dep_ == "dobj" for g in c.children))
            or c.dep_ == "compound" and c.tag_ == "NNS" and c.i == t.i - 1 for c in t.children)

    def passive(t: Token) -> bool:  # "Spare tips in three sizes are sold separately"
        return t.dep_ == "ROOT" and t.tag_ == "VBN" and any(c.dep_ == "nsubjpass" and c.i < t.i for c in t.children) \
            and any(c.dep_ == "auxpass" and c.lower_ in ("is", "are", "was", "were") for c in t.children)

    def plural_subject(t: Token) -> bool:
        # "Bare patches left by dogs fill/VB in fastest ...": a plural noun phrase opening the sentence
        # is the subject of the verb the tagger left in its base form
        # (no comma parts a subject from its verb: "Heat/NN 2 tablespoons/nsubj of oil ..., add/ROOT the onion")
        return t.dep_ == "ROOT" and t.tag_ == "VB" and t.i > 0 and t.doc[t.i - 1].text != "," and any(
            c.dep_ == "nsubj" and c.tag_ == "NNS" and c.left_edge.i == sent.start and c.i < t.i
            and (c.left_edge.tag_ in ("JJ", "DT", "CD", "PRP$") or not lex.is_base_verb(c.left_edge.lower_))   # ("stack/NN plates sink/VB")
            for c in t.children)
    # (a modal of the main verb: "... but never soak it, because the wood can crack" commands)
    # (no statement either: the noun of a leading phrase the parser made the subject, "for two heat zones/nsubj
    # pile/VBP the coals ...")
    opener = next((t for t in sent if t.pos_ not in _OPENERS and not t.is_space), None)
    led = _behind_leading_phrase(sent, opener, lex) if opener is not None and opener.lower_ in _LEADING_PREPS else None
    # ("If it is peeling or the wood feels/ROOT soft, sand the spot": the parser's root inside the
    # leading condition states nothing; the command behind its comma is the sentence's)
    condition = _leading_condition(sent, opener, lex)
    # ("Damp/VB soil cuts/NNS cleanly": the subject's adjective the tagger took for the command)
    stating = (t for t in sent if t.i > condition or condition == sent.start)
    return any(t.tag_ == "MD" and t.head.dep_ == "ROOT" or predicate(t) and (led is None or t.i != led.i)
               or passive(t) or plural_subject(t) for t in stating) or S.adjective_subject_statement(sent[0], lex)


def _leading_condition(sent: Span, opener: Token | None, lex) -> int:
    """Where the sentence's command starts behind a leading condition: the base-form verb right
    behind the condition's first comma ("If ..., sand ..."), or the one a condition with no comma
    runs into ("if one bursts just scoop it out"); else the sentence's start."""
    if opener is None or opener.lower_ not in S.CONDITION_MARKS - {"for", "as"}:
        return sent.start
    bare = _behind_bare_condition(sent, opener, lex)
    if bare is not None:
        return bare.i
    comma = next((t for t in sent if t.text == "," and t.i > opener.i), None)
    after = next((t for t in sent if comma is not None and t.i > comma.i and t.pos_ not in _OPENERS), None)
    if after is not None and after.is_alpha and after.pos_ != "AUX" and lex.is_base_verb(after.lower_) \
            and not any(c.dep_ in ("nsubj", "nsubjpass", "aux") and c.i > comma.i for c in after.children):
        return after.i      # (a subject before the comma is the condition's: "If the spike leans/NNS/nsubj, tie it ...")
    return sent.start


def _parse_articled(parser: SemanticParser, variant: Articled, prompt: str, delta: int, built: list[_Instr],
                    ante: Obj | None) -> Obj | None:
    """Parse ``prompt`` + the text with restored articles; offsets point into the text without them
    (``delta`` is where the prompted text would start in the step's text)."""
    for s in _piece_sents(parser, prompt + variant.text, prompt=bool(prompt)):
        ante = _parse(parser, s, delta, built, ante,
                      where=lambda i: delta + len(prompt) + variant.original_offset(i - len(prompt)))
    return ante


def _arguments(b: _Instr, of: bool = True) -> list[str]:
    """The lemmas of an instruction's objects and landmarks (with those of "of" phrases or not)."""
    return [o.noun.lemma for o in [*b.objects, *(o for w, objs in b.preps if of or w != "of" for o in objs)]]


def _grounding(found: list[_Instr], physical) -> int:
    """How well a parse's commands are grounded: their objects and landmarks that are things."""
    return sum(1 for b in found for w in _arguments(b, of=False) if physical(w))


def _more_commands(found: list[_Instr], alt: list[_Instr], physical, sent: Span) -> bool:
    """The articled reading has every command of the first, read alike, and more that act on
    things, each a word the first parse tagged as a verb too ("cover it with rubbing alcohol and
    screw/VBD the lid on": the first parse missed the command; "stem/NN end down" is none)."""
    verbs = {t.lower_ for t in sent if t.pos_ == "VERB"}
    def key(b: _Instr) -> tuple:
        return b.lemma, tuple(_arguments(b, of=False))

    if not found or len(alt) <= len(found):
        return False
    first, mine = [key(b) for b in found], [key(b) for b in alt]
    extra = [b for b in alt if key(b) not in first]
    return all(k in mine for k in first) and bool(extra) and all(
        b.verb.lower_ in verbs and any(physical(w) for w in _arguments(b, of=False)) for b in extra)


def _accepted(found: list[_Instr], physical=None) -> bool:
    """A second parse behind the cue found the command it opens with.  A bare command from a
    longer sentence is a statement the cue bent ("Drain cleaners can damage pipes").  With
    ``physical``, the command must act on or at a thing."""
    head = next((b for b in found if b.verb.idx == len(PROMPT)), None)
    if head is None:
        return False
    if physical is not None:
        return any(physical(w) for w in _arguments(head))
    return bool(head.objects or head.preps or head.time or all(
        t.pos_ in ("ADV", "PUNCT", "SPACE") for t in head.verb.doc[head.verb.i + 1:]))


def _parse(parser: SemanticParser, sent: Span, delta: int, built: list[_Instr], ante: Obj | None,
           where: Callable[[int], int] | None = None) -> Obj | None:
    """The commands of a sentence of a piece that starts at ``delta`` in the step's text (``where``:
    another map of its offsets, for a text with restored articles)."""
    n = len(built)
    ante = parser.sentence(sent, built, ante, where=where or (lambda i: i + delta))
    for b in built[n:]:
        b.delta = delta
    return ante


def _statement_cut(sent: Span, lex) -> tuple[int, int] | None:
    """Where a comma splice turns from the command the sentence opens with to a statement with a
    subject of its own that the parser made the root ("now shake it hard for 5 minutes, wrap it in
    a towel, it gets painfully cold"): the end of the command's part and the start of the
    statement's (character offsets), else None."""
    root = sent.root
    first = next((t for t in sent if t.pos_ not in _OPENERS and not t.is_space), None)
    if first is not None and first.lower_ in _LEADING_PREPS:
        first = _behind_leading_phrase(sent, first, lex) or first     # "for the stinky bits add ..., the smell goes"
    elif first is not None and first.lower_ in S.CONDITION_MARKS:
        first = initial_verb(sent, lex) or first    # "if one bursts just scoop it out, it happens"
    subject = next((c for c in root.children if c.dep_ in ("nsubj", "nsubjpass", "expl")), None)
    if first is None or subject is None or root.pos_ not in ("VERB", "AUX") or first.i == root.i \
            or not (first.is_alpha and first.pos_ != "AUX" and lex.is_base_verb(first.lower_)):
        return None
    # (a statement: its verb is finite or has a modal, not a command whose list the parser cut
    # ("put the cabbage, the carrots and the onion/nsubj in a bowl, sprinkle/VBP the salt"); and
    # the first word is no label ("edit: ...")
    # (and a form of "be" or a verb behind a personal pronoun: "..., the straps are the grossest", "..., i touch
    # mine up with a file")
    finite = root.tag_ in ("VBZ", "VBD") or any(c.dep_ == "aux" and c.tag_ in ("MD", "VBZ", "VBP", "VBD")
                                                for c in root.children) \
        or root.tag_ == "VBP" and (root.lower_ in ("are", "am", "'re") or subject.lower_ in ("i", "we", "they"))
    if not finite or first.i + 1 < len(sent.doc) and sent.doc[first.i + 1].text == ":":
        return None
    edge = subject.left_edge.i
    comma = sent.doc[edge - 1] if edge - 1 > first.i + 1 else None    # (not "Yellow, hazy headlights can ...")
    if comma is None or comma.text != "," or root.i < edge:
        return None
    return comma.idx, sent.doc[edge].idx


def initial_verb(sent: Span, lex) -> Token | None:
    """The word the sentence's command should be headed by: its first word when that is a verb in
    its base form ("Boil water ..."), or the first word behind a leading clause ("When the water
    boils, add ..."; "Using a fork, whisk ...")."""
    content = [t for t in sent if (t.pos_ not in _OPENERS or lex.verb_taken_for_adverb(t)) and not t.is_space]
    if not content:
        return None
    first = content[0]
    if first.is_alpha and first.pos_ != "AUX" and lex.is_base_verb(first.lower_):
        return first
    if first.lower_ in S.CONDITION_MARKS or first.pos_ in ("SCONJ", "ADP") or first.tag_ == "VBG":
        comma = next((t for t in sent if t.text == "," and t.i > first.i), None)
        after = next((t for t in sent if comma is not None and t.i > comma.i and t.pos_ not in _OPENERS), None)
        if after is not None and after.is_alpha and after.pos_ != "AUX" and lex.is_base_verb(after.lower_):
            return after
        if first.lower_ in _LEADING_PREPS:
            return _behind_leading_phrase(sent, first, lex)
        if first.lower_ in S.CONDITION_MARKS:
            return _behind_bare_condition(sent, first, lex)
    return None


def _behind_bare_condition(sent: Span, first: Token, lex) -> Token | None:
    """"if one bursts/NNS just scoop/VBP it out", "when its finished/NN add/VB your detergent": a
    leading condition with no comma whose verb the tagger read as a noun, which the parser made
    the subject of the command behind it (a form of a verb, "bursts", "finished", heads no real
    subject: "if people cross/VBP the lawn" states)."""
    for v in sent:
        if v.i > first.i + 1 and v.tag_ in ("VB", "VBP") and v.is_alpha and lex.is_base_verb(v.lower_) \
                and not any(c.dep_ in ("aux", "auxpass") for c in v.children) \
                and any(c.dep_ == "nsubj" and c.tag_ in ("NN", "NNS") and lex.inflected_verb(c.lower_)
                        and not lex.mostly_noun(lex.wn.morphy(c.lower_, "v"))
                        and c.left_edge.i == first.i + 1 and all(t.pos_ == "ADV" for t in sent.doc[c.right_edge.i + 1:v.i])
                        for c in v.children):
            return v
        # "if your knuckles feel loose take/VB the tape off": a base form with no subject of its own
        # behind the condition's subject and verb
        if v.i > first.i + 2 and v.tag_ == "VB" and v.is_alpha and lex.is_base_verb(v.lower_) \
                and v.dep_ not in ("xcomp", "ccomp", "conj", "aux") \
                and not any(c.dep_ in ("nsubj", "nsubjpass", "aux", "auxpass", "mark") for c in v.children) \
                and any(w.pos_ in ("VERB", "AUX") and any(c.dep_ in ("nsubj", "nsubjpass") and first.i < c.i < w.i
                                                          for c in w.children) for w in sent.doc[first.i + 1:v.i]):
            return v
        # "if you find one lift/VB it off", "if its still runny/NN add/VB more ice": a base form agrees
        # with no singular subject, so the subject is the condition's and the verb the command
        if v.i > first.i + 2 and v.tag_ == "VB" and v.is_alpha and lex.is_base_verb(v.lower_) \
                and not any(c.dep_ in ("aux", "auxpass") for c in v.children) \
                and any(c.dep_ == "nsubj" and first.i < c.i < v.i and (c.tag_ in ("NN", "CD") or c.lower_ in ("it", "one", "this"))
                        for c in v.children):
            return v
    return None


def _behind_leading_phrase(sent: Span, first: Token, lex) -> Token | None:
    """"for the stinky bits add a splash of vinegar", "after about 5 min open the bag": a leading
    phrase with no comma behind it, whose noun the parser made the subject of the command's verb
    (a base form right behind that noun, with no auxiliary: "for the kids will love it" states; the
    parser may make the verb agree with the noun, "for two heat zones/nsubj pile/VBP the coals ...", or
    read a past with the form of the base, "for two loaves split/VBD the dough")."""
    for v in sent:
        if v.i > first.i + 1 and (v.tag_ in ("VB", "VBP") or v.tag_ == "VBD" and v.lower_ == v.lemma_.lower()) \
                and v.is_alpha and lex.is_base_verb(v.lower_) \
                and not any(c.dep_ in ("aux", "auxpass") for c in v.children) \
                and any(c.dep_ == "nsubj" and c.left_edge.i == first.i + 1 and c.right_edge.i == v.i - 1
                        for c in v.children):
            return v
    return None


def command_starts(sent: Span, parser: SemanticParser) -> list[Token]:
    """Words where a command of its own starts that the parser folded into the phrase before it:
    behind a comma or "and", a base-form verb the tagger did not take for a verb, which the model
    does tag as the verb of "Please <the rest>" ("..., open the door"; "... and cook").  Behind
    "then", which hardly ever comes before a noun, or right before a phrase of its own ("... and
    season with salt"), it is enough that the model reads it as a verb after a modal ("You should
    <the rest>": "..., then flush")."""
    out = []
    doc = sent.doc
    for t in sent:
        if t.lower_ in _MID_CONDITIONS and t.i > sent.start and doc[t.i - 1].text in (",", ";"):
            # "feel the small bag, if its still runny add/advcl more ice": a condition with no comma
            # behind it, and the command it leads to, after the sentence's first command
            v = _behind_bare_condition(sent, t, parser.lex)
            if v is not None and not any(w.text in (",", ";") for w in doc[t.i:v.i]):
                out.append(t)
            continue
        if t.i == sent.start or not t.is_alpha or not parser.lex.is_base_verb(t.lower_):
            continue
        j = t.i - 1
        while j >= sent.start and doc[j].lower_ in _CONNECTORS:
            j -= 1
        if j == t.i - 1 or j < sent.start:
            continue
        then = any(doc[k].lower_ == "then" for k in range(j + 1, t.i))
        nxt = doc[t.i + 1] if t.i + 1 < sent.end else None
        if _closing_verb(t, nxt, doc[j], parser.lex) and any(_read_as_verb(parser, cue, t, sent) for cue in (PROMPT, _MODAL_CUE)):
            out.append(t)   # "Rinse the cups and dry.", "Put the plates on the table and wash."
            continue
        if t.tag_ == "VB" and t.dep_ == "conj" and t.head.pos_ in ("NOUN", "PROPN") and t.head.dep_ == "pobj" \
                and doc[t.i - 1].lower_ == "and" \
                and any(c.dep_ == "dobj" for c in t.children):
            out.append(t)   # "... with the scouring pad and hose/VB/conj<pad the grate down": a command hung on a noun
            continue
        # (a word mostly a noun that acts on nothing is the list's next noun: "between your thumb and finger")
        if _stranded_command(t) and not (parser.lex.mostly_noun(t.lower_) and not any(
                c.dep_ in ("dobj", "prt", "prep") for c in t.children)) and _read_as_verb(parser, PROMPT, t, sent):
            out.append(t)   # "add the milk and the butter and mix/conj<butter until ...": no command reaches it
            continue
        if then and t.tag_ == "VB" and t.dep_ == "advcl" and t.head.i > t.i and any(
                c.dep_ in ("nsubj", "nsubjpass") and c.i > t.i for c in t.head.children):
            # "dry it with the cloth, then press/advcl<lifts a sticker on ..., it lifts the dust": the
            # commands hung on the statement that closes the comma splice
            out.append(t)
            continue
        opening = next((w for w in sent if w.is_alpha), None)
        # ("quarter/NN/npadvmod<cut the cabbage, cut/VBD out the core": a base form tagged as a past)
        base = t.tag_ == "VB" or t.tag_ in ("VBD", "VBN") and t.lower_ == t.lemma_.lower()
        if doc[j + 1].text == "," and base and opening is not None and opening.pos_ != "VERB" \
                and parser.lex.is_base_verb(opening.lower_) and t.is_ancestor(opening) \
                and (then or opening.dep_ in ("advcl", "dep", "npadvmod") and opening.head.i == t.i):
            # ("Tip/NN/advcl<bring in the lentils, the tomatoes and the stock, bring everything to a boil")
            out.append(t)   # "Tug/NNP the blade/nsubj<lower gently, then lower the arm": the first command missed
            continue
        if t.pos_ not in ("NOUN", "PROPN", "X", "INTJ") and not (t.pos_ == "ADJ" and (
                then or not parser.lex.has_adjective(t.lower_) or nxt is not None and (nxt.pos_ in ("DET", "PRON") or nxt.like_num))):
            continue    # a content word mistaken; a real adjective only before its object ("clean the pan")
        objected = nxt is not None and (nxt.pos_ in ("DET", "PRON") or nxt.tag_ == "PRP$")   # "and toast it": no noun
        # ("or scratch at it", "or twist while you throw": a phrase about a thing in view or a clause with
        # a subject of its own; not a stuff, "a paste of soda and water into it")
        objected = objected or nxt is not None and t.dep_ == "conj" and not parser.lex.is_substance(t.lower_) and (
            nxt.pos_ == "ADP" and t.i + 2 < sent.end and doc[t.i + 2].lower_ in ("it", "them")
            or nxt.pos_ == "SCONJ" and nxt.lower_ in ("while", "when", "until", "till") and t.i + 2 < sent.end
            and doc[t.i + 2].lower_ in ("you", "it", "they", "we", "i"))
        if not objected and _like_its_partner(t, parser.lex) or (t.dep_ == "conj" and t.head.tag_ in ("JJ", "VBN", "VBG")):
            continue    # "with salt and pepper", "browned and tender": coordinated words of one kind
        after = doc[t.i + 2] if t.i + 2 < sent.end else None
        if t.dep_ == "conj" and t.head.pos_ in ("NOUN", "PROPN") and nxt is not None and (
                nxt.pos_ == "CCONJ" and after is not None
                and (after.pos_ in ("DET", "ADJ", "NUM") or parser.lex.mostly_noun(after.lower_))
                or nxt.pos_ == "NOUN" and parser.lex.mostly_noun(t.lower_)):
            # "don't use soap, bleach/conj<soap or dish/conj<bleach detergent": members of a list the next
            # noun goes on with, a noun mostly before a noun (not "wash the cups, rinse and dry them")
            continue
        if any(a.pos_ in ("VERB", "AUX") and a.dep_ in _CLAUSES for a in t.ancestors):
            continue    # "... to loosen up the grime and grease": inside a clause of its own
        # behind "then", or right before a phrase ("and season with salt"), the modal cue may decide
        cues = [PROMPT] + ([_MODAL_CUE] if then or nxt is not None and nxt.pos_ == "ADP" else [])
        if any(_read_as_verb(parser, cue, t, sent) for cue in cues):
            out.append(t)
    return out


def _stranded_command(t: Token) -> bool:
    """"add the milk and the butter and mix/conj<butter until ...", "rinse it under running water and
    check/conj<running that ...": a base-form verb without a subject that the parse coordinated with a
    noun or with a verb of another form, where no command's chain of conjuncts reaches it."""
    if t.dep_ != "conj" or t.tag_ != "VB" or t.pos_ != "VERB" or t.doc[t.i - 1].lower_ not in ("and", "then") \
            or any(c.dep_ in ("nsubj", "nsubjpass", "aux") for c in t.children):
        return False
    head = t.head
    # (not in a clause about something else: "cats that scratch and kick", "the chicks pip a hole and
    # then rest")
    # (but "let it cool/ccomp and repeat": what the thing let be does is no command, the next verb is
    # one -- as annotators have it nine times in ten)
    let = head.dep_ in ("ccomp", "xcomp") and head.head.lemma_ in _LETTING and any(
        c.dep_ in ("dobj", "prep", "prt") for c in t.children)
    verb = next((a for a in t.ancestors if a.pos_ in ("VERB", "AUX")), None)
    if verb is not None and (verb.dep_ in ("relcl", "acl") or verb.tag_ not in ("VBG", "VBN") and not let and any(
            c.dep_ in ("nsubj", "nsubjpass") and c.lower_ != "you" for c in verb.children)):
        return False
    chained = head
    while chained.dep_ == "conj":
        chained = chained.head
    return let or head.pos_ in ("NOUN", "PROPN") or head.dep_ in ("dobj", "pobj") and head.pos_ != "ADJ" \
        or head.pos_ == "VERB" and head.tag_ in ("VBG", "VBN", "VBZ", "VBD") and chained.dep_ != "ROOT"


def _closing_verb(t: Token, nxt: Token | None, before: Token, lex) -> bool:
    """A bare word that ends the sentence behind "and" and that WordNet's tagged corpus uses more
    as a verb than as a noun, after a noun with its article: a last command ("rinse the cups and
    dry", "put them on the table and wash"), not a further noun of a list ("the salt and pepper",
    "the eggs and milk": nouns)."""
    if nxt is not None and not nxt.is_punct:
        return False
    verbs, nouns = lex.tagged_count(t.lower_, "v"), lex.tagged_count(t.lower_, "n")
    first = lex.lexnames(t.lower_, top=1)
    if verbs <= nouns or first and first[0] in PHYSICAL and verbs < max(5, 3 * nouns):
        return False    # "pepper" (a thing first, and rarely a verb) ends a list
    if any(c.dep_ in ("det", "poss", "amod", "compound", "nummod") for c in t.children):
        return False
    return before.pos_ in ("NOUN", "PROPN") and any(c.dep_ in ("det", "poss") for c in before.children) \
        and t.doc[t.i - 1].lower_ == "and"


def _read_as_verb(parser: SemanticParser, cue: str, t: Token, sent: Span) -> bool:
    probe = parser.nlp(cue + sent.doc.text[t.idx:sent.end_char])
    k = len(cue.split())
    return len(probe) > k and probe[k].lower_ == t.lower_ and probe[k].tag_ == "VB" and probe[k].dep_ == "ROOT"


def _like_its_partner(tok: Token, lex) -> bool:
    partner = tok.head if tok.dep_ == "conj" else None
    return partner is not None and partner.pos_ in ("NOUN", "PROPN") and lex.same_kind(tok, partner)


def _pieces(sent: Span, starts: list[Token]) -> list[tuple[int, int]]:
    """Character spans of the commands: up to the connector before each start, then from it."""
    doc = sent.doc
    bounds = [sent.start_char]
    ends = []
    for t in starts:
        j = t.i - 1
        while doc[j].lower_ in _CONNECTORS:
            j -= 1
        ends.append(doc[j].idx + len(doc[j].text))
        bounds.append(t.idx)
    ends.append(sent.end_char)
    return list(zip(bounds, ends))


def _share_raised_objects(doc: Doc, pieces: list[tuple[int, int]], found: list[list[_Instr]]) -> None:
    """"Peel and slice the carrots" cut into "Peel" and "slice the carrots": a lone verb joined by a
    bare "and" to the next command shares its objects."""
    for k in range(len(pieces) - 1):
        between = doc.text[pieces[k][1]:pieces[k + 1][0]].strip().lower()
        alone, nxt = found[k], found[k + 1]
        if between == "and" and len(alone) == 1 and not (alone[0].objects or alone[0].preps) and nxt and nxt[0].objects \
                and " " not in doc.text[pieces[k][0]:pieces[k][1]].strip():
            alone[0].objects = [replace(o, quantity=None) for o in nxt[0].objects]


def _share_negation(doc: Doc, pieces: list[tuple[int, int]], found: list[list[_Instr]]) -> None:
    """"never throw snow over your shoulder or twist ...", "don't rub the gum or scratch at it": a
    command joined by a bare "or" to a negated one is negated too."""
    for k in range(1, len(pieces)):
        between = doc.text[pieces[k - 1][1]:pieces[k][0]].strip().lower()
        if between == "or" and found[k - 1] and found[k - 1][-1].negated:
            for b in found[k]:
                b.negated = True


@functools.lru_cache(maxsize=1)
def _line_labels() -> frozenset[str]:
    return read_words(_LABELS_PATH)


_NEEDED = re.compile(r"\s*(?:[-*]\s*)?(?:(?:the\s+)?(?:what|things?|stuff|everything|items?|gear|kit)\s+"
                     r"(?:you|we|i)(?:'ll|\s+will|\s+would|'d)?\s+need\b(?!\s+to\b)"
                     r"|(?:you|we)(?:'ll|\s+will)?(?:\s+also)?\s+need\s*:"
                     r"|(?:what'?s\s+)?in\s+the\s+(?:box|kit|pack|package)\s*:)", re.IGNORECASE)


def _advice_label(doc: Doc) -> bool:
    """The line opens with a label of advice or of a list before a colon (``data/line_labels.txt``),
    or says what is needed or what comes in the box ("what you need: ice cubes, a plastic bag, ...",
    "stuff you need: matches", "In the box: charger, cable")."""
    if _NEEDED.match(doc.text):
        return True
    colon = next((t for t in doc[:4] if t.text == ":"), None)
    if colon is None or colon.i == 0:
        return False
    # ("Kit contents: ...", "Tools required: ..."): a list named by its last word
    label = [t.lower_ for t in doc[:colon.i] if not t.is_space]
    return label[-1] in _line_labels()


_MINOR_WORDS = frozenset({"a", "an", "the", "of", "and", "or", "to", "in", "on", "with", "for", "from", "at", "by",
                          "your", "my", "our", "&"})


def _title_line(text: str) -> bool:
    """A line of two to eight words in title case (or capitals) with no punctuation is a title or a
    heading ("Sheet Pan Nachos", "CARE AND CLEANING OF YOUR CHANDELIER"): every such line of the
    development golds gives no command."""
    words = text.split()
    return 2 <= len(words) <= 8 and all(w.isalpha() and w[0].isupper() or w.lower() in _MINOR_WORDS
                                        for w in (w.replace("'", "").replace("-", "") for w in words))


def _capital_heading(text: str) -> bool:
    """A line of two words or more in capitals ("BUTTERFLY GARDEN - CARE INSTRUCTIONS", "PAINT CARE:
    REMOVING LIGHT SCRATCHES") is a heading or a label: none of the 53 such lines of the development
    golds gives a command."""
    letters = [c for c in text if c.isalpha()]
    return len(text.split()) >= 2 and len(letters) >= 6 and sum(c.isupper() for c in letters) >= 0.8 * len(letters)


def _list_heading(text: str) -> bool:
    """A short line ending in a colon heads the list of steps below it ("Before you begin:", "Do
    not:", "Mixing and applying:"): no such line of the development golds gives a command."""
    return text.rstrip().endswith(":") and len(text.split()) <= 8


_LIST_NUMBER = re.compile(r"\s*\d{1,2}[.)]\s+(?=([A-Za-z]+))")


def list_number(text: str, lex) -> int | None:
    """The end of a list number before a command ("9. Put the box back ..."): the number parsed
    with the sentence makes the small model read it as a statement."""
    m = _LIST_NUMBER.match(text)
    return m.end() if m is not None and lex.is_base_verb(m.group(1).lower()) else None


_ADVICE = frozenset({"tip", "tips", "note", "warning", "caution", "hint", "important", "edit", "update", "ps"})


def heading_label(doc: Doc, lex) -> int | None:
    """The end of a label before a colon that heads a command ("Step 2: Add ...", "Barbecue
    marinade: mix ..."): a few words with no article, pronoun or preposition, which is a noun
    phrase or no command itself ("Stir constantly: ..." is a command and stays)."""
    colon = next((t for t in doc[:6] if t.text == ":"), None)
    if colon is None or colon.i == 0:
        return None
    label = [t for t in doc[:colon.i] if not t.is_space]
    # ("Warning: never put ...", "Note: don't ...": the command behind its negation or adverb)
    after = next((t for t in doc[colon.i + 1:] if not t.is_space and not t.is_punct
                  and t.pos_ not in ("ADV", "PART") and t.lower_ not in ("do", "don't")), None)
    if after is None or not label or len(label) > 4:
        return None
    if len(label) == 2 and label[0].is_alpha and label[1].like_num or len(label) == 1 and label[0].lower_ in _ADVICE:
        # "Step 4: While you wait, spray ...": a numbered heading, whatever follows; "Tip: If you
        # have no basket, ...": a label of advice is no verb ("tip"), whatever follows
        return colon.idx + 1
    if not lex.is_base_verb(after.lower_):
        return None
    # ("The base: pour sea water over ...": an article may open the name of the part)
    named = label[1:] if len(label) > 1 and label[0].lower_ == "the" else label
    # ("Day 1, morning: dip ...", "Days 2 to 7: leave ...": a time in the schedule)
    timed = any(t.like_num for t in named)
    if any((t.pos_ in ("DET", "PRON", "ADP", "AUX", "SCONJ") or not (t.is_alpha or t.like_num))
           and not (timed and t.lower_ in (",", "to", "-")) for t in named):
        return None
    if lex.is_base_verb(label[0].lower_) and label[-1].pos_ not in ("NOUN", "PROPN", "NUM"):
        return None
    return colon.idx + 1


def _aside(parser: SemanticParser, text: str, offset: int, built: list[_Instr], ante: Obj | None) -> Obj | None:
    """Attach "(480 ml)", "(up to the marked line)" or "(then plug it in)" where it belongs."""
    before = [b for b in built if b.offset < offset]
    host = before[-1] if before else None
    aside = prepare_doc(parser.nlp, parser.lex, text)
    if parser.lex.discourse_marker(aside.text):
        return ante
    # (the commands before it are in view of its pronouns: "cover the jar with its lid (don't screw
    # it on tight)" is the lid)
    trial = list(before)
    for sent in aside.sents:
        ante = parser.sentence(sent, trial, host.objects[0] if host and host.objects and len(trial) == len(before)
                               else ante, repair=False, where=lambda i: offset + i)
    new = trial[len(before):]
    if new:
        built.extend(new)
        return ante
    if host is None:
        return ante
    hdoc = host.verb.doc
    prev = next((t for t in reversed(hdoc) if t.idx + host.delta + len(t.text) <= offset), None)
    root = aside[:].root
    if prev is not None and prev.i in host.quantity_tokens:
        amount = Q.glued(root) or (Q.unit_of(root) and Q.count_of(root)
                                   and Q.quant(*Q.count_of(root), Q.unit_of(root).name))
        if amount:
            host.quantities.append(amount)
    elif root.pos_ == "ADP":
        parser.add_prep(host, root, ante)
    return ante
