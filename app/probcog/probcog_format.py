"""Reader for ProbCog's BLN files: ``.blnd`` declarations, ``.blnl`` constraints, XMLBIF ``.xml``
fragments and ``.blogdb`` databases (Jain's ProbCog, ``examples/meals``).

XMLBIF conventions used by ProbCog: a node named like an atom (``sitsAtIn(p,pl,m)``) is a fragment
child or parent; a bare lower-case node (``pl``) is a *parameter* parent standing for the constant the
variable is bound to (its own prior is ignored); ``=OR:usesAnyIn(p,u,m)|g`` is a functional aggregator
(its table is ignored). Table rows follow the GIVEN order, the child varying fastest. Rows that sum to
0 -- ProbCog's learner leaves unseen parent configurations all-zero -- become uniform, the documented
default of :mod:`app.probcog.learn`, so every row is a distribution.
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from app.probcog.database import Database
from app.probcog.errors import ModelError, ModelSyntaxError
from app.probcog.logic import parse_formula
from app.probcog.model import (BOOLEAN, Aggregator, Atom, Constraint, Domain, Fragment, Model,
                               Predicate, validate)

_DECL = re.compile(r"^(random|logical)\s+(\w+)\s+(\w+)\s*\(([^()]*)\)$")
_ATOM_NAME = re.compile(r"^([A-Za-z_]\w*)\(([^()]*)\)$")
_AGG = re.compile(r"^=(OR|AND):([A-Za-z_]\w*\([^()]*\))\|([\w,]+)$")


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise ModelSyntaxError(f"cannot read: {exc.strerror}", path) from None


def read_blnd(path: str | Path) -> Model:
    """Read a ProbCog BLN: the ``.blnd`` and the fragments and constraints files it names."""
    path = Path(path)
    types: dict[str, list[str]] = {}
    preds: list[Predicate] = []
    frag_file = cons_file = None
    for no, raw in enumerate(_read(path).splitlines(), 1):
        line = raw.split("//", 1)[0].strip().rstrip(";").strip()
        if not line:
            continue
        word = line.split()[0]
        if word in ("fragments", "constraints"):
            target = (path.parent / line.split(None, 1)[1].strip()) if len(line.split()) > 1 else None
            if target is None:
                raise ModelSyntaxError(f"'{word}' needs a file name", path, no)
            if word == "fragments":
                frag_file = target
            else:
                cons_file = target
        elif word == "Type":
            for name in line[4:].split(","):
                types.setdefault(name.strip(), [])
        elif word == "guaranteed":
            parts = line.split(None, 2)
            if len(parts) < 3:
                raise ModelSyntaxError("expected 'guaranteed TYPE C1, C2, ...'", path, no)
            types.setdefault(parts[1], []).extend(c.strip() for c in parts[2].split(",") if c.strip())
        elif word in ("random", "logical"):
            m = _DECL.match(line)
            if not m:
                raise ModelSyntaxError(f"expected '{word} RANGE pred(TYPE, ...)', found {line!r}", path, no)
            kind, rng, name, args = m.groups()
            arg_types = tuple(a.strip() for a in args.split(",") if a.strip())
            for t in arg_types + ((rng,) if rng != BOOLEAN else ()):
                types.setdefault(t, [])
            preds.append(Predicate(name, arg_types, rng, kind == "logical"))
        else:
            raise ModelSyntaxError(f"unknown declaration {word!r}", path, no)
    if frag_file is None:
        raise ModelSyntaxError("no 'fragments FILE.xml;' declaration", path)
    fragments, aggregators, outcomes = _read_xml(frag_file, {p.name: p for p in preds})
    for p in preds:  # a value type without guaranteed values takes the outcomes of the XML node
        if p.range != BOOLEAN and not types[p.range] and p.name in outcomes:
            types[p.range] = list(outcomes[p.name])
    domains = tuple(Domain(n, tuple(v)) for n, v in types.items())
    model = Model(path.stem, domains, tuple(preds), (), tuple(aggregators),
                  read_blnl(cons_file) if cons_file else (), f"ProbCog BLN {path.name}")
    frags = tuple(_reorder(model, f, frag_file) for f in fragments)
    try:
        return validate(Model(model.name, domains, model.predicates, frags, model.aggregators,
                              model.constraints, model.description))
    except ModelError as exc:
        raise ModelError(f"{path}: {exc}") from None


def read_blnl(path: str | Path) -> tuple[Constraint, ...]:
    """Read hard constraints, one formula per sentence ending in ``.``; errors name file and line."""
    path = Path(path)
    out, buf, start = [], "", None
    for no, raw in enumerate(_read(path).splitlines(), 1):
        line = raw.split("//", 1)[0].strip()
        if not line:
            continue
        if not buf:
            start = no
        buf = f"{buf} {line}".strip()
        if buf.endswith("."):
            out.append(Constraint(parse_formula(buf, path, start), buf))
            buf = ""
    if buf:
        raise ModelSyntaxError("formula does not end with '.'", path, start)
    return tuple(out)


def read_blogdb(path: str | Path) -> Database:
    return Database.from_file(path)


def _parse_atom_name(text: str, path, line) -> Atom:
    m = _ATOM_NAME.match(text.replace(" ", ""))
    if not m:
        raise ModelSyntaxError(f"node name {text!r} is neither an atom nor a variable", path, line)
    return Atom(m.group(1), tuple(a for a in m.group(2).split(",") if a))


def _read_xml(path: Path, preds: dict[str, Predicate]):
    text = _read(path)
    def_lines = [text.count("\n", 0, m.start()) + 1 for m in re.finditer(r"<DEFINITION\b", text)]
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise ModelSyntaxError(f"XML: {exc.msg if hasattr(exc, 'msg') else exc}", path, exc.position[0]) from None
    outcomes: dict[str, tuple[str, ...]] = {}
    for var in root.iter("VARIABLE"):
        name = (var.findtext("NAME") or "").strip()
        outcomes[name] = tuple((o.text or "").strip() for o in var.findall("OUTCOME"))
    fragments, aggregators = [], []
    for d, line in zip(root.iter("DEFINITION"), def_lines):
        child = (d.findtext("FOR") or "").strip()
        given = [(g.text or "").strip() for g in d.findall("GIVEN")]
        if child.isidentifier() and child[:1].islower():
            continue  # a parameter node's own prior
        agg = _AGG.match(child.replace(" ", ""))
        if agg:
            if len(given) != 1:
                raise ModelSyntaxError(f"aggregator {child} needs exactly one parent", path, line)
            aggregators.append(Aggregator(_parse_atom_name(agg.group(2), path, line), agg.group(1),
                                          tuple(agg.group(3).split(",")), _parse_atom_name(given[0], path, line)))
            continue
        atom = _parse_atom_name(child, path, line)
        if atom.predicate not in preds:
            raise ModelSyntaxError(f"fragment for undeclared predicate {atom.predicate!r}", path, line)
        parents = []
        for g in given:
            g = g.replace(" ", "")
            parents.append(g if g.isidentifier() and g[:1].islower() else _parse_atom_name(g, path, line))
        try:
            values = [float(x) for x in (d.findtext("TABLE") or "").split()]
        except ValueError:
            raise ModelSyntaxError(f"TABLE of {child} holds a non-number", path, line) from None
        for name in [child] + given:
            if name not in outcomes:
                raise ModelSyntaxError(f"no VARIABLE declared for {name!r}", path, line)
        shape = [len(outcomes[g]) for g in given] + [len(outcomes[child])]
        if len(values) != int(np.prod(shape)):
            raise ModelSyntaxError(f"TABLE of {child} has {len(values)} numbers, expected "
                                   f"{int(np.prod(shape))}", path, line)
        fragments.append((Fragment(atom, tuple(parents), None), np.array(values).reshape(shape),
                          [outcomes[g] for g in given] + [outcomes[child]], line))
    pred_outcomes = {frag.child.predicate: axes[-1] for frag, _, axes, _ in fragments}
    return fragments, aggregators, pred_outcomes


def _reorder(model: Model, item, path: Path) -> Fragment:
    """Permute table axes from the XML's outcome order to the model's value order."""
    frag, table, axes_from, line = item
    axes_to = [model.parent_values(frag, p) for p in frag.parents] + [model.values(frag.child.predicate)]
    for axis, (src, dst) in enumerate(zip(axes_from, axes_to)):
        if sorted(src) != sorted(dst):
            raise ModelSyntaxError(f"fragment {frag.child}: outcomes {list(src)} do not match the "
                                   f"declared values {list(dst)}", path, line)
        table = np.take(table, [src.index(v) for v in dst], axis=axis)
    rows = table.reshape(-1, table.shape[-1])
    sums = rows.sum(axis=1, keepdims=True)
    rows = np.where(sums > 0, rows / np.where(sums > 0, sums, 1), 1.0 / rows.shape[1])
    return Fragment(frag.child, frag.parents, tuple(tuple(float(x) for x in r) for r in rows))
