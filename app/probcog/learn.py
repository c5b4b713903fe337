"""Exact maximum-likelihood learning of BLN fragments by counting (paper 001, section 5.3).

Every grounding of a fragment's child over the constants of the training database is one observation
of (parent configuration, child value). The database is closed-world: a Boolean atom it does not list is
False; a non-Boolean atom it does not list is unknown and its groundings are skipped. Counting is
vectorized: each predicate becomes a dense array of value indices over its argument constants, and a
fragment's configurations are counted with one ``bincount`` (pgmpy's ``DiscreteMLE`` would need a
DataFrame row per grounding; the tests use it as an oracle and it agrees).

Smoothing: ``prior="dirichlet"`` adds ``pseudo_count`` to every cell; ``prior="bdeu"`` adds
``equivalent_sample_size / (rows * values)`` (BDeu). Parent configurations never seen (no counts and
no prior) get the documented default: the uniform distribution -- never NaN.
Atoms of predicates the model does not declare are ignored (ProbCog's training files carry extra ones).
"""
from __future__ import annotations

from dataclasses import replace
from itertools import product

import numpy as np

from app.probcog.database import Database
from app.probcog.errors import DatabaseError, ModelError
from app.probcog.ground import collect_constants, precondition_types
from app.probcog.logic import simplify
from app.probcog.model import BOOLEAN, FALSE, Atom, Fragment, Model, validate


def _tensors(model: Model, db: Database, consts: dict[str, tuple[str, ...]]) -> dict[str, np.ndarray]:
    index = {t: {c: k for k, c in enumerate(v)} for t, v in consts.items()}
    out = {}
    for pred in model.predicates:
        shape = [len(consts[t]) for t in pred.arg_types]
        default = model.values(pred.name).index(FALSE) if pred.range == BOOLEAN else -1
        out[pred.name] = np.full(shape, default, dtype=np.int32)
    for a in db.atoms:
        if a.predicate not in out:
            continue
        pred = model.predicate(a.predicate)
        vals = model.values(a.predicate)
        if a.value not in vals:
            raise DatabaseError(f"{a}: {a.value!r} is not a value of {a.predicate} ({', '.join(vals)})")
        pos = tuple(index[t][c] for t, c in zip(pred.arg_types, a.args))
        out[a.predicate][pos] = vals.index(a.value)
    return out


def _broadcast(tensor: np.ndarray, args: tuple[str, ...], grid_vars: list[str]) -> np.ndarray:
    if len(set(args)) != len(args):
        raise ModelError(f"repeated variable in {args}: not supported by learning")
    positions = [grid_vars.index(a) for a in args]
    perm = np.argsort(positions)
    shape = [1] * len(grid_vars)
    moved = tensor.transpose(perm) if tensor.ndim else tensor
    for k in perm:
        shape[positions[k]] = tensor.shape[k]
    return moved.reshape(shape)


def fragment_counts(model: Model, frag: Fragment, tensors: dict[str, np.ndarray],
                    consts: dict[str, tuple[str, ...]], logical: dict | None = None) -> np.ndarray:
    """Counts[row, value] of a fragment over all groundings of its child."""
    types = model.variable_types(frag)
    grid_vars = list(frag.child.args)
    grid_shape = [len(consts[types[v]]) for v in grid_vars]
    card = len(model.values(frag.child.predicate))
    child = np.broadcast_to(_broadcast(tensors[frag.child.predicate], frag.child.args, grid_vars), grid_shape)
    config = np.zeros(grid_shape, dtype=np.int64)
    valid = child >= 0
    rows = 1
    for par in frag.parents:
        if isinstance(par, Atom):
            vals = _broadcast(tensors[par.predicate], par.args, grid_vars)
            pcard = len(model.values(par.predicate))
        else:
            pcard = len(model.parent_values(frag, par))
            size = len(consts[types[par]])
            vals = np.arange(size).reshape([size if v == par else 1 for v in grid_vars])
        config = config * pcard + vals
        valid &= np.broadcast_to(vals >= 0, grid_shape)
        rows *= pcard
    if frag.precondition is not None:
        valid &= _precondition_mask(model, frag, consts, grid_vars, types, logical or {})
    cells = config * card + child
    counts = np.bincount(cells[valid].ravel(), minlength=rows * card)
    return counts.reshape(rows, card).astype(float)


def _precondition_mask(model, frag, consts, grid_vars, types, logical) -> np.ndarray:
    types = precondition_types(model, frag)

    def known(pred, args):
        return logical.get((pred, args), FALSE if model.predicate(pred).range == BOOLEAN else None)

    mask = np.zeros([len(consts[types[v]]) for v in grid_vars], dtype=bool)
    for idx in product(*(range(n) for n in mask.shape)):
        binding = {v: consts[types[v]][i] for v, i in zip(grid_vars, idx)}
        mask[idx] = simplify(frag.precondition, binding, lambda v: consts[types[v]], known) is True
    return mask


def normalize(counts: np.ndarray, prior: str = "none", pseudo_count: float = 1.0,
              equivalent_sample_size: float = 1.0) -> np.ndarray:
    """Rows of counts -> distributions; all-zero rows (unseen configurations) become uniform."""
    rows, card = counts.shape
    if prior == "dirichlet":
        counts = counts + pseudo_count
    elif prior == "bdeu":
        counts = counts + equivalent_sample_size / (rows * card)
    elif prior != "none":
        raise ModelError(f"unknown prior {prior!r} (none, dirichlet, bdeu)")
    totals = counts.sum(axis=1, keepdims=True)
    return np.where(totals > 0, counts / np.where(totals > 0, totals, 1.0), 1.0 / card)


def learn(spec: Model, db: Database, prior: str = "none", pseudo_count: float = 1.0,
          equivalent_sample_size: float = 1.0) -> Model:
    """The model ``spec`` with every fragment's table estimated from ``db`` (existing tables ignored)."""
    declared = [a for a in db.atoms if a.predicate in spec.predicate_map]
    consts = collect_constants(spec, declared)
    tensors = _tensors(spec, Database(tuple(declared)), consts)
    logical = {a.key: a.value for a in declared if spec.predicate(a.predicate).logical}
    frags = []
    for frag in spec.fragments:
        counts = fragment_counts(spec, frag, tensors, consts, logical)
        table = normalize(counts, prior, pseudo_count, equivalent_sample_size)
        frags.append(replace(frag, table=tuple(tuple(float(x) for x in r) for r in table)))
    return validate(replace(spec, fragments=tuple(frags)))


def structure(model: Model) -> Model:
    """The structure-only spec of a model (tables dropped), e.g. to relearn it."""
    return replace(model, fragments=tuple(replace(f, table=None) for f in model.fragments))
