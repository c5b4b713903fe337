"""Small vocabularies the plan language renders with, read from ``data/*.yaml`` once."""
from __future__ import annotations

import re
from functools import cache
from importlib import resources

import yaml

from app.planlib.errors import MethodError


@cache
def load_data(name: str) -> dict:
    """A YAML mapping from ``app/planlib/data/<name>``; a malformed file is a :class:`MethodError`."""
    try:
        text = resources.files("app.planlib").joinpath("data").joinpath(name).read_text(encoding="utf-8")
        data = yaml.safe_load(text)
    except (OSError, yaml.YAMLError) as exc:
        raise MethodError(f"cannot read plan library data file {name}: {exc}") from exc
    if not isinstance(data, dict):
        raise MethodError(f"plan library data file {name} must hold a mapping")
    return data


def camel_words(name: str) -> str:
    """``toTheLeftOf`` -> "to the left of", ``Table-PieceOfFurniture`` -> "table"."""
    base = name.split("-")[0]
    return re.sub(r"(?<!^)(?=[A-Z])", " ", base).lower()


def relation_phrase(relation: str) -> str:
    """``toTheLeftOf`` -> "left of" (unknown relations: their camelCase words)."""
    entry = load_data("relations.yaml").get(relation)
    return entry["phrase"] if entry else camel_words(relation)


def relation_keyword(relation: str) -> str:
    """``toTheLeftOf`` -> ``left-of`` for the CRAM-style rendering."""
    entry = load_data("relations.yaml").get(relation)
    return entry["keyword"] if entry else camel_words(relation).replace(" ", "-")
