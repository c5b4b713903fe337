"""cogito's own BLN format: one readable YAML file (read with :func:`read_model`, written with
:func:`write_model`). Errors name the file and the line.

    format: cogito-bln/1
    name: table_setting
    domains:            # a type and its guaranteed constants ([] = constants come from the evidence)
      person: []
      seat: [Seat0, Seat1, Seat2, Seat3]
    predicates:         # range defaults to Boolean; logical: true = always given, no fragment
      takesPartIn: {args: [person, meal]}
      mealT: {args: [meal], range: mealType}
    fragments:          # P(child | parents); a bare variable parent (pl) is a parameter
      - child: sitsAtIn(p, pl, m)
        parents: ["name(p)", pl, "takesPartIn(p, m)"]   # quote atoms: YAML splits [...] at commas
        table:          # "parent values": distribution over the child's range (True, False)
          "Anna, Seat0, True": [0.1, 0.9]
      - child: mealT(m)
        table: [0.4, 0.3, 0.3]      # no parents: one distribution
    aggregators:        # child = OR over `over` of parent
      - {child: "usesAnyIn(p, u, m)", function: OR, over: [f], parent: "usesAnyForIn(p, u, f, m)"}
    constraints:        # hard first-order constraints, ProbCog syntax (app.probcog.logic)
      - "sitsAtIn(p, pl, m) ^ sitsAtIn(p2, pl, m) => p = p2"
"""
from __future__ import annotations

import re
from pathlib import Path

import yaml

from app.probcog.errors import ModelError, ModelSyntaxError
from app.probcog.logic import parse_formula, to_text
from app.probcog.model import (BOOLEAN, Aggregator, Atom, Constraint, Domain, Fragment, Model,
                               Predicate, _configs, validate)

FORMAT = "cogito-bln/1"
_ATOM = re.compile(r"^\s*([A-Za-z_]\w*)\s*\(([^()]*)\)\s*$")


class _Map(dict):
    line: int = 0
    key_lines: dict


class _Loader(yaml.SafeLoader):
    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):  # aliases can blow a small file up exponentially
            mark = self.peek_event().start_mark
            raise yaml.YAMLError(f"YAML aliases are not allowed in a model (line {mark.line + 1})")
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):
        out = _Map(super().construct_mapping(node, deep=True))
        out.line = node.start_mark.line + 1
        out.key_lines = {self.construct_object(k, deep=True): k.start_mark.line + 1 for k, _ in node.value}
        return out


    def construct_sequence(self, node, deep=False):
        out = _Seq(super().construct_sequence(node, deep=True))
        out.item_lines = [item.start_mark.line + 1 for item in node.value]
        return out


class _Seq(list):
    item_lines: list


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _Loader.construct_mapping)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _Loader.construct_sequence)


def _atom(text, path, line) -> Atom:
    m = _ATOM.match(str(text))
    if not m:
        hint = " -- quote atoms inside [...] lists: YAML splits them at commas" if "(" in str(text) else ""
        raise ModelSyntaxError(f"not an atom: {text!r} (expected pred(x, y)){hint}", path, line)
    return Atom(m.group(1), tuple(a.strip() for a in m.group(2).split(",") if a.strip()))


def loads_model(text: str, path: str | Path = "<model>") -> Model:
    try:
        data = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise ModelSyntaxError(f"YAML: {getattr(exc, 'problem', None) or exc}", path,
                               mark.line + 1 if mark else None) from None
    if not isinstance(data, dict):
        raise ModelSyntaxError("a model file is a YAML mapping", path, 1)
    if data.get("format") != FORMAT:
        raise ModelSyntaxError(f"expected 'format: {FORMAT}'", path, getattr(data, "key_lines", {}).get("format", 1))
    lines = data.key_lines

    def section(key, kind):
        val = data.get(key, kind())
        if not isinstance(val, kind):
            raise ModelSyntaxError(f"'{key}' must be a {'mapping' if kind is dict else 'list'}", path, lines.get(key))
        return val

    domains = []
    for name, values in section("domains", dict).items():
        if not isinstance(values, list):
            raise ModelSyntaxError(f"domain {name}: a list of constants", path, data["domains"].key_lines[name])
        domains.append(Domain(str(name), tuple(str(v) for v in values)))
    preds = []
    for name, spec in section("predicates", dict).items():
        line = data["predicates"].key_lines[name]
        if not isinstance(spec, dict) or "args" not in spec:
            raise ModelSyntaxError(f"predicate {name}: expected {{args: [...], range: ...}}", path, line)
        unknown = set(spec) - {"args", "range", "logical"}
        if unknown:
            raise ModelSyntaxError(f"predicate {name}: unknown keys {sorted(unknown)}", path, line)
        preds.append(Predicate(str(name), tuple(str(a) for a in spec["args"]), str(spec.get("range", BOOLEAN)),
                               bool(spec.get("logical", False))))
    model = Model(str(data.get("name", Path(str(path)).stem)), tuple(domains), tuple(preds),
                  description=str(data.get("description", "")))
    frags = []
    for entry in section("fragments", list):
        line = getattr(entry, "line", None)
        if not isinstance(entry, dict) or "child" not in entry:
            raise ModelSyntaxError("a fragment is a mapping with 'child'", path, line)
        child = _atom(entry["child"], path, line)
        parents = tuple(_atom(p, path, line) if "(" in str(p) else str(p).strip() for p in entry.get("parents", []))
        pre = entry.get("precondition")
        frag = Fragment(child, parents, None, parse_formula(str(pre), path, line) if pre else None)
        if "table" in entry:
            frag = Fragment(child, parents, _table(model, frag, entry["table"], path, line), frag.precondition)
        frags.append(frag)
    aggs = []
    for entry in section("aggregators", list):
        line = getattr(entry, "line", None)
        try:
            aggs.append(Aggregator(_atom(entry["child"], path, line), str(entry.get("function", "OR")),
                                   tuple(str(v) for v in entry["over"]), _atom(entry["parent"], path, line)))
        except (KeyError, TypeError):
            raise ModelSyntaxError("an aggregator needs child, over and parent", path, line) from None
    cons = []
    entries = section("constraints", list)
    for c, line in zip(entries, getattr(entries, "item_lines", [None] * len(entries))):
        cons.append(Constraint(parse_formula(str(c), path, line), str(c)))
    model = Model(model.name, model.domains, model.predicates, tuple(frags), tuple(aggs), tuple(cons),
                  model.description)
    try:
        return validate(model)
    except ModelError as exc:
        raise ModelError(f"{path}: {exc}") from None


def _table(model: Model, frag: Fragment, raw, path, line):
    try:
        parent_vals = [model.parent_values(frag, p) for p in frag.parents]
        width = len(model.values(frag.child.predicate))
    except ModelError as exc:
        raise ModelSyntaxError(str(exc), path, line) from None
    if not frag.parents:
        if not isinstance(raw, list) or len(raw) != width:
            raise ModelSyntaxError(f"{frag.child}: table must be a list of {width} numbers", path, line)
        return (tuple(float(x) for x in raw),)
    if not isinstance(raw, dict):
        raise ModelSyntaxError(f"{frag.child}: table must map 'parent values' to distributions", path, line)
    rows = {}
    for key, dist in raw.items():
        row_line = getattr(raw, "key_lines", {}).get(key, line)
        names = tuple(s.strip() for s in str(key).split(","))
        if len(names) != len(parent_vals) or any(n not in v for n, v in zip(names, parent_vals)):
            raise ModelSyntaxError(f"{frag.child}: bad table row {key!r} (parents "
                                   f"{', '.join(map(str, frag.parents))})", path, row_line)
        if not isinstance(dist, list) or len(dist) != width or not all(isinstance(x, (int, float)) for x in dist):
            raise ModelSyntaxError(f"{frag.child}: row {key!r} must be {width} numbers", path, row_line)
        rows[names] = tuple(float(x) for x in dist)
    out = []
    for cfg in _configs([len(v) for v in parent_vals]):
        names = tuple(parent_vals[k][i] for k, i in enumerate(cfg))
        out.append(rows.get(names, tuple([1.0 / width] * width)))  # missing row: uniform default
    return tuple(out)


def read_model(path: str | Path) -> Model:
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelSyntaxError(f"cannot read: {exc.strerror}", p) from None
    return loads_model(text, p)


def dumps_model(model: Model, digits: int = 6) -> str:
    """The model as cogito-bln YAML text (probabilities rounded to ``digits`` decimals)."""
    data = {"format": FORMAT, "name": model.name}
    if model.description:
        data["description"] = model.description
    data["domains"] = {d.name: list(d.values) for d in model.domains}
    data["predicates"] = {}
    for p in model.predicates:
        spec = {"args": list(p.arg_types)}
        if p.range != BOOLEAN:
            spec["range"] = p.range
        if p.logical:
            spec["logical"] = True
        data["predicates"][p.name] = spec
    data["fragments"] = []
    for f in model.fragments:
        entry = {"child": str(f.child).replace(",", ", ")}
        if f.parents:
            entry["parents"] = [str(p).replace(",", ", ") for p in f.parents]
        if f.precondition is not None:
            entry["precondition"] = to_text(f.precondition)
        if f.table is not None:
            if not f.parents:
                entry["table"] = [round(x, digits) for x in f.table[0]]
            else:
                vals = [model.parent_values(f, p) for p in f.parents]
                entry["table"] = {", ".join(vals[k][i] for k, i in enumerate(cfg)): [round(x, digits) for x in row]
                                  for cfg, row in zip(_configs([len(v) for v in vals]), f.table)}
        data["fragments"].append(entry)
    if model.aggregators:
        data["aggregators"] = [{"child": str(a.child), "function": a.function, "over": list(a.over),
                                "parent": str(a.parent)} for a in model.aggregators]
    if model.constraints:
        data["constraints"] = [c.text for c in model.constraints]
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=110, allow_unicode=True)


def write_model(model: Model, path: str | Path, header: str = "") -> None:
    text = dumps_model(model)
    if header:
        text = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines()) + text
    Path(path).write_text(text, encoding="utf-8")
