"""The importer's front door: URL / HTML / text -> ``FormalHowTo``.

fetch -> extract steps -> parse -> word senses -> formal instructions.  Models (spaCy, WordNet,
the ontology) are loaded once per process by :func:`get_importer`.

What text of a step is parsed: the step's own text -- for wikiHow the bold summary, which is the
command; the detail sentences after it are mostly advice and explanations, so they are read only
when the summary gives no command ("Lay out the silverware." vs "Silverware goes ...").
"""
from __future__ import annotations

import functools
import hashlib
from dataclasses import dataclass, replace

from app.importer.errors import ImporterError, NoInstructionsError
from app.importer.formal import FormalBuilder, failures_of, refined_action, task_of
from app.importer.parse import DEFAULT_MODEL, SemanticParser, load_pipeline
from app.importer.types import FormalHowTo, ImportedStep, ImportFailure, Instr, Obj


_PUTTING = "PuttingSomethingSomewhere"     # an action that needs a goal


@dataclass(frozen=True)
class StepText:
    text: str
    section: str | None = None
    details: tuple[str, ...] = ()


class Importer:
    """Everything loaded once: the spaCy pipeline, WordNet, the ontology and the concept mapping."""

    def __init__(self, model: str = DEFAULT_MODEL, counts=None) -> None:
        from app.importer.lexicon import Lexicon
        from app.importer.senses import SenseDisambiguator
        from app.kb.disambiguation_data import disambiguation_stats
        from app.kb.mapping import load_mapping
        from app.kb.ontology import load_ontology
        from app.kb.wordnet import get_wordnet

        from app.kb.errors import KBError

        try:
            nlp = load_pipeline(model)
        except OSError as exc:
            raise ImporterError(f"spaCy model {model!r} is not installed: {exc}") from exc
        try:
            wordnet = get_wordnet()
            self.ontology = load_ontology()
            mapping, stats = load_mapping(), disambiguation_stats()
        except KBError as exc:
            raise ImporterError(f"the knowledge base could not be loaded: {exc}") from exc
        self.parser = SemanticParser(nlp, Lexicon(wordnet))
        self.senses = SenseDisambiguator(wordnet, mapping, self.ontology, stats, counts)
        # (the parser asks the counts in use, so cross-validation folds keep them apart too)
        self.parser.lex.apart = lambda lemma, separated=True: self.senses.counts.phrasal_apart(lemma, separated)
        self.parser.lex.joined = lambda lemma: self.senses.counts.phrasal_joined(lemma)

    def instructions(self, text: str, ante: Obj | None = None, title: bool = False) -> tuple[tuple[Instr, ...], Obj | None]:
        """The commands of one step's text (or, with ``title``, of the how-to's title) with senses
        and (refined) action concepts, and what a pronoun in the next step refers to."""
        parsed = self.parser.parse_step(text, ante, title=title)
        annotated = [self.senses.annotate(i) for i in parsed.instructions]
        kept = tuple(replace(i, action=self._action(i)) for i in annotated if self.senses.is_command(i))
        return kept, parsed.antecedent

    def _action(self, ins: Instr) -> str | None:
        """The action concept the objects and goals call for; where they call for none beyond the
        verb's own, the one annotators usually gave the verb in that sense (``SenseCounts.usual_action``;
        leave-one-set-out over the development sets: +10 of 5,614 instructions at the KB level, and +21 of
        6,167 more for senses with no concept of their own, which take a hypernym's)."""
        refined = refined_action(self.ontology, ins, self._noun_concept)
        mapped = self.senses.mapping.concepts_for_synset(ins.verb.synset or "")
        # (not where the particle or the complement made the action: "whisk in the sugar" adds it)
        # (a sense with no concept of its own took its action from a hypernym: what annotators gave
        # the sense is better knowledge, "dab glue on the knot" applies it)
        if refined is None or refined != ins.action or mapped and ins.action not in mapped:
            return refined
        usual = self.senses.counts.usual_action(ins.verb.lemma, ins.verb.synset)
        # (nor where the objects chose between the sense's own concepts -- "melt the wax" is no melting
        # of food, though MeltingFood is the sense's second concept -- but where the verb only took the
        # sense's first one: "stir the sugar into the water" adds it, as annotators have it; nor for a
        # narrower action, which is the objects' and goals' to call for -- unless it is one of the
        # sense's own ("watch the pan" observes it), or the sense has no concept of its own and the
        # broader one is a hypernym's)
        if usual is None or not self.ontology.has_class(usual) or usual in mapped and (
                refined != mapped[0] or self.ontology.refinable_to(refined, usual)) \
                or mapped and usual not in mapped and self.ontology.is_a(usual, refined):
            return refined
        # (nor a putting where nothing says where: "tip the bottle slightly" tilts it, "tip the rice
        # into the pot" puts it there)
        if usual == _PUTTING and not self.ontology.is_a(refined, _PUTTING) and not any(
                getattr(self.ontology.preposition(p.word), "kind", None) in ("goal", "destination") for p in ins.preps):
            return refined
        return usual

    def _looks_like_command(self, text: str) -> bool:
        first = next((w for w in text.split() if w.isalpha()), "")
        return self.parser.lex.is_base_verb(first.lower())

    def _noun_concept(self, lemma: str) -> str | None:
        return self.senses.noun(lemma).concept

    def import_steps(self, title: str, steps: list[StepText], source: str | None = None,
                     *, require_instructions: bool = True) -> FormalHowTo:
        builder = FormalBuilder(self.ontology)
        self.senses.begin_howto([title, *(s.text for s in steps)])   # context for noun senses
        title_instr, title_ante = self.instructions(_title_command(title), None, title=True)
        task, task_args = task_of(list(title_instr), builder)
        imported, actions, failures = [], [], []
        # (what a title makes is no thing the first steps act on: "Make a Paper Snowflake", "fold it")
        made = bool(title_instr) and self.parser.lex.creates(title_instr[0].verb.lemma)
        ante = self.parser.objects.coref.topic(title_ante, (s.text for s in steps), "made" if made else "topic")
        for index, step in enumerate(steps, start=1):
            instrs, ante = self.instructions(step.text, ante)
            for detail in step.details if not instrs else ():
                instrs, ante = self.instructions(detail, ante)
                if instrs:
                    break
            if not instrs and self._looks_like_command(step.text):
                failures.append(ImportFailure("not_recognized", index, step.text,
                                              "starts like a command but no instruction was recognized"))
            missing = []
            for ins in instrs:
                action = builder.action(ins, index, step.text)
                failures += failures_of(ins, index, step.text, action is not None)
                missing.append(action.missing_roles if action is not None else ())
                if action is not None:
                    actions.append(action)
            imported.append(ImportedStep(index, step.text, instrs, step.section, tuple(missing)))
        if require_instructions and not any(s.instructions for s in imported):
            raise NoInstructionsError(f"no English instruction found in {len(steps)} step(s) of {title!r}")
        return FormalHowTo(title=title, task=task, task_args=task_args, actions=tuple(actions),
                           steps=tuple(imported), failures=tuple(failures), source=source)


def _title_command(title: str) -> str:
    """"How to Set a Table" -> "Set a Table" (the title is parsed like a step)."""
    low = title.strip()
    for prefix in ("how to ", "how do i ", "how to: "):
        if low.lower().startswith(prefix):
            return low[len(prefix):]
    return low


@functools.lru_cache(maxsize=2)
def get_importer(model: str = DEFAULT_MODEL) -> Importer:
    return Importer(model)


def import_text(text: str, title: str | None = None, *, model: str = DEFAULT_MODEL) -> FormalHowTo:
    """Plain text: one step per line or a numbered list."""
    from app.importer.extract import steps_from_text

    if not isinstance(text, str):
        raise ImporterError("the how-to text must be a string")
    doc = steps_from_text(text, title)
    source = "text:" + hashlib.sha256(text.encode("utf-8", "replace")).hexdigest()
    return get_importer(model).import_steps(doc.title, _steps(doc), source)


def import_html(html: str, url: str | None = None, *, model: str = DEFAULT_MODEL) -> FormalHowTo:
    """A saved or fetched page: schema.org HowTo/Recipe, wikiHow, or a generic ordered list."""
    from app.importer.extract import extract_steps

    doc = extract_steps(html, url)
    return get_importer(model).import_steps(doc.title, _steps(doc), url or doc.source)


def import_url(url: str, *, allow_hosts=frozenset(), timeout_connect: float = 5.0, timeout_read: float = 15.0,
               max_bytes: int = 5_000_000, max_redirects: int = 5, model: str = DEFAULT_MODEL) -> FormalHowTo:
    """Fetch ``url`` (with the SSRF guard and limits of ``fetch.py``) and import the page."""
    from app.importer.fetch import FetchLimits, fetch

    limits = FetchLimits(connect_timeout=timeout_connect, read_timeout=timeout_read, max_bytes=max_bytes,
                         max_redirects=max_redirects, allow_hosts=frozenset(allow_hosts))
    page = fetch(url, limits)
    if page.content_type.startswith("text/plain"):
        return import_text(page.text, model=model)
    return import_html(page.text, page.final_url, model=model)


def _steps(doc) -> list[StepText]:
    return [StepText(s.text, s.section, s.details) for s in doc.steps]


__all__ = ["Importer", "StepText", "get_importer", "import_html", "import_text", "import_url"]
