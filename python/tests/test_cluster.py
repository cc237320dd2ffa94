"""fapkit.cluster on a LocalCluster of two worker processes and on a real scheduler with two
workers: outputs byte-identical to the command line's, bad inputs failed with its error, a
worker killed mid-run, --resume after an interrupted run. Skipped where Dask is absent."""
import csv
import os
import pathlib
import signal
import socket
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")
psutil = pytest.importorskip("psutil")

import fapkit  # noqa: E402
from fapkit import cluster  # noqa: E402

from conftest import SOURCE_DIR, run_fapkit  # noqa: E402

STREAMS = 160  # + 4 malformed + 36 tracks = 200 inputs
TRACKS = 36
MALFORMED = {
    "letters.fap": "2.1 letters 25 2\n" + " ".join(["1"] * 68) + "\n0 " + " ".join(["5"] * 65) + " x\n",
    "short-mask.fap": "2.1 short 25 1\n" + " ".join(["1"] * 67) + "\n0 " + " ".join(["5"] * 66) + "\n",
    "truncated.fap": "2.1 truncated 25 2\n" + "0 0 1 1" + " 0" * 64 + "\n0 120\n",
    "empty.fap": "",
}


def _stream(random, frames):
    """A smile-like motion of the lip corners, brows and jaw, its amplitude drawn per stream."""
    values = np.zeros((frames, 68))
    envelope = np.sin(np.pi * np.arange(frames) / (frames - 1))
    for fap, scale in ((3, 200), (6, 150), (7, 150), (12, 120), (13, 120), (31, 80), (32, 80), (53, 90), (54, 90)):
        values[:, fap - 1] = np.round(envelope * scale * random.uniform(0.3, 1.2))
    return values


def _track_rows(random):
    rest = fapkit.load_face().points[:, :2]
    ids = fapkit.FEATURE_POINT_IDS
    moved = {"8.3": (4, 2), "8.4": (-4, 2), "4.1": (0, 3), "4.2": (0, 3), "2.1": (0, -6)}
    rows = ["frame,fp,x,y"]
    scale = random.uniform(0.5, 1.5)
    for i in range(8):
        w = scale * np.sin(np.pi * i / 7)
        points = rest.copy()
        for name, (dx, dy) in moved.items():
            points[ids.index(name)] += w * np.array([dx, dy])
        rows += [f"{i},{ids[k]},{x!r},{y!r}" for k, (x, y) in enumerate(points) if not np.isnan(x)]
    return "\n".join(rows) + "\n"


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """200 small inputs in a tree: streams/a, streams/b (with the malformed ones), tracks."""
    root = tmp_path_factory.mktemp("inputs")
    random = np.random.default_rng(31)
    for i in range(STREAMS):
        folder = root / "streams" / ("a" if i % 2 else "b" / pathlib.Path(f"{i % 3}"))
        folder.mkdir(parents=True, exist_ok=True)
        fapkit.write_fap(folder / f"joy{i:03}.fap", _stream(random, 12), name=f"joy{i}")
    for name, text in MALFORMED.items():
        (root / "streams" / "b" / name).write_text(text)
    (root / "tracks").mkdir()
    for i in range(TRACKS):
        (root / "tracks" / f"smile{i:02}.csv").write_text(_track_rows(random))
    return root


@pytest.fixture(scope="module")
def client():
    with cluster.local_cluster(2) as local, distributed.Client(local) as connected:
        yield connected


def _manifest(folder):
    with open(folder / "manifest.csv", newline="") as file:
        return list(csv.DictReader(file))


def _no_temporaries(folder):
    return [path for path in folder.rglob(".*") if ".tmp" in path.name]


def test_outputs_are_the_command_lines_and_bad_inputs_fail_with_its_error(tmp_path, inputs, client):
    streams_out, tracks_out = tmp_path / "tables", tmp_path / "tracks"
    summary = cluster.run("fap2fdt", [inputs / "streams"], streams_out, client=client)
    assert (summary.ok, summary.failed, summary.exit_code) == (STREAMS, len(MALFORMED), 1)
    tracked = cluster.run("track2fap", [inputs / "tracks"], tracks_out, client=client,
                          options={"neutral_frame": 0, "fps": 25})
    assert (tracked.ok, tracked.failed, tracked.exit_code) == (TRACKS, 0, 0)

    rows = _manifest(streams_out) + _manifest(tracks_out)
    assert len(rows) == 200 and len({row["input"] for row in rows}) == 200
    workers = {row["worker"] for row in rows}
    assert len(workers) == 2  # both worker processes took tasks
    checks = [(row, streams_out, inputs / "streams") for row in _manifest(streams_out)] + \
             [(row, tracks_out, inputs / "tracks") for row in _manifest(tracks_out)]

    def command_line(check):
        row, _, _ = check
        source, reference = pathlib.Path(row["input"]), tmp_path / "cli" / row["output"]
        reference.parent.mkdir(parents=True, exist_ok=True)
        if source.suffix == ".fap":
            return run_fapkit("fap2fdt", source, "-o", reference)
        return run_fapkit("track2fap", source, "-o", reference, "--neutral-frame", "0", "--fps", "25")

    # The command line on every input, as many at once as there are cores (a process each).
    with ThreadPoolExecutor(os.cpu_count()) as pool:
        runs = list(pool.map(command_line, checks))
    for (row, out, root), done in zip(checks, runs):
        source, reference = pathlib.Path(row["input"]), tmp_path / "cli" / row["output"]
        # The tree below the inputs' common folder, kept under the output folder.
        assert row["output"] == str(source.relative_to(root).with_suffix(".fdt" if source.suffix == ".fap" else ".fap"))
        if row["status"] == "ok":
            assert done.returncode == 0, done.stderr
            assert (out / row["output"]).read_bytes() == reference.read_bytes(), row["input"]
            assert int(row["size"]) == reference.stat().st_size
        else:
            assert source.name in MALFORMED
            assert done.returncode == 1
            assert row["error"] and row["error"] in done.stderr, (row["error"], done.stderr)
            assert row["error_code"] == "ParseError"
            assert row["error_file"] == str(source) and int(row["error_line"]) >= 1
            assert not (out / row["output"]).exists()
    assert not _no_temporaries(streams_out) and not _no_temporaries(tracks_out)


@pytest.mark.parametrize("command, inputs_below, arguments, options, extension", [
    ("convert", "streams/a/*.fap", ["--dialect", "greta"], {"dialect": "greta"}, ".fap"),
    ("fap2fdt", "streams/a/*.fap", ["--all"], {"all": True}, ".csv"),
    ("validate", "streams/a/*.fap", [], {}, ".txt"),
    ("track2fdt", "tracks/*.csv", ["--plateau", "--neutral-frame", "0"], {"plateau": True, "neutral_frame": 0}, ".fdt"),
    ("track2fdt", "tracks/*.csv", ["--frame", "3", "--min-confidence", "0.5", "--expression", "x"],
     {"frame": 3, "min_confidence": 0.5, "expression": "x"}, ".fdt"),
    ("track2fdt", "tracks/*.csv", ["--all", "--face-id", "0"], {"all": True, "face_id": 0}, ".csv"),
    ("track2fap", "tracks/*.csv", ["--direct", "--min-confidence", "0.5", "--fps", "25"],
     {"direct": True, "min_confidence": 0.5, "fps": 25}, ".fap"),
])
def test_other_commands_write_what_the_command_line_writes(tmp_path, inputs, client, command, inputs_below, arguments,
                                                           options, extension):
    sources = sorted(inputs.glob(inputs_below))[:4]
    summary = cluster.run(command, [str(path) for path in sources], tmp_path / "out", client=client, options=options)
    assert summary.ok == len(sources)
    for source in sources:
        produced = (tmp_path / "out" / source.name).with_suffix(extension)
        if command == "validate":
            done = run_fapkit("validate", source)
            assert produced.read_text() == done.stdout
        else:
            reference = tmp_path / ("cli" + extension)
            assert run_fapkit(command, source, "-o", reference, *arguments).returncode == 0
            assert produced.read_bytes() == reference.read_bytes()


def test_track_writes_what_the_command_line_writes(tmp_path, client):
    videos = tmp_path / "videos"
    videos.mkdir()
    # Three frames of the sample portrait (one video: each worker that tracks loads the shape model).
    made = subprocess.run(["ffmpeg", "-v", "error", "-loop", "1", "-i", SOURCE_DIR / "samples" / "face.png", "-frames:v",
                           "3", "-vf", "scale=320:-2", "-r", "10", "-c:v", "mpeg4", videos / "face.mp4"])
    assert made.returncode == 0
    summary = cluster.run("track", [videos], tmp_path / "out", client=client)
    assert (summary.ok, summary.failed) == (1, 0)
    assert run_fapkit("track", videos / "face.mp4", "-o", tmp_path / "cli.csv").returncode == 0
    assert (tmp_path / "out" / "face.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    # The command's tracker options, through the same operation.
    summary = cluster.run("track", [videos], tmp_path / "faces", client=client,
                          options={"all_faces": True, "every": 1, "no_smooth": True})
    assert (summary.ok, summary.failed) == (1, 0)
    assert run_fapkit("track", videos / "face.mp4", "--all-faces", "--every", "1", "--no-smooth",
                      "-o", tmp_path / "faces.csv").returncode == 0
    assert (tmp_path / "faces" / "face.csv").read_bytes() == (tmp_path / "faces.csv").read_bytes()
    assert (tmp_path / "faces.csv").read_bytes() != (tmp_path / "cli.csv").read_bytes()


def test_fdt2fap_writes_what_the_command_line_writes(tmp_path, client):
    tables = tmp_path / "tables"
    tables.mkdir()
    smile = SOURCE_DIR / "samples" / "smile.fdt"
    (tables / "smile.fdt").write_bytes(smile.read_bytes())
    summary = cluster.run("fdt2fap", [tables], tmp_path / "out", client=client, options={"fps": 10, "hold": 0.3})
    assert summary.ok == 1
    assert run_fapkit("fdt2fap", smile, "-o", tmp_path / "cli.fap", "--fps", "10", "--hold", "0.3").returncode == 0
    assert (tmp_path / "out" / "smile.fap").read_bytes() == (tmp_path / "cli.fap").read_bytes()


def test_a_worker_killed_while_it_works_loses_nothing(tmp_path, inputs, client):
    sources = [inputs / "streams"]
    out = tmp_path / "out"
    result = {}
    running = threading.Thread(target=lambda: result.update(summary=cluster.run(
        "convert", sources, out, client=client, options={"fps": 50}, batch=50)))
    running.start()
    deadline = time.monotonic() + 60
    while not (out / "manifest.csv").exists() or len(_manifest(out)) < 20:
        assert time.monotonic() < deadline
        time.sleep(0.002)
    busy = [address for address, keys in client.processing().items() if keys]
    target = busy[0] if busy else next(iter(client.scheduler_info()["workers"]))
    pids = client.run(os.getpid, workers=[target])
    os.kill(next(iter(pids.values())), signal.SIGKILL)
    killed_at = len(_manifest(out))
    running.join(120)
    summary = result["summary"]
    assert killed_at < STREAMS  # the run was under way when the worker died
    assert (summary.ok, summary.failed) == (STREAMS, len(MALFORMED))
    rows = _manifest(out)
    assert len(rows) == STREAMS + len(MALFORMED) == len({row["input"] for row in rows})
    assert not _no_temporaries(out)
    for row in rows[::16]:
        if row["status"] == "ok":
            reference = tmp_path / "cli.fap"
            assert run_fapkit("convert", row["input"], "-o", reference, "--fps", "50").returncode == 0
            assert (out / row["output"]).read_bytes() == reference.read_bytes()
    client.wait_for_workers(2, timeout=30)  # the nanny restarted it, for the tests that follow


def test_a_new_manifest_holds_its_header_before_it_is_opened_for_rows(tmp_path, monkeypatch):
    # A run's manifest was first created empty, then given its header: a reader in between (the
    # resume test polling it) found a file without columns.
    seen = []
    real_open = open

    def watching_open(path, mode="r", *args, **kwargs):
        if str(path).endswith(cluster.MANIFEST) and "a" in mode:
            seen.append(pathlib.Path(path).read_bytes() if os.path.exists(path) else None)
        return real_open(path, mode, *args, **kwargs)

    monkeypatch.setattr("builtins.open", watching_open)
    manifest = cluster.Manifest(str(tmp_path), resume=False)
    manifest.close([])
    assert seen == [(",".join(cluster.MANIFEST_COLUMNS) + "\r\n").encode()]
    assert not list(tmp_path.glob("*.tmp"))


def test_resume_after_an_interrupted_run_runs_only_the_missing_inputs(tmp_path, inputs, client):
    out = tmp_path / "out"
    command = [sys.executable, "-m", "fapkit.cluster", "convert", str(inputs / "streams"), "-o", str(out),
               "--scheduler", client.scheduler.address, "--batch", "8", "--fps", "40"]
    interrupted = subprocess.Popen(command, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (out / "manifest.csv").exists() or len(_manifest(out)) < 30:
        assert time.monotonic() < deadline and interrupted.poll() is None
        time.sleep(0.002)
    interrupted.send_signal(signal.SIGINT)
    assert interrupted.wait(30) == 130, interrupted.stderr.read()
    before = {row["input"]: row for row in _manifest(out)}
    assert 30 <= len(before) < STREAMS + len(MALFORMED)
    done = {i: row for i, row in before.items() if row["status"] == "ok"}
    stamps = {i: (out / row["output"]).stat().st_mtime_ns for i, row in done.items()}

    summary = cluster.run("convert", [inputs / "streams"], out, client=client, resume=True, options={"fps": 40})
    assert summary.skipped == len(done)
    assert summary.ok + summary.skipped == STREAMS and summary.failed == len(MALFORMED)
    after = _manifest(out)
    assert len(after) == STREAMS + len(MALFORMED)
    for row in after:
        if row["input"] in done:
            assert row["status"] == "skipped"
            assert (out / row["output"]).stat().st_mtime_ns == stamps[row["input"]]  # not written again
    fresh = cluster.run("convert", [inputs / "streams"], tmp_path / "fresh", client=client, options={"fps": 40})
    assert fresh.ok == STREAMS
    for row in after:
        if row["status"] != "failed":
            assert (out / row["output"]).read_bytes() == (tmp_path / "fresh" / row["output"]).read_bytes()
    assert not _no_temporaries(out)


def _free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _listening(process):
    addresses = set()
    for each in [process, *process.children(recursive=True)]:
        try:
            addresses |= {c.laddr for c in each.connections("inet") if c.status == psutil.CONN_LISTEN}
        except psutil.NoSuchProcess:
            pass
    return addresses


def test_a_real_scheduler_and_two_workers_on_127_0_0_1(tmp_path, inputs):
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    # Dask's HTTP servers (the dashboard, health and metrics) listen on every address unless told.
    local = ["--host", "127.0.0.1", "--dashboard-address", "127.0.0.1:0"]
    started = [subprocess.Popen(["dask", "scheduler", "--port", str(port), *local],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        for _ in range(2):
            started.append(subprocess.Popen(
                ["dask", "worker", address, "--nthreads", "1", *local],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        with distributed.Client(address, timeout=30) as watcher:
            watcher.wait_for_workers(2, timeout=60)
        done = subprocess.run([sys.executable, "-m", "fapkit.cluster", "validate", str(inputs / "streams"), "-o",
                               str(tmp_path / "out"), "--scheduler", address], capture_output=True, text=True)
        assert done.returncode == 1, done.stderr
        rows = _manifest(tmp_path / "out")
        assert len(rows) == STREAMS + len(MALFORMED)
        assert sum(row["status"] == "failed" for row in rows) == len(MALFORMED)
        assert len({row["worker"] for row in rows}) == 2
        listening = set().union(*(_listening(psutil.Process(p.pid)) for p in started))
        assert listening and all(where.ip == "127.0.0.1" for where in listening), listening
    finally:
        for process in reversed(started):
            process.send_signal(signal.SIGINT)
        for process in started:
            try:
                process.wait(30)
            except subprocess.TimeoutExpired:
                process.kill()
    assert all(process.poll() is not None for process in started)
