"""The command line and the Python module answer alike: tables of cases, each run through the
command (`fapkit classify --format csv`, `aus`, `fap2fdt`) and through the Python call of the same
operation, compared value for value (verdict, distance, intensity, the second and its distance;
units; the table's text), and tables of refusals, each an exit code and the exception Python
raises for it."""
import os
import shutil
import subprocess

import numpy as np
import pytest

import fapkit
from conftest import SOURCE_DIR, run_fapkit
from test_expressions import _labelled_pairs

SMILE = SOURCE_DIR / "samples" / "smile.fdt"
WAVE = SOURCE_DIR / "tests" / "data" / "wave.fap"
NEUTRAL_68 = SOURCE_DIR / "tests" / "data" / "landmarks" / "default68.pts"
SMILE_68 = SOURCE_DIR / "tests" / "data" / "landmarks" / "smile68.pts"
FACE_PTS = SOURCE_DIR / "samples" / "face.pts"


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    folder = tmp_path_factory.mktemp("model")
    pairs = _labelled_pairs(folder)
    trained = run_fapkit("expressions", "train", "--pairs", pairs, "-o", folder / "model")
    assert trained.returncode == 0, trained.stderr
    return folder / "model"


# (case, the command's arguments after `classify --format csv`, the Python call's input and
# options); "MODEL" stands for the trained model's folder.
CASES = [
    ("a table", [SMILE], SMILE, {}),
    ("a stream's plateau", [WAVE], WAVE, {}),
    ("a stream's segments", ["--all", WAVE], WAVE, {"all": True}),
    ("a landmark pair", ["--pair", NEUTRAL_68, SMILE_68], (NEUTRAL_68, SMILE_68), {}),
    ("a landmark pair, the neutral's pupils, exact fits", ["--pair", NEUTRAL_68, SMILE_68, "--pupils", "neutral", "--exact"],
     (NEUTRAL_68, SMILE_68), {"pupils": "neutral", "exact": True}),
    ("a table by action units", ["--by", "aus", SMILE], SMILE, {"by": "aus"}),
    ("a stream by action units", ["--by", "aus", WAVE], WAVE, {"by": "aus"}),
    ("a pair by action units", ["--by", "aus", "--pair", NEUTRAL_68, SMILE_68], (NEUTRAL_68, SMILE_68), {"by": "aus"}),
    ("a fixed unknown distance", ["--unknown-above", "0.05", SMILE], SMILE, {"unknown_above": 0.05}),
    ("a neutral threshold", ["--threshold", "0.5", WAVE], WAVE, {"threshold": 0.5}),
    ("per-point weights", ["--weights", "per_point", SMILE], SMILE, {"weights": "per_point"}),
    # A model trained on feature-point pairs once failed on tables and streams ("no built-in layout fp").
    ("a table by a model", ["--model", "MODEL", SMILE], SMILE, {"model": "MODEL"}),
    ("a stream by a model", ["--model", "MODEL", WAVE], WAVE, {"model": "MODEL"}),
]


def _csv_fields(result: fapkit.Classification):
    best = result.ranking[0]
    second = best if result.neutral else result.ranking[1] if len(result.ranking) > 1 else None
    return [result.expression, f"{0.0 if result.neutral else best.distance:.4f}",
            f"{0.0 if result.neutral else best.intensity:.3f}", second.expression if second else "",
            f"{second.distance:.4f}" if second else ""]


def _python(what, options):
    options = dict(options)
    if options.pop("all", False):
        return fapkit.classify_segments(what, **options)
    return [fapkit.classify(what, **options)]


@pytest.mark.parametrize("case, args, what, options", CASES, ids=[case[0] for case in CASES])
def test_classify_answers_alike(case, args, what, options, model):
    args = [model if a == "MODEL" else a for a in args]
    options = {k: model if v == "MODEL" else v for k, v in options.items()}
    cli = run_fapkit("classify", "--format", "csv", *args)
    assert cli.returncode == 0, cli.stderr
    rows = [line.split(",")[1:] for line in cli.stdout.splitlines()[1:]]
    assert rows, cli.stdout
    assert [_csv_fields(result) for result in _python(what, options)] == rows


def test_a_table_file_is_classified_as_the_command_classifies_it():
    # Before one operation answered both, Python read every path as a stream.
    result = fapkit.classify(str(SMILE))
    assert result.expression == "joy" and result.part == "table"


# (case, the command's arguments after `classify`, its exit code, the Python call, the exception).
REFUSALS = [
    ("landmarks given as an input", [FACE_PTS], 2, lambda m: fapkit.classify(FACE_PTS), fapkit.InvalidArgument),
    ("action units with a library", ["--by", "aus", "--library", "MODEL", SMILE], 2,
     lambda m: fapkit.classify(SMILE, by="aus", library=m), fapkit.InvalidArgument),
    ("action units with a model", ["--by", "aus", "--model", "MODEL", SMILE], 2,
     lambda m: fapkit.classify(SMILE, by="aus", model=m), fapkit.InvalidArgument),
    ("a library and a model", ["--library", "MODEL", "--model", "MODEL", SMILE], 2,
     lambda m: fapkit.classify(SMILE, library=m, model=m), fapkit.InvalidArgument),
    ("a file that is not there", [SOURCE_DIR / "no-such.fap"], 1,
     lambda m: fapkit.classify(SOURCE_DIR / "no-such.fap"), fapkit.FapkitError),
    ("a threshold of 0", ["--threshold", "0", SMILE], 2, lambda m: fapkit.classify(SMILE, threshold=0), fapkit.InvalidArgument),
]


@pytest.mark.parametrize("case, args, code, call, raised", REFUSALS, ids=[case[0] for case in REFUSALS])
def test_classify_refuses_alike(case, args, code, call, raised, model):
    cli = run_fapkit("classify", *[model if a == "MODEL" else a for a in args])
    assert cli.returncode == code, cli.stderr
    with pytest.raises(raised):
        call(model)


# (case, the command's arguments after `aus --format csv`, the Python call's input and options).
AUS_CASES = [
    ("a table", [SMILE], SMILE, {}),
    ("a stream's plateau", [WAVE], WAVE, {}),
    ("a stream's every frame", ["--all", WAVE], WAVE, {"all_frames": True}),
    ("a landmark pair", ["--pair", NEUTRAL_68, SMILE_68], (NEUTRAL_68, SMILE_68), {}),
    ("a landmark pair, the neutral's pupils", ["--pair", NEUTRAL_68, SMILE_68, "--pupils", "neutral"],
     (NEUTRAL_68, SMILE_68), {"pupils": "neutral"}),
    ("a track", [SOURCE_DIR / "samples" / "smile-track.csv"], SOURCE_DIR / "samples" / "smile-track.csv", {}),
    ("a track's neutral frame and rate", ["--neutral-frame", "3", "--fps", "20", SOURCE_DIR / "samples" / "smile-track.csv"],
     SOURCE_DIR / "samples" / "smile-track.csv", {"neutral_frame": 3, "fps": 20}),
]


@pytest.mark.parametrize("case, args, what, options", AUS_CASES, ids=[case[0] for case in AUS_CASES])
def test_aus_answer_alike(case, args, what, options):
    cli = run_fapkit("aus", "--format", "csv", *args)
    assert cli.returncode == 0, cli.stderr
    header, *lines = cli.stdout.splitlines()
    assert header.split(",")[2:2 + len(fapkit.ACTION_UNITS)] == list(fapkit.ACTION_UNITS)
    estimate = fapkit.estimate_aus(what, **options)
    rows = estimate.intensity.reshape(-1, len(fapkit.ACTION_UNITS))
    assert len(rows) == len(lines)
    for line, row in zip(lines, rows):
        fields = line.split(",")
        assert fields[2:2 + len(row)] == [f"{value + 0.0:.3f}" for value in row]


def test_aus_refuse_alike():
    cli = run_fapkit("aus", "--all", "--pair", NEUTRAL_68, SMILE_68)
    assert cli.returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.estimate_aus((NEUTRAL_68, SMILE_68), all_frames=True)
    assert run_fapkit("aus", SOURCE_DIR / "samples" / "face.png").returncode == 1
    with pytest.raises(fapkit.FapkitError):
        fapkit.estimate_aus(SOURCE_DIR / "samples" / "face.png")


@pytest.fixture(scope="module")
def streams(tmp_path_factory):
    """A folder of two streams: the smile animated on the default face, and the wave."""
    folder = tmp_path_factory.mktemp("streams")
    made = run_fapkit("fdt2fap", SMILE, "-o", folder / "smile.fap")
    assert made.returncode == 0, made.stderr
    (folder / "wave.fap").write_bytes(WAVE.read_bytes())
    return folder


# (case, the command's arguments after `fap2fdt -q`, the Python call's streams and options);
# "SMILE", "FOLDER" stand for the fixture's smile stream and folder.
FAP2FDT_CASES = [
    ("a stream's apex", [WAVE], WAVE, {}),
    ("a stream's plateau, named", ["--plateau", "--expression", "hello", WAVE], WAVE,
     {"frame": "plateau", "expression": "hello"}),
    ("a frame with shared points", ["--frame", "12", "--shared-points", WAVE], WAVE, {"frame": 12, "shared_points": True}),
    ("a fold bound", ["--min-jacobian", "0.25", "SMILE"], "SMILE", {"min_jacobian": 0.25}),
    ("the paper's plain least squares", ["--exact", "SMILE"], "SMILE", {"exact": True}),
    ("two streams' mean", ["SMILE", WAVE], ["SMILE", WAVE], {}),
    ("a folder's mean on one thread", ["-j", "1", "FOLDER"], "FOLDER", {"jobs": 1}),
]


def _stream_path(value, streams):
    return {"SMILE": streams / "smile.fap", "FOLDER": streams}.get(value, value) if isinstance(value, str) else value


@pytest.mark.parametrize("case, args, what, options", FAP2FDT_CASES, ids=[case[0] for case in FAP2FDT_CASES])
def test_fap2fdt_answers_alike(case, args, what, options, streams, tmp_path):
    out = tmp_path / "table.fdt"
    cli = run_fapkit("fap2fdt", "-q", *[_stream_path(a, streams) for a in args], "-o", out)
    assert cli.returncode == 0, cli.stderr
    what = [_stream_path(p, streams) for p in what] if isinstance(what, list) else _stream_path(what, streams)
    table, fits = fapkit.stream_to_fdt(what, **options)
    assert table.text("xml") == out.read_text()
    several = isinstance(fits, list)
    assert several == (table.subjects is not None and table.subjects > 1)
    for fit in fits if several else [fits]:
        assert len(fit["report"]) == 16


def test_fap2fdt_refuses_alike(streams, tmp_path):
    out = tmp_path / "table.fdt"
    # A frame past the stream's end; one of two streams failing (nothing written); no stream at all.
    assert run_fapkit("fap2fdt", "--frame", "10000", WAVE, "-o", out).returncode == 1
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.stream_to_fdt(WAVE, 10_000)
    broken = tmp_path / "broken.fap"
    broken.write_text("2.1\n")
    assert run_fapkit("fap2fdt", WAVE, broken, "-o", out).returncode == 1
    assert not out.exists()
    with pytest.raises(fapkit.ParseError):
        fapkit.stream_to_fdt([WAVE, broken])
    empty = tmp_path / "empty"
    empty.mkdir()
    assert run_fapkit("fap2fdt", empty, "-o", out).returncode == 1
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.stream_to_fdt(empty)


def test_python_defaults_are_the_library_s():
    # The signatures take the library's option structs' defaults, never numbers written again.
    import inspect
    defaults = fapkit._DEFAULTS
    assert defaults == {"fps": 25, "onset": 0.5, "hold": 1.0, "offset": 0.5, "intensity": 1, "reach": 0.6}
    assert inspect.signature(fapkit.write_fap).parameters["fps"].default == defaults["fps"]
    assert inspect.signature(fapkit.animate_script).parameters["fps"].default == defaults["fps"]
    animate = inspect.signature(fapkit.Rig.animate).parameters
    assert [animate[name].default for name in ("fps", "onset", "hold", "offset")] == \
        [defaults[name] for name in ("fps", "onset", "hold", "offset")]
    assert inspect.signature(fapkit.warp).parameters["reach"].default == defaults["reach"]
    for function in (fapkit.classify, fapkit.classify_segments):
        # None: the library's ClassifyRequest default.
        assert inspect.signature(function).parameters["threshold"].default is None


# (case, the arguments after `track2fap TRACK -o OUT`, the keyword options of fapkit.track_to_fap).
TRACK2FAP_CASES = [
    ("the defaults", [], {}),
    ("a neutral frame and a rate", ["--neutral-frame", "2", "--fps", "25"], {"neutral_index": 2, "fps": 25}),
    ("a confidence floor", ["--min-confidence", "0.5"], {"min_confidence": 0.5}),
    ("a fold bound and the shared pupils", ["--min-jacobian", "0.25", "--pupils", "neutral"],
     {"min_jacobian": 0.25, "pupils": "neutral"}),
    ("a neutral file", ["--neutral", NEUTRAL_68], {"neutral_file": NEUTRAL_68}),
    ("direct, named", ["--direct", "--name", "hello"], {"direct": True, "name": "hello"}),
]


@pytest.mark.parametrize("case, args, options", TRACK2FAP_CASES, ids=[case[0] for case in TRACK2FAP_CASES])
def test_track2fap_answers_alike(case, args, options, tmp_path):
    track = SOURCE_DIR / "samples" / "smile-track.csv"
    out = tmp_path / "cli.fap"
    cli = run_fapkit("track2fap", track, "-o", out, *args)
    assert cli.returncode == 0, cli.stderr
    written, python = fapkit.read_fap(out), fapkit.track_to_fap(track, **options)
    np.testing.assert_array_equal(python.mask, written.mask)
    np.testing.assert_array_equal(python.values, written.values)
    np.testing.assert_array_equal(python.frame_numbers, written.frame_numbers)
    assert (python.fps, python.name) == (written.fps, written.name)


def test_track2fap_refuses_alike(tmp_path):
    track = SOURCE_DIR / "samples" / "smile-track.csv"
    assert run_fapkit("track2fap", track, "--min-jacobian", "1.5", "-o", tmp_path / "x.fap").returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.track_to_fap(track, min_jacobian=1.5)
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.track_to_fap(track, loudness=3)
    # Every row of the sample track is at 0.98: a floor above it leaves nothing.
    assert run_fapkit("track2fap", track, "--min-confidence", "0.99", "-o", tmp_path / "x.fap").returncode == 1
    with pytest.raises(fapkit.FapkitError):
        fapkit.track_to_fap(track, min_confidence=0.99)
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.track_to_fap(np.zeros((3, 68, 2)), min_face=20)


@pytest.fixture(scope="module")
def portrait_video(tmp_path_factory):
    """Four frames of the sample portrait as an MPEG-4 video (skipped without ffmpeg or dlib's model)."""
    if shutil.which("ffmpeg") is None:
        pytest.skip("ffmpeg is not installed")
    if not os.path.exists(fapkit._fapkit.default_shape_model):
        pytest.skip("dlib's shape predictor model is absent (Debian: libdlib-data)")
    video = tmp_path_factory.mktemp("video") / "face.mp4"
    made = subprocess.run(["ffmpeg", "-v", "error", "-loop", "1", "-i", SOURCE_DIR / "samples" / "face.png", "-frames:v",
                           "4", "-vf", "scale=320:-2", "-r", "10", "-c:v", "mpeg4", video])
    assert made.returncode == 0
    return video


# (case, the arguments after `track VIDEO -o OUT`, the keyword options of fapkit.track_video_file).
TRACK_CASES = [
    ("the defaults", [], {}),
    ("every face", ["--all-faces"], {"all_faces": True}),
    ("searched every frame, unsmoothed", ["--every", "1", "--no-smooth"], {"every": 1, "smooth": False}),
    ("the landmarks as the predictor places them", ["--no-flow"], {"flow": False}),
    ("a smallest face and a follow limit", ["--min-face", "80", "--follow", "2"], {"min_face": 80, "follow": 2}),
]


@pytest.mark.parametrize("case, args, options", TRACK_CASES, ids=[case[0] for case in TRACK_CASES])
def test_track_answers_alike(case, args, options, portrait_video, tmp_path):
    cli = run_fapkit("track", portrait_video, "-o", tmp_path / "cli.csv", *args)
    assert cli.returncode == 0, cli.stderr
    summary = fapkit.track_video_file(portrait_video, tmp_path / "python.csv", **options)
    assert (tmp_path / "python.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    assert summary["summary"] == cli.stderr.strip()
    assert (summary["frames"], summary["found"], summary["faces"]) == (4, 4, 1)


def test_track_refuses_alike(portrait_video, tmp_path):
    # An output that is not a CSV: refused before the video is opened, nothing written.
    assert run_fapkit("track", portrait_video, "-o", tmp_path / "t.fap").returncode == 1
    with pytest.raises(fapkit.InvalidArgument, match="OpenFace-compatible CSV"):
        fapkit.track_video_file(portrait_video, tmp_path / "t.fap")
    assert run_fapkit("track", portrait_video, "--all-faces", "--face-index", "1", "-o", tmp_path / "t.csv").returncode == 2
    with pytest.raises(fapkit.InvalidArgument, match="does not go with all faces"):
        fapkit.track_video_file(portrait_video, tmp_path / "t.csv", all_faces=True, face_index=1)
    assert list(tmp_path.iterdir()) == []


def test_track_video_of_every_face_gives_the_rows_of_each_face_id(portrait_video, tmp_path):
    assert run_fapkit("track", portrait_video, "--all-faces", "-o", tmp_path / "faces.csv").returncode == 0
    tracks = fapkit.track_video(portrait_video, all_faces=True)
    assert list(tracks) == [0]
    written = fapkit.read_landmark_track(tmp_path / "faces.csv", frontalise=False)
    np.testing.assert_array_equal(tracks[0].points, written.points)
    np.testing.assert_array_equal(tracks[0].frame_numbers, written.frame_numbers)


@pytest.mark.filterwarnings("ignore::fapkit.FapWarning")  # the rows of the other face, counted
def test_track2fap_reads_the_face_id_asked_for(tmp_path):
    # The sample track as face 0 beside a copy of it moved 5 px as face 1, rows interleaved.
    lines = (SOURCE_DIR / "samples" / "smile-track.csv").read_text().splitlines()
    header = [name.strip() for name in lines[0].split(",")]
    rows = []
    for line in lines[1:]:
        fields = [field.strip() for field in line.split(",")]
        rows.append(", ".join(fields))
        moved = [str(float(value) + 5) if name.startswith(("x_", "y_")) else value for name, value in zip(header, fields)]
        moved[header.index("face_id")] = "1"
        rows.append(", ".join(moved))
    track = tmp_path / "two.csv"
    track.write_text("\n".join([lines[0]] + rows) + "\n")
    for face in (0, 1):
        written = _track2fap_written(tmp_path, track, "--face-id", str(face))
        python = fapkit.track_to_fap(track, face_id=face)
        np.testing.assert_array_equal(python.values, written.values)
    # A face moved as a whole makes the same expression: both faces give one stream.
    np.testing.assert_array_equal(fapkit.track_to_fap(track, face_id=1).values, fapkit.track_to_fap(track).values)
    assert run_fapkit("track2fap", track, "--face-id", "2", "-o", tmp_path / "x.fap").returncode == 1
    with pytest.raises(fapkit.ParseError, match="no usable row has face_id 2; the face_ids of its usable rows: 0, 1"):
        fapkit.track_to_fap(track, face_id=2)


def _track2fap_written(tmp_path, track, *args):
    out = tmp_path / "cli.fap"
    cli = run_fapkit("track2fap", track, "-o", out, *args)
    assert cli.returncode == 0, cli.stderr
    return fapkit.read_fap(out)


# (case, the arguments after `track2fdt TRACK -o OUT.fdt`, the keyword options of fapkit.track_to_fdt).
TRACK2FDT_CASES = [
    ("the defaults", [], {}),
    ("the plateau", ["--plateau"], {"frame": "plateau"}),
    ("a frame, a neutral frame, a name", ["--frame", "5", "--neutral-frame", "1", "--expression", "hello"],
     {"frame": 5, "neutral_index": 1, "expression": "hello"}),
    ("a neutral file", ["--neutral", NEUTRAL_68], {"neutral_file": NEUTRAL_68}),
    ("a fold bound and the shared pupils", ["--min-jacobian", "0.25", "--pupils", "neutral"],
     {"min_jacobian": 0.25, "pupils": "neutral"}),
    ("a confidence floor", ["--min-confidence", "0.5"], {"min_confidence": 0.5}),
]


@pytest.mark.parametrize("case, args, options", TRACK2FDT_CASES, ids=[case[0] for case in TRACK2FDT_CASES])
def test_track2fdt_answers_alike(case, args, options, tmp_path):
    track = SOURCE_DIR / "samples" / "smile-track.csv"
    cli = run_fapkit("track2fdt", track, "-o", tmp_path / "cli.fdt", *args)
    assert cli.returncode == 0, cli.stderr
    table, chosen = fapkit.track_to_fdt(track, **options)
    fapkit.save_fdt(table, tmp_path / "python.fdt")
    assert (tmp_path / "python.fdt").read_bytes() == (tmp_path / "cli.fdt").read_bytes()
    assert chosen["frames"] == 121
    if "frame" in options and isinstance(options["frame"], int):
        assert chosen["frame_index"] == options["frame"]


def test_track2fdt_refuses_alike(tmp_path):
    track = SOURCE_DIR / "samples" / "smile-track.csv"
    out = tmp_path / "x.fdt"
    assert run_fapkit("track2fdt", track, "--min-jacobian", "1.5", "-o", out).returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.track_to_fdt(track, min_jacobian=1.5)
    with pytest.raises(fapkit.InvalidArgument, match="takes no option loudness"):
        fapkit.track_to_fdt(track, loudness=3)
    assert run_fapkit("track2fdt", track, "--neutral-frame", "1", "--neutral", NEUTRAL_68, "-o", out).returncode == 2
    with pytest.raises(fapkit.InvalidArgument, match="not both"):
        fapkit.track_to_fdt(track, neutral_index=1, neutral_file=NEUTRAL_68)
    # Every row of the sample track is at 0.98: a floor above it leaves nothing.
    assert run_fapkit("track2fdt", track, "--min-confidence", "0.99", "-o", out).returncode == 1
    with pytest.raises(fapkit.FapkitError):
        fapkit.track_to_fdt(track, min_confidence=0.99)
    assert not out.exists()


# (case, the arguments after `fdt2fap TABLE -o OUT.fap`, the keyword timing of fapkit.animate).
FDT2FAP_CASES = [
    ("the defaults", [], {}),
    ("a rate and a hold", ["--fps", "10", "--hold", "0.3"], {"fps": 10, "hold": 0.3}),
    ("half the table, quick", ["--intensity", "0.5", "--onset", "0.1", "--offset", "0.1"],
     {"intensity": 0.5, "onset": 0.1, "offset": 0.1}),
]


@pytest.mark.parametrize("case, args, timing", FDT2FAP_CASES, ids=[case[0] for case in FDT2FAP_CASES])
def test_fdt2fap_answers_alike(case, args, timing, tmp_path):
    cli = run_fapkit("fdt2fap", SMILE, "-o", tmp_path / "cli.fap", *args)
    assert cli.returncode == 0, cli.stderr
    stream = fapkit.animate(fapkit.load_fdt(SMILE), **timing)
    written = fapkit.read_fap(tmp_path / "cli.fap")
    np.testing.assert_array_equal(stream.values, written.values)
    np.testing.assert_array_equal(stream.mask, written.mask)
    assert (stream.fps, stream.name) == (written.fps, written.name)
    # Written by Python, the same bytes.
    fapkit.write_fap(tmp_path / "python.fap", stream.values, stream.mask, fps=stream.fps, name=stream.name)
    assert (tmp_path / "python.fap").read_bytes() == (tmp_path / "cli.fap").read_bytes()


def test_validate_answers_alike(tmp_path):
    import json
    cases = [WAVE, SOURCE_DIR / "samples" / "smile.fdt"] + sorted((SOURCE_DIR / "tests" / "data" / "malformed").glob("*.fap"))[:8]
    for path in cases:
        cli = run_fapkit("validate", "--format", "json", path)
        record = json.loads(cli.stdout)[0]
        report = fapkit.validate(path)
        assert report.valid() == (cli.returncode == 0), path
        assert sorted(f.code for f in report.errors) == sorted(e["code"] for e in record["errors"]), path
        assert sorted(f.code for f in report.warnings) == sorted(w["code"] for w in record["warnings"]), path
        text = run_fapkit("validate", path)
        assert report.summary == text.stdout.strip(), path


@pytest.fixture(scope="module")
def labelled_pairs(tmp_path_factory):
    return _labelled_pairs(tmp_path_factory.mktemp("labelled"))


# (case, the landmark options of `expressions train` and `evaluate`, the same as keywords).
LABELLED_CASES = [
    ("the defaults", [], {}),
    ("the neutral's pupils", ["--pupils", "neutral"], {"pupils": "neutral"}),
    ("a fold bound", ["--min-jacobian", "0.4"], {"min_jacobian": 0.4}),
]


@pytest.mark.parametrize("case, args, options", LABELLED_CASES, ids=[case[0] for case in LABELLED_CASES])
def test_training_writes_the_model_the_command_writes(case, args, options, labelled_pairs, tmp_path):
    cli = run_fapkit("expressions", "train", "--pairs", labelled_pairs, "-o", tmp_path / "cli", *args)
    assert cli.returncode == 0, cli.stderr
    tables = fapkit.train_expressions(labelled_pairs, output=tmp_path / "python", **options)
    written = sorted(path.name for path in (tmp_path / "cli").iterdir())
    assert written == sorted(path.name for path in (tmp_path / "python").iterdir())
    assert "discriminant.xml" in written and len(written) == len(tables) + 1
    for name in written:
        assert (tmp_path / "cli" / name).read_bytes() == (tmp_path / "python" / name).read_bytes(), name
    # Trained without a folder, the same tables.
    in_memory = fapkit.train_expressions(labelled_pairs, **options)
    for label, table in tables.items():
        np.testing.assert_array_equal(in_memory[label].parameters, table.parameters)


@pytest.mark.parametrize("case, args, options", LABELLED_CASES + [("the nearest table", ["--nearest-table"],
                                                                    {"nearest_table": True})],
                         ids=[case[0] for case in LABELLED_CASES] + ["the nearest table"])
def test_evaluation_answers_alike(case, args, options, labelled_pairs):
    import json
    cli = run_fapkit("expressions", "evaluate", "--pairs", labelled_pairs, "--format", "json", *args)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads(cli.stdout)
    evaluation = fapkit.evaluate_expressions(labelled_pairs, **options)
    for key in ("recognised", "total", "labels", "confusion"):
        assert evaluation[key] == expected[key], key


def test_training_and_evaluation_refuse_alike(labelled_pairs, tmp_path):
    # A model folder where a file is.
    (tmp_path / "taken").write_text("a file\n")
    assert run_fapkit("expressions", "train", "--pairs", labelled_pairs, "-o", tmp_path / "taken").returncode == 1
    with pytest.raises(fapkit.FapkitError):
        fapkit.train_expressions(labelled_pairs, output=tmp_path / "taken")
    # A pairs file that is not there.
    missing = tmp_path / "missing.csv"
    assert run_fapkit("expressions", "evaluate", "--pairs", missing).returncode == 1
    with pytest.raises(fapkit.FapIOError):
        fapkit.evaluate_expressions(missing)
    # An option neither knows.
    assert run_fapkit("expressions", "train", "--pairs", labelled_pairs, "-o", tmp_path / "m", "--colour", "red").returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.train_expressions(labelled_pairs, colour="red")


LANDMARKS = SOURCE_DIR / "tests" / "data" / "landmarks"
# (case, the pairs given to `landmarks2fdt`, its options, the same as keywords).
LANDMARKS2FDT_CASES = [
    ("one pair", [(NEUTRAL_68, SMILE_68)], [], {}),
    ("one pair named", [(NEUTRAL_68, SMILE_68)], ["--expression", "grin"], {"expression": "grin"}),
    ("two pairs, their mean", [(NEUTRAL_68, SMILE_68), (LANDMARKS / "default68.txt", LANDMARKS / "smile68.txt")], [], {}),
    ("a sequence's set", [(LANDMARKS / "default-fp.csv", LANDMARKS / "smile-fp-sequence.csv")], ["--frame", "1"],
     {"frame": 1}),
    ("a sequence's apex, the neutral's pupils", [(LANDMARKS / "default-fp.csv", LANDMARKS / "smile-fp-sequence.csv")],
     ["--pupils", "neutral"], {"pupils": "neutral"}),
    ("a fold bound", [(NEUTRAL_68, SMILE_68)], ["--min-jacobian", "0.5"], {"min_jacobian": 0.5}),
    ("the paper's plain least squares", [(NEUTRAL_68, SMILE_68)], ["--exact"], {"exact": True}),
]


@pytest.mark.parametrize("case, pairs, args, options", LANDMARKS2FDT_CASES, ids=[case[0] for case in LANDMARKS2FDT_CASES])
def test_landmarks2fdt_answers_alike(case, pairs, args, options, tmp_path):
    files = [path for pair in pairs for path in pair]
    cli = run_fapkit("landmarks2fdt", *files, "-o", tmp_path / "cli.fdt", *args)
    assert cli.returncode == 0, cli.stderr
    if len(pairs) == 1:
        table, report = fapkit.landmarks_to_fdt(*pairs[0], **options)
        assert len(report) == fapkit.REGION_COUNT
    else:
        table, reports = fapkit.landmarks_to_fdt([n for n, _ in pairs], [e for _, e in pairs], **options)
        assert len(reports) == len(pairs)
    table.save(tmp_path / "python.fdt")
    assert (tmp_path / "python.fdt").read_bytes() == (tmp_path / "cli.fdt").read_bytes()


def test_exact_and_a_fold_bound_exclude_each_other_alike(tmp_path):
    assert run_fapkit("landmarks2fdt", NEUTRAL_68, SMILE_68, "--exact", "--min-jacobian", "0.2",
                      "-o", tmp_path / "out.fdt").returncode == 2
    for options in ({"exact": True, "min_jacobian": 0.2}, {"min_jacobian": 0.2, "exact": True}):
        with pytest.raises(fapkit.InvalidArgument):
            fapkit.landmarks_to_fdt(NEUTRAL_68, SMILE_68, **options)
        with pytest.raises(fapkit.InvalidArgument):
            fapkit.stream_to_fdt(WAVE, **options)


def test_landmarks2fdt_refuses_alike(tmp_path):
    missing = tmp_path / "missing.pts"
    assert run_fapkit("landmarks2fdt", NEUTRAL_68, missing, "-o", tmp_path / "out.fdt").returncode == 1
    with pytest.raises(fapkit.FapIOError):
        fapkit.landmarks_to_fdt(NEUTRAL_68, missing)
    # Past the sequence's last set.
    sequence = (LANDMARKS / "default-fp.csv", LANDMARKS / "smile-fp-sequence.csv")
    assert run_fapkit("landmarks2fdt", *sequence, "--frame", "99", "-o", tmp_path / "out.fdt").returncode == 1
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.landmarks_to_fdt(*sequence, frame=99)
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.landmarks_to_fdt([NEUTRAL_68], [SMILE_68, SMILE_68])
    assert not (tmp_path / "out.fdt").exists()


@pytest.fixture(scope="module")
def smiles(tmp_path_factory):
    """The sample smile animated at full and at half intensity."""
    folder = tmp_path_factory.mktemp("smiles")
    for name, intensity in [("full", "1"), ("half", "0.5")]:
        assert run_fapkit("fdt2fap", SMILE, "-o", folder / f"{name}.fap", "--intensity", intensity).returncode == 0
    return folder


# (case, the options of `convert`, the same as keywords).
CONVERT_CASES = [
    ("the defaults", [], {}),
    ("Greta's dialect", ["--dialect", "greta"], {"dialect": "greta"}),
    ("resampled", ["--fps", "50"], {"fps": 50}),
    ("the source's numbers", ["--keep-frame-numbers"], {"keep_frame_numbers": True}),
]


@pytest.mark.parametrize("case, args, options", CONVERT_CASES, ids=[case[0] for case in CONVERT_CASES])
def test_convert_writes_the_bytes_the_command_writes(case, args, options, tmp_path):
    assert run_fapkit("convert", WAVE, "-o", tmp_path / "cli.fap", *args).returncode == 0
    fapkit.convert_stream(WAVE, tmp_path / "python.fap", **options)
    assert (tmp_path / "python.fap").read_bytes() == (tmp_path / "cli.fap").read_bytes()


def test_convert_refuses_alike(tmp_path):
    # An output whose name says another format, refused before anything is read.
    assert run_fapkit("convert", WAVE, "-o", tmp_path / "out.png").returncode == 1
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.convert_stream(WAVE, tmp_path / "out.png")
    missing = tmp_path / "missing.fap"
    assert run_fapkit("convert", missing, "-o", tmp_path / "out.fap").returncode == 1
    with pytest.raises(fapkit.FapIOError):
        fapkit.convert_stream(missing, tmp_path / "out.fap")
    assert run_fapkit("convert", WAVE, "-o", tmp_path / "out.fap", "--fps", "50", "--keep-frame-numbers").returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.convert_stream(WAVE, tmp_path / "out.fap", fps=50, keep_frame_numbers=True)
    assert not list(tmp_path.iterdir())


def _command_comparison(a, b, tolerance):
    """`fapkit compare`'s printout as numbers: frames, each FAP's rms and max, the largest difference."""
    result = run_fapkit("compare", a, b, "--tolerance", tolerance)
    lines = result.stdout.splitlines()
    frames = [int(word) for word in lines[0].replace(",", " ").split() if word.isdigit()]
    faps = {}
    for line in lines[2:]:
        words = line.split()
        if len(words) == 5 and words[0].isdigit():
            faps[int(words[0])] = (float(words[2]), float(words[3]))
    largest = float(lines[-1].split()[2])
    return result.returncode, frames, faps, largest


@pytest.mark.parametrize("pair, tolerance", [(("full", "full"), "0"), (("full", "half"), "0"), (("full", "half"), "1000")],
                         ids=["itself", "half the smile", "half the smile, tolerated"])
def test_compare_answers_alike(pair, tolerance, smiles):
    a, b = (smiles / f"{name}.fap" for name in pair)
    code, frames, faps, largest = _command_comparison(a, b, tolerance)
    comparison = fapkit.compare_streams(a, b, tolerance=float(tolerance))
    assert code == (0 if comparison.within else 1)
    assert frames == [comparison.frames_a, comparison.frames_b, comparison.common_frames]
    assert faps == {d["fap"]: (round(d["rms"], 3), round(d["max"], 3)) for d in comparison.faps}
    assert largest == comparison.max_difference
    assert (comparison.max_difference > 0) == (pair[0] != pair[1])


def test_compare_refuses_alike(smiles, tmp_path):
    missing = tmp_path / "missing.fap"
    assert run_fapkit("compare", smiles / "full.fap", missing).returncode == 1
    with pytest.raises(fapkit.FapIOError):
        fapkit.compare_streams(smiles / "full.fap", missing)
    assert run_fapkit("compare", smiles / "full.fap", smiles / "half.fap", "--tolerance", "-1").returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.compare_streams(smiles / "full.fap", smiles / "half.fap", tolerance=-1)


AU_FILES = SOURCE_DIR / "tests" / "data" / "fuzz" / "au_csv"
# (case, the AU file, the options of `au2fap`, the same as keywords).
AU2FAP_CASES = [
    ("OpenFace's columns", AU_FILES / "openface.csv", [], {}),
    ("plain columns", AU_FILES / "plain.csv", [], {}),
    ("plain columns at a rate", AU_FILES / "plain.csv", ["--fps", "12.5"], {"fps": 12.5}),
    ("a face from a file", AU_FILES / "plain.csv", ["--face", SOURCE_DIR / "specs" / "neutral_face.xml"],
     {"face": SOURCE_DIR / "specs" / "neutral_face.xml"}),
]


@pytest.mark.parametrize("case, aus, args, options", AU2FAP_CASES, ids=[case[0] for case in AU2FAP_CASES])
def test_au2fap_writes_the_bytes_the_command_writes(case, aus, args, options, tmp_path):
    # The stream is named after its file: one name in two folders.
    (tmp_path / "cli").mkdir()
    (tmp_path / "python").mkdir()
    cli_out, python_out = tmp_path / "cli" / "out.fap", tmp_path / "python" / "out.fap"
    cli = run_fapkit("au2fap", aus, "-o", cli_out, *args)
    assert cli.returncode == 0, cli.stderr
    report = fapkit.au_file_to_fap(aus, python_out, **options)
    assert python_out.read_bytes() == cli_out.read_bytes()
    assert report["summary"].replace(str(python_out), str(cli_out)) == cli.stderr.strip().splitlines()[-1]
    assert report["frames"] == len(fapkit.read_fap(cli_out))


def test_au2fap_refuses_alike(tmp_path):
    assert run_fapkit("au2fap", AU_FILES / "plain.csv", "-o", tmp_path / "out.csv").returncode == 1
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.au_file_to_fap(AU_FILES / "plain.csv", tmp_path / "out.csv")
    assert run_fapkit("au2fap", WAVE, "-o", tmp_path / "out.fap").returncode == 1
    with pytest.raises(fapkit.ParseError):
        fapkit.au_file_to_fap(WAVE, tmp_path / "out.fap")
    assert not list(tmp_path.iterdir())


NEUTRAL_FACE_XML = SOURCE_DIR / "specs" / "neutral_face.xml"
# (case, the input of `render`, its options, the keywords of fapkit.render_svg).
RENDER_CASES = [
    ("the built-in face", "default", [], {}),
    ("a face file, labelled", NEUTRAL_FACE_XML, ["--labels"], {"labels": True}),
    ("a table", SMILE, [], {}),
    ("a table through its field", SMILE, ["--field"], {"field": True}),
    ("a table on a face file", SMILE, ["--face", NEUTRAL_FACE_XML], {"face": NEUTRAL_FACE_XML}),
    ("a stream's frame", WAVE, ["--frame", "3"], {"frame": 3}),
    ("a stream's apex", WAVE, ["--apex"], {"frame": "apex"}),
    ("a stream's plateau", WAVE, ["--plateau"], {"frame": "plateau"}),
    ("a landmark set", SMILE_68, ["--labels"], {"labels": True}),
    ("a track's set", SOURCE_DIR / "samples" / "smile-track.csv", ["--frame", "5"], {"frame": 5}),
]


@pytest.mark.parametrize("case, what, args, options", RENDER_CASES, ids=[case[0] for case in RENDER_CASES])
def test_render_draws_the_picture_the_command_draws(case, what, args, options, tmp_path):
    cli = run_fapkit("render", what, "-o", tmp_path / "cli.svg", *args)
    assert cli.returncode == 0, cli.stderr
    assert fapkit.render_svg(what, **options) == (tmp_path / "cli.svg").read_text()


def test_render_refuses_alike(tmp_path):
    out = tmp_path / "out.svg"
    assert run_fapkit("render", WAVE, "--field", "-o", out).returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.render_svg(WAVE, field=True)
    assert run_fapkit("render", SMILE_68, "--apex", "-o", out).returncode == 2
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.render_svg(SMILE_68, frame="apex")
    missing = tmp_path / "missing.fdt"
    assert run_fapkit("render", missing, "-o", out).returncode == 1
    with pytest.raises(fapkit.FapIOError):
        fapkit.render_svg(missing)
    assert not out.exists()


# (case, the landmark file, its output's extension, the options of `fdt apply`, the same as keywords).
APPLY_CASES = [
    ("a .pts set", SMILE_68, ".pts", [], {}),
    ("a CK+ text set, half the table", LANDMARKS / "default68.txt", ".txt", ["--intensity", "0.5"], {"intensity": 0.5}),
    ("a feature-point CSV, exaggerated", LANDMARKS / "default-fp.csv", ".csv", ["--intensity", "1.5"], {"intensity": 1.5}),
    ("a layout named", NEUTRAL_68, ".pts", ["--layout", "ibug68"], {"layout": "ibug68"}),
]


@pytest.mark.parametrize("case, points, extension, args, options", APPLY_CASES, ids=[case[0] for case in APPLY_CASES])
def test_fdt_apply_writes_the_set_the_command_writes(case, points, extension, args, options, tmp_path):
    cli_out, python_out = tmp_path / f"cli{extension}", tmp_path / f"python{extension}"
    cli = run_fapkit("fdt", "apply", SMILE, points, "-o", cli_out, *args)
    assert cli.returncode == 0, cli.stderr
    moved = fapkit.apply_fdt(SMILE, points, output=python_out, **options)
    assert python_out.read_bytes() == cli_out.read_bytes()
    # The returned set is the one written: in image coordinates (y down), or in fapkit's as read back.
    np.testing.assert_array_equal(moved, fapkit.apply_fdt(SMILE, points, **options))
    upright = fapkit.apply_fdt(SMILE, points, coordinates="fapkit", **options)
    np.testing.assert_array_equal(upright[:, 1], -moved[:, 1])
    written = fapkit.read_landmarks(cli_out).points
    np.testing.assert_allclose(upright[~np.isnan(upright[:, 0])], written[~np.isnan(written[:, 0])], atol=1e-5)


def test_fdt_apply_refuses_alike(tmp_path):
    # A name whose extension says another format than the one read.
    assert run_fapkit("fdt", "apply", SMILE, SMILE_68, "-o", tmp_path / "out.png").returncode == 1
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.apply_fdt(SMILE, SMILE_68, output=tmp_path / "out.png")
    assert run_fapkit("fdt", "apply", SMILE, SMILE_68, "-o", tmp_path / "out.pts", "--intensity", "-1").returncode == 1
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.apply_fdt(SMILE, SMILE_68, output=tmp_path / "out.pts", intensity=-1)
    assert not list(tmp_path.iterdir())


def test_a_table_in_memory_warps_as_its_file_warps(tmp_path):
    # The table crosses into the library whole: the library's tables were fitted on FAP-carried
    # points only, which decides which landmarks the field holds to its maps; given as parameters and
    # reference alone, a warp of the corpus's video/single_face.jpg was judged folding at 0.82 of
    # surprise where the command found it fold-free to 1.27, and every picture here differed.
    face, points = SOURCE_DIR / "samples" / "face.png", SOURCE_DIR / "samples" / "face.pts"
    image, landmarks = fapkit.read_image(face), fapkit.read_landmarks(points).points * [1, -1]
    for name, table in fapkit.expression_library().items():
        assert table.points == "fap", name
        table.save(tmp_path / f"{name}.fdt")
        cli = run_fapkit("warp", face, tmp_path / f"{name}.fdt", "--landmarks", points, "--allow-folds", "-q",
                         "-o", tmp_path / f"{name}.png")
        assert cli.returncode == 0, cli.stderr
        picture, check = fapkit.warp(image, landmarks, table, allow_folds=True)
        np.testing.assert_array_equal(picture, fapkit.read_image(tmp_path / f"{name}.png"), err_msg=name)
        # The fold check as the command reports it ("fold-free up to intensity X" or "at any intensity").
        reported = fapkit.warp_file(face, tmp_path / f"{name}.fdt", tmp_path / "again.png", landmarks=points,
                                    allow_folds=True)
        assert f"{check['fold_free_intensity']:.3g}" in reported or check["fold_free_intensity"] == float("inf"), name


# Every option of a command is a keyword of its Python call, so that a new option cannot be
# added to one and not the other: per command, the call, the options whose keyword is named
# otherwise, the keywords its **options take beyond the landmark reading's (fapkit._fapkit.
# _landmark_options(), the one list the bindings read), and the options that are the command's
# own, each with why.
_RENAMED_EVERYWHERE = {"2d": "flat", "no-flow": "flow", "no-smooth": "smooth", "regions": "face"}  # a Rig holds regions
_PRINTING = {"help", "output", "quiet", "format"}  # Python returns the result; the command prints or writes it
OPTION_PARITY = [
    (["landmarks2fdt"], fapkit.landmarks_to_fdt, {"regions": "regions"}, {"expression", "frame", "regions"}, set()),
    (["track2fdt"], fapkit.track_to_fdt,
     {"apex": "frame", "plateau": "frame", "neutral-frame": "neutral_index", "neutral": "neutral_file",
      "shape-model": "model", "regions": "regions"}, {"neutral_file", "jobs"},
     {"all"}),  # every frame's table as a sequence file: fapkit.cluster's track2fdt --all
    (["track2fap"], fapkit.track_to_fap,
     {"neutral-frame": "neutral_index", "neutral": "neutral_file", "shape-model": "model"}, {"neutral_file", "name"},
     set()),
    (["classify"], fapkit.classify, {"pair": "what", "all": "classify_segments"}, {"unmasked"}, set()),
    (["aus"], fapkit.estimate_aus, {"pair": "what", "all": "all_frames", "neutral": "neutral_file"},
     {"neutral_frame", "neutral_file", "fps"}, {"scale"}),  # the letters FACS prints; Python has the numbers
    (["au2fap"], fapkit.au_file_to_fap, {}, set(), set()),
    (["convert"], fapkit.convert_stream, {}, set(), set()),
    (["compare"], fapkit.compare_streams, {}, set(), set()),
    (["fap2fdt"], fapkit.stream_to_fdt, {"apex": "frame", "plateau": "frame"}, set(),
     {"all", "decimals"}),  # every frame's table: fapkit.fap_to_fdt of read_fap's values; decimals: printing
    (["fdt2fap"], fapkit.animate, {}, {"fps", "onset", "hold", "offset", "intensity"},
     {"dialect"}),  # the stream's writing: fapkit.write_fap(dialect=...)
    (["warp"], fapkit.warp_file, {}, set(), set()),
    (["track"], fapkit.track_video_file, {"shape-model": "model"}, set(), set()),
    (["validate"], fapkit.validate, {}, set(),
     {"strict", "verbose", "jobs"}),  # ValidationReport.valid(strict=True); the findings are all there
    (["player"], fapkit.player_html, {}, set(), set()),
    (["render"], fapkit.render_svg, {"apex": "frame", "plateau": "frame"}, set(), set()),
    (["expressions", "train"], fapkit.train_expressions, {"ckplus": "pairs"}, set(), set()),
    (["expressions", "evaluate"], fapkit.evaluate_expressions, {"ckplus": "pairs"}, set(),
     {"table-i", "into"}),  # the library's own leave-one-source-out evaluation, a build tool (docs/recognition.md)
    (["fdt", "apply"], fapkit.apply_fdt, {}, set(), set()),
]


def _command_options(command):
    import re
    text = run_fapkit(*command, "--help").stdout
    return {name for line in text.splitlines() for name in re.findall(r"^  (?:-\w,)?--([a-z0-9-]+)", line)}


@pytest.mark.parametrize("command, call, renamed, keywords, own", OPTION_PARITY,
                         ids=[" ".join(case[0]) for case in OPTION_PARITY])
def test_every_option_of_a_command_is_a_keyword_of_its_call(command, call, renamed, keywords, own):
    import inspect
    parameters = inspect.signature(call).parameters
    takes_more = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters.values())
    accepted = set(parameters) | (set(fapkit._fapkit._landmark_options()) | keywords if takes_more else set())
    missing = []
    for option in sorted(_command_options(command) - _PRINTING - own):
        name = renamed.get(option, _RENAMED_EVERYWHERE.get(option, option.replace("-", "_")))
        if name not in accepted and not (option in renamed and hasattr(fapkit, name)):  # another call
            missing.append(f"--{option} ({name})")
    assert not missing, f"{' '.join(command)}: no keyword of fapkit.{call.__name__} for " + ", ".join(missing)


def test_the_reading_keywords_are_the_landmark_options_of_the_commands():
    # Each keyword the bindings read stands for an option every landmark command has.
    options = _command_options(["landmarks2fdt"]) | _command_options(["track"])
    named = {_RENAMED_EVERYWHERE.get(o, o.replace("-", "_")) for o in options} | {"shape_model"}
    assert set(fapkit._fapkit._landmark_options()) <= named | {"flat"}
