"""One fapkit command over many files on a Dask cluster (docs/cluster.md).

    python3 -m fapkit.cluster COMMAND INPUTS... -o DIR [--scheduler ADDRESS | --workers N] [--resume] [options]

Every input file (files, folders, globs) is one task that runs the command's library operation
on a worker, in the worker's process (no subprocess per file). Its output goes to a path derived
from the input: the tree below the inputs' common folder, kept under DIR, with the command's
extension. Outputs are written whole or not at all (a temporary name, then a rename), and
DIR/manifest.csv gets one row per input as results come back. ``--resume`` skips the inputs whose
output and manifest row say done. A bad input is recorded with fapkit's error (file, line,
column) and every other task still runs; a worker that dies mid-task has its task retried
elsewhere by Dask, up to ``allowed_failures`` times. Exit status 0 when every input succeeded,
1 when some failed, 2 for a usage error.

From Python::

    from fapkit import cluster
    summary = cluster.run("fap2fdt", ["streams/"], "tables", client=client)   # or workers=4
"""
from __future__ import annotations

import argparse
import csv
import glob
import os
import sys
import time
import uuid
import warnings
from dataclasses import dataclass, field
from typing import Callable, Dict, Iterable, List, Optional, Sequence, Tuple

import fapkit

MANIFEST = "manifest.csv"
MANIFEST_COLUMNS = ("input", "status", "output", "error", "size", "mtime_ns", "error_code", "error_file",
                    "error_line", "error_column", "warnings", "seconds", "worker")
# How often Dask runs a task again after the worker running it died (the scheduler's
# distributed.scheduler.allowed-failures); a task that outlives that many workers is recorded
# as failed with the code KilledWorker.
ALLOWED_FAILURES = 3
# Tasks a worker thread may hold (Dask's worker-saturation, on a cluster made here): every file is
# a task of its own with no dependencies, and a worker holding the next one needs no round trip
# to the scheduler between two.
WORKER_SATURATION = 4.0
# Inputs handed to the scheduler at once: a million-file list is submitted as results come back.
BATCH = 1000


# --- the commands ---


@dataclass(frozen=True)
class Command:
    """How the cluster runs one fapkit command: which files of a folder it takes, the extension
    of its outputs, its options (those of ``fapkit COMMAND``), and the work of one file."""

    extensions: Tuple[str, ...]
    output_extension: Callable[[dict], str]
    add_options: Callable[[argparse.ArgumentParser], None]
    work: Callable[[str, str, dict], List[Tuple[str, str]]]  # (input, output, options) -> warnings


_prepared: Dict[tuple, object] = {}


def _once(key: tuple, make: Callable[[], object]):
    """What make() gives, made once per worker process (a face rig, say)."""
    if key not in _prepared:
        _prepared[key] = make()
    return _prepared[key]


def _file_commands(options: dict):
    key = ("file_commands", options.get("face", "default"), options.get("regions"))
    return _once(key, lambda: fapkit._fapkit._FileCommands(options.get("face", "default"), options.get("regions")))


def _rig(options: dict) -> "fapkit.Rig":
    key = ("rig", options.get("face", "default"), options.get("regions"))
    return _once(key, lambda: fapkit.Rig(options.get("face", "default"), options.get("regions")))


def _write_text(path: str, text: str) -> None:
    """Writes text whole or not at all, under a temporary name as the library's writers do."""
    temporary = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.tmp{uuid.uuid4().hex[:8]}")
    try:
        with open(temporary, "w", encoding="utf-8", newline="") as file:
            file.write(text)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


def _face_options(parser: argparse.ArgumentParser, regions: bool = True) -> None:
    parser.add_argument("--face", default="default", help="the target face (a file, or the built-in default)")
    if regions:
        parser.add_argument("--regions", default=None, help="regions file (default: the built-in regions)")


def _dialect_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--dialect", choices=("mpeg4", "greta"), default="mpeg4", help="how to write the stream")


def _frame_options(parser: argparse.ArgumentParser) -> None:
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--all", action="store_true", help="every frame: a sequence (.csv, or .npy with --format npy)")
    which.add_argument("--frame", type=int, default=None, help="this frame (0-based)")
    which.add_argument("--apex", action="store_true", help="the apex (the default)")
    which.add_argument("--plateau", action="store_true", help="the plateau's median around the apex")


def _frame_choice(options: dict) -> Tuple[str, int]:
    if options.get("all"):
        return "all", 0
    if options.get("frame") is not None:
        return "index", int(options["frame"])
    return ("plateau", 0) if options.get("plateau") else ("apex", 0)


def _track_request(options: dict) -> dict:
    """The track's reading as fapkit.track_to_fap and fapkit.track_to_fdt take it, by the command's names."""
    return {"layout": options.get("layout"), "neutral_frame": options.get("neutral_frame"),
            "neutral_file": options.get("neutral"), "fps": options.get("fps"),
            "min_confidence": options.get("min_confidence"), "face_id": options.get("face_id")}


def _track_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--layout", default=None, help="the landmark layout (default: from the file)")
    neutral = parser.add_mutually_exclusive_group()
    neutral.add_argument("--neutral-frame", type=int, default=None, help="the track's neutral: this frame")
    neutral.add_argument("--neutral", default=None, help="the neutral: a landmark file of its own")
    parser.add_argument("--fps", type=float, default=None, help="frame rate (default: from the timestamps, else 30)")
    parser.add_argument("--min-confidence", type=float, default=None, help="OpenFace rows below it are skipped")
    parser.add_argument("--face-id", type=int, default=None, help="a track of several faces: this face_id's rows")


def _convert(input: str, output: str, options: dict):
    return fapkit._fapkit._convert_file(input, output, options["dialect"], options.get("fps"),
                                        options.get("keep_frame_numbers", False))


def _convert_options(parser):
    _dialect_option(parser)
    parser.add_argument("--fps", type=float, default=None, help="resample to this frame rate")
    parser.add_argument("--keep-frame-numbers", action="store_true", help="write the source's frame numbers")


def _fdt2fap(input: str, output: str, options: dict):
    return _file_commands(options).animate_fdt(input, output, options["fps"], options["onset"], options["hold"],
                                               options["offset"], options["intensity"], options["dialect"])


def _fdt2fap_options(parser):
    # Unset: the library's defaults, as fapkit fdt2fap --help shows them.
    parser.add_argument("--fps", type=float, default=None, help="frames per second")
    parser.add_argument("--onset", type=float, default=None, help="seconds from neutral to the apex")
    parser.add_argument("--hold", type=float, default=None, help="seconds at the apex")
    parser.add_argument("--offset", type=float, default=None, help="seconds back to neutral")
    parser.add_argument("--intensity", type=float, default=None, help="how much of the table")
    _dialect_option(parser)
    _face_options(parser)


def _fap2fdt(input: str, output: str, options: dict):
    choice, index = _frame_choice(options)
    if choice == "all":
        return _file_commands(options).stream_to_fdt_sequence(input, output, options.get("format"),
                                                               options.get("decimals"), options["shared_points"],
                                                               options.get("min_jacobian"), 1)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        table, _ = _rig(options).stream_to_fdt(input, index if choice == "index" else choice, options["shared_points"],
                                               options.get("min_jacobian"))
        if options.get("expression"):
            table.expression = options["expression"]
        fapkit.save_fdt(table, output)
    return [(getattr(w.message, "code", ""), str(w.message)) for w in caught]


def _fap2fdt_options(parser):
    _frame_options(parser)
    parser.add_argument("--format", choices=("csv", "npy"), default=None, help="--all: the sequence's format")
    parser.add_argument("--decimals", type=int, default=None, help="--all, csv: fixed decimals")
    parser.add_argument("--shared-points", action="store_true", help="fit on the shared points too")
    parser.add_argument("--min-jacobian", type=float, default=None, help="keep each map from folding (the bound)")
    parser.add_argument("--expression", default=None, help="expression name (default: each input's name)")
    _face_options(parser)


def _table_extension(options: dict) -> str:
    if options.get("all"):
        return ".npy" if options.get("format") == "npy" else ".csv"
    return ".fdt"


def _track2fap(input: str, output: str, options: dict):
    return _file_commands(options).track_to_fap(input, output, dict(_track_request(options), direct=options["direct"],
                                                                     name=options.get("name")))


def _track2fap_options(parser):
    parser.add_argument("--direct", action="store_true", help="FAP values straight from the feature points")
    parser.add_argument("--name", default=None, help="the stream's header name (default: each track's file name)")
    _track_options(parser)
    _face_options(parser)


def _track2fdt(input: str, output: str, options: dict):
    choice, index = _frame_choice(options)
    request = dict(_track_request(options), expression=options.get("expression"), regions=options.get("regions"),
                   jobs=1)
    if choice != "all":
        request["frame"] = index if choice == "index" else choice
    return _file_commands(options).track_to_fdt(input, output, request, choice == "all")


def _track2fdt_options(parser):
    _frame_options(parser)
    parser.add_argument("--expression", default=None, help="expression name (default: each track's name)")
    _track_options(parser)
    _face_options(parser)


def _track(input: str, output: str, options: dict):
    fapkit.track_video_file(input, output, **_given(options, "all_faces", "every", "min_face", "follow", "face_index",
                                                    "model"), smooth=False if options["no_smooth"] else None,
                            flow=False if options["no_flow"] else None)
    return []


def _track_video_options(parser):
    parser.add_argument("--all-faces", action="store_true", help="every face, a row per face and frame under its face_id")
    parser.add_argument("--min-face", type=float, default=None, help="the smallest face box found, in pixels")
    parser.add_argument("--every", type=int, default=None, help="search the whole frame every N frames too")
    parser.add_argument("--follow", type=int, default=None, help="frames a missed face is followed from its landmarks")
    parser.add_argument("--face-index", type=int, default=None, help="the face a track starts on, 0 the largest")
    parser.add_argument("--no-flow", action="store_true", help="the landmarks not refined by optical flow")
    parser.add_argument("--no-smooth", action="store_true", help="no temporal smoothing of the landmarks")
    parser.add_argument("--model", default=None, help="the shape predictor's model (default: dlib's, from Debian)")


class _ValidationFailed(Exception):
    """A file that validate finds invalid: the first error (or, --strict, warning) as fapkit reports it."""

    def __init__(self, finding):
        super().__init__(finding.text)
        self.code = finding.code
        self.file, self.line, self.column = finding.file, finding.line, finding.column


def _validate(input: str, output: str, options: dict):
    report = fapkit.validate(input)
    _write_text(output, (report.strict_summary if options["strict"] else report.summary) + "\n")
    if not report.valid(options["strict"]):
        raise _ValidationFailed((report.errors or report.warnings)[0])
    return [(finding.code, finding.message) for finding in report.warnings]


def _validate_options(parser):
    parser.add_argument("--strict", action="store_true", help="treat warnings as errors")


def _csv_text(header: Sequence[str], rows: Iterable[Sequence]) -> str:
    lines = [",".join(header)]
    lines += [",".join(f"{value:.6g}" if isinstance(value, float) else str(value) for value in row) for row in rows]
    return "\n".join(lines) + "\n"


def _aus(input: str, output: str, options: dict):
    estimate = fapkit.estimate_aus(input, face=_rig(options), all_frames=options["all"])
    intensity = estimate.intensity.reshape(-1, len(fapkit.ACTION_UNITS))
    residual = [float(r) for r in (estimate.residual if options["all"] else [estimate.residual])]
    rows = [[frame, *map(float, values), residual[frame]] for frame, values in enumerate(intensity)]
    _write_text(output, _csv_text(("frame", *fapkit.ACTION_UNITS, "residual"), rows))
    return []


def _aus_options(parser):
    parser.add_argument("--all", action="store_true", help="every frame, not the plateau")
    _face_options(parser, regions=False)


def _given(options: dict, *names: str) -> dict:
    """The options among names that were given (the others take the called function's defaults)."""
    return {name: options[name] for name in names if options.get(name) is not None}


def _classify(input: str, output: str, options: dict):
    if options["all"]:
        parts = fapkit.classify_segments(input, face=_rig(options),
                                         **_given(options, "library", "threshold", "min_frames"))
    else:
        parts = [fapkit.classify(input, face=_rig(options), **_given(options, "library", "threshold"))]
    rows = []
    for part in parts:
        first, last = part.frames if part.frames else ("", "")
        nearest = part.ranking[0].distance if part.ranking else ""
        rows.append([part.part, first, last, part.expression, nearest, part.motion])
    _write_text(output, _csv_text(("part", "first", "last", "expression", "distance", "motion"), rows))
    return []


def _classify_options(parser):
    parser.add_argument("--all", action="store_true", help="every segment of the stream")
    parser.add_argument("--library", default=None, help="an expression library folder (default: the built-in one)")
    parser.add_argument("--threshold", type=float, default=None, help="the least motion that is not neutral")
    parser.add_argument("--min-frames", type=int, default=None, help="--all: the shortest segment")
    _face_options(parser, regions=False)


_STREAMS = (".fap",)
_TRACKS = (".csv",)
_VIDEOS = (".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg")

COMMANDS: Dict[str, Command] = {
    "convert": Command(_STREAMS, lambda o: ".fap", _convert_options, _convert),
    "validate": Command(_STREAMS, lambda o: ".txt", _validate_options, _validate),
    "fap2fdt": Command(_STREAMS, _table_extension, _fap2fdt_options, _fap2fdt),
    "fdt2fap": Command((".fdt",), lambda o: ".fap", _fdt2fap_options, _fdt2fap),
    "track": Command(_VIDEOS, lambda o: ".csv", _track_video_options, _track),
    "track2fap": Command(_TRACKS, lambda o: ".fap", _track2fap_options, _track2fap),
    "track2fdt": Command(_TRACKS, _table_extension, _track2fdt_options, _track2fdt),
    "aus": Command(_STREAMS, lambda o: ".csv", _aus_options, _aus),
    "classify": Command(_STREAMS, lambda o: ".csv", _classify_options, _classify),
}


# --- one task ---


def _remove_leftovers(output: str) -> None:
    """The temporary files of an earlier attempt at this output (a worker killed while writing)."""
    folder, name = os.path.split(output)
    for leftover in glob.glob(os.path.join(glob.escape(folder), f".{glob.escape(name)}.tmp*")):
        try:
            os.remove(leftover)
        except FileNotFoundError:
            pass


def _worker_name() -> str:
    try:
        from distributed import get_worker
        return get_worker().address
    except (ImportError, ValueError):
        return f"{os.uname().nodename}:{os.getpid()}"


def run_one(command: str, input: str, output: str, options: dict) -> dict:
    """Runs the command on one file (what a task does on its worker): the output written whole
    or not at all; bad input is a result with fapkit's error, not an exception."""
    start = time.perf_counter()
    result = {"input": input, "output": output, "status": "ok", "worker": _worker_name()}
    try:
        os.makedirs(os.path.dirname(output) or ".", exist_ok=True)
        _remove_leftovers(output)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            met = COMMANDS[command].work(input, output, options)
        codes = [code for code, _ in met or []] + [getattr(w.message, "code", "") or w.category.__name__ for w in caught]
        result["warnings"] = ";".join(code for code in codes if code)
        stat = os.stat(output)
        result["size"], result["mtime_ns"] = stat.st_size, stat.st_mtime_ns
    except (fapkit.FapkitError, _ValidationFailed, OSError, ValueError) as error:
        result.update(status="failed", error=str(error), error_code=getattr(error, "code", "") or type(error).__name__,
                      error_file=getattr(error, "file", "") or "", error_line=getattr(error, "line", "") or "",
                      error_column=getattr(error, "column", "") or "")
        if isinstance(error, _ValidationFailed) and os.path.exists(output):
            stat = os.stat(output)
            result["size"], result["mtime_ns"] = stat.st_size, stat.st_mtime_ns
    result["seconds"] = round(time.perf_counter() - start, 6)
    return result


# --- inputs and outputs ---


def expand_inputs(inputs: Sequence[str], extensions: Sequence[str]) -> Tuple[List[str], str]:
    """The files the inputs name (a folder: its files with the extensions, at any depth; a glob:
    its matches), absolute, sorted and without repeats, and the folder they all lie below."""
    files, roots = set(), []
    for given in map(os.fspath, inputs):
        if glob.has_magic(given):
            matches = glob.glob(given, recursive=True)
            if not matches:
                raise fapkit.InvalidArgument(f"{given}: no file matches")
            for match in matches:
                if os.path.isdir(match):
                    files.update(_folder_files(match, extensions))
                else:
                    files.add(os.path.abspath(match))
            roots.extend(os.path.abspath(m if os.path.isdir(m) else os.path.dirname(m)) for m in matches)
        elif os.path.isdir(given):
            found = _folder_files(given, extensions)
            if not found:
                raise fapkit.InvalidArgument(f"{given}: no {'/'.join(extensions)} files in it")
            files.update(found)
            roots.append(os.path.abspath(given))
        else:
            files.add(os.path.abspath(given))  # a missing file is that task's error
            roots.append(os.path.dirname(os.path.abspath(given)))
    if not files:
        raise fapkit.InvalidArgument("no inputs")
    return sorted(files), os.path.commonpath(roots)


def _folder_files(folder: str, extensions: Sequence[str]) -> List[str]:
    found = []
    for parent, folders, names in os.walk(folder):
        folders.sort()
        found += [os.path.abspath(os.path.join(parent, name)) for name in names
                  if name.lower().endswith(tuple(extensions)) and not name.startswith(".")]
    return found


def output_path(input: str, root: str, output_dir: str, extension: str) -> str:
    """The input's place below root, under output_dir, with the command's extension."""
    relative = os.path.relpath(input, root)
    return os.path.join(output_dir, os.path.splitext(relative)[0] + extension)


class Manifest:
    """DIR/manifest.csv: a row per result, appended and flushed as results come back, so that an
    interrupted run keeps what it did; the last row of an input is its state. close() rewrites
    it with one row per input."""

    def __init__(self, output_dir: str, resume: bool):
        self.path = os.path.join(output_dir, MANIFEST)
        self.rows: Dict[str, dict] = {}
        if resume and os.path.exists(self.path):
            with open(self.path, newline="", encoding="utf-8") as file:
                for row in csv.DictReader(file):
                    if None not in row and None not in row.values():  # a row cut short by a killed run
                        self.rows[row["input"]] = row
        elif os.path.exists(self.path):
            os.remove(self.path)
        if not os.path.exists(self.path):
            # Made whole with its header, then appended to: whoever reads it meanwhile (a user
            # watching the run) never finds it empty.
            temporary = self.path + ".tmp"
            with open(temporary, "w", newline="", encoding="utf-8") as file:
                csv.DictWriter(file, MANIFEST_COLUMNS).writeheader()
            os.replace(temporary, self.path)
        self._file = open(self.path, "a", newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._file, MANIFEST_COLUMNS, restval="")

    def done(self, input: str, output: str) -> Optional[dict]:
        """The row that says the input is done (its output still as the row recorded it), or None."""
        row = self.rows.get(input)
        if not row or row["status"] not in ("ok", "skipped"):
            return None
        try:
            stat = os.stat(output)
        except FileNotFoundError:
            return None
        if str(stat.st_size) != row["size"] or str(stat.st_mtime_ns) != row["mtime_ns"]:
            return None
        return row

    def add(self, row: dict) -> None:
        self.rows[row["input"]] = row
        self._writer.writerow({key: row.get(key, "") for key in MANIFEST_COLUMNS})
        self._file.flush()

    def close(self, order: Sequence[str]) -> None:
        """Rewrites the manifest whole: the inputs of this run in order, then the earlier others."""
        self._file.close()
        temporary = self.path + ".tmp"
        seen = set(order)
        with open(temporary, "w", newline="", encoding="utf-8") as file:
            writer = csv.DictWriter(file, MANIFEST_COLUMNS, restval="")
            writer.writeheader()
            for input in list(order) + [i for i in self.rows if i not in seen]:
                if input in self.rows:
                    writer.writerow({key: self.rows[input].get(key, "") for key in MANIFEST_COLUMNS})
        os.replace(temporary, self.path)


@dataclass
class Summary:
    ok: int = 0
    failed: int = 0
    skipped: int = 0
    manifest: str = ""
    failures: List[dict] = field(default_factory=list)  # the failed rows

    @property
    def exit_code(self) -> int:
        return 1 if self.failed else 0


# --- the run ---


def _progress_bar(total: int, show: Optional[bool]):
    if show is None:
        show = sys.stderr.isatty()
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, unit="file", disable=not show, file=sys.stderr)


def run(command: str, inputs: Sequence[str], output_dir: str, client=None, workers: Optional[int] = None,
        scheduler: Optional[str] = None, resume: bool = False, options: Optional[dict] = None,
        progress: Optional[bool] = None, batch: int = BATCH, allowed_failures: int = ALLOWED_FAILURES) -> Summary:
    """Runs ``fapkit COMMAND`` on every input on a Dask cluster: ``client`` (a distributed.Client),
    else one connected to ``scheduler`` ("tcp://host:port"), else a LocalCluster of ``workers``
    processes (default: one per core) made for the run. options: the command's options by their
    long names (``{"all": True, "format": "npy"}``); the others take the command's defaults.
    progress: a bar on stderr (default: when stderr is a terminal). Returns the counts; the
    manifest has every input's row."""
    if command not in COMMANDS:
        raise fapkit.InvalidArgument(f"no command {command!r} (the cluster runs {', '.join(sorted(COMMANDS))})")
    spec = COMMANDS[command]
    options = {**default_options(command), **(options or {})}
    files, root = expand_inputs(inputs, spec.extensions)
    output_dir = os.path.abspath(output_dir)
    os.makedirs(output_dir, exist_ok=True)
    extension = spec.output_extension(options)

    from distributed import Client

    owned = []
    if client is None:
        if scheduler:
            client = Client(scheduler)  # its retry limit and queueing are the scheduler's own configuration
        else:
            owned.append(local_cluster(workers, allowed_failures))
            client = Client(owned[0])
        owned.insert(0, client)
    try:
        link = _dashboard_link(client)
        if link:
            print(f"fapkit.cluster: dashboard at {link}", file=sys.stderr)
        return _run_tasks(client, command, files, root, output_dir, extension, options, resume, progress, batch)
    finally:
        for thing in owned:
            thing.close()


def _scheduler_config(allowed_failures: int = ALLOWED_FAILURES):
    import dask
    return dask.config.set({"distributed.scheduler.allowed-failures": allowed_failures,
                            "distributed.scheduler.worker-saturation": WORKER_SATURATION})


def local_cluster(workers: Optional[int] = None, allowed_failures: int = ALLOWED_FAILURES):
    """A LocalCluster as run() makes one: ``workers`` processes (default: one per core) of one
    thread each, every port on 127.0.0.1, the retry limit and queueing above."""
    from distributed import LocalCluster
    with _scheduler_config(allowed_failures):
        return LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                            host="127.0.0.1", dashboard_address="127.0.0.1:0")


def _serves_dashboard() -> bool:
    """On the scheduler: whether its HTTP server has the dashboard's pages (they need Bokeh)."""
    import importlib.util
    return importlib.util.find_spec("bokeh") is not None


def _dashboard_link(client) -> Optional[str]:
    try:
        served = "dashboard" in client.scheduler_info().get("services", {}) and client.run_on_scheduler(_serves_dashboard)
    except Exception:  # a scheduler that does not run functions: no address to give
        return None
    return client.dashboard_link if served else None


def _run_tasks(client, command, files, root, output_dir, extension, options, resume, progress, batch) -> Summary:
    from distributed import as_completed

    manifest = Manifest(output_dir, resume)
    summary = Summary(manifest=manifest.path)
    bar = _progress_bar(len(files), progress)
    run_id = uuid.uuid4().hex[:8]

    def record(row: dict) -> None:
        row["output"] = os.path.relpath(row["output"], output_dir)
        manifest.add(row)
        setattr(summary, row["status"], getattr(summary, row["status"]) + 1)
        if row["status"] == "failed":
            summary.failures.append(row)
        if bar is not None:
            bar.update(1)

    def tasks():
        for index, input in enumerate(files):
            output = output_path(input, root, output_dir, extension)
            done = manifest.done(input, output) if resume else None
            if done:
                record({**done, "input": input, "output": output, "status": "skipped"})
            else:
                yield index, input, output

    # The results come with the futures (no round trip each); a dead task's error as its result.
    pending = as_completed(with_results=True, raise_errors=False)
    submitted = {}
    queue = tasks()

    def submit(count: int) -> None:
        for index, input, output in _take(queue, count):
            future = client.submit(run_one, command, input, output, options, key=f"fapkit-{command}-{run_id}-{index}",
                                   pure=False)
            submitted[future.key] = (input, output)
            pending.add(future)

    try:
        submit(batch)
        for future, row in pending:
            input, output = submitted.pop(future.key)
            if isinstance(row, BaseException):  # the task outlived its workers, or was cancelled
                row = {"input": input, "output": output, "status": "failed", "error": str(row),
                       "error_code": type(row).__name__}
            future.release()
            record(row)
            if len(submitted) < batch // 2:
                submit(batch - len(submitted))
    finally:
        if bar is not None:
            bar.close()
        manifest.close(files)
    return summary


def _take(iterator, count: int):
    for _ in range(count):
        try:
            yield next(iterator)
        except StopIteration:
            return


# --- the command line ---


def _parser(command: Optional[str] = None) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python3 -m fapkit.cluster",
        description="Run one fapkit command over many files on a Dask cluster (docs/cluster.md).")
    parser.add_argument("command", choices=sorted(COMMANDS), help="the fapkit command")
    parser.add_argument("inputs", nargs="+", help="input files, folders (their files at any depth) or globs")
    parser.add_argument("-o", "--output", required=True, help="the folder of the outputs and of manifest.csv")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", default=None, help="a running scheduler's address (tcp://host:port)")
    where.add_argument("--workers", type=int, default=None, help="a local cluster of N worker processes")
    parser.add_argument("--resume", action="store_true", help="skip the inputs the manifest says are done")
    parser.add_argument("--batch", type=int, default=BATCH, help="inputs handed to the scheduler at once")
    parser.add_argument("--allowed-failures", type=int, default=ALLOWED_FAILURES,
                        help="times a task is run again after its worker died (a cluster made here; a running "
                             "scheduler has its own distributed.scheduler.allowed-failures)")
    parser.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                        help="the progress bar (default: when stderr is a terminal)")
    if command in COMMANDS:
        COMMANDS[command].add_options(parser.add_argument_group(f"options of {command}"))
    return parser


def default_options(command: str) -> dict:
    """The command's options with their defaults, by their long names with underscores."""
    parser = argparse.ArgumentParser(add_help=False)
    COMMANDS[command].add_options(parser)
    return vars(parser.parse_args([]))


def main(argv: Optional[Sequence[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    command = next((word for word in argv if not word.startswith("-")), None)
    arguments = _parser(command).parse_args(argv)
    general = {"command", "inputs", "output", "scheduler", "workers", "resume", "batch", "allowed_failures", "progress"}
    options = {key: value for key, value in vars(arguments).items() if key not in general}
    try:
        summary = run(arguments.command, arguments.inputs, arguments.output, workers=arguments.workers,
                      scheduler=arguments.scheduler, resume=arguments.resume, options=options,
                      progress=arguments.progress, batch=max(1, arguments.batch),
                      allowed_failures=arguments.allowed_failures)
    except fapkit.FapkitError as error:
        print(f"fapkit.cluster: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("fapkit.cluster: interrupted; --resume goes on from the manifest", file=sys.stderr)
        return 130
    for row in summary.failures[:20]:
        where = "" if row["input"] in row["error"] else f"{row['input']}: "
        print(f"fapkit.cluster: {where}{row['error']}", file=sys.stderr)
    print(f"fapkit.cluster: {summary.ok} ok, {summary.failed} failed, {summary.skipped} skipped; {summary.manifest}",
          file=sys.stderr)
    return summary.exit_code


if __name__ == "__main__":
    sys.exit(main())
