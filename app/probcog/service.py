"""Service-facing functions: load a model, answer queries, relearn the default model.

``query(model, evidence, queries, method="auto")`` grounds the model for the evidence's constants,
expands each query pattern (``usesAnyIn(P1,?u,M)``: ``?u`` ranges over the constants of its type) and
answers every ground atom with P(atom = True) -- or P(atom = value) for a non-Boolean atom, keyed
``atom=value``. ``auto`` runs exact variable elimination when every component needed is narrow enough
(largest factor up to 2**22 entries) and sampling otherwise.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from functools import lru_cache
from itertools import product
from pathlib import Path

import numpy as np

from app.probcog.database import Database, parse_atom
from app.probcog.errors import ModelSyntaxError, ProbcogError, QueryError
from app.probcog.ground import GroundNetwork, atom_name, components, ground, relevant

DEFAULT_SAMPLES = 20000
MODELS_DIR = Path(__file__).parent / "models"
DEFAULT_MODEL = MODELS_DIR / "table_setting.yaml"
DEFAULT_OBSERVATIONS = MODELS_DIR / "table_setting_observations.yaml"
BUILTIN_MODELS = {"table_setting": DEFAULT_MODEL}


@dataclass(frozen=True)
class QueryResult:
    results: dict[str, float]
    method: str  # "exact" | "sampling"
    seconds: float
    ess: float | None = None
    algorithm: str = ""
    samples: int | None = None

    def to_dict(self) -> dict:
        return {"results": self.results, "method": self.method, "seconds": self.seconds, "ess": self.ess,
                "algorithm": self.algorithm, "samples": self.samples}


def load_model(path: str | Path):
    """Our YAML, a ProbCog ``.blnd`` (its ``.xml`` and ``.blnl`` beside it), or a directory holding
    exactly one of them; the name ``table_setting`` is the shipped default model."""
    from app.probcog.format import read_model
    from app.probcog.probcog_format import read_blnd
    if str(path) in BUILTIN_MODELS:
        return load_default_model()
    p = Path(path)
    if p.is_dir():
        found = sorted(p.glob("*.yaml")) + sorted(p.glob("*.yml")) + sorted(p.glob("*.blnd"))
        if len(found) != 1:
            raise ModelSyntaxError(f"the directory holds {len(found)} model files (.yaml/.blnd); name one", p)
        p = found[0]
    if not p.exists():
        raise ModelSyntaxError("no such model file", p)
    if p.suffix == ".blnd":
        return read_blnd(p)
    if p.suffix in (".yaml", ".yml"):
        return read_model(p)
    raise ModelSyntaxError("unknown model format (expected .yaml, .yml or .blnd)", p)


@lru_cache(maxsize=1)
def load_default_model():
    """The shipped table-setting model (learned by ``app/probcog/tools/make_default_model.py``)."""
    from app.probcog.format import read_model
    return read_model(DEFAULT_MODEL)


def load_observations(path: str | Path = DEFAULT_OBSERVATIONS) -> Database:
    """The shipped observation database: YAML ``meals: [{id, meal, persons: [{name, seat, eats}]}]``
    turned into ground atoms (see ``models/README.md``)."""
    from app.probcog.observations import read_observations
    return read_observations(path)


def relearn(spec, database: Database, **smoothing):
    """Relearn a model's tables from stored observations (``spec`` may carry old tables: ignored)."""
    from app.probcog.learn import learn
    return learn(spec, database, **smoothing)


def _evidence(evidence) -> Database:
    if isinstance(evidence, Database):
        return evidence
    if isinstance(evidence, str):
        raise QueryError("evidence must be a list of atoms, not one string")
    return Database.from_strings(list(evidence))


def expand(net: GroundNetwork, patterns: list[str]) -> list[tuple[str, int, int]]:
    """Ground atoms matching the patterns as (result key, node id, value index)."""
    model = net.model
    out, seen = [], set()
    for pattern in patterns:
        atom = _query_atoms([pattern])[0]
        _check_patterns(model, [atom])
        pred = model.predicate(atom.predicate)
        choices = []
        for a, t in zip(atom.args, pred.arg_types):
            if a.startswith("?"):
                choices.append(net.constants[t])
            elif a not in net.constants[t]:
                raise QueryError(f"query {pattern!r}: {a!r} is not a constant of type {t}")
            else:
                choices.append((a,))
        values = model.values(atom.predicate)
        for args in product(*choices):
            name = atom_name(atom.predicate, args)
            i = net.index[name]
            picks = [0] if values == ("True", "False") else range(len(values))
            for v in picks:
                key = name if values == ("True", "False") else f"{name}={values[v]}"
                if key not in seen:
                    seen.add(key)
                    out.append((key, i, v))
    if not out:
        raise QueryError("the query patterns match no ground atom")
    return out


def _query_atoms(patterns):
    atoms = []
    for p in patterns:
        try:
            atoms.append(parse_atom(p, allow_variables=True))
        except ModelSyntaxError as exc:
            raise QueryError(f"bad query pattern {p!r}: {exc.reason}") from None
    return atoms


def _check_patterns(model, atoms) -> None:
    for atom in atoms:
        pred = model.predicate_map.get(atom.predicate)
        if pred is None or pred.logical:
            raise QueryError(f"query {atom}: {atom.predicate!r} is not a random predicate of the model")
        if len(atom.args) != len(pred.arg_types):
            raise QueryError(f"query {atom}: {atom.predicate} takes {len(pred.arg_types)} arguments")
        for a, t in zip(atom.args, pred.arg_types):
            known = model.domain_map[t].values
            if not a.startswith("?") and known and a not in known:
                raise QueryError(f"query {atom}: {a!r} is not a constant of type {t} ({', '.join(known)})")


def prepare(model, evidence, queries: list[str]):
    """Ground network and expanded query atoms (shared by :func:`query` and ``likely_let``)."""
    ev = _evidence(evidence)
    atoms = _query_atoms(queries)
    _check_patterns(model, atoms)
    net = ground(model, ev, atoms)
    return net, expand(net, queries)


def query(model, evidence, queries: list[str], method: str = "auto", samples: int = DEFAULT_SAMPLES,
          seed: int = 0) -> QueryResult:
    """Probabilities of the ground atoms matching ``queries`` given ``evidence`` (atom strings or a
    :class:`Database`). Raises a :class:`ProbcogError` subclass on bad input or impossible evidence."""
    _check_method(method, samples)
    if method != "sampling":
        from app.probcog.infer import _pgmpy
        _pgmpy()  # a one-time import of about 2 s is not part of the answer's time
    start = time.perf_counter()
    net, atoms = prepare(model, evidence, queries)
    result, _ = answer(net, atoms, method, samples, seed)
    return QueryResult(result.results, result.method, time.perf_counter() - start, result.ess,
                       result.algorithm, result.samples)


def _check_method(method: str, samples: int) -> None:
    if method not in ("auto", "exact", "sampling"):
        raise QueryError(f"method must be auto, exact or sampling, not {method!r}")
    if samples < 1:
        raise QueryError("samples must be positive")


def answer(net: GroundNetwork, atoms, method: str = "auto", samples: int = DEFAULT_SAMPLES, seed: int = 0):
    """Answer expanded atoms on a ground network; returns the result and the exact engine (or None)."""
    from app.probcog.infer import MAX_WIDTH_BITS, ExactEngine
    _check_method(method, samples)
    start = time.perf_counter()
    engine = ExactEngine(net)
    if method == "auto":
        free = [i for _, i, _ in atoms if i not in net.evidence]
        method = "exact" if all(engine.width([i]) <= MAX_WIDTH_BITS for i in free) else "sampling"
    if method == "exact":
        marginals = engine.marginals([i for _, i, _ in atoms])  # checks the evidence first
        results = {key: float(marginals[i][v]) for key, i, v in atoms}
        return QueryResult(_round(results), "exact", time.perf_counter() - start, None,
                           "variable elimination"), engine
    marg, ess, algorithm = sample_marginals(net, [i for _, i, _ in atoms], samples, seed)
    results = {key: float(marg[i][v]) for key, i, v in atoms}
    return QueryResult(_round(results), "sampling", time.perf_counter() - start, ess, algorithm, samples), None


def sample_marginals(net: GroundNetwork, ids: list[int], samples: int, seed: int, respect: bool = True):
    """Sampled marginals of ``ids``, the smallest ESS over the components sampled, the algorithm."""
    from app.probcog.sampling import sample_component
    rng = np.random.default_rng(seed)
    marg: dict[int, np.ndarray] = {}
    for i in ids:
        if i in net.evidence:
            marg[i] = np.eye(len(net.nodes[i].values))[net.evidence[i]]
    targets = [i for i in ids if i not in net.evidence]
    ess, algorithms = [], set()
    keep = relevant(net, targets)
    for comp in components(net, keep):
        mine = [i for i in targets if i in set(comp.variables)]
        if comp.has_constraints or mine:
            res = sample_component(net, comp, mine, samples, rng, respect)
            marg.update(res.marginals)
            ess.append(res.ess)
            algorithms.add(res.algorithm)
    return marg, (min(ess) if ess else float(samples)), " + ".join(sorted(algorithms)) or "none"


def _round(results: dict[str, float]) -> dict[str, float]:
    return {k: round(v, 10) for k, v in results.items()}


__all__ = ["QueryResult", "query", "load_model", "load_default_model", "relearn", "prepare", "expand",
           "ProbcogError", "load_observations"]
