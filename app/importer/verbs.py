"""Which words of a parsed sentence are its imperative verbs (paper 001, sec. 3.1).

The small spaCy model mis-tags imperatives: a sentence-initial verb tagged PROPN/ADJ/NOUN is taken
as the verb when WordNet knows it as a verb in its base form ("open/ADJ dishwasher/ROOT"), and so is
one coordinated behind a noun.  A verb with a subject or a modal is no command, nor is one listed
behind a narrator's verb ("I sit down, get the remote"); control verbs hand over to the verb they
govern ("try to use", "remember to turn off"), and "make sure the pan is hot" has none.
"""
from __future__ import annotations

from spacy.tokens import Span, Token

from app.importer import complements as C
from app.importer import syntax as S
from app.importer.lexicon import Lexicon

_SUBJECTS = {"nsubj", "nsubjpass", "csubj", "csubjpass", "expl"}
NARRATORS = {"i", "we", "you", "he", "she", "they"}
_MODALS = {"to", "can", "could", "should", "will", "would", "may", "might", "must", "shall"}
_CONTROL_VERBS = {"try", "remember", "forget", "continue", "start", "begin", "proceed", "attempt", "keep"}
_BY_VERBS = {"start", "begin", "finish", "end"}     # "start by removing ...", "finish by wiping ..."


_RUN_ON_MARKS = frozenset({"until", "when", "once", "while", "before", "after", "as"})

class VerbFinder:
    """The imperative verbs of a sentence, each with whether the tagger missed it (``repaired``)."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lex = lexicon

    def repair(self, sent: Span) -> tuple[Token, Token | None, bool]:
        """The sentence's verb: the root, or a sentence-initial verb the tagger missed (then also
        the noun it was taken to modify, which is its object: "open/ADJ dishwasher/ROOT")."""
        root = sent.root
        if root.pos_ not in ("VERB", "AUX") and self.lex.is_base_verb(root.lower_) and any(c.dep_ == "dobj" for c in root.children):
            return root, None, True     # "once it boils, lower/JJR the eggs ...": only a verb takes an object
        if root.tag_ == "VBZ" and self.lex.has_noun(root.lower_) and self.lex.wn.morphy(root.lower_, "n") != root.lower_:
            # "Add the kernels ..., then pick out the thyme stems/VBZ/ROOT": the last noun the parser made
            # the verb of a sentence whose commands are its clausal subject
            command = next((c for c in root.children if c.dep_ == "csubj" and c.tag_ == "VB" and c.i == sent.start), None)
            if command is not None:
                return command, None, False
        first = next((t for t in sent if t.is_alpha and t.pos_ not in ("ADV", "CCONJ", "INTJ")
                      or self.lex.verb_taken_for_adverb(t)), None)
        if first is not None and first.pos_ == "AUX" and first.lower_ == "do" and first.dep_ == "aux" \
                and (first.head.tag_ == "VB" or self.lex.is_base_verb(first.head.lower_)) \
                and first.head.dep_ in ("advcl", "ccomp", "dep") and first.head.head.dep_ == "ROOT" \
                and first.head.i < first.head.head.i and any(c.dep_ == "neg" for c in first.head.children):
            # "Don't overfill/advcl it: a thin row ... is/ROOT easier", "dont put/ccomp them in the dryer
            # ..., the heat sets/ROOT ...", "Don't tug/NN/dep hard: tissue tears/ROOT easily": a negated
            # command the parser hung below the statement after it
            return first.head, None, first.head.pos_ != "VERB"
        if first is not None and (first.dep_ == "mark" or first.dep_ == "advmod" and first.lower_ in S.CONDITION_MARKS) \
                and first.head.dep_ == "advcl":
            # "if you used soap, rinse/ccomp both sides ..., otherwise the soap leaves/ROOT a film": the
            # command behind a leading condition, which the parser hung below the statement after it
            main = first.head.head
            if main.tag_ in ("VB", "VBP") and main.dep_ in ("advcl", "ccomp") and main.head.dep_ == "ROOT" \
                    and first.head.i < main.i < main.head.i and main.doc[main.i - 1].text == "," \
                    and not any(c.dep_ in ("mark", "aux", "nsubj") for c in main.children) \
                    and not self._is_imperative(main.head, False):
                return main, None, False
        if first is None or first.pos_ == "AUX" or not self.lex.is_base_verb(first.lower_):
            return sent.root, None, False
        if first.dep_ == "ROOT":
            return first, None, first.pos_ != "VERB"
        if first.head.dep_ == "ROOT" and first.dep_ in ("amod", "compound", "nmod", "punct", "dep") \
                and first.head.pos_ in ("NOUN", "PROPN") and first.i < first.head.i:
            return first, first.head, True
        if first.tag_ in ("VB", "VBP") and first.dep_ in ("advcl", "ccomp") and first.head.dep_ == "ROOT" and first.i < first.head.i \
                and not any(c.dep_ in ("mark", "aux", "nsubj") for c in first.children) \
                and not self._is_imperative(first.head, False):
            # a clause that opens with a bare base-form verb and no subordinator is the command; the
            # parser made it subordinate to a later noun of its object list ("Dust the shelves, the
            # TV/ROOT stand and the lamps": a further object) or to a result clause ("Leave the
            # butter out, so it's/ROOT soft", "turn/ccomp the oven off ..., so they dry/ROOT")
            noun = first.head if first.head.pos_ in ("NOUN", "PROPN") else None
            return first, noun, False
        return sent.root, None, False

    @staticmethod
    def _controlled(verb: Token) -> Token | None:
        """"Try to use fresh vegetables", "remember to turn off the stove", "be sure to wash": the
        instruction is the verb the control verb governs; "make sure the pan is hot" has none."""
        def to_verb(head: Token) -> Token | None:     # "try to stir", "keep stirring"
            return next((c for c in head.children if c.dep_ == "xcomp" and c.pos_ == "VERB"
                         and (c.tag_ == "VBG" or any(a.dep_ == "aux" and a.lower_ == "to" for a in c.children))), None)

        lemma = verb.lemma_.lower()
        sure = next((c for c in verb.children if c.lower_ in ("sure", "certain", "careful")   # "be careful not to burn it"
                     and c.dep_ in ("acomp", "ccomp", "oprd", "advmod")), None)
        if lemma in ("make", "be") and sure is not None:
            return to_verb(sure) or to_verb(verb)
        if lemma == "feel" and any(c.lower_ == "free" for c in verb.children):
            return None     # "feel free to add more garlic": a suggestion, no command
        if lemma in _BY_VERBS and not any(c.dep_ == "dobj" for c in verb.children):
            by = next((c for c in verb.children if c.dep_ == "prep" and c.lower_ == "by"), None)
            gerund = next((c for c in by.children if c.dep_ == "pcomp" and c.tag_ == "VBG"), None) if by else None
            if gerund is not None:
                return gerund   # "start by removing the racks": the removing is the command
        if lemma not in _CONTROL_VERBS or any(c.dep_ == "dobj" for c in verb.children) or C.continued(verb, lemma):
            return verb     # ("keep stirring" is keeping on: complements.py names its action)
        return to_verb(verb) or verb

    def find(self, start: Token, start_repaired: bool):
        """The root verb and the verbs coordinated with it ("take the cup and put it ...")."""
        seen: set[int] = set()
        queue = [(start, start_repaired)]
        # "it keeps for a day and is great over ice, but never bring it back to a boil": a command
        # behind a statement, however deep the parser hung the statement
        # (and wherever the statement hangs: "read the label/advcl<say first, some of them say ..., and take out")
        queue += [(d, d.pos_ != "VERB") for d in start.sent if d.i != start.i and S.consequence_command(d, self.lex)]
        queue += [(d, False) for d in start.sent if d.i != start.i and S.negated_behind_comma(d)]
        queue += [(d, False) for d in start.sent if d.i != start.i and S.stray_conjunct_command(d, self.lex)]
        # "Bake/VB/nsubj the cake for 40 minutes, until a toothpick ... comes/ROOT out clean": the
        # sentence's first word, a base verb with an object, is no subject but the command
        # (a subordinate clause runs on into the root: "until", "when"; not "Cut/nsubj both ends/VBZ/ROOT off")
        queue += [(d, False) for d in start.sent if d.i == start.sent.start and d.dep_ == "nsubj" and d.tag_ == "VB"
                  and any(c.dep_ == "dobj" for c in d.children)
                  and any(t.dep_ == "mark" and t.lower_ in _RUN_ON_MARKS for t in start.doc[d.i:d.head.i])]
        # "Peel/NN/nsubj and core/conj the apples, cut/ROOT them ...": a first word coordinated with a
        # command that has an object, before a comma splice, is a command sharing that object
        queue += [(d, True) for d in start.sent if d.i == start.sent.start and d.dep_ == "nsubj"
                  and d.tag_ in ("NN", "NNP", "VB") and self.lex.is_base_verb(d.lower_)
                  and any(c.dep_ == "conj" and c.tag_ == "VB" and any(o.dep_ == "dobj" for o in c.children)
                          and any(t.text == "," for t in start.doc[c.right_edge.i: d.head.i]) for c in d.children)]
        while queue:
            tok, repaired = queue.pop(0)
            if tok.i in seen:
                continue
            seen.add(tok.i)
            governed = self._controlled(tok) if self._is_imperative(tok, repaired, allow_be=True) else tok
            if governed is None:        # "make sure the pan is hot": a check to keep in mind, no action
                continue
            if governed.i != tok.i:     # a gerund ("keep stirring", "start by removing") is the command it names
                tok, repaired = governed, governed.tag_ == "VBG"
                seen.add(tok.i)
            imperative = self._is_imperative(tok, repaired)
            if imperative:
                yield tok, repaired
            nodes = [tok] + ([tok.head] if repaired and tok.head.i != tok.i else [])
            nodes += [g for g in [C.let_go(tok, tok.lemma_.lower())] if g is not None]   # "let go of it and step/conj<go back"
            # "I sit down on the couch, get the remote, ...", "the oil will coat the pan, help it ...":
            # verbs listed behind one told by a person or under a modal share its subject; they are
            # the narrative's or the statement's, not commands
            subjects = [c for c in tok.children if c.dep_ in _SUBJECTS]
            narrated = not imperative and any(c.lower_ in NARRATORS for c in subjects) or bool(subjects) and any(
                c.dep_ == "aux" and c.tag_ == "MD" for c in tok.children)
            for node in nodes:
                for child in node.children:
                    # a clause of its own starts behind a comma, a conjunction or "then" ("a quarter turn/VB": none)
                    if child.dep_ == "conj" and imperative and S.resulting_state_conj(child, self.lex):
                        continue    # "tie the bag shut": a state (complements.py), no second command
                    if child.dep_ == "conj" and repaired and tok.tag_ == "VBG" and child.tag_ == "VBG":
                        queue.append((child, True))     # "start by removing ... and setting them aside"
                    elif child.dep_ in ("dep", "parataxis") and S.new_clause(child) and not narrated \
                            or (child.dep_ == "conj" and (imperative or not narrated and S.comma_splice(child))) \
                            or (child.dep_ == "csubj" and imperative and S.comma_before(child, tok)) \
                            or (child.dep_ in ("conj", "acomp") and S.main_after_subordinate(child)) \
                            or S.conditioned_conjunct(child, self.lex) \
                            or (imperative and (S.leading_command(child) or S.run_on_command(child))):
                        # (", then lay/VBD/dep them on a towel": a command's next clause, as a conjunct would be)
                        queue.extend(self._verb_like(child, imperative and child.dep_ in ("conj", "dep", "parataxis")))
                    elif S.consequence_command(child, self.lex):
                        # "kernels can hurt your teeth, so remove them", "... works better, but keep it away"
                        queue.append((child, child.pos_ != "VERB"))
                    elif child.dep_ == "advmod" and imperative:
                        queue.extend(self._verb_like(child)[1:] if child.pos_ == "VERB" else self._verb_like(child))
            if imperative:
                # "..., saving the juice, then cut/dep<saving the pepper", "overlapping them like tiles,
                # season/conj<overlapping them": the next command, hung below the command's participle
                queue.extend((g, False) for c in tok.children if c.tag_ == "VBG" and c.i > tok.i
                             and c.dep_ in ("advcl", "xcomp", "conj") for g in c.children if S.after_participle(g, c))
                # a verb the parser coordinated with a noun of this phrase: "slice in half, quarters, or leave"
                # (not a noun mostly, before a noun: "soap, bleach or dish/VB detergent" lists a dish soap)
                queue.extend((d, False) for d in tok.subtree if d.dep_ == "conj" and d.pos_ == "VERB"
                             and not (self.lex.mostly_noun(d.lower_) and d.i + 1 < len(d.doc) and d.doc[d.i + 1].pos_ == "NOUN")
                             and (d.head.pos_ in ("NOUN", "PROPN", "NUM") and not S.inside_clause(d.head, tok)
                                  and (not self.lex.same_kind(d, d.head)     # "glass and mirror/VBP cleaner"
                                       or S.clause_behind_comma(d))   # ("with the back facing you, and clip or pin the edges")
                                  or S.to_taste(d.head)))   # "season with salt to taste/VB and serve/conj hot"
                # "wring out the towel until it stops and lay/conj<stops it flat", "fold shirts that
                # crease and lay/conj<crease them flat": a verb with an object of its own, coordinated
                # with a verb of a clause below the command, is the next command
                # (such a verb's clause is no command: "when you go to bed or leave/conj<go the house, and
                # never use/conj<go ..." is "use" only)
                # ("lay/VBD it flat": a base form the tagger took for a past is repaired)
                queue.extend((d, d.tag_ != "VB" or not S.command_in_clause(d, tok, self.lex)) for d in tok.subtree
                             if S.command_in_clause(d, tok, self.lex) or S.verb_taken_for_noun(d, self.lex))

    def _verb_like(self, tok: Token, commanded: bool = False) -> list[tuple[Token, bool]]:
        if S.noun_taken_for_verb(tok, self.lex):
            return []   # "put the spices on the door rack/VB": the head of the noun before, no command
        if tok.pos_ in ("VERB", "AUX"):
            # "fold the blankets and lay/VBD them over the sofa": coordinated with a command, a form
            # that is also a base form ("lay", the past of "lie") is that command's base form
            return [(tok, commanded and tok.tag_ in ("VBD", "VBN") and tok.lower_ != tok.lemma_.lower()
                     and self.lex.is_base_verb(tok.lower_) and not any(c.dep_ in _SUBJECTS for c in tok.children))]
        if self.lex.is_base_verb(tok.lower_) and any(c.dep_ == "dobj" for c in tok.children):
            return [(tok, True)]    # "unplug the toaster and empty/ADJ the tray": only a verb takes an object
        partner = next((c for c in tok.children if c.dep_ == "conj" and c.pos_ == "VERB"), None)
        if commanded and partner is not None and partner.i > tok.i + 1 and self.lex.is_base_verb(tok.lower_) \
                and tok.doc[tok.i + 1].dep_ == "cc" and any(c.dep_ == "dobj" for c in partner.children):
            # "... and open/JJ and close the shears": a base verb joined to a verb with an object shares it
            return [(tok, True), (partner, False)]
        # a verb coordinated behind a noun or adverb the parser hung on the verb
        # ("slice in half, quarters, or leave whole"; "remove the pot immediately and pour ...")
        return [(c, False) for c in tok.children if c.dep_ == "conj" and c.pos_ == "VERB"]

    def _is_imperative(self, tok: Token, repaired: bool, allow_be: bool = False) -> bool:
        if (tok.lemma_.lower() == "be" and not allow_be) or any(c.dep_ in _SUBJECTS and not S.comma_before(c, tok)
                                                                  for c in tok.children):
            return False
        if tok.tag_ == "VBP" and any(c.dep_ == "compound" and c.tag_ == "NNS" and c.i == tok.i - 1
                                     and c.doc[c.left_edge.i].pos_ in ("ADJ", "DET", "NUM", "NOUN") for c in tok.children):
            return False    # "Flat screens/NNS/compound scratch/VBP easily": a plural subject the parser made a compound
        if S.opens_adjective_statement(tok, self.lex):
            return False    # "Wet or damp hair sizzles on the barrel": the hair's adjectives
        modals = _MODALS - {"to"} if tok.dep_ == "xcomp" else _MODALS    # "try to use ..." was chosen above
        if any(c.dep_ in ("aux", "auxpass") and c.lower_ in modals for c in tok.children):
            return False
        # "put", "cut", "spread": past forms spelled like the base form are read as imperatives, and
        # so is a sentence-initial base form the tagger took for a past ("Lay" as the past of "lie")
        # (", then lay/VBD it back down": a base form, whatever the tagger says)
        return repaired or tok.tag_ in ("VB", "VBP") or (allow_be and tok.tag_ == "VB") or (tok.tag_ in ("VBD", "VBN") and (
            tok.lower_ == tok.lemma_.lower() or (S.clause_initial(tok) or S.past_read_for_base(tok)) and self.lex.is_base_verb(tok.lower_)))
