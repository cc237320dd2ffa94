"""Action units through the module: au_to_fap as au2fap blends, estimate_aus as aus estimates,
against the command line."""
import csv
import io

import numpy as np
import pytest

import fapkit
from conftest import SOURCE_DIR, run_fapkit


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


def _smiling_pair(tmp_path):
    """samples/face.pts (the 84 feature points of the built-in face) and the same set with the lip
    corners raised and pulled out, the lower lids and cheeks raised (AU12 with AU6), as image pixels (y
    down)."""
    lines = (SOURCE_DIR / "samples" / "face.pts").read_text().splitlines()
    first = lines.index("{") + 1
    points = [list(map(float, line.split())) for line in lines[first:lines.index("}")]]
    at = fapkit.FEATURE_POINT_IDS.index
    width = abs(points[at("3.7")][0] - points[at("3.12")][0])
    moved = [list(p) for p in points]
    for point, out in (("8.4", -1), ("8.3", 1), ("2.5", -1), ("2.4", 1)):
        moved[at(point)][0] += out * 0.03 * width
        moved[at(point)][1] -= 0.04 * width
    for point, up in (("3.3", 0.012), ("3.4", 0.012), ("5.3", 0.05), ("5.4", 0.05)):
        moved[at(point)][1] -= up * width

    def write(name, pts):
        body = "\n".join(f"{x:.6f} {y:.6f}" for x, y in pts)
        (tmp_path / name).write_text(f"version: 1\nn_points: {len(pts)}\n{{\n{body}\n}}\n")
        return tmp_path / name
    return write("neutral.pts", points), write("smile.pts", moved)


def test_aus_and_classify_by_aus_give_what_the_command_gives(tmp_path):
    source_dir = SOURCE_DIR
    """Parity: the same intensities (both sides and each), residual and emotion for a table, a
    stream's plateau and a landmark pair, with the defaults the library's option structs hold."""
    (tmp_path / "aus.csv").write_text("frame,AU06,AU12\n0,0,0\n1,0.3,0.5\n2,0.6,1\n3,0.6,1\n4,0.3,0.5\n")
    assert run_fapkit("au2fap", tmp_path / "aus.csv", "-o", tmp_path / "smile.fap").returncode == 0
    neutral, smile = _smiling_pair(tmp_path)
    cases = [
        (["aus", source_dir / "samples" / "smile.fdt"], fapkit.load_fdt(source_dir / "samples" / "smile.fdt")),
        (["aus", tmp_path / "smile.fap"], tmp_path / "smile.fap"),
        (["aus", "--pair", neutral, smile], (neutral, smile)),
    ]
    sided = [name for name in fapkit.ACTION_UNITS if f"{name}L" in run_fapkit("aus", tmp_path / "smile.fap", "--format",
                                                                               "csv").stdout.splitlines()[0].split(",")]
    for command, what in cases:
        result = run_fapkit(*command, "--format", "csv")
        assert result.returncode == 0, result.stderr
        (row,) = list(csv.DictReader(io.StringIO(result.stdout)))
        estimate = fapkit.estimate_aus(what)
        for i, name in enumerate(fapkit.ACTION_UNITS):
            assert float(row[name]) == pytest.approx(estimate.intensity[i], abs=5e-4), (command, name)
            if name in sided:
                assert float(row[name + "L"]) == pytest.approx(estimate.left[i], abs=5e-4), (command, name)
                assert float(row[name + "R"]) == pytest.approx(estimate.right[i], abs=5e-4), (command, name)
        assert float(row["residual"]) == pytest.approx(estimate.residual, abs=5e-5)
        classified = run_fapkit("classify", "--by", "aus", *command[1:], "--format", "csv")
        assert classified.returncode == 0, classified.stderr
        (line,) = classified.stdout.splitlines()[1:]
        expression, distance = line.split(",")[1:3]
        ours = fapkit.classify(what, by="aus")
        assert ours.expression == expression, command
        assert float(distance) == pytest.approx(ours.ranking[0].distance, abs=5e-5)
    pair = fapkit.estimate_aus((neutral, smile)).as_dict()
    assert pair["AU12"] >= 0.2 and pair["AU06"] >= 0.2
    assert fapkit.classify((neutral, smile), by="aus").expression == "joy"
    # The defaults come from the library: the command's --threshold and --unknown-above.
    help_text = run_fapkit("classify", "--help").stdout
    assert f"above 0={fapkit._AU_DEFAULTS['threshold']:g}\n                              Neutral below" in help_text
    # No one limit by default: each table's own, in the command and here alike.
    assert fapkit._AU_DEFAULTS["unknown_above"] is None
    assert "(default: each table's own limit" in help_text
    # by="aus" takes no library, as the command refuses --by aus --model.
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.classify(tmp_path / "smile.fap", by="aus", library=source_dir / "specs" / "expressions")
    unknown = fapkit.classify(tmp_path / "smile.fap", by="aus", unknown_above=1e-6)
    assert unknown.expression == "unknown"
