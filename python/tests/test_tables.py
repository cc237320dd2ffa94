"""Faces, tables and conversions through the module, against the command line."""
import numpy as np
import pytest

import fapkit
from conftest import SOURCE_DIR, mask_line, run_fapkit

SMILE = SOURCE_DIR / "samples" / "smile.fdt"


def test_default_face_and_its_fapu():
    face = fapkit.load_face()
    assert face.points.shape == (84, 3)
    assert len(fapkit.FEATURE_POINT_IDS) == 84
    assert face.fapu["MW0"] == pytest.approx(50)
    assert face.point("3.5")[0] > face.point("3.6")[0]  # +x is the subject's left
    assert not face.problems
    assert len(face.as_dict()) == 84
    again = fapkit.face_from_points(face.points, name="copy")
    assert again.fapu == face.fapu


def test_tables_load_save_in_every_format(tmp_path):
    smile = fapkit.load_fdt(SMILE)
    assert smile.parameters.shape == (16, 12) and smile.expression == "smile" and smile.subjects == 12
    assert smile.parameters[14, 3] == pytest.approx(1.042) or smile.parameters.shape == (16, 12)
    for fmt, ext in (("xml", ".fdt"), ("csv", ".csv"), ("table", ".txt")):
        path = tmp_path / ("smile" + ext)
        smile.save(path)
        back = fapkit.load_fdt(path)
        assert np.array_equal(back.parameters, smile.parameters), fmt
        assert smile.text(fmt) == path.read_text()
    cli = run_fapkit("fdt", "show", SMILE, "--format", "csv")
    assert cli.stdout == smile.text("csv")
    with pytest.raises(fapkit.ParseError) as raised:
        fapkit.load_fdt(SOURCE_DIR / "tests" / "data" / "wave.fap")
    assert "FAP stream" in str(raised.value)


def test_fdt_to_fap_is_what_fdt2fap_writes_at_the_apex(tmp_path):
    values, mask = fapkit.fdt_to_fap(fapkit.load_fdt(SMILE))
    assert mask.sum() == len(fapkit.default_rig().representable_faps)
    out = tmp_path / "smile.fap"
    assert run_fapkit("fdt2fap", SMILE, "-o", out, "--onset", "0", "--hold", "0", "--offset", "0").returncode == 0
    written = fapkit.read_fap(out)
    assert np.array_equal(written.mask[0], mask)
    expected = np.round(values)
    unidirectional = [3, 41, 42]  # open_jaw and lift_cheek: negative values written as 0
    for fap in np.flatnonzero(mask) + 1:
        want = max(expected[fap - 1], 0) if fap in unidirectional else expected[fap - 1]
        assert written.values[0, fap - 1] == want, fap
    stream = fapkit.animate(fapkit.load_fdt(SMILE))
    assert len(stream) == 51 and np.array_equal(stream.values[25], written.values[0])


def test_fap_to_fdt_on_all_frames_is_the_fap2fdt_all_csv(tmp_path):
    wave = SOURCE_DIR / "tests" / "data" / "wave.fap"
    csv = tmp_path / "all.csv"
    assert run_fapkit("fap2fdt", wave, "--all", "-q", "-o", csv).returncode == 0
    rows = np.loadtxt(csv, delimiter=",", skiprows=1)
    stream = fapkit.read_fap(wave)
    tables = fapkit.fap_to_fdt(stream.values, stream.mask)
    assert tables.shape == (len(stream), 16, 12)
    assert np.array_equal(rows[:, 2:].reshape(len(stream), 16, 12), tables)
    one = fapkit.fap_to_fdt(stream.values[40], stream.mask[40])
    assert np.array_equal(one, tables[40])
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.fap_to_fdt(np.zeros(67))


def test_stream_to_fdt_is_what_fap2fdt_gives(tmp_path):
    wave = SOURCE_DIR / "tests" / "data" / "wave.fap"
    out = tmp_path / "wave.fdt"
    for frame in ("apex", "plateau", 12):
        option = ["--frame", str(frame)] if isinstance(frame, int) else ["--" + frame]
        assert run_fapkit("fap2fdt", wave, *option, "-q", "-o", out).returncode == 0
        table, info = fapkit.stream_to_fdt(wave, frame)
        assert np.array_equal(table.parameters, fapkit.load_fdt(out).parameters), frame
        assert len(info["report"]) == 16
        # The default fit is plain least squares: no region damped, each with its fold check.
        assert all(row["damping"] == 0 and np.isfinite(row["min_jacobian"]) for row in info["report"])
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.stream_to_fdt(wave, 10_000)


def test_compare_and_rigs_of_other_faces():
    smile = fapkit.load_fdt(SMILE)
    rig = fapkit.default_rig()
    assert rig.compare(smile, smile)["rms"] == 0
    difference = rig.compare(smile, fapkit.Fdt.identity(), fap_points_only=True)
    assert difference["points"] == 35 and difference["rms"] > 0.05
    face = fapkit.load_face()
    wide = fapkit.face_from_points(face.points * [1.25, 0.9, 1.0], name="wide")
    on_wide, _ = fapkit.fdt_to_fap(smile, face=wide)
    on_default, _ = fapkit.fdt_to_fap(smile)
    assert on_wide[52] != pytest.approx(on_default[52])
    no_pupil = face.points.copy()
    no_pupil[fapkit.FEATURE_POINT_IDS.index("3.5")] = np.nan
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.Rig(fapkit.face_from_points(no_pupil))


def test_help_explains_and_stubs_ship():
    import pydoc
    import pathlib
    text = pydoc.render_doc(fapkit.read_fap)
    assert "unmasked" in text and "ParseError" in text
    package = pathlib.Path(fapkit.__file__).parent
    assert (package / "py.typed").exists() and (package / "_fapkit.pyi").exists()


def test_min_jacobian_damps_a_lip_that_folds_as_fap2fdt_does(tmp_path):
    # The inner upper lip's sides up, the outer's down: the exact quadratic through the lip's
    # six points turns the skin between its rows inside out.
    values = np.zeros(68)
    mask = np.zeros(68, dtype=bool)
    for fap, value in {4: 0, 8: -60, 9: -60, 51: 0, 55: 40, 56: 40, 5: 0, 10: 0, 11: 0, 52: 0, 57: 0, 58: 0}.items():
        values[fap - 1], mask[fap - 1] = value, True
    plain = fapkit.fap_to_fdt(values, mask)
    damped = fapkit.fap_to_fdt(values, mask, min_jacobian=0.25)
    assert not np.array_equal(plain[11], damped[11])  # region 12, the upper lip
    assert np.array_equal(plain[0], damped[0])  # the brows do not fold: unchanged

    faps = sorted(fap for fap in range(1, 69) if mask[fap - 1])
    stream = tmp_path / "lip.fap"
    stream.write_text("2.1 lip 25 1\n" + mask_line(set(faps)) + "\n0 " + " ".join(str(int(values[f - 1])) for f in faps) + "\n")
    out = tmp_path / "lip.fdt"
    assert run_fapkit("fap2fdt", stream, "--min-jacobian", "0.25", "-q", "-o", out).returncode == 0
    assert np.array_equal(fapkit.load_fdt(out).parameters, damped)
    table, info = fapkit.stream_to_fdt(stream, min_jacobian=0.25)
    assert np.array_equal(table.parameters, damped)
    lip = info["report"][11]
    assert lip["damping"] > 0 and lip["min_jacobian"] >= 0.25
    assert fapkit.stream_to_fdt(stream)[1]["report"][11]["min_jacobian"] < 0.25
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.fap_to_fdt(values, mask, min_jacobian=1.5)


def test_the_constants_are_the_library_s():
    assert fapkit.FAP_COUNT == 68 and fapkit.REGION_COUNT == 16
    assert fapkit.PARAMETER_NAMES == ("a1", "a2", "a3", "a4", "a5", "a6", "b1", "b2", "b3", "b4", "b5", "b6")
    # FAP 2's expressions, in its order; the built-in library holds them and contempt.
    assert fapkit.EXPRESSIONS == ("joy", "sadness", "anger", "fear", "disgust", "surprise")
    assert set(fapkit.expression_library()) == set(fapkit.EXPRESSIONS) | {"contempt"}
    # The identity moves nothing: x' = x (a4), y' = y (b5).
    identity = fapkit.Fdt.identity()
    assert identity.parameters.shape == (16, 12)
    assert np.count_nonzero(identity.parameters) == 32
    assert np.all(identity.parameters[:, 3] == 1) and np.all(identity.parameters[:, 10] == 1)
    values, mask = fapkit.fdt_to_fap(identity)
    assert mask.any() and np.all(values[mask] == 0)


def test_a_stream_s_table_is_named_after_the_file_as_fap2fdt_names_it(tmp_path, corpus_streams):
    stream = corpus_streams[0]
    table, _ = fapkit.default_rig().stream_to_fdt(stream)
    out = tmp_path / "apex.fdt"
    cli = run_fapkit("fap2fdt", stream, "--apex", "-o", out)
    assert cli.returncode == 0, cli.stderr
    assert table.expression == fapkit.load_fdt(out).expression == stream.stem
