"""Human-readable and JSON renderings of import results and evaluation reports (for the CLI)."""
from __future__ import annotations

from app.importer.evaluate import PAPER_2010, ImportReport, instruction_json
from app.importer.types import ActionInstance, FormalHowTo, ObjectInstance


def howto_json(formal: FormalHowTo) -> dict:
    """``{"title", "task", "steps": [{"text", "instructions": [...]}]}`` in the gold file's fields."""
    return {
        "title": formal.title, "task": formal.task, "task_args": [o.id for o in formal.task_args],
        "source": formal.source,
        "steps": [{"text": s.text, "section": s.section,
                   "instructions": [instruction_json(i, m) for i, m in zip(s.instructions, s.missing_roles)]}
                  for s in formal.steps],
        "failures": [{"kind": f.kind, "step": f.step_index, "detail": f.detail} for f in formal.failures],
    }


def _obj(o: ObjectInstance) -> str:
    return o.id if o.part_of is None else f"{o.id}(of {o.part_of.id})"


def _action_lines(a: ActionInstance) -> list[str]:
    lines = [f"  (isa {a.id} {a.concept})"]
    seen = set()
    for o in a.object_acted_on + tuple(r.ground for r in a.purpose) + a.from_location + a.instrument:
        if o.id not in seen:
            seen.add(o.id)
            lines.append(f"  (isa {o.id} {o.concept or '?unmapped:' + o.lemma})")
    lines += [f"  (objectActedOn {a.id} {_obj(o)})" for o in a.object_acted_on]
    lines += [f"  (purposeOf-Generic {a.id} ({r.relation} {r.figure.id if r.figure else '?'} {_obj(r.ground)}))"
              for r in a.purpose]
    lines += [f"  (fromLocation {a.id} {_obj(o)})" for o in a.from_location]
    lines += [f"  (deviceUsed {a.id} {_obj(o)})" for o in a.instrument]
    for q in a.amounts:
        rng = f"{q.value:g}" + (f"-{q.upper:g}" if q.upper is not None else "")
        lines.append(f"  (amountOf {a.id} {rng} {q.unit})")
    if a.duration:
        rng = f"{a.duration.value:g}" + (f"-{a.duration.upper:g}" if a.duration.upper is not None else "")
        lines.append(f"  (duration {a.id} {rng} {a.duration.unit})")
    if a.negated:
        lines.append(f"  (not-to-be-done {a.id})")
    if a.missing_roles:
        lines.append(f"  ; missing: {', '.join(a.missing_roles)}")
    return lines


def render_howto(formal: FormalHowTo) -> str:
    args = " ".join(o.id for o in formal.task_args)
    ids = " ".join(a.id for a in formal.actions)
    out = [f"; {formal.title}", f"(methodForAction ({formal.task} {args}".rstrip() + ")",
           f"  (actionSequence (TheList {ids})))", ""]
    for a in formal.actions:
        out.append(f"; step {a.step_index}: {a.text}")
        out += _action_lines(a)
    for f in formal.failures:
        out.append(f"; not imported (step {f.step_index}, {f.kind}): {f.detail}")
    return "\n".join(out)


def _pct(n: int, d: int) -> str:
    return f"{n} ({100 * n / d:.0f}%)" if d else str(n)


def print_report(report: ImportReport) -> None:
    """The paper's Table 2 / Table 3 / Fig. 15 layout, 2010 (automatic parses) beside ours."""
    from rich.console import Console
    from rich.table import Table

    n, tr, te = report.instructions, PAPER_2010["train"], PAPER_2010["test"]
    t2 = Table(title="Table 2: instruction level (before mapping to the knowledge base)")
    for col in ("", "cogito", "2010 train (aut.)", "2010 test (aut.)"):
        t2.add_column(col)
    t2.add_row("Actual instructions", _pct(n, n), _pct(tr["instructions"], tr["instructions"]),
               _pct(te["instructions"], te["instructions"]))
    t2.add_row("Correctly recognized (core)", _pct(report.correct_core, n), _pct(tr["correct"], tr["instructions"]),
               _pct(te["correct"], te["instructions"]))
    t2.add_row("Correct incl. amounts/time/negation", _pct(report.correct_full, n), "-", "-")
    t2.add_row("False negative", _pct(report.false_negative, n), _pct(tr["false_negative"], tr["instructions"]),
               _pct(te["false_negative"], te["instructions"]))
    t2.add_row("False positive", _pct(report.false_positive, n), _pct(tr["false_positive"], tr["instructions"]),
               _pct(te["false_positive"], te["instructions"]))
    t2.add_row("Word senses correct", f"{100 * report.sense_accuracy:.1f}% of {report.sense_total}", "-", "-")
    t3 = Table(title="Table 3: knowledge-base level")
    for col in ("", "cogito", "2010 train (aut.)", "2010 test (aut.)"):
        t3.add_column(col)
    fails = report.failures
    t3.add_row("Import failures", _pct(n - report.kb_correct, n), _pct(31, 88), _pct(33, 64))
    for kind, label, old in (("not_recognized", "Incorrectly/not recognized", (29, 20)),
                             ("missing_wordnet_entry", "Missing WordNet entries", (0, 2)),
                             ("missing_concept_mapping", "Missing concept mappings", (0, 11)),
                             ("disambiguation_error", "Disambiguation errors", (0, 2)),
                             ("misc_import_error", "Misc. import errors", (2, 0))):
        t3.add_row(label, str(fails.get(kind, 0)), str(old[0]), str(old[1]))
    t3.add_row("Correctly imported into KB", _pct(report.kb_correct, n), _pct(tr["kb"], tr["instructions"]),
               _pct(te["kb"], te["instructions"]))
    f15 = Table(title="Fig. 15: per how-to")
    for col in ("how-to", "instructions", "instr. level", "KB level", "false positives"):
        f15.add_column(col)
    for h in report.per_howto:
        f15.add_row(h.howto, str(h.instructions), _pct(h.correct_core, h.instructions),
                    _pct(h.kb_correct, h.instructions), str(h.false_positive))
    console = Console()
    for table in (t2, t3, f15):
        console.print(table)


def _brief(i: dict | None) -> str:
    """``put[put.v.01] (cup) on(table) -> PuttingSomethingSomewhere`` for one instruction dict."""
    if not i:
        return "-"
    objs = ", ".join(o["lemma"] for o in i["objects"])
    preps = "".join(f' {p["prep"]}({", ".join(o["lemma"] for o in p["objects"])})' for p in i["preps"])
    unmapped = [o["lemma"] for o in i["objects"] + [o for p in i["preps"] for o in p["objects"]]
                if "concept" in o and not o["concept"]]
    tail = f" unmapped: {', '.join(unmapped)}" if unmapped else ""
    return f'{"not " if i.get("negated") else ""}{i["verb"]["lemma"]}[{i["verb"].get("synset")}] ({objs}){preps} -> {i.get("action")}{tail}'


def error_lines(report: ImportReport) -> list[str]:
    """One block per failure, for ``cogito eval import --errors``: where, why, gold vs predicted."""
    lines = []
    for e in report.errors:
        lines.append(f'{e["howto"]}:{e["step"]} {e["cause"]}: {e["text"]}')
        if e["gold"] is not None:
            lines.append(f"    gold {_brief(e['gold'])}")
        for p in e["predicted"] or [None]:
            lines.append(f"    pred {_brief(p)}")
    return lines
