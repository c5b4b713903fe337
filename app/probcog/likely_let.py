"""``likely-let`` (paper 001, section 5.4): bind plan variables to likely ground atoms.

    likely_let(model, evidence, bindings_spec, method="auto", samples=..., seed=0) -> LikelyLet

``model``: a :class:`~app.probcog.model.Model` (e.g. ``load_default_model()``); ``evidence``: atom
strings (``"takesPartIn(P1,M)"``, ``"name(P1)=Anna"``) or a :class:`Database`; ``bindings_spec``: a
list of :class:`LetSpec` (or dicts with the same keys, or a mapping name -> spec). Each spec names a
query pattern with ``?variables`` and one post-processing operator:

* ``argmax="?person"`` -- one atom per value of ``?person``: the atom that holds in the most probable
  joint assignment (MAP) of the spec's atoms, so that, e.g., two persons never get the same seat
  when a hard constraint forbids it (per-atom argmaxes could collide);
* ``threshold=0.05`` -- every atom with probability at least the threshold;
* neither -- every atom, with its probability.

The result maps each spec's name to a tuple of :class:`BoundAtom` (atom, variable bindings,
probability); ``result.values("places", "?seat")`` lists the constants bound to one variable.
Example, "set the table for Anna, Bert and Dorothy, breakfast"::

    likely_let(load_default_model(), meal_evidence(["Anna", "Bert", "Dorothy"], "Breakfast"),
               table_setting_bindings())
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from app.probcog.database import parse_atom
from app.probcog.errors import QueryError
from app.probcog.model import Model


@dataclass(frozen=True)
class LetSpec:
    name: str
    query: str
    argmax: str | tuple[str, ...] | None = None
    threshold: float | None = None


@dataclass(frozen=True)
class BoundAtom:
    atom: str
    bindings: tuple[tuple[str, str], ...]  # (("?person", "P1"), ("?seat", "Seat1"))
    probability: float

    def get(self, variable: str) -> str:
        return dict(self.bindings)[variable]


@dataclass(frozen=True)
class LikelyLet:
    bindings: dict[str, tuple[BoundAtom, ...]]
    method: str
    seconds: float

    def __getitem__(self, name: str) -> tuple[BoundAtom, ...]:
        return self.bindings[name]

    def values(self, name: str, variable: str) -> list[str]:
        return [b.get(variable) for b in self.bindings[name]]

    def grouped(self, name: str, variable: str) -> dict[str, list[BoundAtom]]:
        out: dict[str, list[BoundAtom]] = {}
        for b in self.bindings[name]:
            out.setdefault(b.get(variable), []).append(b)
        return out


def _specs(bindings_spec) -> list[LetSpec]:
    if isinstance(bindings_spec, dict):
        bindings_spec = [dict(v, name=k) if isinstance(v, dict) else v for k, v in bindings_spec.items()]
    out = []
    for s in bindings_spec:
        if isinstance(s, dict):
            try:
                s = LetSpec(**s)
            except TypeError as exc:
                raise QueryError(f"bad likely-let spec {s!r}: {exc}") from None
        if not isinstance(s, LetSpec):
            raise QueryError(f"a likely-let spec is a LetSpec or a dict, not {s!r}")
        if s.argmax is not None and s.threshold is not None:
            raise QueryError(f"spec {s.name!r}: use argmax or threshold, not both")
        if s.threshold is not None and not 0.0 <= s.threshold <= 1.0:
            raise QueryError(f"spec {s.name!r}: threshold must be within [0, 1]")
        out.append(s)
    if len({s.name for s in out}) != len(out):
        raise QueryError("likely-let spec names must be distinct")
    return out


def _bindings(pattern: str, atom_key: str) -> tuple[tuple[str, str], ...]:
    pat = parse_atom(pattern, allow_variables=True)
    name = atom_key.split("=", 1)[0]
    args = name[name.index("(") + 1:-1].split(",")
    return tuple((p, a) for p, a in zip(pat.args, args) if p.startswith("?"))


def likely_let(model: Model, evidence, bindings_spec, method: str = "auto", samples: int | None = None,
               seed: int = 0) -> LikelyLet:
    """Bind each spec's variables from its query given ``evidence`` (see the module docstring)."""
    from app.probcog.service import DEFAULT_SAMPLES, answer, expand, prepare
    start = time.perf_counter()
    specs = _specs(bindings_spec)
    samples = samples or DEFAULT_SAMPLES
    net, all_atoms = prepare(model, evidence, [s.query for s in specs])
    result, engine = answer(net, all_atoms, method, samples, seed)
    out: dict[str, tuple[BoundAtom, ...]] = {}
    for spec in specs:
        atoms = expand(net, [spec.query])
        bound = [BoundAtom(key, _bindings(spec.query, key), result.results[key]) for key, _, _ in atoms]
        if spec.threshold is not None:
            bound = [b for b in bound if b.probability >= spec.threshold]
        elif spec.argmax is not None:
            group_vars = (spec.argmax,) if isinstance(spec.argmax, str) else tuple(spec.argmax)
            pattern_vars = [v for v, _ in bound[0].bindings] if bound else []
            if any(v not in pattern_vars for v in group_vars):
                raise QueryError(f"spec {spec.name!r}: argmax variable(s) {group_vars} not in {spec.query}")
            ids = sorted({i for _, i, _ in atoms})
            if engine is not None:
                assignment = engine.mpe(ids)
            else:
                assignment = _best_sample(net, ids, samples, seed)
            holds = {key for key, i, v in atoms if assignment[i] == v}
            groups: dict[tuple, list[BoundAtom]] = {}
            for b in bound:
                groups.setdefault(tuple(b.get(v) for v in group_vars), []).append(b)
            bound = []
            for members in groups.values():
                winners = [b for b in members if b.atom in holds] or members
                bound.append(max(winners, key=lambda b: b.probability))
        out[spec.name] = tuple(bound)
    return LikelyLet(out, result.method, time.perf_counter() - start)


def _best_sample(net, ids, samples, seed):
    """Approximate MAP when exact elimination does not fit: the highest-weight sample."""
    import numpy as np

    from app.probcog.ground import components, relevant
    from app.probcog.sampling import sample_component
    rng = np.random.default_rng(seed)
    assignment = {i: net.evidence[i] for i in ids if i in net.evidence}
    targets = [i for i in ids if i not in net.evidence]
    for comp in components(net, relevant(net, targets)):
        mine = [i for i in targets if i in set(comp.variables)]
        if mine:
            res = sample_component(net, comp, mine, samples, rng)
            assignment.update({i: res.best[i] for i in mine})
    return assignment


def meal_evidence(persons: list[str], meal: str, model: Model | None = None) -> list[str]:
    """Evidence for "set the table for <persons>, <meal>": persons P1..Pn take part in meal M. A name
    the model does not know (a guest) gets no ``name`` atom, so the model averages over persons."""
    known = None
    if model is not None and "name" in model.predicate_map:
        known = set(model.values("name"))
    ev = [f"mealT(M)={meal}"]
    for k, person in enumerate(persons, 1):
        ev.append(f"takesPartIn(P{k},M)")
        if known is None or person in known:
            ev.append(f"name(P{k})={person}")
    return ev


def table_setting_bindings(threshold: float = 0.5) -> list[LetSpec]:
    """The paper's likely-let for table setting: a seat per person (argmax), the likely utensils."""
    return [LetSpec("places", "sitsAtIn(?person,?seat,M)", argmax="?person"),
            LetSpec("utensils", "usesAnyIn(?person,?utensil,M)", threshold=threshold)]


__all__ = ["LetSpec", "BoundAtom", "LikelyLet", "likely_let", "meal_evidence", "table_setting_bindings"]
