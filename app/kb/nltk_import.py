"""NLTK's WordNet reader class, imported without NLTK's optional SciPy / scikit-learn / pandas glue.

Why: ``import nltk.anything`` runs NLTK's package ``__init__``, which imports all of NLTK; a few of
its modules import SciPy (``metrics.association``: Fisher's exact test; ``translate.gale_church``),
scikit-learn (``classify.scikitlearn``, ``parse.transitionparser``) and through them pandas, when
they are installed -- and pgmpy installs them. That is 2-4 s of the importer's start-up (and ~120 MB)
for modules the WordNet reader never uses. Each of those imports sits in ``try/except ImportError``
with a fallback, so while NLTK is imported a finder makes them fail -- only in the importing thread,
so another thread importing SciPy at that moment is unaffected. Libraries already imported are used
as they are, and importing them later works normally (only those NLTK helpers keep their fallbacks;
nothing of ``app`` uses them through NLTK). Import NLTK's WordNet reader from here (or from
:mod:`app.kb.wordnet`), not from ``nltk`` directly, in modules imported at start-up.
"""
from __future__ import annotations

import importlib.abc
import sys
import threading

NLTK_OPTIONAL = frozenset({"scipy", "sklearn", "pandas"})


class SkipForThisThread(importlib.abc.MetaPathFinder):
    """Makes ``import scipy`` (etc.) fail with ``ModuleNotFoundError`` in the thread that made it."""

    def __init__(self, names: frozenset[str]) -> None:
        self.names, self.thread = names, threading.get_ident()

    def find_spec(self, fullname, path=None, target=None):  # noqa: ARG002 - finder protocol
        if fullname.partition(".")[0] in self.names and threading.get_ident() == self.thread:
            raise ModuleNotFoundError(f"{fullname} is skipped while NLTK is imported", name=fullname)
        return None


def _import_reader_class() -> type:
    skip = SkipForThisThread(NLTK_OPTIONAL)
    sys.meta_path.insert(0, skip)
    try:
        from nltk.corpus.reader.wordnet import WordNetCorpusReader as reader_class
    except ImportError:
        reader_class = None  # an NLTK that needs one of them unguarded: import it whole below
    finally:
        sys.meta_path.remove(skip)
    if reader_class is None:
        from nltk.corpus.reader.wordnet import WordNetCorpusReader as reader_class
    return reader_class


WordNetCorpusReader = _import_reader_class()

__all__ = ["NLTK_OPTIONAL", "SkipForThisThread", "WordNetCorpusReader"]
