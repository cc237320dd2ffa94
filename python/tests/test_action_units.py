"""Action units through the module: au_to_fap as au2fap blends, estimate_aus as aus estimates,
against the command line."""
import csv
import io

import numpy as np
import pytest

import fapkit
from conftest import run_fapkit


def test_the_action_units_of_the_library():
    assert fapkit.ACTION_UNITS[0] == "AU01" and fapkit.ACTION_UNITS[-1] == "AU43"
    assert len(fapkit.ACTION_UNITS) == 20


def test_au_to_fap_gives_au2fap_values(tmp_path):
    values = fapkit.au_to_fap({"AU12": 1.0, "AU26": 0.2})
    assert values.shape == (68,)
    assert values[59 - 1] == 300  # raise_l_cornerlip_o: AU12's table
    assert values[3 - 1] == 44    # open_jaw: 0.2 x AU26's 220
    frames = np.zeros((3, 20))
    frames[1, fapkit.ACTION_UNITS.index("AU12")] = 1.0
    frames[2, fapkit.ACTION_UNITS.index("AU12")] = 1.0
    frames[2, fapkit.ACTION_UNITS.index("AU26")] = 0.2
    many = fapkit.au_to_fap(frames)
    assert many.shape == (3, 68)
    assert not many[0].any()
    np.testing.assert_array_equal(many[2], values)
    # The command writes the same values.
    (tmp_path / "aus.csv").write_text("frame,AU12,AU26\n0,0,0\n1,1,0\n2,1,0.2\n")
    result = run_fapkit("au2fap", tmp_path / "aus.csv", "-o", tmp_path / "out.fap")
    assert result.returncode == 0, result.stderr
    stream = fapkit.read_fap(tmp_path / "out.fap")
    np.testing.assert_array_equal(stream.values[2][2:], values[2:])
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.au_to_fap({"AU11": 1.0})
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.au_to_fap(np.zeros(5))


def test_estimate_aus_finds_the_units_back(tmp_path):
    values = fapkit.au_to_fap({"AU01": 0.5, "AU12": 1.0})
    estimate = fapkit.estimate_aus(values)
    found = estimate.as_dict()
    assert found["AU12"] == pytest.approx(1.0, abs=0.02)
    assert found["AU01"] == pytest.approx(0.5, abs=0.02)
    assert estimate.residual < 0.01
    table = fapkit.expression_library()["joy"]
    assert fapkit.estimate_aus(table).as_dict()["AU12"] > 0.5
    frames = fapkit.estimate_aus(np.stack([np.zeros(68), values]))
    assert frames.intensity.shape == (2, 20) and frames.residual.shape == (2,)
    assert not frames.intensity[0].any()
    # Every frame of a stream, as aus --all --format csv.
    (tmp_path / "aus.csv").write_text("frame,AU01,AU12\n0,0,0\n1,0.5,1\n")
    assert run_fapkit("au2fap", tmp_path / "aus.csv", "-o", tmp_path / "out.fap").returncode == 0
    stream = fapkit.estimate_aus(tmp_path / "out.fap", all_frames=True)
    result = run_fapkit("aus", tmp_path / "out.fap", "--all", "--format", "csv")
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    assert len(rows) == 2
    for row, intensity in zip(rows, stream.intensity):
        for name, value in zip(fapkit.ACTION_UNITS, intensity):
            assert float(row[name]) == pytest.approx(value, abs=5e-4)
