"""Streams through the module: the same values as the C++ reader and the command line."""
import gc
import os
import sys
import warnings

import numpy as np
import pytest

import fapkit
from conftest import SOURCE_DIR, mask_line, run_fapkit

MALFORMED = SOURCE_DIR / "tests" / "data" / "malformed"


def malformed_cases():
    """The malformed streams the C++ tests use too: (file, line, column, what the message says)."""
    for row in (MALFORMED / "index.tsv").read_text().splitlines():
        if row and not row.startswith("#"):
            name, line, column, says, _case = row.split("\t")
            yield pytest.param(MALFORMED / name, int(line), int(column), says, id=name)


def write(tmp_path, text, name="s.fap"):
    path = tmp_path / name
    path.write_bytes(text.encode())
    return path


def test_read_fap_gives_values_mask_numbers_and_header(tmp_path):
    path = write(tmp_path, "2.1 joy 30 2\n" + mask_line({3, 48}) + "\n0 10 3000\n" + mask_line({5}) + "\n1 -7\n")
    stream = fapkit.read_fap(path)
    assert stream.values.shape == (2, 68) and stream.values.dtype == np.float64
    assert stream.mask.dtype == bool
    assert stream.values[0, 2] == 10 and stream.values[0, 47] == 3000 and stream.values[1, 4] == -7
    assert stream.mask.sum() == 3
    assert list(stream.frame_numbers) == [0, 1]
    assert (stream.fps, stream.name, stream.version) == (30, "joy", "2.1")
    assert stream.fap(5)[1] == -7
    held = fapkit.read_fap(path, unmasked="hold")
    assert held.values[1, 2] == 10 and held.mask.sum() == 2 * 66  # FAPs 3..68 in both frames
    assert fapkit.read_fap(path, unmasked="zero").values[1, 2] == 0
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.read_fap(path, unmasked="maybe")


def test_records_of_fap_1_and_2(tmp_path):
    path = write(tmp_path, mask_line({1, 2, 3}) + "\n0 3 7 40 1 1 63 4 20 0 1 250\n")
    stream = fapkit.read_fap(path)
    assert stream.visemes.tolist() == [[0, 3, 7, 40, 1]]
    assert stream.expressions.tolist() == [[0, 1, 63, 4, 20, 0, 1]]
    assert stream.values[0, 2] == 250


@pytest.mark.parametrize("path,line,column,says", malformed_cases())
def test_bad_streams_raise_parse_error_at_their_place(path, line, column, says):
    with pytest.raises(fapkit.ParseError) as raised:
        fapkit.read_fap(path)
    error = raised.value
    assert isinstance(error, ValueError)
    assert (error.file, error.line, error.column) == (str(path), line, column)
    place = f"{path}:{line}:{column}: " if column else f"{path}:{line}: "
    assert str(error).startswith(place) and says in str(error)
    cli = run_fapkit("validate", path)
    assert cli.returncode == 1 and place in cli.stdout + cli.stderr


def test_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        fapkit.read_fap(tmp_path / "absent.fap")


def test_quirks_become_python_warnings_with_their_codes(tmp_path):
    path = write(tmp_path, "2.1 x 25 1\r\n" + mask_line({3}) + "\r\n0 12\r\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fapkit.read_fap(path)
    codes = [w.message.code for w in caught if issubclass(w.category, fapkit.FapWarning)]
    assert codes == ["W-CRLF"]
    assert caught[0].message.line == 1


def test_corpus_streams_read_whole_equal_read_in_chunks_and_write_back(corpus_streams, tmp_path):
    for path in corpus_streams:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", fapkit.FapWarning)
            stream = fapkit.read_fap(path)
            chunks = list(fapkit.iter_fap(path, chunk_frames=7))
            if len(stream) == 0:
                assert chunks == []
                continue
            assert np.array_equal(np.concatenate([c.values for c in chunks]), stream.values), path
            assert np.array_equal(np.concatenate([c.mask for c in chunks]), stream.mask), path
            assert [c.first_index for c in chunks] == list(range(0, len(stream), 7))
            out = tmp_path / "out.fap"
            fapkit.write_fap(out, stream.values, stream.mask, fps=stream.fps, name="copy",
                             frame_numbers=stream.frame_numbers)
            again = fapkit.read_fap(out)
        assert np.array_equal(again.mask[:, 2:], stream.mask[:, 2:]), path
        assert np.array_equal(again.values[:, 2:], np.round(stream.values[:, 2:])), path


def test_validate_findings_are_those_of_the_command_line(corpus_streams):
    checked = 0
    for path in corpus_streams[::10]:
        report = fapkit.validate(path)
        cli = run_fapkit("validate", path)
        assert report.valid() == (cli.returncode == 0), path
        assert report.summary in cli.stdout
        for finding in report.findings:
            place = f"{finding.file}:{finding.line}" if finding.line else finding.file
            assert f"[{finding.code}]" in cli.stderr and place in cli.stderr, (path, finding)
        checked += 1
    assert checked > 10


def test_write_fap_checks_shapes_and_writes_nothing_on_error(tmp_path):
    out = tmp_path / "w.fap"
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.write_fap(out, np.zeros((3, 67)))
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.write_fap(out, np.zeros((3, 68)), mask=np.ones((2, 68)))
    assert not out.exists()
    fapkit.write_fap(out, np.arange(2 * 68).reshape(2, 68), dialect="greta")
    assert fapkit.read_fap(out).dialect.startswith("Greta")


def resident_kib():
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmRSS"))


def test_repeated_reads_leak_no_references_or_memory(tmp_path):
    path = tmp_path / "many.fap"
    fapkit.write_fap(path, np.ones((2000, 68)))
    for _ in range(50):  # warm up allocators and caches
        fapkit.read_fap(path)
    gc.collect()
    name = str(path)
    name_refs, objects, before = sys.getrefcount(name), len(gc.get_objects()), resident_kib()
    for _ in range(1000):
        stream = fapkit.read_fap(name)
        assert stream.values.base is not None  # a view of the C++ buffer, freed with the array
    del stream
    gc.collect()
    assert sys.getrefcount(name) == name_refs
    assert len(gc.get_objects()) - objects < 50
    assert resident_kib() - before < 4096  # each read holds ~1.2 MB; 1000 leaked would be 1.2 GB
