"""First-order formulas of hard constraints and preconditions, in ProbCog's syntax.

Syntax: ``!`` not, ``^`` (or ``&``) and, ``v`` (or ``|``; so ``v`` is no variable name) or, ``=>``, ``<=>``, ``EXIST x,y (F)``,
``FORALL x (F)``, atoms ``pred(t1,...)`` (Boolean) or ``pred(t1,...)=Value``, and (in)equality of
terms ``x = y`` / ``x != y``. Lower-case identifiers are variables, the rest constants. A formula is
grounded by :func:`simplify` (evidence and equalities folded in) and compiled to a truth table over its
remaining ground atoms by :func:`truth_table`: that table is the CPT of a deterministic node.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from itertools import product
from typing import Callable, Union

import numpy as np

from app.probcog.errors import ModelError, ModelSyntaxError


@dataclass(frozen=True)
class Lit:
    predicate: str
    args: tuple[str, ...]
    value: str = "True"


@dataclass(frozen=True)
class Eq:
    left: str
    right: str


@dataclass(frozen=True)
class Not:
    arg: "Formula"


@dataclass(frozen=True)
class And:
    args: tuple["Formula", ...]


@dataclass(frozen=True)
class Or:
    args: tuple["Formula", ...]


@dataclass(frozen=True)
class Implies:
    left: "Formula"
    right: "Formula"


@dataclass(frozen=True)
class Iff:
    left: "Formula"
    right: "Formula"


@dataclass(frozen=True)
class Quant:
    kind: str  # "EXIST" | "FORALL"
    variables: tuple[str, ...]
    body: "Formula"


Formula = Union[Lit, Eq, Not, And, Or, Implies, Iff, Quant]

_TOKEN = re.compile(r"\s*(<=>|=>|!=|[()!^&|,=]|[A-Za-z0-9_\-\.\"']+)")


def is_variable(term: str) -> bool:
    return term[:1].islower() and term.isidentifier()


class _Parser:
    def __init__(self, text: str, path, line: int):
        self.path, self.line = path, line
        self.tokens: list[str] = []
        pos = 0
        stripped = text.rstrip().rstrip(".")
        while pos < len(stripped):
            m = _TOKEN.match(stripped, pos)
            if not m or not m.group(1):
                if stripped[pos:].strip() == "":
                    break
                self.error(f"unexpected character {stripped[pos:].strip()[0]!r}")
            self.tokens.append(m.group(1).strip("\"'"))
            pos = m.end()
        self.i = 0

    def error(self, message: str):
        raise ModelSyntaxError(message, self.path, self.line)

    def peek(self) -> str | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self, expected: str | None = None) -> str:
        tok = self.peek()
        if tok is None:
            self.error(f"unexpected end of formula{f', expected {expected!r}' if expected else ''}")
        if expected is not None and tok != expected:
            self.error(f"expected {expected!r}, found {tok!r}")
        self.i += 1
        return tok

    def parse(self) -> Formula:
        if not self.tokens:
            self.error("empty formula")
        f = self.iff()
        if self.peek() is not None:
            self.error(f"unexpected {self.peek()!r}")
        return f

    def iff(self) -> Formula:
        left = self.implies()
        while self.peek() == "<=>":
            self.take()
            left = Iff(left, self.implies())
        return left

    def implies(self) -> Formula:
        left = self.disj()
        if self.peek() == "=>":
            self.take()
            return Implies(left, self.implies())
        return left

    def disj(self) -> Formula:
        items = [self.conj()]
        while self.peek() in ("v", "|"):
            self.take()
            items.append(self.conj())
        return items[0] if len(items) == 1 else Or(tuple(items))

    def conj(self) -> Formula:
        items = [self.unary()]
        while self.peek() in ("^", "&"):
            self.take()
            items.append(self.unary())
        return items[0] if len(items) == 1 else And(tuple(items))

    def unary(self) -> Formula:
        tok = self.peek()
        if tok == "!":
            self.take()
            return Not(self.unary())
        if tok == "(":
            self.take()
            f = self.iff()
            self.take(")")
            return f
        if tok in ("EXIST", "FORALL"):
            self.take()
            variables = [self.take()]
            while self.peek() == ",":
                self.take()
                variables.append(self.take())
            for v in variables:
                if not is_variable(v):
                    self.error(f"{tok} needs variables, found {v!r}")
            self.take("(")
            body = self.iff()
            self.take(")")
            return Quant(tok, tuple(variables), body)
        return self.atom()

    def atom(self) -> Formula:
        name = self.take()
        if not re.fullmatch(r"[A-Za-z_][\w\-]*", name):
            self.error(f"expected an atom or a term, found {name!r}")
        if self.peek() == "(":
            self.take()
            args = [self.take()]
            while self.peek() == ",":
                self.take()
                args.append(self.take())
            self.take(")")
            if self.peek() == "=":
                self.take()
                return Lit(name, tuple(args), self.take())
            return Lit(name, tuple(args))
        if self.peek() in ("=", "!="):
            op = self.take()
            eq = Eq(name, self.take())
            return eq if op == "=" else Not(eq)
        self.error(f"expected '(' or '=' after {name!r}")


def parse_formula(text: str, path=None, line: int | None = None) -> Formula:
    """Parse one formula (a trailing ``.`` is allowed); syntax errors name ``path`` and ``line``."""
    return _Parser(text, path, line).parse()


def free_variables(f: Formula, bound: frozenset = frozenset()) -> list[str]:
    out: list[str] = []

    def visit(g: Formula, b: frozenset):
        if isinstance(g, Lit):
            terms = g.args
        elif isinstance(g, Eq):
            terms = (g.left, g.right)
        elif isinstance(g, Quant):
            visit(g.body, b | set(g.variables))
            return
        else:
            for sub in _children(g):
                visit(sub, b)
            return
        for t in terms:
            if is_variable(t) and t not in b and t not in out:
                out.append(t)

    visit(f, bound)
    return out


def subformulas(f: Formula):
    """``f`` and every formula inside it."""
    yield f
    for sub in _children(f):
        yield from subformulas(sub)


def _children(f: Formula) -> tuple[Formula, ...]:
    if isinstance(f, Not):
        return (f.arg,)
    if isinstance(f, (And, Or)):
        return f.args
    if isinstance(f, (Implies, Iff)):
        return (f.left, f.right)
    if isinstance(f, Quant):
        return (f.body,)
    return ()


def variable_types(f: Formula, arg_types: Callable[[str], tuple[str, ...]]) -> dict[str, str]:
    """Type of every variable from the argument positions it fills; ``x = y`` shares types."""
    types: dict[str, str] = {}
    eqs: list[Eq] = []

    def visit(g: Formula):
        if isinstance(g, Lit):
            sig = arg_types(g.predicate)
            if len(sig) != len(g.args):
                raise ModelError(f"{g.predicate} takes {len(sig)} arguments, given {len(g.args)}")
            for t, typ in zip(g.args, sig):
                if is_variable(t) and types.setdefault(t, typ) != typ:
                    raise ModelError(f"variable {t!r} used with types {types[t]} and {typ}")
        elif isinstance(g, Eq):
            eqs.append(g)
        for sub in _children(g):
            visit(sub)

    visit(f)
    for _ in range(len(eqs) + 1):
        for e in eqs:
            for a, b in ((e.left, e.right), (e.right, e.left)):
                if is_variable(a) and a not in types and b in types:
                    types[a] = types[b]
    return types


GroundResult = Union[bool, Formula]


def simplify(f: Formula, binding: dict[str, str], domain: Callable[[str], tuple[str, ...]],
             known: Callable[[str, tuple[str, ...]], str | None]) -> GroundResult:
    """Ground ``f`` under ``binding``; quantifiers expand over ``domain(variable)``; atoms whose
    value ``known`` returns are folded in. Returns True, False or a ground formula."""
    if isinstance(f, Lit):
        args = tuple(binding.get(a, a) for a in f.args)
        value = known(f.predicate, args)
        if value is not None:
            return value == f.value
        return Lit(f.predicate, args, f.value)
    if isinstance(f, Eq):
        return binding.get(f.left, f.left) == binding.get(f.right, f.right)
    if isinstance(f, Not):
        a = simplify(f.arg, binding, domain, known)
        return (not a) if isinstance(a, bool) else Not(a)
    if isinstance(f, (And, Or)):
        absorbing = isinstance(f, Or)  # True absorbs a disjunction, False a conjunction
        parts = []
        for sub in f.args:
            a = simplify(sub, binding, domain, known)
            if a is absorbing:
                return absorbing
            if a is not (not absorbing):
                parts.append(a)
        if not parts:
            return not absorbing
        return parts[0] if len(parts) == 1 else type(f)(tuple(parts))
    if isinstance(f, Implies):
        return simplify(Or((Not(f.left), f.right)), binding, domain, known)
    if isinstance(f, Iff):
        a = simplify(f.left, binding, domain, known)
        b = simplify(f.right, binding, domain, known)
        if isinstance(a, bool) and isinstance(b, bool):
            return a == b
        if isinstance(a, bool):
            return b if a else simplify(Not(f.right), binding, domain, known)
        if isinstance(b, bool):
            return a if b else simplify(Not(f.left), binding, domain, known)
        return Iff(a, b)
    if isinstance(f, Quant):
        cls = Or if f.kind == "EXIST" else And
        branches = []
        for consts in product(*(domain(v) for v in f.variables)):
            branches.append(dict(binding, **dict(zip(f.variables, consts))))
        return simplify(cls(tuple(_Bound(f.body, b) for b in branches)), {}, domain, known) \
            if branches else f.kind == "FORALL"
    if isinstance(f, _Bound):
        return simplify(f.formula, f.binding, domain, known)
    raise TypeError(f"not a formula: {f!r}")


@dataclass(frozen=True, eq=False)
class _Bound:
    """A sub-formula carrying its own binding (quantifier expansion)."""
    formula: Formula
    binding: dict


def ground_atoms(f: Formula) -> list[tuple[str, tuple[str, ...]]]:
    """The distinct ground atoms of a ground formula, in order of first occurrence."""
    out: list[tuple[str, tuple[str, ...]]] = []

    def visit(g: Formula):
        if isinstance(g, Lit):
            key = (g.predicate, g.args)
            if key not in out:
                out.append(key)
        for sub in _children(g):
            visit(sub)

    visit(f)
    return out


def truth_table(f: Formula, atoms: list[tuple[str, tuple[str, ...]]],
                values: Callable[[str], tuple[str, ...]]) -> np.ndarray:
    """Boolean array indexed by the value indices of ``atoms``: True where ``f`` holds."""
    cards = [len(values(p)) for p, _ in atoms]
    axes = {a: np.arange(c).reshape([c if j == i else 1 for j in range(len(cards))])
            for i, (a, c) in enumerate(zip(atoms, cards))}

    def ev(g: Formula):
        if isinstance(g, Lit):
            return axes[(g.predicate, g.args)] == values(g.predicate).index(g.value)
        if isinstance(g, Not):
            return ~ev(g.arg)
        if isinstance(g, And):
            out = ev(g.args[0])
            for sub in g.args[1:]:
                out = out & ev(sub)
            return out
        if isinstance(g, Or):
            out = ev(g.args[0])
            for sub in g.args[1:]:
                out = out | ev(sub)
            return out
        if isinstance(g, Iff):
            return ev(g.left) == ev(g.right)
        raise TypeError(f"not a ground formula: {g!r}")

    return np.broadcast_to(ev(f), cards).copy()


def to_text(f: Formula) -> str:
    """Print a formula back in the syntax :func:`parse_formula` reads."""
    if isinstance(f, Lit):
        s = f"{f.predicate}({','.join(f.args)})"
        return s if f.value == "True" else f"{s}={f.value}"
    if isinstance(f, Eq):
        return f"{f.left} = {f.right}"
    if isinstance(f, Not):
        if isinstance(f.arg, Eq):
            return f"{f.arg.left} != {f.arg.right}"
        return f"!({to_text(f.arg)})"
    if isinstance(f, And):
        return " ^ ".join(f"({to_text(a)})" for a in f.args)
    if isinstance(f, Or):
        return " v ".join(f"({to_text(a)})" for a in f.args)
    if isinstance(f, Implies):
        return f"({to_text(f.left)}) => ({to_text(f.right)})"
    if isinstance(f, Iff):
        return f"({to_text(f.left)}) <=> ({to_text(f.right)})"
    if isinstance(f, Quant):
        return f"{f.kind} {','.join(f.variables)} ({to_text(f.body)})"
    raise TypeError(f"not a formula: {f!r}")
