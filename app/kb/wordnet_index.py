"""A persistent cache of the index NLTK's WordNet reader builds each time it is opened.

Why: ``WordNetCorpusReader.__init__`` parses ``index.{noun,verb,adj,adv}`` (155k lines, token by
token in Python), the ``*.exc`` exception lists and all of ``data.adj`` (for satellite adjectives)
-- 1.5-3.5 s of the importer's start-up on a busy 2-core machine. What it builds is plain data:

* ``lemmas``: lemma -> part of speech -> synset offsets (NLTK's ``_lemma_pos_offset_map``);
* ``exceptions``: part of speech -> irregular form -> base forms (``_exception_map``);
* ``satellites``: offsets of satellite adjectives (``satellite_offsets``).

They are saved with :mod:`marshal` (builtin types only, so loading runs no code, unlike pickle)
in the normalized WordNet folder and loaded in ~0.15 s with the cyclic garbage collector paused
(it would otherwise run dozens of times over the 600k new objects and triple the time).

The file is one JSON header line, then the marshal payload. The header holds the *key* -- the
SHA-256 of every input file, the NLTK version (the structures are NLTK internals), the
interpreter's cache tag (marshal's format is the interpreter's) and :data:`FORMAT` -- and the
payload's SHA-256. A file whose key differs is stale, one whose payload does not match its digest
or shape is corrupt; either way the caller rebuilds from the files. Writes go to a temporary file
renamed into place, so two processes starting at once each see either no file or a complete one
(both write the same bytes; the last rename wins).
"""
from __future__ import annotations

import contextlib
import gc
import hashlib
import json
import marshal
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

FORMAT = 1
FILE_NAME = ".cogito-index.marshal"
# what NLTK's reader reads to build its index (lexnames is read by NLTK itself: 45 lines)
INPUT_FILES = ("index.noun", "index.verb", "index.adj", "index.adv",
               "noun.exc", "verb.exc", "adj.exc", "adv.exc", "data.adj")
_BASE_POS = ("n", "v", "a", "r")


@dataclass(frozen=True)
class ReaderIndex:
    lemmas: dict[str, dict[str, list[int]]]
    exceptions: dict[str, dict[str, list[str]]]
    satellites: set[int]


@contextlib.contextmanager
def gc_paused():
    """Pause the cyclic collector while hundreds of thousands of long-lived objects are made."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def cache_key(folder: Path) -> dict[str, object]:
    """What the cached index depends on (reading ~10 MB to hash them takes ~20 ms)."""
    import nltk

    return {
        "format": FORMAT,
        "nltk": nltk.__version__,
        "python": sys.implementation.cache_tag,
        "marshal": marshal.version,
        "files": {name: hashlib.sha256((folder / name).read_bytes()).hexdigest() for name in INPUT_FILES},
    }


def index_of(reader) -> ReaderIndex | None:
    """The index of a freshly opened NLTK reader (``None`` if this NLTK keeps it elsewhere)."""
    try:
        lemmas, exceptions = reader._lemma_pos_offset_map, reader._exception_map
        satellites = reader.satellite_offsets
    except AttributeError:
        return None
    return ReaderIndex(dict(lemmas), {pos: exceptions[pos] for pos in _BASE_POS}, set(satellites))


def save(folder: Path, index: ReaderIndex, key: dict[str, object]) -> bool:
    """Write the cache file atomically; ``False`` (and no file) if the folder is not writable."""
    payload = marshal.dumps((index.lemmas, index.exceptions, index.satellites))
    header = json.dumps({"key": key, "sha256": hashlib.sha256(payload).hexdigest(), "length": len(payload)})
    try:
        fd, tmp = tempfile.mkstemp(prefix=".cogito-index-", suffix=".tmp", dir=folder)
    except OSError:
        return False
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(header.encode("utf-8") + b"\n" + payload)
        os.chmod(tmp, 0o644)  # mkstemp makes it private; the cache is plain public data
        os.replace(tmp, folder / FILE_NAME)
        return True
    except OSError:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        return False


def load(folder: Path, key: dict[str, object]) -> ReaderIndex | None:
    """The cached index if it is current and intact, else ``None`` (missing, stale or corrupt)."""
    try:
        data = (folder / FILE_NAME).read_bytes()
        head, _, payload = data.partition(b"\n")
        header = json.loads(head)
        if (not isinstance(header, dict) or header.get("key") != key or header.get("length") != len(payload)
                or header.get("sha256") != hashlib.sha256(payload).hexdigest()):
            return None
        with gc_paused():
            lemmas, exceptions, satellites = marshal.loads(payload)
    except (OSError, ValueError, EOFError, TypeError):
        return None
    if not (isinstance(lemmas, dict) and isinstance(satellites, set) and isinstance(exceptions, dict)
            and set(exceptions) == set(_BASE_POS)):
        return None
    return ReaderIndex(lemmas, exceptions, satellites)
