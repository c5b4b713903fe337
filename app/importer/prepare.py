"""Preparing a step's spaCy document before the semantic parse.

Repairs of the small model's habits on imperatives, all meaning-preserving (same text length, so every
character offset still points into the original text):

* a word in capitals for emphasis ("REALLY", "WILL") is lower-cased when it is a function word or
  an adverb;
* a capitalized sentence-initial verb is often tagged as a name ("Sear/NNP the steaks"): when WordNet
  knows the word as a verb in its base form, it is lower-cased and the text parsed again;
* WordNet noun compounds are merged into one token (place mat, frying pan, olive oil, cream of
  tartar) when the compound names a physical thing -- so "cold water" (WordNet: an unenthusiastic
  response) stays water;
* words the parser attached wrongly are re-attached: a noun it made a modifier, a verb or an
  adjective ("the royal icing/VBG", "a dishcloth/JJ flat"), an adjective it made the object ("a
  light/JJ, even mist"), a command verb it joined to a landmark ("over the salad and scatter/NN
  grated Romano"), a member of a later command's list it made a second object of the first ("put the
  horseradish in a bowl and stir in the vinegar, the salt/dobj<put and the sugar"); ", one section at a
  time" is how things are taken, no thing.
"""
from __future__ import annotations

import re

from spacy.lang.en.stop_words import STOP_WORDS
from spacy.language import Language
from spacy.tokens import Doc, Span

from app.importer.lexicon import Lexicon


# verbs whose object is the subject of a bare clause ("let the varnish set", "make it stick")
_CLAUSE_TAKERS = frozenset({"let", "make", "have", "help", "watch", "see", "hear", "feel"})
# "DON'T add ice", "DONT": the tokenizer splits a contraction only in lower or title case
_CAPS_NEGATION = re.compile(r"\b(?:DON|DOESN|DIDN|CAN|WON|ISN|AREN|SHOULDN)['\u2019]?T\b")
# the fillers of chat-written how-tos ("a thick paste like wallpaper paste lol", "btw if ..."): no word
# of the sentence, though the tagger makes them nouns
_CHAT_FILLERS = re.compile(r"\b(?:lol|lmao|rofl|haha(?:ha)*|btw|imo|imho|tbh|fyi|smh)\b", re.IGNORECASE)


_SHOUTED = re.compile(r"\b[A-Z]{2,}\b(?!\s*:)")


def _unshouted(lex: Lexicon, text: str) -> str:
    """"pour it in REALLY slowly", "it WILL stick": a function word or an adverb written in capitals
    for emphasis is the word (the tagger makes it a name); not in a heading in capitals, nor a label
    ("NOTE:")."""
    words = re.findall(r"[A-Za-z]+", text)
    if sum(w.isupper() for w in words) * 2 > len(words):
        return text

    def lower(m: re.Match) -> str:
        word = m.group(0).lower()
        # (a function word or an adverb; not a setting's name: "set it to LOW", "BROKEN GLASS")
        said = word in STOP_WORDS or len(word) >= 4 and {s.pos() for s in lex.wn.synsets(word)} == {"r"}
        return word if said else m.group(0)

    return _SHOUTED.sub(lower, text)


def _filler_blank(m: re.Match) -> str:
    """A chat filler blanked, of its own length; between two words it still ends the clause before it
    ("dont open it in the wind lol it goes everywhere")."""
    text, start, end = m.string, m.start(), m.end()
    between = start > 1 and text[start - 2].isalnum() and text[start - 1] == " " \
        and text[end:end + 1] == " " and text[end + 1:end + 2].isalnum()
    return ("," + " " * (len(m.group(0)) - 1)) if between else " " * len(m.group(0))


def prepare_doc(nlp: Language, lex: Lexicon, text: str, lowercase_initial: bool = True) -> Doc:
    text = _CAPS_NEGATION.sub(lambda m: m.group(0).capitalize(), text)     # (same length: offsets hold)
    text = _CHAT_FILLERS.sub(_filler_blank, text)
    text = _unshouted(lex, text)
    doc = nlp(text)
    fixed = _lowercase_initial_verbs(lex, doc) if lowercase_initial else text
    if fixed != text:
        doc = nlp(fixed)
    spans: list[Span] = []
    taken: set[int] = set()
    for i in range(len(doc)):
        for n in (3, 2):
            span = doc[i:i + n]
            if len(span) == n and not taken & set(range(i, i + n)) and (_is_compound(lex, span) or _hyphened(lex, span)):
                spans.append(span)
                taken |= set(range(i, i + n))
                break
    # a compound ending in a word the parser took for a modal or a verb ("the garbage can/MD", "the
    # garlic cloves/VBZ/ccomp") keeps the attachment of its first word ("in the garbage/pobj"), not
    # the modal's
    keep = {span[-1].idx: (span[0].dep_, span[0].head.idx) for span in spans if span[-1].pos_ in ("AUX", "VERB")
            and span[0].head.i not in range(span.start, span.end)}
    misread = {span[0].idx for span in spans if span[-1].pos_ == "VERB"}
    merged = {span[0].idx for span in spans}
    with doc.retokenize() as retok:
        for span in spans:
            # (a plural stays one: "the ice cubes" are "them")
            tag = "NNS" if span[-1].tag_ in ("NNS", "NNPS", "VBZ") else "NN"
            retok.merge(span, attrs={"LEMMA": _compound_lemma(lex, span), "POS": "NOUN", "TAG": tag})
    for t in doc:
        before = doc[t.i - 1] if t.i > 0 else None
        if t.idx in merged and t.dep_ in ("ccomp", "xcomp", "advcl", "dep") and t.head.pos_ == "VERB" and before is not None \
                and before.dep_ == "dobj" and before.head.i == t.head.i and before.tag_ == "JJ":
            # "Dab a little/JJ/dobj rubbing alcohol/advcl onto ...": the compound is the object, "a little" its amount
            t.dep_, before.dep_, before.head = "dobj", "amod", t
            for c in [c for c in before.children if c.dep_ == "det"]:
                c.head = t
        if t.dep_ == "dobj" and before is not None and before.head.i == t.i and before.dep_ in ("amod", "compound", "aux") \
                and (t.tag_ == "JJ" and before.tag_ in ("NN", "NNS") and lex.physical(before.lemma_.lower())
                     or _noun_taken_for_adjective(lex, before, t) or _thing_before_its_posture(lex, before, t)):
            # "Lay the loom/amod flat/JJ/dobj on the table": the noun is the object, the adjective how it lies
            for c in [c for c in t.children if c.i < before.i]:
                c.head = before
            before.dep_, before.head, t.dep_ = "dobj", t.head, "oprd"
        if t.dep_ == "ccomp" and t.tag_ in ("VBD", "VBN") and t.lower_.endswith("ed") and t.head.pos_ == "VERB" \
                and t.head.i < t.i and t.head.lemma_.lower() not in _CLAUSE_TAKERS \
                and before is not None and before.dep_ == "nsubj" and before.head.i == t.i and before.pos_ == "NOUN" \
                and not any(c.dep_ in ("dobj", "aux", "auxpass", "prep", "ccomp", "xcomp") for c in t.children) \
                and not any(c.dep_ == "dobj" for c in t.head.children) \
                and (before.left_edge.i == 0 or doc[before.left_edge.i - 1].pos_ != "ADP"):
            # "Use only the adapter/nsubj supplied/VBD/ccomp": the noun is the object, the participle says
            # which (not "with the hood/nsubj closed": how the thing is left)
            for c in [c for c in t.children if c.i < before.i]:
                c.head = before
            before.dep_, before.head = "dobj", t.head
            t.dep_, t.head = "acl", before
        if _ing_noun(lex, t, before):
            # "Make the royal/nsubj icing/VBG/ccomp", "Test the flood/dobj icing/VBG/acl": the -ing word
            # is the noun (a food or a made thing first), the word before it its modifier
            top = before if t.head.i == before.i else t
            t.dep_, t.head = top.dep_, top.head if top is before else t.head
            for c in [c for c in before.children if c.i < before.i]:
                c.head = t
            before.dep_, before.head = "compound" if before.pos_ in ("NOUN", "PROPN") else "amod", t
            t.pos_, t.tag_, t.lemma_ = "NOUN", "NN", t.lower_
            if top is t and t.dep_ == "ccomp":
                t.dep_ = "dobj"
        after = doc[t.i + 1] if t.i + 1 < len(doc) else None
        verb = _verb_taken_for_modifier(lex, t)
        if verb is not None:
            # "Wash and hull/VBP/amod 1 cup/conj of strawberries": the second verb of the pair, its
            # object the noun the parser made the first verb's conjunct
            noun = t.head
            t.dep_, t.head, t.pos_, t.tag_, t.lemma_ = "conj", verb, "VERB", "VB", t.lower_
            noun.dep_, noun.head = "dobj", t
        if _noun_taken_for_verb(lex, t, after):
            # "press the warm/JJ/dobj felt/VBD back into shape", "grease a loaf/dobj pan/VBP with oil":
            # the word tagged as a verb is the thing, the object the parser found its modifier
            verb = t.head
            if after in verb.ancestors:
                # ("Add the kernels ..., then pick out the thyme stems/VBZ/ROOT": the commands hung on the
                # noun as its subject; their first verb is the root)
                top = next(a for a in [verb, *verb.ancestors] if a.head.i == after.i)
                for c in [c for c in after.children if c.i < after.i and c.i != top.i]:
                    c.head = top
                top.head, top.dep_ = top, "ROOT"
            for c in [c for c in after.children if c.i > after.i]:
                c.head = verb
            for c in [c for c in t.children if c.i < t.i]:
                c.head = after
            after.dep_, after.head, after.pos_ = "dobj", verb, "NOUN"
            after.tag_, after.lemma_ = ("NNS" if after.tag_ == "VBZ" else "NN"), after.lower_
            t.dep_, t.head = ("amod" if t.tag_ == "JJ" else "compound"), after
        verb = _bare_verb_taken_for_conjunct(lex, t, after)
        if verb is not None:
            # "into the bowl and press/NN/conj again until ...": a command with no object of its own
            t.dep_, t.head, t.pos_, t.tag_, t.lemma_ = "conj", verb, "VERB", "VB", t.lower_
        verb = _verb_taken_for_conjunct_before_pronoun(lex, t, after)
        if verb is not None:
            # "wipe it with a soft cloth and oil/NN/conj it/appos again": no noun is followed by "it";
            # the word is the next command and the pronoun its object
            # (what follows the pronoun is the new command's: "... and mash it lightly with a fork")
            holders = [a for a in t.ancestors if a.i >= verb.i and (a == verb or verb in a.ancestors)]
            for c in [c for a in holders for c in a.children if c.i > after.i and not c.is_punct and c not in holders]:
                c.head = t
            t.dep_, t.head, t.pos_, t.tag_, t.lemma_ = "conj", verb, "VERB", "VB", t.lower_
            after.dep_, after.head = "dobj", t
        verb = _verb_taken_for_conjunct(lex, t, after)
        if verb is not None:
            # "Tear basil over the salad and scatter/NN/conj grated/VBD Parmesan/dobj on top": the
            # conjunct is a second command, the participle an adjective of its object
            thing = next(c for c in after.children if c.dep_ == "dobj")
            if t.dep_ == "nsubj":     # ("and scatter/NN/nsubj grated/VBD/ROOT Romano"): the verb takes the participle's place
                dep, head = after.dep_, after.head
                for c in [c for c in after.children if c.i not in (thing.i, t.i)]:
                    c.head = t
                t.dep_, t.head = dep, t if dep == "ROOT" else head
            else:
                for c in [c for c in after.children if c.i > thing.i]:
                    c.head = t
                t.dep_, t.head = "conj", verb
            thing.dep_, thing.head = "dobj", t
            after.dep_, after.head = "amod", thing
            t.pos_, t.tag_, t.lemma_ = "VERB", "VB", t.lower_
        noun = _noun_after_adjectives(t)
        if noun is not None:
            # "Spray a light/JJ/dobj, even mist/appos on ...": the noun after the listed adjectives is the object
            for c in [c for c in t.children if c.i < t.i]:
                c.head = noun
            noun.dep_, noun.head = "dobj", t.head
            t.dep_, t.head = "amod", noun
        if t.dep_ == "dobj" and t.tag_ == "JJ" and after is not None and after.dep_ == "dobj" and after.head.i == t.head.i \
                and after.pos_ in ("VERB", "NOUN") and lex.has_noun(after.lower_) and t.head.i < t.i:
            # "Push each wet/JJ/dobj bead/VB/dobj onto a toothpick": the second is the noun, the first its adjective
            for c in [c for c in t.children if c.i < t.i]:
                c.head = after
            t.dep_, t.head = "amod", after
            after.pos_, after.tag_ = "NOUN", "NN"
        if t.idx in misread and t.dep_ in ("ccomp", "xcomp", "advcl", "dep") and t.head.pos_ == "VERB" \
                and t.head.i < t.i and not any(c.dep_ == "dobj" for c in t.head.children):
            t.dep_ = "dobj"     # "Peel the garlic cloves/VBZ/ccomp": the compound is the verb's object
    for t in doc:
        if t.dep_ in ("dobj", "conj", "appos") and _taken_in_turn(t):
            t.dep_, t.head = "npadvmod", next((a for a in t.ancestors if a.pos_ == "VERB"), t.head)
            continue
        member = _list_member_beyond_conjunct(t)
        if member is not None:
            # "Put the horseradish in a bowl and stir in the vinegar, the salt/dobj<Put and the sugar":
            # the list goes on behind the later command's last thing
            t.dep_, t.head = "conj", member
    if keep:
        at = {t.idx: t for t in doc}
        for t in doc:
            key = next((k for k in keep if t.idx <= k < t.idx + len(t.text)), None)
            if key is not None and keep[key][1] in at and at[keep[key][1]] is not t:
                head = at[keep[key][1]]
                if t in head.ancestors:     # "Peel/nsubj the garlic cloves/ROOT": the verb becomes the root
                    head.head, head.dep_ = head, "ROOT"
                t.head, t.dep_ = head, keep[key][0]
    return doc


def _joined(span: Span) -> str:
    return "_".join([t.lower_ for t in span[:-1]] + [span[-1].lemma_.lower()])


def _closed(span: Span) -> str:
    """The two words written as one, as WordNet writes some artifacts ("coffee pot": coffeepot;
    a food stays its head: "pork chop" is a chop, WordNet's "porkchop" notwithstanding)."""
    return _joined(span).replace("_", "") if len(span) == 2 else ""


def _written(span: Span) -> str:
    """The compound as written, its last word not lemmatized: "coffee grounds" (no "coffee ground")."""
    return "_".join(t.lower_ for t in span)


def _hyphened(lex: Lexicon, span: Span) -> bool:
    """"T-shirts", "x-ray": a word WordNet writes with a hyphen, which spaCy splits in three."""
    if len(span) != 3 or span[1].text != "-" or span[0].whitespace_ or span[1].whitespace_:
        return False
    return span[0].is_alpha and span[2].is_alpha and lex.physical(_hyphen_form(lex, span))


def _hyphen_form(lex: Lexicon, span: Span) -> str:
    word = f"{span[0].lower_}-{span[2].lower_}"
    return word if lex.wn.synsets(word, "n") else f"{span[0].lower_}-{lex.wn.morphy(span[2].lower_, 'n') or span[2].lower_}"


def _compound_lemma(lex: Lexicon, span: Span) -> str:
    if len(span) == 3 and span[1].text == "-":
        return lex.noun_lemma(_hyphen_form(lex, span))
    for form in (_joined(span), _written(span)):
        if lex.physical_compound(form) or lex.named_compound(form):
            return lex.noun_lemma(form)
    return lex.noun_lemma(_closed(span))


def _lowercase_initial_verbs(lex: Lexicon, doc: Doc) -> str:
    chars = list(doc.text)
    for sent in doc.sents:
        first = next((t for t in sent if t.is_alpha), None)
        if first is None or first.pos_ in ("VERB", "AUX") or first.text == first.lower_:
            continue
        if first.dep_ in ("compound", "amod") and first.head.dep_ == "nsubj" and first.head.i > first.i \
                and first.head.head.dep_ == "ROOT" and first.head.head.tag_ in ("VBZ", "VBP") and lex.mostly_noun(first.lower_):
            continue    # "Tissue paper flowers/nsubj cost/VBP little": a noun of the subject of a statement
        if lex.is_base_verb(first.lower_):
            low = first.lower_ if first.is_upper else first.text[0].lower() + first.text[1:]
            chars[first.idx:first.idx + len(first.text)] = list(low)
    return "".join(chars)


def _list_member_beyond_conjunct(t):
    """A second object of a verb behind the verb's later conjunct, right behind a comma or "and"
    ("Put the horseradish/dobj in a bowl and stir in the vinegar, the salt/dobj<Put"): the next
    member of the list of the conjunct's last thing (its object, or the landmark of its "in")."""
    verb = t.head
    if t.dep_ != "dobj" or verb.pos_ != "VERB" or t.left_edge.i == 0 \
            or t.doc[t.left_edge.i - 1].lower_ not in (",", "and") \
            or not any(c.dep_ == "dobj" and c.i < t.i for c in verb.children):
        return None
    for w in sorted((c for c in verb.children if c.dep_ == "conj" and c.pos_ == "VERB" and verb.i < c.i < t.i),
                    key=lambda c: -c.i):
        things = [c for c in w.children if c.dep_ == "dobj"] + [
            g for p in w.children if p.dep_ == "prep" and p.lower_ in ("in", "into") for g in p.children if g.dep_ == "pobj"]
        last = max(things, key=lambda c: c.i, default=None)
        if last is not None and last.i < t.i:
            return last
    return None


def _taken_in_turn(t) -> bool:
    """", one section at a time": how the things are taken, no thing of its own."""
    return t.left_edge.i > 0 and t.doc[t.left_edge.i - 1].text == "," \
        and [w.lower_ for w in t.doc[t.i + 1:t.i + 4]] == ["at", "a", "time"]


def _noun_taken_for_verb(lex: Lexicon, t, after) -> bool:
    """A thing (a noun at least as often as a verb) tagged as an inflected verb right behind an object
    with its article, which the parser took for the thing ("the warm/JJ felt/VBD", "a loaf pan/VBP");
    not a participle behind a noun ("any brine left/VBN in the bowl")."""
    if after is None or t.dep_ != "dobj" or t.head.pos_ != "VERB" or t.head.i > t.i \
            or after in t.head.ancestors and after.dep_ != "ROOT":
        return False
    tagged = after.tag_ in ("VBP", "VBZ") or after.tag_ in ("VBD", "VBN") and t.tag_ == "JJ"
    word = after.lower_
    # (the commands the parser hung on the noun as its subject are no subject of its own)
    return tagged and after.dep_ in ("dep", "acl", "ROOT", "conj", "ccomp") and any(c.dep_ == "det" for c in t.children) \
        and not any(c.dep_ in ("nsubj", "dobj", "aux") and c not in t.head.ancestors and c != t.head
                    for c in after.children) and lex.has_noun(word) \
        and lex.tagged_count(word, "n") >= lex.tagged_count(word, "v") and lex.physical(lex.noun_lemma(word, word))


def _verb_taken_for_conjunct(lex: Lexicon, t, after):
    """The command whose verb the parser joined to a landmark ("over the salad and scatter/NN/conj
    grated/VBD Parmesan") or made the subject of the participle after it ("scatter/NN/nsubj
    grated/VBD Romano"): a bare base-form verb after "and", then a participle with the object."""
    if not (t.dep_ == "conj" and t.head.dep_ == "pobj" or t.dep_ == "nsubj" and after is not None and t.head.i == after.i) \
            or t.tag_ not in ("NN", "NNP") or list(t.children) \
            or after is None or after.tag_ not in ("VBD", "VBN") or not lex.is_base_verb(t.lower_) \
            or t.i == 0 or t.doc[t.i - 1].lower_ not in ("and", "then") \
            or not any(c.dep_ == "dobj" for c in after.children):
        return None
    return next((a for a in t.ancestors if a.pos_ == "VERB"), None)


def _verb_taken_for_modifier(lex: Lexicon, t):
    """The second verb of "VERB and VERB the thing" that the parser read as a modifier of the thing
    it joined to the first verb ("Wash and hull/VBP/amod 1 cup/conj<Wash of strawberries")."""
    if t.dep_ != "amod" or t.tag_ not in ("VB", "VBP") or t.i < 2 or t.doc[t.i - 1].lower_ != "and" \
            or t.head.dep_ != "conj" or t.head.i <= t.i or t.head.head.i != t.i - 2 or t.head.head.pos_ != "VERB" \
            or not lex.is_base_verb(t.lower_):
        return None
    return t.head.head


def _bare_verb_taken_for_conjunct(lex: Lexicon, t, after):
    """A verb more than a noun (and no food) behind "and" that the parser joined to a landmark,
    followed by an adverb or a subordinator ("... into the bowl and press/NN again")."""
    if t.dep_ != "conj" or t.tag_ != "NN" or t.head.dep_ != "pobj" or list(t.children) or t.i == 0 \
            or t.doc[t.i - 1].lower_ not in ("and", "then") or lex.mostly_noun(t.lower_) or not lex.is_base_verb(t.lower_) \
            or lex.edible_or_stuff(t.lower_) or after is None or not (after.pos_ == "ADV" or after.dep_ == "mark"):
        return None
    return next((a for a in t.ancestors if a.pos_ == "VERB"), None)


def _verb_taken_for_conjunct_before_pronoun(lex: Lexicon, t, after):
    """A base-form verb behind "and" that the parser joined to a noun although an object pronoun
    follows it ("with a soft cloth and oil/NN it/appos again")."""
    if t.dep_ != "conj" or t.tag_ != "NN" or list(t.children) or t.i == 0 or after is None \
            or t.doc[t.i - 1].lower_ not in ("and", "then") or after.lower_ not in ("it", "them") \
            or after.dep_ not in ("appos", "dobj", "npadvmod", "conj") or not lex.is_base_verb(t.lower_):
        return None
    verb = next((a for a in t.ancestors if a.pos_ == "VERB"), None)
    return verb if after.head.i in (t.i, t.head.i) or after.head == verb else None


def _noun_taken_for_adjective(lex: Lexicon, before, t) -> bool:
    """"Lay a dishcloth/JJ/amod flat/NN/dobj on the table": a thing WordNet has no adjective for,
    tagged as one, before a word that is an adjective too (how the thing is laid)."""
    word = before.lower_
    return before.tag_ == "JJ" and t.tag_ == "NN" and lex.physical(word) and not lex.wn.synsets(word, "a") \
        and not lex.wn.synsets(word, "s") and bool(lex.wn.synsets(t.lower_, "a") or lex.wn.synsets(t.lower_, "s"))


_POSTURES = frozenset({"upright", "upside", "sideways", "vertical", "horizontal"})


def _thing_before_its_posture(lex: Lexicon, before, t) -> bool:
    """"Hold the can/MD upright/VB/dobj", "Store the decanter/JJS upright/NN": however the tagger read
    the two, a word of how a thing stands after a noun says how the noun's thing is held."""
    return t.lower_ in _POSTURES and lex.physical(lex.noun_lemma(before.lemma_.lower(), before.lower_)) \
        and lex.has_noun(before.lower_) and before.pos_ != "PRON"


def _noun_after_adjectives(t):
    """The noun of "a light/JJ/dobj, even mist/appos": a comma, adverbs or adjectives, then a noun the
    parser set beside the adjective it took for the object."""
    if t.dep_ != "dobj" or t.tag_ != "JJ" or t.i + 2 >= len(t.doc) or t.doc[t.i + 1].text != ",":
        return None
    for w in t.doc[t.i + 2: t.i + 5]:
        if w.pos_ in ("NOUN", "PROPN"):
            return w if w.dep_ == "appos" and w.head.i in (t.i, t.head.i) else None
        if w.pos_ not in ("ADJ", "ADV") and w.text != ",":
            return None
    return None


def _ing_noun(lex: Lexicon, t, before) -> bool:
    """An -ing word the parser made a verb though it names a thing after a determiner and a
    modifier: "the royal icing", "the pie filling" (not "the water boiling": a boiling is an act)."""
    if not (t.tag_ == "VBG" or t.tag_ == "NN" and t.dep_ == "ccomp") or not t.lower_.endswith("ing") or lex.wn.morphy(t.lower_, "v") in (None, t.lower_) or before is None or t.dep_ not in ("ccomp", "acl", "xcomp", "dep") \
            or before.tag_ not in ("NN", "JJ", "NNP") or before.dep_ not in ("nsubj", "dobj", "pobj") \
            or not (before.head.i == t.i and t.dep_ == "ccomp" or t.head.i == before.i and t.dep_ != "ccomp"):
        return False
    if not any(c.dep_ == "det" for c in before.children) or any(
            c.dep_ in ("dobj", "aux", "neg", "nsubj", "advmod", "prt", "acomp", "npadvmod") and c.i > t.i for c in t.children):
        return False
    return any(s.lexname() in ("noun.food", "noun.artifact", "noun.substance") for s in lex.wn.synsets(t.lower_, "n")[:2])


def _stuff_of(lex: Lexicon, span: Span) -> bool:
    """"cream of tartar", "bicarbonate of soda", "oil of cloves": a stuff WordNet names with "of"
    (not a shape of the stuff: "a loaf of bread" is bread, a loaf being a kind of bread)."""
    if not (span[0].is_alpha and span[2].is_alpha and span[0].pos_ in ("NOUN", "PROPN") and span[2].pos_ in ("NOUN", "PROPN")):
        return False
    form = next((f for f in (_joined(span), _written(span)) if lex.wn.synsets(f, "n")), "")
    stuff = ("noun.substance", "noun.food")
    whole = lex.wn.synsets(form, "n")[:1]
    first = [s for s in lex.wn.synsets(span[0].lemma_.lower(), "n") if s.lexname() in stuff]
    if not (whole and first and lex.physical_compound(form) and whole[0].lexname() in stuff):
        return False
    kinds = set(lex.wn.synsets(span[2].lemma_.lower(), "n"))
    return not any(kinds & set(f.closure(lambda s: s.hypernyms())) for f in first)


def _is_compound(lex: Lexicon, span: Span) -> bool:
    if len(span) == 3 and span[1].lower_ == "of" and not span[1].is_sent_start:
        return _stuff_of(lex, span)
    if not all(t.is_alpha for t in span) or span[-1].pos_ in ("DET", "ADP", "PRON", "CCONJ", "PART"):
        return False
    after = next((t for t in span.doc[span.end:] if t.pos_ != "ADV"), None)
    if span[-1].pos_ == "AUX" and after is not None and after.pos_ in ("VERB", "AUX", "PART"):
        return False    # "the oil can (easily) be heated" is no oil can; "take the coffee can out" is one
    if span[-1].pos_ == "VERB" and any(c.dep_ in ("mark", "aux", "neg", "dobj") for c in span[-1].children):
        return False    # "wait until the door locks": a clause, no door lock
    if any(t.pos_ not in ("NOUN", "PROPN", "ADJ", "VERB") for t in span[:-1]) or any(t.is_sent_start for t in span[1:]):
        return False
    # (the sentence starts with it, or with adverbs before it: "Never store cheese next to ...")
    initial = span[0].i == span.sent.start or all(
        t.pos_ in ("ADV", "CCONJ", "PUNCT", "INTJ") or t.lower_ in ("never", "always", "then")
        for t in span.doc[span.sent.start:span[0].i])
    if initial and span[0].tag_ == "VB":   # the imperative verb itself
        return False
    if initial and lex.is_base_verb(span[0].lower_) and not any(
            t.pos_ in ("VERB", "AUX") for t in span.sent if t.i >= span.end):
        return False    # "Flush toilet.", "Place mat on table": no other verb, so the first word is the command
    if span[-1].lower_ in ("back", "up", "down", "out", "off", "over", "away") and span[-1].pos_ in ("ADV", "ADP", "PART"):
        return False    # "turn the water back/RB on": no water back (a stove's water jacket)
    if span[0].i > 0 and span.doc[span[0].i - 1].text == "-" and not span.doc[span[0].i - 1].whitespace_:
        return False    # "a lemon-garlic sauce" is a sauce, no garlic sauce
    if span.end < len(span.doc) and span.doc[span.end].text == "-" and not span[-1].whitespace_:
        return False    # "a place mat-sized cloth"
    if all(t.pos_ == "NOUN" and t.tag_ in ("NN", "NNS") for t in span) and lex.named_compound(_joined(span)):
        return True     # "the price tag", "the weather forecast": two nouns WordNet joins
    return lex.physical_compound(_joined(span)) or lex.physical_compound(_written(span)) \
        or bool(_closed(span)) and lex.artifact(_closed(span))
