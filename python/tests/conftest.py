"""Shared fixtures: the built command, the source tree, the corpus (tests that need it skip
where it is absent), scratch folders."""
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("FAPKIT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CORPUS_DIR = pathlib.Path(os.environ.get("FAPKIT_CORPUS_DIR", SOURCE_DIR.parent / "shared" / "corpus"))
FAPKIT_BIN = os.environ.get("FAPKIT_BIN", "fapkit")


def run_fapkit(*args):
    return subprocess.run([FAPKIT_BIN, *map(str, args)], capture_output=True, text=True)


@pytest.fixture
def corpus():
    if not CORPUS_DIR.is_dir():
        pytest.skip("../shared/corpus is not beside this checkout")
    return CORPUS_DIR


@pytest.fixture
def corpus_streams(corpus):
    files = sorted(corpus.rglob("*.fap"))
    assert files, "the corpus holds no .fap file"
    return files


def mask_line(faps, length=68):
    return " ".join("1" if n in faps else "0" for n in range(1, length + 1))
