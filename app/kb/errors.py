"""Errors of the knowledge base: every failure a caller can act on has its own class."""
from __future__ import annotations


class KBError(Exception):
    """Base class of every error raised by :mod:`app.kb`."""


class UnknownClassError(KBError, KeyError):
    """A class (or action concept) name that the ontology does not define."""

    def __init__(self, name: str) -> None:
        super().__init__(f"unknown ontology class {name!r}")
        self.name = name

    def __str__(self) -> str:  # KeyError would otherwise print the repr of the message
        return self.args[0]


class OntologyDataError(KBError):
    """The shipped ontology / mapping data file is missing or malformed."""


class WordNetDataError(KBError):
    """The Princeton WordNet 3.0 files cannot be found or fail the offset check."""
