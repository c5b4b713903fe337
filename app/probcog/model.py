"""Typed specification of a Bayesian logic network (BLN), independent of any file format.

A BLN (Jain et al.; paper 001, section 5.2) is a set of conditional-probability *fragments*, templates
that apply to every ground atom of a predicate, plus hard first-order *constraints*. Grounding it for a
set of constants gives a mixed network (``app.probcog.ground``). A fragment's parents are atoms over
the child's logical variables, or a bare logical variable (a *parameter* such as the seat ``pl``), which
makes the table depend on which constant the variable is bound to.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property
from typing import Union

import numpy as np

from app.probcog.errors import ModelError
from app.probcog.logic import Formula, Lit, subformulas, variable_types as formula_types

BOOLEAN = "Boolean"
TRUE, FALSE = "True", "False"
BOOL_VALUES: tuple[str, ...] = (TRUE, FALSE)


@dataclass(frozen=True)
class Domain:
    """A type: ``values`` are its guaranteed constants (object types) or its value set (value types)."""
    name: str
    values: tuple[str, ...] = ()


@dataclass(frozen=True)
class Predicate:
    """``range`` is ``Boolean`` or a domain name. Logical predicates are always given (closed world)
    and only used in preconditions and constraints; they have no fragment."""
    name: str
    arg_types: tuple[str, ...]
    range: str = BOOLEAN
    logical: bool = False


@dataclass(frozen=True)
class Atom:
    predicate: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.predicate}({','.join(self.args)})"


Parent = Union[Atom, str]  # str: a parameter variable of the child atom


@dataclass(frozen=True)
class Fragment:
    """P(child | parents). ``table`` has one row per parent configuration (C order: the last parent
    varies fastest; parent values in the order of their range), each row a distribution over the
    child's range. ``table`` is None in a structure-only spec that learning fills in."""
    child: Atom
    parents: tuple[Parent, ...] = ()
    table: tuple[tuple[float, ...], ...] | None = None
    precondition: Formula | None = None


@dataclass(frozen=True)
class Aggregator:
    """A functional fragment: ``child`` = function(parent for every binding of ``over``), e.g.
    ProbCog's ``=OR:usesAnyIn(p,u,m)|g`` is usesAnyIn(p,u,m) = OR_g usesAnyForIn(p,u,g,m)."""
    child: Atom
    function: str
    over: tuple[str, ...]
    parent: Atom


@dataclass(frozen=True)
class Constraint:
    """A hard first-order constraint; free variables are universally quantified."""
    formula: Formula
    text: str


@dataclass(frozen=True)
class Model:
    name: str
    domains: tuple[Domain, ...]
    predicates: tuple[Predicate, ...]
    fragments: tuple[Fragment, ...] = ()
    aggregators: tuple[Aggregator, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    description: str = ""

    # --- lookups --------------------------------------------------------------------------------
    @cached_property
    def domain_map(self) -> dict[str, Domain]:
        return {d.name: d for d in self.domains}

    @cached_property
    def predicate_map(self) -> dict[str, Predicate]:
        return {p.name: p for p in self.predicates}

    def predicate(self, name: str) -> Predicate:
        try:
            return self.predicate_map[name]
        except KeyError:
            raise ModelError(f"unknown predicate {name!r}") from None

    def values(self, predicate: str) -> tuple[str, ...]:
        """The range of a predicate as a tuple of value names."""
        rng = self.predicate(predicate).range
        if rng == BOOLEAN:
            return BOOL_VALUES
        if rng not in self.domain_map:
            raise ModelError(f"predicate {predicate!r} has unknown range {rng!r}")
        return self.domain_map[rng].values

    @cached_property
    def _by_predicate(self) -> tuple[dict, dict]:
        frags: dict[str, tuple[Fragment, ...]] = {}
        for f in self.fragments:
            frags[f.child.predicate] = frags.get(f.child.predicate, ()) + (f,)
        aggs: dict[str, Aggregator] = {}
        for a in self.aggregators:
            aggs.setdefault(a.child.predicate, a)
        return frags, aggs

    def fragments_for(self, predicate: str) -> tuple[Fragment, ...]:
        return self._by_predicate[0].get(predicate, ())

    def aggregator_for(self, predicate: str) -> Aggregator | None:
        return self._by_predicate[1].get(predicate)

    @cached_property
    def _types_cache(self) -> dict[int, tuple]:
        return {}

    def variable_types(self, fragment: Fragment | Aggregator) -> dict[str, str]:
        """The type of every logical variable of a fragment, from the argument positions it fills."""
        hit = self._types_cache.get(id(fragment))
        if hit is not None and hit[0] is fragment:
            return hit[1]
        types = self._variable_types(fragment)
        self._types_cache[id(fragment)] = (fragment, types)
        return types

    @cached_property
    def _tables_cache(self) -> dict[int, tuple]:
        return {}

    def table_array(self, fragment: Fragment) -> np.ndarray:
        """The fragment's table as a read-only array shaped (parent cards..., child card), converted
        once per model: grounding needs it for every query, and turning the 8,424 rows of the meals
        model's usesAnyForIn table into an array costs about 3 ms each time."""
        hit = self._tables_cache.get(id(fragment))
        if hit is not None and hit[0] is fragment:
            return hit[1]
        cards = [len(self.parent_values(fragment, p)) for p in fragment.parents]
        table = np.asarray(fragment.table, dtype=float).reshape(cards + [len(self.values(fragment.child.predicate))])
        table.setflags(write=False)
        self._tables_cache[id(fragment)] = (fragment, table)
        return table

    def _variable_types(self, fragment: Fragment | Aggregator) -> dict[str, str]:
        atoms = [fragment.child] + ([fragment.parent] if isinstance(fragment, Aggregator)
                                    else [p for p in fragment.parents if isinstance(p, Atom)])
        types: dict[str, str] = {}
        for atom in atoms:
            pred = self.predicate(atom.predicate)
            if len(atom.args) != len(pred.arg_types):
                raise ModelError(f"{atom}: {atom.predicate} takes {len(pred.arg_types)} arguments")
            for var, typ in zip(atom.args, pred.arg_types):
                if types.setdefault(var, typ) != typ:
                    raise ModelError(f"variable {var!r} used with types {types[var]} and {typ}")
        return types

    def parent_values(self, fragment: Fragment, parent: Parent) -> tuple[str, ...]:
        if isinstance(parent, Atom):
            return self.values(parent.predicate)
        typ = self.variable_types(fragment).get(parent)
        if typ not in self.domain_map:
            raise ModelError(f"fragment {fragment.child}: parameter {parent!r} has unknown type {typ!r}")
        return self.domain_map[typ].values

    def with_tables(self, tables: dict[int, tuple[tuple[float, ...], ...]]) -> "Model":
        frags = tuple(replace(f, table=tables.get(i, f.table)) for i, f in enumerate(self.fragments))
        return replace(self, fragments=frags)

    def with_domain(self, name: str, values: tuple[str, ...]) -> "Model":
        """The model with domain ``name`` extended to ``values``. Rows of parameter parents that take
        a new value get the uniform default of unseen parent configurations."""
        old = self.domain_map[name].values
        if any(v not in values for v in old):
            raise ModelError(f"with_domain may only add constants to {name}")
        domains = tuple(replace(d, values=tuple(values)) if d.name == name else d for d in self.domains)
        new_model = replace(self, domains=domains)
        frags = []
        for f in self.fragments:
            if f.table is None:
                frags.append(f)
                continue
            old_cards = [len(self.parent_values(f, p)) for p in f.parents]
            old_vals = [self.parent_values(f, p) for p in f.parents]
            new_vals = [new_model.parent_values(f, p) for p in f.parents]
            width = len(new_model.values(f.child.predicate))
            rows = []
            for cfg in _configs([len(v) for v in new_vals]):
                names = [new_vals[k][i] for k, i in enumerate(cfg)]
                if all(n in old_vals[k] for k, n in enumerate(names)):
                    idx = 0
                    for k, n in enumerate(names):
                        idx = idx * old_cards[k] + old_vals[k].index(n)
                    rows.append(f.table[idx])
                else:
                    rows.append(tuple([1.0 / width] * width))
            frags.append(replace(f, table=tuple(rows)))
        return replace(new_model, fragments=tuple(frags))


def _configs(cards: list[int]):
    """All parent configurations in C order (last varies fastest)."""
    if not cards:
        yield ()
        return
    for head in range(cards[0]):
        for tail in _configs(cards[1:]):
            yield (head,) + tail


def validate(model: Model) -> Model:
    """Check types, arities and table shapes; raise :class:`ModelError` naming the culprit."""
    for p in model.predicates:
        for t in p.arg_types:
            if t not in model.domain_map:
                raise ModelError(f"predicate {p.name}: unknown argument type {t!r}")
        model.values(p.name)
    for f in model.fragments:
        model.variable_types(f)  # arities and consistent variable types
        if model.predicate(f.child.predicate).logical:
            raise ModelError(f"fragment for logical predicate {f.child.predicate}")
        for par in f.parents:
            if isinstance(par, str) and par not in f.child.args:
                raise ModelError(f"fragment {f.child}: parameter {par!r} is not a variable of the child")
            if isinstance(par, Atom) and not set(par.args) <= set(f.child.args):
                raise ModelError(f"fragment {f.child}: parent {par} has variables the child lacks")
        if f.table is not None:
            rows = 1
            for par in f.parents:
                rows *= len(model.parent_values(f, par))
            width = len(model.values(f.child.predicate))
            if len(f.table) != rows or any(len(r) != width for r in f.table):
                raise ModelError(f"fragment {f.child}: table must be {rows} rows of {width} values "
                                 f"(given {len(f.table)} rows)")
    for a in model.aggregators:
        model.variable_types(a)
        if a.function not in ("OR", "AND"):
            raise ModelError(f"aggregator {a.child}: unknown function {a.function!r}")
        if model.predicate(a.child.predicate).range != BOOLEAN or model.predicate(a.parent.predicate).range != BOOLEAN:
            raise ModelError(f"aggregator {a.child}: OR/AND need Boolean predicates")
    for c in model.constraints + tuple((None, f.precondition) for f in model.fragments if f.precondition):
        text, formula = (c.text, c.formula) if isinstance(c, Constraint) else ("precondition", c[1])
        try:
            formula_types(formula, lambda name: model.predicate(name).arg_types)
            for lit in (g for g in subformulas(formula) if isinstance(g, Lit)):
                if lit.value not in model.values(lit.predicate):
                    raise ModelError(f"{lit.value!r} is not a value of {lit.predicate}")
        except ModelError as exc:
            raise ModelError(f"constraint {text!r}: {exc}") from None
    for p in model.predicates:
        if p.logical:
            continue
        n = len(model.fragments_for(p.name)) + (model.aggregator_for(p.name) is not None)
        if n == 0:
            raise ModelError(f"random predicate {p.name} has no fragment")
    return model
