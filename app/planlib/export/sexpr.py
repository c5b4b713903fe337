"""An RPL/CRAM-like s-expression rendering of a plan, for people to read (not parsed back).

Goals read as RPL goal statements, ``(achieve (loc ?cup (a location (left-of ...))))``, control
structures as their RPL forms, process-module actions as ``(perform (an action ...))``.  Object
designators that have a ``ref`` and one content everywhere are bound once at the top with
``with-designators`` and referred to as ``?ref`` below, as in CRAM programs.
"""
from __future__ import annotations

import re
from collections import defaultdict

from app.importer.types import Quant
from app.planlib.designators import Designator, LocationDesig, Missing, ObjectDesig, Var, iter_values
from app.planlib.occasions import Achieve, GoalSpec, Occasion, Perceive, Perform
from app.planlib.plan import (ForEach, Goal, LikelyLet, Node, Par, Primitive, Seq, TryInOrder,
                              WithFailureHandling)
from app.planlib.tree import Plan
from app.planlib.vocab import relation_keyword

INDENT = "  "


class _Renderer:
    def __init__(self, plan: Plan, with_ids: bool) -> None:
        self.with_ids = with_ids
        seen: dict[str, set[ObjectDesig]] = defaultdict(set)
        for node in plan.nodes():
            for d in _designators_of(node):
                if isinstance(d, ObjectDesig) and d.ref:
                    seen[d.ref].add(d)
        self.bound = {ref: next(iter(ds)) for ref, ds in seen.items() if len(ds) == 1}

    def value(self, v: object) -> str:
        if isinstance(v, ObjectDesig) and v.ref in self.bound and self.bound[v.ref] == v:
            return f"?{v.ref}"
        if isinstance(v, Designator):
            head = {"a": "an" if v.kind[0] in "aeiou" else "a", "the": "the", "all": "all"}[v.quantifier]
            keyed = isinstance(v, LocationDesig)
            parts = [f"({relation_keyword(k) if keyed and k[0].islower() and any(c.isupper() for c in k) else k}"
                     f" {self.value(x)})" for k, x in v.props]
            return f"({head} {v.kind}{' ' if parts else ''}{' '.join(parts)})"
        if isinstance(v, Missing):
            return f"(:missing {v.role})"
        if isinstance(v, Var):
            return v.name
        if isinstance(v, Quant):
            return f"(quantity {v.value:g}{'-%g' % v.upper if v.upper is not None else ''} {v.unit})"
        if isinstance(v, tuple):
            return "(" + " ".join(self.value(x) for x in v) + ")"
        if isinstance(v, str):
            return v if v and not any(c in v for c in ' ()"') else '"' + v.replace('"', '\\"') + '"'
        if v is None:
            return "nil"
        if isinstance(v, bool):
            return "t" if v else "nil"
        return str(v)

    def occasion(self, occ: Occasion) -> str:
        args = [self.occasion(a) if isinstance(a, Occasion) else self.value(a) for a in occ.objects() if a is not None]
        name = re.sub(r"(?<!^)(?=[A-Z])", "-", occ.name).lower()
        return f"({name} {' '.join(args)})"

    def goal(self, spec: GoalSpec) -> str:
        if isinstance(spec, Achieve):
            return f"(achieve {self.occasion(spec.occasion)})"
        if isinstance(spec, Perceive):
            return f"(perceive {self.value(spec.obj)})"
        if isinstance(spec, Perform):
            return f"(perform {self.value(spec.action)})"
        return f"({spec.name.lower()})"

    def node(self, n: Node, depth: int) -> str:
        pad = INDENT * depth
        kids = [self.node(k, depth + 1) for k in n.children()]
        body = "".join("\n" + k for k in kids)
        if isinstance(n, Primitive):
            text = f"(perform {self.value(n.action_designator())})"
        elif isinstance(n, Goal):
            text = self.goal(n.goal)[:-1] + (body if kids else " (:no-method)") + ")"
        elif isinstance(n, (Seq, Par, TryInOrder)):
            text = f"({n.kind}{body})"
        elif isinstance(n, WithFailureHandling):
            opts = f"(:retries {n.retries}" + (f" :next-solution-of {self.value(n.advance)}" if n.advance else "") + ")"
            text = f"(with-failure-handling {opts}{body})"
        elif isinstance(n, ForEach):
            text = f"(for-each {self.value(n.vars)} {self.value(n.items)}{body})"
        elif isinstance(n, LikelyLet):
            spec = n.spec
            assert spec is not None
            binds = (" " + self.value(n.bindings)) if n.bindings is not None else ""
            text = f"(likely-let ({' '.join(spec.vars)}) (:query {self.value(spec.query)}){binds}{body})"
        else:
            text = f"({n.kind}{body})"
        if self.with_ids:
            text = f"(:tag {n.id} {text})"
        return pad + text


def _designators_of(node: Node) -> list[Designator]:
    out: list[Designator] = []
    values = [node.action_designator()] if isinstance(node, Primitive) else \
        [getattr(node.goal, f) for f in node.goal.__dataclass_fields__] if isinstance(node, Goal) else []
    for v in values:
        if isinstance(v, Occasion):
            v = v.objects()
        out.extend(d for d in iter_values(v) if isinstance(d, Designator))  # type: ignore[arg-type]
    return out


def to_sexpr(plan: Plan, *, with_ids: bool = False) -> str:
    """The plan as ``(def-top-level-plan <task> (params) (with-designators (...) body))``."""
    r = _Renderer(plan, with_ids)
    params = " ".join(p.name for p in plan.params)
    desigs = "\n".join(f"{INDENT * 3}({ref} {r.value(r.bound[ref].__class__(r.bound[ref].props, r.bound[ref].quantifier))})"
                       for ref in sorted(r.bound))
    body = r.node(plan.root, 2)
    return (f"(def-top-level-plan {plan.task or 'plan'} ({params})\n{INDENT}(with-designators (\n{desigs})\n"
            f"{body}))")
