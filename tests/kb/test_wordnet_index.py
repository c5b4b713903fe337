"""The persistent cache of NLTK's WordNet index (app.kb.wordnet_index) and the light NLTK import."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from app.kb import wordnet_index
from app.kb.nltk_import import NLTK_OPTIONAL, SkipForThisThread
from app.kb.wordnet import FOLDER_NAME, open_reader

ROOT = Path(__file__).resolve().parents[2]
# words of my own choosing: regular and irregular inflections, compounds, satellite adjectives
SAMPLE = ["cup", "mugs", "knives", "geese", "teaspoon", "frying_pan", "dish_rack", "pour", "poured",
          "ran", "stirring", "put", "set", "turn_on", "hot", "warmer", "best", "ready", "empty",
          "clean", "left", "dry", "quickly", "well", "xyzzy"]


@pytest.fixture()
def folder(wn_cache: Path, wordnet, tmp_path: Path) -> Path:
    """A private copy of the session's normalized folder (its index file included)."""
    copy = tmp_path / FOLDER_NAME
    shutil.copytree(wn_cache / FOLDER_NAME, copy)
    return copy


def _answers(wn) -> dict:
    out = {}
    for word in SAMPLE:
        for pos in (None, "n", "v", "a", "s", "r"):
            synsets = wn.synsets(word, pos)
            out[word, pos] = ([s.name() for s in synsets], [s.lemma_names() for s in synsets],
                              [[h.name() for h in s.hypernyms()] for s in synsets], wn.morphy(word, pos))
    return out


def test_cached_reader_answers_like_a_reader_built_from_the_files(folder: Path) -> None:
    fresh = open_reader(folder, use_cache=False)
    cached = open_reader(folder)
    assert cached.index_from_cache and not fresh.index_from_cache
    assert dict(cached._lemma_pos_offset_map) == dict(fresh._lemma_pos_offset_map)
    assert cached._exception_map == fresh._exception_map
    assert cached._exception_map["s"] is cached._exception_map["a"]
    assert cached.satellite_offsets == fresh.satellite_offsets
    assert _answers(cached) == _answers(fresh)
    assert "hot.s.02" in [s.name() for s in cached.synsets("hot", "s")]
    assert cached.morphy("geese", "n") == "goose" and cached.morphy("ran", "v") == "run"


def test_changed_input_file_makes_the_cache_stale(folder: Path) -> None:
    assert open_reader(folder).morphy("bestly", "r") is None
    with open(folder / "adv.exc", "a", encoding="utf-8") as fh:
        fh.write("bestly well\n")     # an invented irregular adverb: the index must see it
    assert wordnet_index.load(folder, wordnet_index.cache_key(folder)) is None
    rebuilt = open_reader(folder)
    assert not rebuilt.index_from_cache
    assert rebuilt.morphy("bestly", "r") == "well"
    again = open_reader(folder)
    assert again.index_from_cache and again.morphy("bestly", "r") == "well"


def test_other_nltk_version_or_format_is_stale(folder: Path) -> None:
    key = wordnet_index.cache_key(folder)
    assert wordnet_index.load(folder, key) is not None
    assert wordnet_index.load(folder, {**key, "nltk": "0.0"}) is None
    assert wordnet_index.load(folder, {**key, "format": key["format"] + 1}) is None


@pytest.mark.parametrize("damage", ["flip_payload_byte", "truncate", "garbage_header", "empty"])
def test_corrupt_cache_is_refused(folder: Path, damage: str) -> None:
    path = folder / wordnet_index.FILE_NAME
    data = path.read_bytes()
    if damage == "flip_payload_byte":
        middle = len(data) // 2
        data = data[:middle] + bytes([data[middle] ^ 0xFF]) + data[middle + 1:]
    elif damage == "truncate":
        data = data[: len(data) - 1000]
    elif damage == "garbage_header":
        data = b"{not json" + data[data.index(b"\n"):]
    else:
        data = b""
    path.write_bytes(data)
    assert wordnet_index.load(folder, wordnet_index.cache_key(folder)) is None


def test_intact_payload_of_the_wrong_shape_is_refused(folder: Path) -> None:
    key = wordnet_index.cache_key(folder)
    wrong = wordnet_index.ReaderIndex(lemmas={"cup": {"n": [1]}}, exceptions={"n": {}}, satellites=set())
    assert wordnet_index.save(folder, wrong, key)
    assert wordnet_index.load(folder, key) is None   # exceptions of one part of speech only


def test_corrupt_cache_is_rebuilt_by_two_openers_at_once(folder: Path) -> None:
    path = folder / wordnet_index.FILE_NAME
    path.write_bytes(path.read_bytes()[:5000])     # as if a disk filled up mid-write
    readers, errors = [], []

    def open_one() -> None:
        try:
            readers.append(open_reader(folder))
        except Exception as exc:  # noqa: BLE001 - reported by the assertion below
            errors.append(exc)

    threads = [threading.Thread(target=open_one) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and len(readers) == 2
    assert all("cup.n.01" in [s.name() for s in r.synsets("cups")] for r in readers)
    assert not any(r.index_from_cache for r in readers)
    assert [p.name for p in folder.iterdir() if p.name.startswith(".cogito-index")] == [wordnet_index.FILE_NAME]
    assert open_reader(folder).index_from_cache


def test_save_into_a_missing_folder_reports_failure(folder: Path, tmp_path: Path) -> None:
    assert not wordnet_index.save(tmp_path / "absent", wordnet_index.index_of(open_reader(folder)), {})


def test_skip_finder_only_affects_its_own_thread() -> None:
    skip = SkipForThisThread(frozenset({"nonexistent_pkg_for_test"}))
    with pytest.raises(ModuleNotFoundError):
        skip.find_spec("nonexistent_pkg_for_test.sub")
    assert skip.find_spec("json") is None
    seen = []
    other = threading.Thread(target=lambda: seen.append(skip.find_spec("nonexistent_pkg_for_test")))
    other.start()
    other.join()
    assert seen == [None]


def test_importing_the_wordnet_module_skips_nltk_optional_stack() -> None:
    code = ("import sys, json; import app.kb.wordnet; before = sorted(m for m in sys.modules "
            "if m.partition('.')[0] in %r); import scipy.stats; print(json.dumps(before))" % (set(NLTK_OPTIONAL),))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert json.loads(proc.stdout.strip().splitlines()[-1]) == []
