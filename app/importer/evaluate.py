"""Scoring the importer against a gold file, exactly as ``eval/GOLD_FORMAT.md`` says.

* the gold lines are grouped by ``howto``; each how-to's lines are imported, in order, as one
  plain-text how-to (one step per line) and predicted steps are aligned with gold lines by position;
* core: verb lemma, multiset of object lemmas and set of (prep, landmark lemmas) equal; full: also
  quantities, time and negation; false negative: a gold instruction with no correct prediction;
  false positive: a prediction matching no gold instruction;
* word senses: the share of gold verbs, objects and landmarks whose predicted synset is gold's;
* knowledge-base level: core-correct, action concept equal, every object and landmark mapped.

The paper's Table 2/3 and Fig. 15 (2010, automatic parses) are printed beside our figures.
"""
from __future__ import annotations

import json
from collections import Counter
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping

from app.importer.errors import ImporterError
from app.importer.types import Instr

# paper 001, Tables 2 and 3, automatically parsed (train / test set)
PAPER_2010 = {
    "train": {"instructions": 88, "correct": 59, "false_negative": 29, "false_positive": 4, "kb": 57},
    "test": {"instructions": 64, "correct": 44, "false_negative": 20, "false_positive": 3, "kb": 31},
}


class GoldFormatError(ImporterError):
    """The gold file is not JSON Lines in the documented format."""


def instruction_json(ins: Instr, missing_roles: tuple[str, ...] = ()) -> dict:
    """An instruction in the gold file's fields (plus ``missing_roles``), as ``cogito import --json``."""
    def obj(o):
        d = {"lemma": o.noun.lemma, "synset": o.noun.synset, "concept": o.noun.concept}
        if o.coref:
            d["coref"] = True
        return d

    def quant(q):
        d = {"value": q.value, "unit": q.unit}
        if q.upper is not None:
            d["upper"] = q.upper
        if q.of:
            d["of"] = q.of
        return d

    return {
        "verb": {"lemma": ins.verb.lemma, "synset": ins.verb.synset},
        "action": ins.action,
        "negated": ins.negated,
        "objects": [obj(o) for o in ins.objects],
        "preps": [{"prep": p.word, "objects": [obj(o) for o in p.objects]} for p in ins.preps],
        "quantities": [quant(q) for q in ins.quantities],
        "time": quant(ins.time) if ins.time else None,
        "missing_roles": list(missing_roles),
    }


def _core(i: Mapping) -> tuple:
    objects = tuple(sorted(o["lemma"] for o in i["objects"]))
    preps = frozenset((p["prep"], tuple(sorted(o["lemma"] for o in p["objects"]))) for p in i["preps"])
    return i["verb"]["lemma"], objects, preps


def _q(q: Mapping | None) -> tuple | None:
    if q is None:
        return None
    upper = q.get("upper")
    return round(float(q["value"]), 3), None if upper is None else round(float(upper), 3), q["unit"]


def _full(i: Mapping) -> tuple:
    return _core(i), tuple(sorted(map(_q, i["quantities"]), key=repr)), _q(i.get("time")), bool(i["negated"])


@dataclass(frozen=True)
class HowtoScore:
    howto: str
    instructions: int
    correct_core: int
    correct_full: int
    kb_correct: int
    false_positive: int


@dataclass(frozen=True)
class ImportReport:
    instructions: int
    correct_core: int
    correct_full: int
    false_negative: int
    false_positive: int
    sense_total: int
    sense_correct: int
    kb_correct: int
    failures: dict[str, int]
    per_howto: tuple[HowtoScore, ...]
    errors: tuple[dict, ...] = field(default=(), compare=False)

    @property
    def sense_accuracy(self) -> float:
        return self.sense_correct / self.sense_total if self.sense_total else 0.0

    def rate(self, n: int) -> float:
        return n / self.instructions if self.instructions else 0.0

    def to_json(self, errors: bool = False) -> dict:
        """The report as one object; ``errors`` adds every failed gold instruction and false positive."""
        out = {
            "instructions": self.instructions,
            "correct_core": self.correct_core, "correct_core_rate": round(self.rate(self.correct_core), 4),
            "correct_full": self.correct_full, "correct_full_rate": round(self.rate(self.correct_full), 4),
            "false_negative": self.false_negative, "false_positive": self.false_positive,
            "false_positive_rate": round(self.rate(self.false_positive), 4),
            "sense_accuracy": round(self.sense_accuracy, 4), "senses": self.sense_total,
            "kb_correct": self.kb_correct, "kb_rate": round(self.rate(self.kb_correct), 4),
            "failures": dict(self.failures),
            "per_howto": [asdict(h) for h in self.per_howto],
            "paper_2010": PAPER_2010,
        }
        if errors:
            out["errors"] = list(self.errors)
        return out


def read_json_lines(path: str | Path, kind: str, check: Callable[[dict], object], error: type[ImporterError],
                    limit: int | None = None) -> list[dict]:
    """The records of a JSON Lines file in order (at most ``limit``); ``check`` raises KeyError/TypeError/
    ValueError on a record that is not a ``kind``, reported as ``error`` with file and line."""
    records = []
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise error(f"cannot read {kind} file {path}: {exc}") from exc
    for n, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            r = json.loads(line)
            if not isinstance(r, dict):
                raise TypeError(f"expected a JSON object, got {type(r).__name__}")
            check(r)
        except (ValueError, KeyError, TypeError) as exc:
            raise error(f"{path}:{n}: not a {kind} record ({exc})") from exc
        records.append(r)
        if limit is not None and len(records) >= limit:
            break
    return records


def read_gold(path: str | Path) -> list[dict]:
    records = read_json_lines(path, "gold", lambda r: (r["howto"], r["text"], r["instructions"]), GoldFormatError)
    if not records:
        raise GoldFormatError(f"{path}: no gold records")
    return records


def _words(i: Mapping) -> list[tuple[str, str, str | None]]:
    """(role, lemma, synset) of the verb, the objects and the landmarks."""
    out = [("verb", i["verb"]["lemma"], i["verb"].get("synset"))]
    out += [("obj", o["lemma"], o.get("synset")) for o in i["objects"]]
    out += [("lm:" + p["prep"], o["lemma"], o.get("synset")) for p in i["preps"] for o in p["objects"]]
    return out


def _sense_hits(gold: Mapping, pred: Mapping | None) -> tuple[int, int]:
    words = _words(gold)
    if pred is None:
        return 0, len(words)
    available = Counter(_words(pred))
    hits = 0
    for role, lemma, synset in words:
        if available[(role, lemma, synset)] > 0:
            available[(role, lemma, synset)] -= 1
            hits += 1
    return hits, len(words)


def score(gold_records: Iterable[Mapping], predicted: Mapping[tuple[str, int], list[dict]]) -> ImportReport:
    """Score predictions (``(howto, step) -> instruction dicts``) against gold records."""
    totals = Counter()
    failures = Counter()
    per: dict[str, Counter] = {}
    errors = []
    for r in gold_records:
        gold, preds = list(r["instructions"]), list(predicted.get((r["howto"], r["step"]), []))
        h = per.setdefault(r["howto"], Counter())
        unmatched = list(range(len(preds)))
        for g in gold:
            h["instructions"] += 1
            match = next((k for k in unmatched if _core(preds[k]) == _core(g)), None)
            same_verb = next((k for k in unmatched if preds[k]["verb"]["lemma"] == g["verb"]["lemma"]), None)
            partner = match if match is not None else same_verb
            hits, n = _sense_hits(g, preds[partner] if partner is not None else None)
            totals["sense_correct"] += hits
            totals["sense_total"] += n
            where = {"howto": r["howto"], "step": r["step"], "text": r["text"], "gold": g}
            if match is None:
                failures["not_recognized"] += 1
                errors.append({**where, "cause": "not_recognized", "predicted": preds})
                continue
            unmatched.remove(match)
            p = preds[match]
            h["correct_core"] += 1
            h["correct_full"] += _full(p) == _full(g)
            mapped = all(o.get("concept") for o in p["objects"]) and all(
                o.get("concept") for q in p["preps"] for o in q["objects"])
            if p.get("action") == g.get("action") and mapped:
                h["kb_correct"] += 1
                continue
            if not all(w.get("synset") for w in [p["verb"], *p["objects"], *(o for q in p["preps"] for o in q["objects"])]):
                cause = "missing_wordnet_entry"
            elif not mapped or p.get("action") is None:
                cause = "missing_concept_mapping"
            elif p["verb"].get("synset") != g["verb"].get("synset"):
                cause = "disambiguation_error"
            else:
                cause = "misc_import_error"
            failures[cause] += 1
            errors.append({**where, "cause": cause, "predicted": [p]})
        h["false_positive"] += len(unmatched)
        if unmatched:
            errors.extend({"howto": r["howto"], "step": r["step"], "text": r["text"], "gold": None,
                           "cause": "false_positive", "predicted": [preds[k]]} for k in unmatched)
    for h in per.values():
        totals.update(h)
    return ImportReport(
        instructions=totals["instructions"], correct_core=totals["correct_core"],
        correct_full=totals["correct_full"], false_negative=totals["instructions"] - totals["correct_core"],
        false_positive=totals["false_positive"], sense_total=totals["sense_total"],
        sense_correct=totals["sense_correct"], kb_correct=totals["kb_correct"], failures=dict(failures),
        per_howto=tuple(HowtoScore(k, v["instructions"], v["correct_core"], v["correct_full"], v["kb_correct"],
                                   v["false_positive"]) for k, v in per.items()),
        errors=tuple(errors))


def predict(gold_records: list[Mapping], importer) -> dict[tuple[str, int], list[dict]]:
    """Import every how-to of the gold file (its lines as one plain-text how-to)."""
    from app.importer.service import StepText

    by_howto: dict[str, list[Mapping]] = {}
    for r in gold_records:
        by_howto.setdefault(r["howto"], []).append(r)
    predicted = {}
    for howto, rows in by_howto.items():
        formal = importer.import_steps(howto.replace("_", " "), [StepText(r["text"]) for r in rows],
                                       require_instructions=False)
        for r, step in zip(rows, formal.steps):
            predicted[(howto, r["step"])] = [instruction_json(i, m) for i, m in
                                             zip(step.instructions, step.missing_roles)]
    return predicted


def evaluate(gold_path: str | Path, importer=None) -> ImportReport:
    from app.importer.service import get_importer

    records = read_gold(gold_path)
    return score(records, predict(records, importer or get_importer()))


def cross_validate(gold_path: str | Path, importer=None) -> ImportReport:
    """Leave-one-how-to-out: the sense counts are learned from the *other* how-tos of the file, so
    every how-to is scored as unseen text (the honest estimate of a trained disambiguator)."""
    from app.importer.senses import train
    from app.importer.service import get_importer

    importer = importer or get_importer()
    records = read_gold(gold_path)
    saved = importer.senses.counts
    predicted: dict[tuple[str, int], list[dict]] = {}
    try:
        for howto in dict.fromkeys(r["howto"] for r in records):
            importer.senses.use_counts(train(r for r in records if r["howto"] != howto))
            predicted.update(predict([r for r in records if r["howto"] == howto], importer))
    finally:
        importer.senses.use_counts(saved)
    return score(records, predicted)


def combine(reports: Iterable[ImportReport]) -> ImportReport:
    """Several gold files' reports as one: counts summed, how-tos and failures listed together."""
    reports = list(reports)
    failures = Counter()
    for r in reports:
        failures.update(r.failures)
    total = lambda field: sum(getattr(r, field) for r in reports)     # noqa: E731
    return ImportReport(
        instructions=total("instructions"), correct_core=total("correct_core"), correct_full=total("correct_full"),
        false_negative=total("false_negative"), false_positive=total("false_positive"),
        sense_total=total("sense_total"), sense_correct=total("sense_correct"), kb_correct=total("kb_correct"),
        failures=dict(failures), per_howto=tuple(h for r in reports for h in r.per_howto),
        errors=tuple(e for r in reports for e in r.errors))


def leave_one_set_out(gold_paths: list[str | Path], untrained: Iterable[str | Path] = (),
                      importer=None) -> ImportReport:
    """Leave-one-set-out over several gold files: each file is scored with sense counts learned from
    the *other* files, never from those in ``untrained`` (scored, kept out of every training) nor
    from a blind set (which the sense trainer refuses)."""
    from app.importer.senses import is_blind, train
    from app.importer.service import get_importer

    importer = importer or get_importer()
    paths = [Path(p) for p in gold_paths]
    if len(paths) < 2:
        raise GoldFormatError("leave-one-set-out needs at least two gold files")
    kept_out = {Path(p).resolve() for p in untrained} | {p.resolve() for p in paths if is_blind(str(p))}
    records = {p: read_gold(p) for p in paths}
    saved = importer.senses.counts
    reports = []
    try:
        for held in paths:
            importer.senses.use_counts(train(r for p in paths if p != held and p.resolve() not in kept_out
                                             for r in records[p]))
            reports.append(score(records[held], predict(records[held], importer)))
    finally:
        importer.senses.use_counts(saved)
    return combine(reports)

