"""The expression library through the module: tables, recognition, FAP 2 expansion and
animation scripts, against the command line."""
import csv
import io

import numpy as np
import pytest

import fapkit
from conftest import SOURCE_DIR, mask_line, run_fapkit

GREETING = SOURCE_DIR / "samples" / "greeting.anim"


def blended(table, t):
    identity = fapkit.Fdt.identity().parameters
    return identity + t * (table.parameters - identity)


def test_the_builtin_library_holds_the_six_expressions_and_contempt_fitted_on_fap_points():
    library = fapkit.expression_library()
    assert tuple(sorted(library)) == tuple(sorted(fapkit.EXPRESSIONS + ("contempt",)))
    assert library["joy"].points == "fap" and library["joy"].subjects == 4
    assert library["contempt"].std is None  # one source, its FACS prototype
    assert library["joy"].std.shape == (16, 12)


def test_a_library_folder_and_its_errors(tmp_path):
    library = fapkit.expression_library()
    library["joy"].save(tmp_path / "joy.fdt")
    fapkit.load_fdt(SOURCE_DIR / "samples" / "smile.fdt").save(tmp_path / "smile.fdt")
    assert sorted(fapkit.expression_library(tmp_path)) == ["joy", "smile"]
    result = fapkit.classify(blended(library["joy"], 0.5), library=tmp_path)
    assert [m.expression for m in result.ranking] == ["joy", "smile"]
    with pytest.raises(fapkit.FapkitError):
        fapkit.expression_library(tmp_path / "missing")


def test_each_table_is_recognised_as_itself_with_its_intensity():
    for name, table in fapkit.expression_library().items():
        for t in (1.0, 0.5):
            result = fapkit.classify(fapkit.Fdt(blended(table, t), points=table.points))
            assert result.expression == name and not result.neutral
            assert result.ranking[0].distance == pytest.approx(0, abs=1e-9)
            assert result.ranking[0].intensity == pytest.approx(t, rel=1e-9)
            assert len(result.ranking) == 7 and result.margin > 0
    identity = fapkit.classify(fapkit.Fdt.identity())
    assert identity.neutral and identity.expression == "neutral" and identity.motion == 0


def test_a_frame_of_fap_values_is_classified_like_its_table():
    joy = fapkit.expression_library()["joy"]
    values, mask = fapkit.fdt_to_fap(joy)
    result = fapkit.classify(values, mask)
    assert result.part == "frame" and result.expression == "joy"
    assert result.ranking[0].intensity == pytest.approx(1, abs=0.05)


def test_streams_their_plateau_and_segments_as_fapkit_classify(tmp_path):
    stream = tmp_path / "greeting.fap"
    assert run_fapkit("animate", GREETING, "-o", stream).returncode == 0
    cli = run_fapkit("classify", "--format", "csv", stream)
    row = next(csv.DictReader(io.StringIO(cli.stdout)))
    plateau = fapkit.classify(stream)
    assert plateau.part == "plateau" and plateau.expression == row["expression"]
    assert f"{plateau.ranking[0].distance:.4f}" == row["distance"]
    assert plateau.plateau[0] <= plateau.plateau[1]

    cli_all = list(csv.DictReader(io.StringIO(run_fapkit("classify", "--all", "--format", "csv", stream).stdout)))
    segments = fapkit.classify_segments(stream)
    assert [s.expression for s in segments] == [r["expression"] for r in cli_all]
    assert [f"{stream}[{s.frames[0]}..{s.frames[1]}]" for s in segments] == [r["input"] for r in cli_all]
    assert all(s.part == "segment" for s in segments) and len(segments) >= 3

    still = tmp_path / "still.fap"
    still.write_text("2.1 still 25 5\n" + "".join(f"{mask_line({31})}\n{i} 1\n" for i in range(5)))
    (quiet,) = fapkit.classify_segments(still)
    assert quiet.part == "no_segment" and quiet.neutral and quiet.plateau is None


def test_animate_script_is_what_fapkit_animate_writes(tmp_path):
    out = tmp_path / "greeting.fap"
    assert run_fapkit("animate", GREETING, "--fps", "30", "-o", out).returncode == 0
    written = fapkit.read_fap(out)
    made = fapkit.animate_script(GREETING, fps=30)
    assert made.name == "greeting" and made.fps == 30
    assert np.array_equal(made.mask, written.mask)
    assert np.array_equal(made.values, written.values)
    assert np.array_equal(made.frame_numbers, written.frame_numbers)
    bad = tmp_path / "bad.anim"
    bad.write_text("0.0 joy intensity\n")
    with pytest.raises(fapkit.ParseError) as raised:
        fapkit.animate_script(bad)
    assert raised.value.line == 1


def test_expand_fap2_is_what_fapkit_expand_writes(tmp_path):
    source = tmp_path / "in.fap"
    source.write_text("2.1 e 25 2\n" + mask_line({2, 3}) + "\n0 1 40 6 20 0 0 30\n" + mask_line({3}) + "\n1 10\n")
    out = tmp_path / "out.fap"
    assert run_fapkit("expand", source, "-o", out).returncode == 0
    written = fapkit.read_fap(out)
    expanded = fapkit.expand_fap2(source)
    assert len(expanded.expressions) == 0 and not expanded.mask[:, 1].any()
    assert np.array_equal(expanded.mask, written.mask)
    assert np.array_equal(expanded.values, written.values)
    frame = fapkit.expand_fap2(source, combine="frame")
    assert frame.values[0, 2] == 30  # FAP 3 as the frame wrote it
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.expand_fap2(source, combine="both")


def test_bad_arguments():
    joy = fapkit.expression_library()["joy"]
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.classify(joy, weights="per_face")
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.classify(joy, threshold=0)
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.classify(fapkit.Fdt(joy.parameters, points="sparse"))
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.classify(np.zeros(12))
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.classify_segments(SOURCE_DIR / "tests" / "data" / "wave.fap", min_frames=0)


def test_tables_keep_what_they_were_fitted_on(tmp_path):
    table, _ = fapkit.stream_to_fdt(SOURCE_DIR / "tests" / "data" / "wave.fap")
    assert table.points == "fap"
    table.save(tmp_path / "wave.fdt")
    assert fapkit.load_fdt(tmp_path / "wave.fdt").points == "fap"
    assert 'points="fap"' in table.text("xml")


def _labelled_pairs(tmp_path):
    """Three subjects (the built-in face stretched, as feature-point CSVs), each showing joy and surprise through
    `fapkit fdt apply`, written with a pairs CSV beside them."""
    face = fapkit.load_face()
    library = fapkit.expression_library()
    rows = ["subject,neutral,expressive,label"]
    for subject, (sx, sy) in enumerate([(1.0, 1.0), (1.15, 0.95), (0.9, 1.1)]):
        neutral = tmp_path / f"s{subject}.csv"
        neutral.write_text("fp,x,y\n" + "".join(f"{pid},{p[0] * sx},{p[1] * sy}\n" for pid, p in face.as_dict().items()))
        for label, name, intensity in [("smiling", "joy", 0.8), ("astonished", "surprise", 0.7)]:
            library[name].save(tmp_path / f"{name}.fdt")
            out = tmp_path / f"s{subject}-{label}.csv"
            result = run_fapkit("fdt", "apply", tmp_path / f"{name}.fdt", neutral, "-o", out, "--intensity", intensity)
            assert result.returncode == 0, result.stderr
            rows.append(f"S{subject},{neutral.name},{out.name},{label}")
    (tmp_path / "pairs.csv").write_text("\n".join(rows) + "\n")
    return tmp_path / "pairs.csv"


def test_train_evaluate_and_classify_pairs_as_the_command_line_does(tmp_path):
    pairs = _labelled_pairs(tmp_path)
    tables = fapkit.train_expressions(pairs, output=tmp_path / "model")
    assert sorted(tables) == ["astonished", "smiling"]
    assert tables["smiling"].subjects == 3
    assert (tmp_path / "model" / "discriminant.xml").is_file()

    evaluation = fapkit.evaluate_expressions(pairs, leave_one_subject_out=True)
    assert set(evaluation) == {"recognised", "total", "accuracy", "labels", "confusion"}
    assert evaluation["total"] == 6 and evaluation["labels"] == ["astonished", "smiling"]
    cli = run_fapkit("expressions", "evaluate", "--pairs", pairs, "--leave-one-subject-out", "--format", "json")
    assert cli.returncode == 0, cli.stderr
    import json
    expected = json.loads(cli.stdout)
    assert evaluation["recognised"] == expected["recognised"] and evaluation["confusion"] == expected["confusion"]
    with pytest.raises(fapkit.InvalidArgument):
        fapkit.evaluate_expressions(pairs, leave_one_subject_out=False)

    pair = (tmp_path / "s1.csv", tmp_path / "s1-smiling.csv")
    by_model = fapkit.classify(pair, model=tmp_path / "model")
    assert by_model.expression == "smiling"
    by_library = fapkit.classify(pair)
    assert by_library.expression == "joy"
    assert by_library.ranking[0].intensity == pytest.approx(0.8, abs=1e-3)
    csv_line = run_fapkit("classify", "--format", "csv", "--model", tmp_path / "model", "--pair", *pair).stdout.splitlines()[1]
    assert csv_line.split(",")[1] == "smiling"
