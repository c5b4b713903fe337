"""Grounding designators with reasoning rules (paper 003 §II.B-III).

Several rules may answer the same query.  A rule is registered for a designator kind and a
property pattern (keys that must be present, exact values, an optional predicate) with a
priority; :meth:`RuleRegistry.resolve` tries the applicable rules in order (highest priority
first, then registration order), each a *generator* of solutions, lazily.  A
:class:`Resolution` is CRAM's ``reference`` / ``next-solution``: the plan interpreter takes the
current solution, and when the action it parameterized fails, asks for the next one -- from the
same rule while it has more, then from the next rule -- until the retries are used up.

The projection registers its geometric rules (``(a location (toTheLeftOf ...))`` -> poses) into
a registry made by ``app.planlib.rules.builtin_registry()``; the belief state is opaque here,
rules may ask it what :class:`Belief` lists (and anything more their author knows it has).
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from app.planlib.designators import DESIGNATOR_TYPES, Designator, Value
from app.planlib.errors import DesignatorError, NoSolution


@runtime_checkable
class Belief(Protocol):
    """What a reasoning rule may ask of the robot's belief state."""

    def objects(self) -> Iterable[str]:
        """Ids of the objects the robot knows of."""
        ...

    def object_type(self, obj: str) -> str | None:
        """The ontology class of an object ("DrinkingMug")."""
        ...

    def object_properties(self, obj: str) -> Mapping[str, object]:
        """Symbolic properties of an object (color, location names, "in": "cupboard1", ...)."""
        ...

    def is_a(self, cls: str, superclass: str) -> bool:
        """Ontology subsumption, reflexive."""
        ...

    def free_arms(self) -> Sequence[str]:
        """Arms that hold nothing now, preferred first."""
        ...

    def anchored(self, ref: str) -> object | None:
        """What a designator ``ref`` is currently bound to (a perceived object id), if anything."""
        ...


RuleFn = Callable[[Designator, Belief], Iterable[Any]]


@dataclass(frozen=True)
class Rule:
    """One way of answering a designator query; ``fn`` yields solutions (possibly none)."""

    name: str
    kind: str
    fn: RuleFn
    requires: frozenset[str] = frozenset()
    values: tuple[tuple[str, Value], ...] = ()
    when: Callable[[Designator], bool] | None = None
    priority: int = 0

    def applies(self, designator: Designator) -> bool:
        if designator.kind != self.kind:
            return False
        if not all(designator.has(k) for k in self.requires):
            return False
        if not all(v in designator.all(k) for k, v in self.values):
            return False
        return self.when is None or bool(self.when(designator))


@dataclass(frozen=True)
class Solution:
    """A solution and the rule that produced it (the projection logs both)."""

    value: Any
    rule: str
    designator: Designator


class RuleRegistry:
    """An ordered set of reasoning rules."""

    def __init__(self, rules: Iterable[Rule] = ()) -> None:
        self._rules: list[Rule] = []
        for r in rules:
            self.add(r)

    def add(self, rule: Rule) -> Rule:
        if rule.kind not in DESIGNATOR_TYPES:
            raise DesignatorError(f"rule {rule.name!r}: unknown designator kind {rule.kind!r} "
                                  f"(one of {sorted(DESIGNATOR_TYPES)})")
        if any(r.name == rule.name for r in self._rules):
            raise DesignatorError(f"a rule named {rule.name!r} is already registered")
        self._rules.append(rule)
        return rule

    def rule(self, kind: str, *, requires: Iterable[str] = (), values: Mapping[str, Value] | None = None,
             when: Callable[[Designator], bool] | None = None, priority: int = 0,
             name: str | None = None) -> Callable[[RuleFn], RuleFn]:
        """Decorator: ``@registry.rule("location", values={"to": "reach"}, priority=10)``."""
        def register(fn: RuleFn) -> RuleFn:
            self.add(Rule(name or fn.__name__, kind, fn, frozenset(requires),
                          tuple((values or {}).items()), when, priority))
            return fn
        return register

    def remove(self, name: str) -> None:
        self._rules = [r for r in self._rules if r.name != name]

    def copy(self) -> "RuleRegistry":
        return RuleRegistry(self._rules)

    def __iter__(self) -> Iterator[Rule]:
        return iter(self._rules)

    def __len__(self) -> int:
        return len(self._rules)

    def rules_for(self, designator: Designator) -> list[Rule]:
        """Applicable rules, in the order they are tried (stable sort on descending priority)."""
        return sorted((r for r in self._rules if r.applies(designator)), key=lambda r: -r.priority)

    def resolve(self, designator: Designator, belief: Belief) -> Iterator[Solution]:
        """All solutions, lazily: every solution of the first rule, then of the next, ..."""
        for rule in self.rules_for(designator):
            for value in rule.fn(designator, belief):
                yield Solution(value, rule.name, designator)

    def reference(self, designator: Designator, belief: Belief, *, unique: bool = True) -> "Resolution":
        """A cursor at the first solution (CRAM ``reference``); see :class:`Resolution`."""
        return Resolution(self, designator, belief, unique=unique)


class Resolution:
    """The solutions of one designator, consumed one at a time (CRAM ``next-solution``).

    With ``unique`` (default) a value another rule already proposed is skipped, so a retry
    never repeats a parameterization that just failed."""

    def __init__(self, registry: RuleRegistry, designator: Designator, belief: Belief,
                 *, unique: bool = True) -> None:
        self.designator = designator
        self._solutions = registry.resolve(designator, belief)
        self._seen: list[Any] = []
        self._unique = unique
        self._current: Solution | None = None
        self._started = False
        self.tried = 0

    def _advance(self) -> Solution:
        self._started = True
        for sol in self._solutions:
            if self._unique and any(sol.value == s for s in self._seen):
                continue
            self._seen.append(sol.value)
            self.tried += 1
            self._current = sol
            return sol
        self._current = None
        raise NoSolution(self.designator, self.tried)

    @property
    def current(self) -> Solution:
        """The solution in use (computing the first one on first access)."""
        if not self._started:
            return self._advance()
        if self._current is None:
            raise NoSolution(self.designator, self.tried)
        return self._current

    def next_solution(self) -> Solution:
        """Drop the current solution and return the next; :class:`NoSolution` when none is left."""
        if not self._started:
            self._advance()
        if self._current is None:
            raise NoSolution(self.designator, self.tried)
        return self._advance()

    def __iter__(self) -> Iterator[Solution]:
        """The remaining solutions, starting with the current one."""
        try:
            yield self.current
            while True:
                yield self.next_solution()
        except NoSolution:
            return

