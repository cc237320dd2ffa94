"""fapkit: MPEG-4 facial animation (FAP streams) and quadratic deformation tables (FDTs).

Streams are numpy arrays: ``values`` is frames x 68 (FAP n in column n - 1) and ``mask``
says which FAPs each frame sets. A Facial Deformation Table is a (16, 12) array: one
quadratic map (a1..a6, b1..b6) per face region, in pupil-normalised coordinates.

    >>> import fapkit
    >>> stream = fapkit.read_fap("joy.fap")
    >>> tables = fapkit.fap_to_fdt(stream.values, stream.mask)   # (frames, 16, 12)
    >>> smile = fapkit.load_fdt("smile.fdt")
    >>> values, mask = fapkit.fdt_to_fap(smile)                 # on the built-in face

Everything runs in the C++ library (the GIL is released during reads and conversions).
Bad input raises :class:`ParseError` (a ValueError) with ``file``, ``line`` and ``column``;
tolerated quirks of a file are :class:`FapWarning` warnings with their ``code``.
"""
from __future__ import annotations

import os as _os
import tempfile as _tempfile
import warnings as _warnings
from dataclasses import dataclass as _dataclass, field as _field
from typing import TYPE_CHECKING as _TYPE_CHECKING, Union as _Union

if _TYPE_CHECKING:  # annotations only: nothing of typing becomes a name of fapkit
    from typing import Any, Dict, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as _np

class FapkitError(Exception):
    """An error of the fapkit library, with where it happened (file, line and column; 0 = unknown)."""

    def __init__(self, text: str, file: str = "", line: int = 0, column: int = 0, message: str = ""):
        super().__init__(text)
        self.file = file
        self.line = line
        self.column = column
        self.message = message or text


class ParseError(FapkitError, ValueError):
    """The input is malformed or out of range: ``file``, ``line`` and ``column`` say where."""


class FapIOError(FapkitError, OSError):
    """A file could not be opened, read or written."""


class InvalidArgument(FapkitError, ValueError):
    """The arguments of a call make no sense (a face without pupils, a wrong array shape, ...)."""


class FapWarning(UserWarning):
    """A quirk of an input that fapkit tolerates; ``code`` is stable (``W-CRLF``, ``W-MASK-69``, ...)."""

    def __init__(self, text: str, code: str = "", file: str = "", line: int = 0, column: int = 0):
        super().__init__(text)
        self.code = code
        self.file = file
        self.line = line
        self.column = column


from . import _fapkit  # noqa: E402  (the exceptions above must exist before the module raises them)

FAP_COUNT: int = _fapkit.fap_count
REGION_COUNT: int = _fapkit.region_count
PARAMETER_NAMES: Tuple[str, ...] = tuple(_fapkit.parameter_names)
_TABLE_SHAPE = (REGION_COUNT, len(PARAMETER_NAMES))
FEATURE_POINT_IDS: Tuple[str, ...] = tuple(_fapkit._feature_point_ids())
# The defaults of aus and classify --by aus, read from the library's option structs (AuOptions,
# ClassifyOptions): dead_band, scale, presence, threshold, unknown_above.
_AU_DEFAULTS: dict = _fapkit._action_unit_defaults()
# The library's option structs' defaults (fps, animation timings, the field's reach).
_DEFAULTS: dict = _fapkit._defaults()
FDT_FORMATS: Tuple[str, ...] = tuple(_fapkit._fdt_formats())

PathLike = _Union[str, _os.PathLike]


def _is_path(what) -> bool:
    return isinstance(what, (str, _os.PathLike))


def _path(path: PathLike) -> str:
    return _os.fspath(path)


# --- streams ---


@_dataclass
class FapStream:
    """A FAP stream in memory. ``visemes`` rows: (frame index, select1, select2, blend, def);
    ``expressions`` rows: (frame index, select1, intensity1, select2, intensity2, init_face, def)."""

    values: _np.ndarray
    mask: _np.ndarray
    frame_numbers: _np.ndarray
    fps: float = _DEFAULTS["fps"]
    name: str = ""
    version: str = "2.1"
    dialect: str = ""
    quirks: Tuple[str, ...] = ()
    visemes: _np.ndarray = _field(default_factory=lambda: _np.zeros((0, 5), dtype=_np.int64))
    expressions: _np.ndarray = _field(default_factory=lambda: _np.zeros((0, 7), dtype=_np.int64))
    has_header: bool = True
    declared_frames: Optional[int] = None

    def __len__(self) -> int:
        return int(self.values.shape[0])

    def fap(self, number: int) -> _np.ndarray:
        """The values of FAP ``number`` (1..68) in every frame."""
        if not 1 <= number <= FAP_COUNT:
            raise InvalidArgument(f"FAP {number} is outside 1..68")
        return self.values[:, number - 1]


@_dataclass
class FapChunk:
    """Consecutive frames of a stream read by :func:`iter_fap`; ``first_index`` is the index
    of its first frame in the stream, and record rows count frames within the chunk."""

    values: _np.ndarray
    mask: _np.ndarray
    frame_numbers: _np.ndarray
    first_index: int
    visemes: _np.ndarray
    expressions: _np.ndarray


def _records(rows: Sequence[Sequence[int]], width: int) -> _np.ndarray:
    return _np.asarray(rows, dtype=_np.int64).reshape(-1, width)


def read_fap(path: PathLike, unmasked: Optional[str] = None) -> FapStream:
    """Reads a .fap file in any dialect (MPEG-4, Greta, Xface, SEMAINE); ``"-"`` is standard input.

    unmasked: None keeps frames as written (values 0 where the mask is 0); ``"hold"`` gives a
    FAP the last value the stream set (MPEG-4 decoders), ``"zero"`` makes it 0 (Xface).
    Raises ParseError with the line and column of malformed input.
    """
    data = _fapkit._read_fap(_path(path), unmasked)
    header = data["header"]
    return FapStream(
        values=data["values"], mask=data["mask"], frame_numbers=data["frame_numbers"], fps=header["fps"],
        name=header["name"], version=header["version"], dialect=data["dialect"], quirks=tuple(data["quirks"]),
        visemes=_records(data["visemes"], 5), expressions=_records(data["expressions"], 7),
        has_header=header["has_header"], declared_frames=header["declared_frames"])


def _stream_of(data: dict) -> FapStream:
    return FapStream(values=data["values"], mask=data["mask"], frame_numbers=data["frame_numbers"], fps=data["fps"],
                     name=data["name"], visemes=_records(data["visemes"], 5),
                     expressions=_records(data["expressions"], 7))


def iter_fap(path: PathLike, chunk_frames: int = 65536, unmasked: Optional[str] = None) -> Iterator[FapChunk]:
    """Reads a stream in chunks of at most ``chunk_frames`` frames, in constant memory."""
    reader = _fapkit._ChunkReader(_path(path), chunk_frames, unmasked)
    while True:
        try:
            data = reader.next()
        except StopIteration:
            return
        yield FapChunk(values=data["values"], mask=data["mask"], frame_numbers=data["frame_numbers"],
                       first_index=data["first_index"], visemes=_records(data["visemes"], 5),
                       expressions=_records(data["expressions"], 7))


def write_fap(path: PathLike, values, mask=None, fps: float = _DEFAULTS["fps"], dialect: str = "mpeg4", name: str = "",
              frame_numbers=None) -> None:
    """Writes frames x 68 values (integers, as every peer reads them; decimals are rounded with
    a warning) as a .fap file, whole or not at all. Without a mask every low-level FAP 3..68 is
    set (FAP 1 and 2 only where a mask sets them). dialect: ``"mpeg4"`` (canonical 2.1) or ``"greta"``."""
    values = _np.asarray(values, dtype=_np.float64)
    if values.ndim == 1:
        values = values.reshape(1, -1)
    if mask is not None:
        mask = _np.asarray(mask, dtype=bool)
        if mask.ndim == 1:
            mask = mask.reshape(1, -1)
    if frame_numbers is not None:
        frame_numbers = _np.asarray(frame_numbers, dtype=_np.int64)
    _fapkit._write_fap(_path(path), values, mask, float(fps), dialect, name, frame_numbers)


@_dataclass
class Finding:
    """One finding of :func:`validate`: its stable code, severity and first place."""

    code: str
    severity: str
    file: str
    line: int
    column: int
    message: str
    occurrences: int = 1
    text: str = ""  # the finding as ``fapkit validate`` prints it


@_dataclass
class ValidationReport:
    file: str
    frames: int
    findings: Tuple[Finding, ...]
    summary: str  # the line ``fapkit validate`` prints (``strict_summary``: with --strict)
    strict_summary: str = ""

    @property
    def errors(self) -> Tuple[Finding, ...]:
        return tuple(f for f in self.findings if f.severity == "error")

    @property
    def warnings(self) -> Tuple[Finding, ...]:
        return tuple(f for f in self.findings if f.severity == "warning")

    def valid(self, strict: bool = False) -> bool:
        """No errors (and, when strict, no warnings either), as ``fapkit validate [--strict]``."""
        return not self.errors and not (strict and self.warnings)


def validate(path: PathLike) -> ValidationReport:
    """Checks a .fap file against the format and the FAP table; never raises for bad input."""
    data = _fapkit._validate(_path(path))
    return ValidationReport(file=data["file"], frames=data["frames"],
                            findings=tuple(Finding(**finding) for finding in data["findings"]),
                            summary=data["summary"], strict_summary=data["strict_summary"])


def convert_stream(input: PathLike, output: PathLike, dialect: str = "mpeg4", fps: Optional[float] = None,
                   keep_frame_numbers: bool = False) -> None:
    """Re-emits a FAP stream canonically, as ``fapkit convert`` does: in ``dialect`` ("mpeg4" or
    "greta"), resampled to ``fps`` where given, frames numbered 0..n-1 unless
    ``keep_frame_numbers``. The output is written whole or not at all; the stream's quirks are
    :class:`FapWarning` warnings."""
    if fps is not None and keep_frame_numbers:
        raise InvalidArgument("a resampled stream's frames are numbered anew: fps and keep_frame_numbers exclude "
                              "each other")
    for code, text in _fapkit._convert_file(_path(input), _path(output), dialect, fps, keep_frame_numbers):
        _warnings.warn(FapWarning(text, code), stacklevel=2)


@_dataclass(frozen=True)
class StreamComparison:
    """Two streams compared FAP by FAP over the frame numbers both have (``fapkit compare``):
    ``faps`` holds per FAP set in either its ``rms``, ``max`` and ``worst_frame`` (None where
    nothing differs), ``worst_frames`` the frames that differ most (number, fap, difference)."""

    frames_a: int
    frames_b: int
    common_frames: int
    faps: Tuple[dict, ...]
    worst_frames: Tuple[dict, ...]
    record_mismatches: int
    max_difference: float
    within: bool  # the command's exit status 0: frames in common, records alike, nothing beyond the tolerance


def compare_streams(a: PathLike, b: PathLike, tolerance: float = 0.0) -> StreamComparison:
    """How far apart two FAP streams are (``fapkit compare A B --tolerance T``), read in step in
    constant memory."""
    data = _fapkit._compare(_path(a), _path(b), tolerance)
    return StreamComparison(**dict(data, faps=tuple(data["faps"]), worst_frames=tuple(data["worst_frames"])))


# --- faces ---


@_dataclass
class Face:
    """A neutral face: ``points`` is (84, 3), rows in FEATURE_POINT_IDS order, NaN where absent;
    MPEG-4 axes (+x the subject's left, +y up, +z forward)."""

    name: str
    points: _np.ndarray
    fapu: Optional[dict] = None
    problems: Tuple[str, ...] = ()
    source: str = ""

    def point(self, point_id: str) -> Optional[_np.ndarray]:
        """The position of a feature point ("3.5"), or None when the face lacks it."""
        row = self.points[FEATURE_POINT_IDS.index(point_id)]
        return None if _np.isnan(row[0]) else row

    def as_dict(self) -> dict:
        """The points the face has, by id."""
        return {pid: row.copy() for pid, row in zip(FEATURE_POINT_IDS, self.points) if not _np.isnan(row[0])}


def _face_of(data: dict) -> Face:
    return Face(name=data["name"], points=data["points"], fapu=data["fapu"], problems=tuple(data["problems"]),
                source=data["source"])


def load_face(path: PathLike = "default") -> Face:
    """Reads a face (the project's XML or CSV, Greta *_FDPs.txt, visage .fdp); "default" is the built-in one."""
    return _face_of(_fapkit._load_face(_path(path)))


def face_from_points(points, name: str = "face") -> Face:
    """A face from an (84, 3) or (84, 2) array in FEATURE_POINT_IDS order (NaN where absent)."""
    return _face_of(_fapkit._check_face_points(name, _np.asarray(points, dtype=_np.float64)))


# --- tables ---


@_dataclass
class Fdt:
    """A Facial Deformation Table: ``parameters`` (16, 12), row k - 1 for region k, columns a1..a6, b1..b6."""

    parameters: _np.ndarray
    std: Optional[_np.ndarray] = None
    expression: str = ""
    subjects: Optional[int] = None
    points: Optional[str] = None  # what it was fitted on: "fap" (FAP-carried points), "dense", or unknown
    # The neutral each region was fitted on: 16 lists of (name, x, y) in its pupil frame, or None
    # (FDT format version 3; docs/fitting.md).
    reference: Optional[list] = None

    @staticmethod
    def identity(expression: str = "neutral") -> "Fdt":
        return Fdt(_np.tile(_np.asarray(_fapkit._identity_map()), (REGION_COUNT, 1)), expression=expression)

    def save(self, path: PathLike, format: Optional[str] = None) -> None:
        save_fdt(self, path, format)

    def text(self, format: str = "table") -> str:
        """The table as the file of that format would hold it (xml, csv or table)."""
        return _fapkit._format_fdt(self.expression, self.subjects, self.parameters, self.std, self.points, format,
                                   self.reference)


def _fdt_of(data) -> Fdt:
    expression, subjects, parameters, std, points, reference = data
    return Fdt(parameters=parameters, std=std, expression=expression, subjects=subjects, points=points,
               reference=reference)


def _as_fdt(table) -> Fdt:
    """A table handed to the library whole: an :class:`Fdt` as it is (its fitted points and
    reference decide with its maps), a path read, a (16, 12) array as parameters alone."""
    if isinstance(table, Fdt):
        return table
    if _is_path(table):
        return load_fdt(table)
    return Fdt(parameters=_np.asarray(table, dtype=_np.float64))


def load_fdt(path: PathLike) -> Fdt:
    """Reads an FDT in any of its formats (.fdt/.xml, .csv, the .txt text table)."""
    return _fdt_of(_fapkit._load_fdt(_path(path)))


def save_fdt(table: Fdt, path: PathLike, format: Optional[str] = None) -> None:
    """Writes an FDT whole or not at all; the format follows the extension unless given."""
    _fapkit._save_fdt(_path(path), table.expression, table.subjects, _np.asarray(table.parameters, dtype=_np.float64),
                      table.std, table.points, format, table.reference)


# --- conversion ---


class Rig:
    """A face prepared for conversion (its pupil frame, FAPU, each FAP's step, the regions'
    points): build one per face and reuse it. face: a path, "default" or a :class:`Face`."""

    def __init__(self, face: Union[PathLike, Face] = "default", regions: Optional[PathLike] = None):
        regions_path = None if regions is None else _path(regions)
        if isinstance(face, Face):
            self._rig = _fapkit._Rig(face.name, face.points, regions_path)
        else:
            self._rig = _fapkit._Rig(_path(face), regions_path)
        info = self._rig.info()
        self.face = _face_of(info["face"])
        self.neutral: _np.ndarray = info["neutral"]  # (84, 2) pupil-normalised frontal points, NaN where absent
        self.representable_faps: Tuple[int, ...] = tuple(info["representable_faps"])

    def fap_to_fdt(self, values, mask=None, shared_points: bool = False, out: Optional[_np.ndarray] = None,
                   min_jacobian: Optional[float] = None) -> _np.ndarray:
        """FAP values of one frame (68,) -> (16, 12), or of frames (n, 68) -> (n, 16, 12).
        mask: which FAPs each frame sets (default: all of 3..68); only set in-plane FAPs enter the fit.
        out: an array of the result's shape (float64, C-contiguous) to write into and return.
        min_jacobian: keep each map from folding between its points (``fap2fdt --min-jacobian``)."""
        values = _np.asarray(values, dtype=_np.float64)
        return self._rig.fap_to_fdt(values, None if mask is None else _np.asarray(mask, dtype=bool), shared_points, out,
                                    min_jacobian)

    def fdt_to_fap(self, table) -> Tuple[_np.ndarray, _np.ndarray]:
        """The FAP values (68,) a table gives this face, unrounded, and the mask of those it sets."""
        return self._rig.fdt_to_fap(_as_fdt(table))

    def animate(self, table: Fdt, fps: float = _DEFAULTS["fps"], onset: float = _DEFAULTS["onset"],
                hold: float = _DEFAULTS["hold"], offset: float = _DEFAULTS["offset"],
                intensity: float = _DEFAULTS["intensity"]) -> FapStream:
        """The table as an animation: raised-cosine onset, hold, offset; integer FAP values."""
        return _stream_of(self._rig.animate(_as_fdt(table), fps, onset, hold, offset, intensity))

    def stream_to_fdt(self, path: Union[PathLike, Sequence[PathLike]], frame: Union[str, int] = "apex",
                      shared_points: bool = False, min_jacobian: Optional[float] = None,
                      expression: Optional[str] = None, jobs: int = 0,
                      exact: bool = False) -> Tuple[Fdt, Union[dict, List[dict]]]:
        """The FDT of one frame of a .fap file, read in one streaming pass: frame is "apex",
        "plateau" or a frame index. Returns the table and how its frame was chosen and fitted.
        Several files or a folder, as ``fapkit fap2fdt`` takes them: the mean table of theirs
        (read on ``jobs`` threads, 0 one per core) and a list of those, one per stream; the table
        is named ``expression``, else after the first file. ``exact``: the paper's plain least
        squares (fap2fdt --exact; not with ``min_jacobian``)."""
        choice, index = ("index", int(frame)) if isinstance(frame, int) else (frame, 0)
        several = not isinstance(path, (str, _os.PathLike))
        paths = [_path(p) for p in path] if several else [_path(path)]
        data = self._rig.streams_to_fdt(paths, choice, index, shared_points, min_jacobian, exact, expression or "", jobs)
        fits = data["fits"]
        return _fdt_of(data["table"]), fits if several or len(fits) > 1 else fits[0]

    def compare(self, a, b, fap_points_only: bool = False) -> dict:
        """How far apart two tables move this face's owned points (RMS, normalised units), per region."""
        return self._rig.compare(_as_fdt(a), _as_fdt(b), fap_points_only)


_default_rig: Optional[Rig] = None


def default_rig() -> Rig:
    """The built-in face and regions, prepared once."""
    global _default_rig
    if _default_rig is None:
        _default_rig = Rig()
    return _default_rig


def _rig_for(face) -> Rig:
    if isinstance(face, Rig):
        return face
    if isinstance(face, str) and face == "default":
        return default_rig()
    return Rig(face)


def fap_to_fdt(values, mask=None, face: Union[PathLike, Face, Rig] = "default", shared_points: bool = False,
               out: Optional[_np.ndarray] = None, min_jacobian: Optional[float] = None) -> _np.ndarray:
    """FAP values to FDT parameters on a face: (68,) -> (16, 12), (n, 68) -> (n, 16, 12); see Rig.fap_to_fdt."""
    return _rig_for(face).fap_to_fdt(values, mask, shared_points, out, min_jacobian)


def fdt_to_fap(table, face: Union[PathLike, Face, Rig] = "default") -> Tuple[_np.ndarray, _np.ndarray]:
    """An FDT (an Fdt or a (16, 12) array) to FAP values (68,) and their mask on a face."""
    return _rig_for(face).fdt_to_fap(table)


def animate(table: Fdt, face: Union[PathLike, Face, Rig] = "default", **timing) -> FapStream:
    """An FDT as a FAP animation on a face (fps, onset, hold, offset, intensity as in ``fapkit fdt2fap``)."""
    return _rig_for(face).animate(table, **timing)


def stream_to_fdt(path: Union[PathLike, Sequence[PathLike]], frame: Union[str, int] = "apex",
                  face: Union[PathLike, Face, Rig] = "default", shared_points: bool = False,
                  min_jacobian: Optional[float] = None, expression: Optional[str] = None,
                  jobs: int = 0, exact: bool = False) -> Tuple[Fdt, Union[dict, List[dict]]]:
    """The FDT of a stream's apex, plateau or indexed frame, or the mean of several streams' (a
    list, or a folder), as ``fapkit fap2fdt``."""
    return _rig_for(face).stream_to_fdt(path, frame, shared_points, min_jacobian, expression, jobs, exact)


# --- landmarks ---

LAYOUTS: Tuple[str, ...] = tuple(_fapkit._layout_names())


@_dataclass
class LandmarkSet:
    """One set of landmarks: ``points`` (n, 2) in fapkit's frame (+x the image's right, +y up;
    image files are flipped on reading), NaN where the set lacks a point."""

    points: _np.ndarray
    layout: str
    format: str
    frame_number: int = 0
    time: Optional[float] = None
    sets: int = 1


def read_landmarks(path: PathLike, layout: Optional[str] = None, index: int = 0) -> LandmarkSet:
    """Reads set ``index`` of a landmark file (.pts, CK+ text, fp CSV, OpenFace CSV, MediaPipe);
    the layout ("ibug68", "mediapipe478", "fp" or a layout file) follows from the file unless given."""
    data = _fapkit._read_landmarks(_path(path), layout, index)
    return LandmarkSet(**data)


def landmarks_to_fdt(neutral, expressive, layout: Optional[str] = None,
                     coordinates: str = "image", min_jacobian: Optional[float] = None, **files) -> Tuple[Fdt, list]:
    """The paper's procedure on one subject: neutral and expressive landmark arrays (n, 2) or
    (n, 3) of one layout (by default the one their count gives: 68 -> ibug68, 468/478 ->
    mediapipe478) -> the FDT of every region, fitted on every landmark the region holds, and
    the fit report per region. coordinates: "image" (pixels, y down, as trackers write them)
    or "fapkit" (y up). z is not used: frontalise 3D points first.

    Given files (landmark files, images or videos), as ``fapkit landmarks2fdt`` reads them: two
    paths give the table and its report; two lists of paths, pair by pair, their mean +- std table
    and the report of each pair. ``files``: frame (the expressive sequence's set; default its
    apex), expression (default: the first expressive file's name), regions, and how the files are
    read as for ``classify`` (pupils, shape_model, min_confidence, flat, face_id, the tracker's
    options)."""
    one = _is_path(neutral) and _is_path(expressive)
    several = isinstance(neutral, (list, tuple)) and bool(neutral) and all(map(_is_path, neutral))
    if one or several:
        if several and len(neutral) != len(expressive):
            raise InvalidArgument(f"{len(neutral)} neutral files and {len(expressive)} expressive ones: give pairs")
        pairs = list(zip(map(_path, neutral), map(_path, expressive))) if several else [(_path(neutral),
                                                                                         _path(expressive))]
        data = _fapkit._landmark_files_to_fdt(pairs, dict(files, layout=layout, min_jacobian=min_jacobian))
        return _fdt_of(data["table"]), data["reports"] if several else data["reports"][0]
    if files:
        raise InvalidArgument(f"landmarks_to_fdt takes {', '.join(sorted(files))} only with files")
    if coordinates not in ("image", "fapkit"):
        raise InvalidArgument(f'coordinates must be "image" or "fapkit", not "{coordinates}"')
    data = _fapkit._landmarks_to_fdt(_np.asarray(neutral, dtype=_np.float64), _np.asarray(expressive, dtype=_np.float64),
                                     layout, coordinates == "image", min_jacobian)
    return _fdt_of(data["table"]), data["report"]


def apply_fdt(table, points, layout: Optional[str] = None, intensity: float = 1.0,
              coordinates: str = "image", output: Optional[PathLike] = None, **landmarks) -> _np.ndarray:
    """A person's landmark set (n, 2) deformed by a table (an :class:`Fdt`, a (16, 12) array or a
    path), as ``fapkit fdt apply`` does: each region's map evaluated where the table was fitted
    (its reference neutral; docs/fitting.md), scaled by ``intensity``. Returns the moved set in
    the same coordinates ("image": y down, or "fapkit": y up).

    ``points`` may be a landmark file (or an image, read through the face tracker), read as the
    command reads it (``landmarks``: shape_model and the tracker's options); with ``output`` the
    moved set is written there in the file's own format, whole or not at all."""
    if coordinates not in ("image", "fapkit"):
        raise InvalidArgument(f'coordinates must be "image" or "fapkit", not "{coordinates}"')
    if _is_path(points):
        return _fapkit._apply_fdt_to_file(_as_fdt(table), _path(points),
                                          None if output is None else _path(output), intensity,
                                          coordinates == "image", dict(landmarks, layout=layout))
    if output is not None or landmarks:
        raise InvalidArgument("output and the reading options are for a landmark file: give its path")
    return _fapkit._apply_fdt(_as_fdt(table), _np.asarray(points, dtype=_np.float64), layout,
                              intensity, coordinates == "image")


@_dataclass
class LandmarkTrack:
    """Every usable set of a landmark file: ``points`` (frames, n, 2) in fapkit's frame,
    ``times`` in seconds (NaN where the file has none), ``head_rotation`` (frames, 3) as
    pitch, yaw, roll in radians (FAPs 48-50; NaN where the file has none). ``fps`` is the rate
    the timestamps give where they are regular and a video's (1..240), else 30 and ``fps_note``
    says why."""

    points: _np.ndarray
    frame_numbers: _np.ndarray
    times: _np.ndarray
    head_rotation: _np.ndarray
    fps: float
    fps_note: str
    format: str
    skipped: int = 0


def read_landmark_track(path: PathLike, frontalise: bool = True, model: Optional[PathLike] = None) -> LandmarkTrack:
    """Reads a tracked sequence (OpenFace CSV, frame,fp CSV) or a single set as a one-frame
    track. OpenFace rows that failed tracking are skipped (counted in ``skipped``); with
    frontalise, OpenFace's 3D landmarks are turned frontal by undoing the head pose. A video or
    a photograph is tracked on the way (:func:`track_video`)."""
    return LandmarkTrack(**_fapkit._read_landmark_track(_path(path), frontalise, _tracker_options(model=model)))


def _model(model: Optional[PathLike]) -> str:
    return _fapkit.default_shape_model if model is None else _path(model)


def _tracker_options(model: Optional[PathLike] = None, **given) -> "_fapkit.TrackerOptions":
    """The library's tracker options (its defaults), with those given that are not None."""
    options = _fapkit.TrackerOptions()
    options.model = _model(model)
    for name, value in given.items():
        if value is not None:
            setattr(options, name, value)
    return options


def track_video(path: PathLike, every: Optional[int] = None, smooth: Optional[bool] = None,
                model: Optional[PathLike] = None, min_face: Optional[float] = None,
                follow: Optional[int] = None, face_index: Optional[int] = None, flow: Optional[bool] = None,
                all_faces: bool = False) -> Union[LandmarkTrack, Dict[int, LandmarkTrack]]:
    """A video's face tracked a frame at a time (as ``fapkit track``, with its options and
    defaults: ``min_face`` the smallest face box found in pixels, the whole frame searched
    every ``every`` frames too, a missed face followed from its landmarks for up to ``follow``
    frames, the track started on the ``face_index``-th largest face, the landmarks refined by
    optical flow unless ``flow`` is false, One Euro smoothing unless ``smooth`` is false), as the
    arrays the track readers give:
    frames without a face or below the default minimum confidence are left out (counted in
    ``skipped``), points in fapkit's frame (y up) of the ibug68 layout, times from the
    container, the head rotation of each frame. ``model``: dlib's shape predictor (default:
    where Debian's libdlib-data installs it).

    ``all_faces``: every face (``fapkit track --all-faces``), as the rows that command writes
    read back face by face: a track per ``face_id`` that has a usable row, by face_id."""
    options = _tracker_options(model=model, every=every, smooth=smooth, min_face=min_face, follow=follow,
                               face_index=face_index, flow=flow)
    if not all_faces:
        return LandmarkTrack(**_fapkit._read_landmark_track(_path(path), False, options))
    with _tempfile.TemporaryDirectory() as folder:
        rows = _os.path.join(folder, "faces.csv")
        faces = _fapkit._track_video(_path(path), rows, options, True)["faces"]
        tracks = {}
        for face in range(faces):
            try:
                tracks[face] = LandmarkTrack(**_fapkit._read_landmark_track(rows, False, options, face))
            except ParseError:
                pass  # the face's rows are all below the minimum confidence: no usable set
        return tracks


def track_video_file(video: PathLike, output: PathLike, all_faces: bool = False, every: Optional[int] = None,
                     smooth: Optional[bool] = None, model: Optional[PathLike] = None, min_face: Optional[float] = None,
                     follow: Optional[int] = None, face_index: Optional[int] = None,
                     flow: Optional[bool] = None) -> dict:
    """``fapkit track`` itself: the track written to ``output`` (an OpenFace-compatible CSV), whole
    or not at all, with the command's options and defaults; returns the frames read, the frames
    with a face, the faces (identities) and the summary line the command prints."""
    options = _tracker_options(model=model, every=every, smooth=smooth, min_face=min_face, follow=follow,
                               face_index=face_index, flow=flow)
    return _fapkit._track_video(_path(video), _path(output), options, all_faces)


def detect_landmarks(image, all_faces: bool = True, model: Optional[PathLike] = None) -> _np.ndarray:
    """The faces of an image (a (height, width[, channels]) uint8 array or a PNG/JPEG path) and
    their 68 landmarks, largest face first, as (faces, 68, 2) pixels (x right, y down);
    (0, 68, 2) when there is no face. Only the largest face unless ``all_faces``."""
    pixels = read_image(image) if isinstance(image, (str, _os.PathLike)) else _np.asarray(image, dtype=_np.uint8)
    return _fapkit._detect_landmarks(pixels, all_faces, _model(model))


def track_to_fdt(track: PathLike, frame: Union[str, int] = "apex", neutral_index: Optional[int] = None,
                 layout: Optional[str] = None, fps: Optional[float] = None, expression: Optional[str] = None,
                 regions: Optional[PathLike] = None, model: Optional[PathLike] = None,
                 **options) -> Tuple[Fdt, dict]:
    """The Facial Deformation Table of one frame of a tracked landmark sequence on the tracked
    subject (``fapkit track2fdt``, the same table): ``frame`` "apex", "plateau" or an index of
    the track's usable frames; the neutral from the rest the track opens with unless
    ``neutral_index`` or ``neutral_file`` is given; named ``expression``, else after the track's
    file. The track is a track file, a landmark file, an image or a video (tracked on the way),
    with the command's other options by their names: ``neutral_file``, ``min_confidence``,
    ``flat``, ``face_id``, ``pupils``, ``min_jacobian``, and the tracker's. Returns the table and
    how its frame was chosen and fitted."""
    if options.get("neutral_file") is not None:
        options["neutral_file"] = _path(options["neutral_file"])
    data = _fapkit._track_to_fdt(_path(track), dict(
        options, frame=frame, neutral_frame=neutral_index, layout=layout, fps=fps, expression=expression,
        regions=None if regions is None else _path(regions), shape_model=_model(model)))
    table = data.pop("table")
    return _fdt_of(table), data


def track_to_fap(track, neutral_index: Optional[int] = None, layout: Optional[str] = None,
                 face: Union[PathLike, Face, Rig] = "default", direct: bool = False, fps: Optional[float] = None,
                 model: Optional[PathLike] = None, **options) -> FapStream:
    """A tracked landmark sequence to a FAP stream on a face, by the library's one track -> FAP
    pipeline (``fapkit track2fap``): per frame the FDT of neutral -> frame on the tracked subject
    applied to the target face (the paper's expression transfer; ``direct``: straight from the
    subject's feature points in its own FAPU), only the FAPs whose feature point the layout
    observes, head rotations (48-50) where the track has them, eye rotations (23-26) where it has
    gaze, values rounded and limited to each FAP's range.

    track: a file path (read as the command reads it: the same values; ``neutral_index`` None
    lets fapkit choose from the rest the track opens with, ``fps`` None takes the
    timestamps'), a :class:`LandmarkTrack` (its points and head rotations) or an array
    (frames, n, 2) in fapkit's frame (``neutral_index`` None: frame 0; ``fps`` None: the
    track's, else 30). A path also takes the command's other options by their names:
    ``neutral_file``, ``name``, ``min_confidence``, ``flat``, ``face_id`` (a track of several
    faces: whose rows), ``pupils``, ``min_jacobian``, and
    for a video the tracker's ``min_face``, ``every``, ``follow``, ``face_index``, ``flow``, ``smooth``
    (None or left out: the command's default)."""
    rig = _rig_for(face)._rig
    if isinstance(track, (str, _os.PathLike)):
        if options.get("neutral_file") is not None:
            options["neutral_file"] = _path(options["neutral_file"])
        return _stream_of(rig.track_file_to_fap(_path(track), dict(
            options, neutral_frame=neutral_index, layout=layout, direct=direct, fps=fps, shape_model=_model(model))))
    if options:
        raise InvalidArgument(f"options for a track file only: {', '.join(sorted(options))}")
    head = track.head_rotation if isinstance(track, LandmarkTrack) else None
    rate = fps if fps is not None else (track.fps if isinstance(track, LandmarkTrack) else 30.0)
    points = track.points if isinstance(track, LandmarkTrack) else track
    return _stream_of(rig.track_to_fap(_np.asarray(points, dtype=_np.float64),
                                       None if head is None else _np.asarray(head, dtype=_np.float64),
                                       neutral_index or 0, layout, direct, rate))


# --- expressions ---

EXPRESSIONS: Tuple[str, ...] = tuple(_fapkit.expressions)


def expression_library(folder: Optional[PathLike] = None) -> dict:
    """The expression tables by name: the built-in library (the six basic expressions and contempt), or every
    ``*.fdt`` directly in ``folder``."""
    tables, _origin = _fapkit._expression_library(None if folder is None else _path(folder))
    return {table.expression: table for table in map(_fdt_of, tables)}


@_dataclass
class ExpressionMatch:
    """How near one library table comes to an input: ``distance`` |u - s v| / |u| (0 a perfect
    match, 1 nothing explained) at the best ``intensity`` s >= 0, over ``points`` points."""

    expression: str
    distance: float
    intensity: float
    points: int


@_dataclass
class Classification:
    """Which expression an input shows. ``ranking`` is nearest first; ``neutral`` when no known
    point moves ``threshold`` or more (``motion`` is the largest move, normalised units)."""

    neutral: bool
    motion: float
    margin: float
    ranking: Tuple[ExpressionMatch, ...]
    unknown: bool = False  # the nearest table leaves more of the motion unexplained than its limit
    tied: int = 1  # tables sharing the nearest distance
    part: str = "table"  # "table", "frame", "pair", "plateau", "segment" or "no_segment"
    frames: Optional[Tuple[int, int]] = None  # the stream frames (from 0) of a plateau or segment
    plateau: Optional[Tuple[int, int]] = None  # the frames whose per-FAP median was classified
    verdict: str = ""  # the library's verdict (see expression)

    @property
    def expression(self) -> str:
        """The verdict: the nearest table's expression, "neutral", "unknown", or tied names joined
        by "|" (docs/recognition.md)."""
        return self.verdict


def _classification_of(data: dict, **where) -> Classification:
    ranking = tuple(ExpressionMatch(**{key: match[key] for key in ("expression", "distance", "intensity", "points")})
                    for match in data["ranking"])
    return Classification(neutral=data["neutral"], motion=data["motion"], margin=data["margin"], ranking=ranking,
                          unknown=data["unknown"], tied=data["tied"], verdict=data["verdict"], **where)


def _classified_row(row: dict) -> Classification:
    frames = None if row["part"] in ("pair", "table") else (row["first"], row["last"])
    return _classification_of(row["classification"], part=row["part"], frames=frames, plateau=row["plateau"])


def _is_pair(what) -> bool:
    return isinstance(what, tuple) and len(what) == 2 and all(map(_is_path, what))


def classify(what, mask=None, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
             threshold: Optional[float] = None, weights: Optional[str] = None, model: Optional[PathLike] = None,
             by: Optional[str] = None, unknown_above: Optional[float] = None, layout: Optional[str] = None,
             shape_model: Optional[PathLike] = None, **reading):
    """Which expression ``what`` shows, as ``fapkit classify`` finds it (one library operation
    answers both):

    - the path of a .fap stream (its plateau around the apex) or of an .fdt table;
    - a (neutral, expressive) pair of landmark file paths (images and videos through the face
      tracker; ``layout``, ``shape_model`` as the command's --layout, --shape-model): the
      subject's own neutral deformed by each table (``fapkit classify --pair``);
    - an :class:`Fdt` (its ``points`` say where it was fitted) or a (16, 12) array;
    - FAP values of one frame (68,), with ``mask`` (default: every FAP 3..68 set).

    ``model``: a folder :func:`train_expressions` wrote, instead of ``library``: its discriminant
    ranks pairs, tables and streams, its tables give the intensities.
    ``by="aus"``: the emotion prototypes over the action units ``what`` shows (no library or
    model). ``threshold``, ``unknown_above`` (default: each table's own limit) and ``weights``
    ("per_region" or "per_point") default as the command's options. ``reading``: how a stream and
    landmark files are read and a pair fitted, as the command's options (unmasked, pupils,
    min_confidence, flat for --2d, face_id, image_size, min_jacobian or exact, the tracker's).
    Returns a :class:`Classification`; for all of a stream's segments see :func:`classify_segments`."""
    options = dict(reading, library=None if library is None else _path(library),
                   model=None if model is None else _path(model), by=by, threshold=threshold,
                   unknown_above=unknown_above, weights=weights, layout=layout,
                   shape_model=None if shape_model is None else _path(shape_model))
    rig = _rig_for(face)._rig
    if _is_pair(what):
        (row,) = rig.classify_inputs([], [(_path(what[0]), _path(what[1]))], options)
        return _classified_row(row)
    if isinstance(what, (str, _os.PathLike)):
        (row,) = rig.classify_inputs([_path(what)], [], options)
        return _classified_row(row)
    if isinstance(what, Fdt) or _np.shape(what) == _TABLE_SHAPE:
        return _classification_of(rig.classify_table(_as_fdt(what), options))
    values = _np.asarray(what, dtype=_np.float64)
    mask = None if mask is None else _np.asarray(mask, dtype=bool)
    return _classification_of(rig.classify_frame(values, mask, options), part="frame")


def train_expressions(pairs: PathLike, output: Optional[PathLike] = None, **landmarks) -> dict:
    """Tables trained on labelled landmark pairs (``fapkit expressions train``): ``pairs`` is a
    CSV with the header subject,neutral,expressive,label (paths relative to it) or a CK+ folder
    (Landmarks/, Emotion/). Returns one mean +- std :class:`Fdt` per label; with ``output``, writes
    the model folder there (the tables and discriminant.xml), for ``classify(..., model=output)``.
    ``landmarks``: how the pairs' files are read and fitted, as for ``classify`` (layout, pupils,
    shape_model, min_confidence, flat, face_id, min_jacobian, and the tracker's options)."""
    tables, _has_discriminant = _fapkit._train_expressions(_path(pairs), None if output is None else _path(output),
                                                           landmarks)
    return {table.expression: table for table in map(_fdt_of, tables)}


def evaluate_expressions(pairs: PathLike, leave_one_subject_out: bool = True, nearest_table: bool = False,
                         **landmarks) -> dict:
    """Leave-one-subject-out recognition over labelled pairs (``fapkit expressions evaluate
    --leave-one-subject-out``): a dict of recognised, total, accuracy, labels and confusion
    (rows: the pair's label, columns: recognised as), as its json. ``landmarks`` as for
    :func:`train_expressions`."""
    if not leave_one_subject_out:
        raise InvalidArgument("only leave_one_subject_out=True is evaluated: a subject in its own training fold "
                              "measures nothing")
    return _fapkit._evaluate_expressions(_path(pairs), dict(landmarks, nearest_table=nearest_table))


def classify_segments(path: PathLike, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
                      threshold: Optional[float] = None, min_frames: Optional[int] = None, weights: Optional[str] = None,
                      model: Optional[PathLike] = None, by: Optional[str] = None,
                      unknown_above: Optional[float] = None, **reading) -> list:
    """Each segment of a stream (a run of at least ``min_frames`` frames moving ``threshold`` or
    more), classified by its plateau, as ``fapkit classify --all``. A stream without a segment
    gives one neutral classification of its apex (part "no_segment"). Options as :func:`classify`."""
    options = dict(reading, library=None if library is None else _path(library),
                   model=None if model is None else _path(model), by=by, threshold=threshold,
                   unknown_above=unknown_above, weights=weights, min_frames=min_frames, all=True)
    return [_classified_row(row) for row in _rig_for(face)._rig.classify_inputs([_path(path)], [], options)]


# --- action units ---

# The action units of the library (docs/action-units.md), in the order of every intensity array.
ACTION_UNITS: Tuple[str, ...] = tuple(_fapkit._action_units())


def _au_intensities(aus) -> _np.ndarray:
    if isinstance(aus, dict):
        unknown = [name for name in aus if name not in ACTION_UNITS]
        if unknown:
            raise InvalidArgument(f"no action unit {unknown[0]!r} in the library (it has {', '.join(ACTION_UNITS)})")
        return _np.array([float(aus.get(name, 0.0)) for name in ACTION_UNITS])
    return _np.asarray(aus, dtype=_np.float64)


def au_to_fap(aus, face: Union[PathLike, Face, Rig] = "default") -> _np.ndarray:
    """FAP values of action-unit intensities, as ``fapkit au2fap`` blends them (displacements
    add, the fold bound and the FAP ranges hold, values rounded): ``aus`` is a dict
    ``{"AU12": 1.0}``, an array (20,) in :data:`ACTION_UNITS` order, or (frames, 20); 1 is a
    unit's table at the intensity its source calls full. Returns (68,) or (frames, 68) values
    (FAP n at index n - 1; 0 where no table moves the FAP)."""
    return _rig_for(face)._rig.au_to_fap(_au_intensities(aus))


def au_file_to_fap(input: PathLike, output: PathLike, face: Union[PathLike, Face, Rig] = "default",
                   fps: Optional[float] = None) -> dict:
    """``fapkit au2fap INPUT -o OUTPUT``: a file of action-unit intensities per frame (OpenFace,
    py-feat or frame,AU01,... CSV) to a FAP stream, written whole or not at all. ``fps``: the
    output's rate (default: the file's timestamps, else 30). Returns the report: kind, fps,
    frames, held (rows without a face), unfolded_frames, clamped_values, summary (the command's
    line)."""
    return _rig_for(face)._rig.au_file_to_fap(_path(input), _path(output), fps)


@_dataclass
class AuEstimate:
    """Action-unit intensities (in :data:`ACTION_UNITS` order; (20,) or (frames, 20); 0..1 of
    each unit's table, estimates above 1 held at 1 and counted in ``clipped``), the same read on
    the subject's left and right side alone (``fapkit aus``'s L and R columns), and the residual
    each leaves, relative to the input's measures (float or (frames,))."""
    intensity: _np.ndarray
    residual: Any
    left: Optional[_np.ndarray] = None
    right: Optional[_np.ndarray] = None
    clipped: int = 0

    def as_dict(self) -> dict:
        """One estimate as {"AU01": ..., ...}."""
        return dict(zip(ACTION_UNITS, (float(v) for v in self.intensity)))


def estimate_aus(what, mask=None, face: Union[PathLike, Face, Rig] = "default", all_frames: bool = False,
                 dead_band: Optional[float] = None, layout: Optional[str] = None,
                 shape_model: Optional[PathLike] = None, **reading) -> AuEstimate:
    """Action-unit intensities that ``what`` shows, as ``fapkit aus`` estimates them (one library
    operation answers both; the non-negative combination of the units' appearance measures
    nearest the input's own):

    - the path of a .fap stream or a landmark track (a video among them): its plateau, or every
      frame with ``all_frames``; of an .fdt table;
    - a (neutral, expressive) pair of landmark file paths (``fapkit aus --pair``), read with
      ``dead_band`` (default: the library's AuOptions), ``layout`` and ``shape_model`` as the
      command's --layout and --shape-model;
    - FAP values (68,) or (frames, 68), with ``mask`` of the same shape (default: FAPs 3..68 set);
    - an :class:`Fdt` or a (16, 12) array.

    ``reading``: a track's neutral and rate (neutral_frame, neutral_file, fps) and how landmark
    files are read, as the command's options (pupils, min_confidence, flat for --2d, face_id,
    image_size, min_jacobian or exact, the tracker's)."""
    rig = _rig_for(face)._rig
    options = dict(reading, all=all_frames, dead_band=dead_band, layout=layout,
                   shape_model=None if shape_model is None else _path(shape_model))
    if _is_pair(what):
        return AuEstimate(**rig.estimate_aus_inputs([], [(_path(what[0]), _path(what[1]))], options))
    if isinstance(what, (str, _os.PathLike)):
        return AuEstimate(**rig.estimate_aus_inputs([_path(what)], [], options))
    if isinstance(what, Fdt) or _np.shape(what) == _TABLE_SHAPE:
        return AuEstimate(**rig.estimate_aus_table(_as_fdt(what)))
    values = _np.asarray(what, dtype=_np.float64)
    return AuEstimate(**rig.estimate_aus_frames(values, None if mask is None else _np.asarray(mask, dtype=bool)))


def expand_fap2(path: PathLike, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
                combine: str = "add") -> FapStream:
    """A stream with its FAP 2 (expression) records replaced by the library's low-level FAPs, as
    ``fapkit expand``; combine: "add", "frame" or "expression" (where both set a FAP)."""
    folder = None if library is None else _path(library)
    return _stream_of(_rig_for(face)._rig.expand_fap2(_path(path), folder, combine))


def animate_script(path: PathLike, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
                   fps: float = _DEFAULTS["fps"]) -> FapStream:
    """The FAP stream of an animation script (docs/animation-scripts.md), as ``fapkit animate``."""
    folder = None if library is None else _path(library)
    return _stream_of(_rig_for(face)._rig.animate_script(_path(path), folder, fps))



# --- pictures ---


def read_image(path: PathLike) -> _np.ndarray:
    """A PNG or JPEG as a (height, width, channels) uint8 array (channels 1-4)."""
    return _fapkit._read_image(_path(path))


def write_png(path: PathLike, image) -> None:
    """Writes a (height, width) or (height, width, 1-4) uint8 array as a PNG, whole or not at all."""
    _fapkit._write_png(_np.asarray(image, dtype=_np.uint8), _path(path))


def warp(image, landmarks, table, layout: Optional[str] = None, intensity: float = 1.0, reach: float = _DEFAULTS["reach"],
         grid: bool = False, side_by_side: bool = False, allow_folds: bool = False,
         shape_model: Optional[PathLike] = None) -> Tuple[_np.ndarray, dict]:
    """A face image deformed by a table through its dense field, as ``fapkit warp``.

    image: a (height, width[, channels]) uint8 array or a PNG/JPEG path; landmarks: (n, 2) pixel
    positions (x right, y down; any layout of the landmark path, by default from n), a landmark
    file (.pts, CK+, OpenFace, MediaPipe), or None for an image path: the face tracker finds them
    (dlib's ``shape_model``); table: an :class:`Fdt`, a (16, 12) array or a path.
    Returns the picture (the input's size; twice as wide with ``side_by_side``) and the fold
    check: min_jacobian, worst (x, y), fold_free_intensity, max_displacement (pixels), folds and
    fold_refusal (why a field that folds is refused, as ``fapkit warp`` says it; empty otherwise).
    A field that folds the image raises InvalidArgument unless ``allow_folds`` (then warning
    W-WARP-FOLD), by the library's one rule (operations/warp_image.hpp)."""
    if landmarks is None:
        if not isinstance(image, (str, _os.PathLike)):
            raise InvalidArgument("landmarks=None finds them in the image: give the image as a path")
        landmarks = image
    pixels = read_image(image) if isinstance(image, (str, _os.PathLike)) else _np.asarray(image, dtype=_np.uint8)
    if isinstance(landmarks, (str, _os.PathLike)):
        points, landmark_file = None, _path(landmarks)
    else:
        points, landmark_file = _np.asarray(landmarks, dtype=_np.float64), None
    picture, check = _fapkit._warp(pixels, points, landmark_file, layout, _as_fdt(table), intensity, reach, grid,
                                   side_by_side, allow_folds, _model(shape_model))
    if pixels.ndim == 2 and picture.shape[2] == 1:
        picture = picture[:, :, 0]
    return picture, check


def warp_file(image: PathLike, table: PathLike, output: PathLike, landmarks: Optional[PathLike] = None,
              layout: Optional[str] = None, intensity: float = 1.0, reach: float = _DEFAULTS["reach"], grid: bool = False,
              side_by_side: bool = False, animate: int = 0, fps: Optional[float] = None, allow_folds: bool = False,
              shape_model: Optional[PathLike] = None) -> str:
    """``fapkit warp`` itself: the picture (or with ``animate`` N, a looping GIF or numbered PNGs)
    written to ``output``, whole or not at all; returns the fold check's line the command prints."""
    return _fapkit._warp_image_file(_path(image), "" if landmarks is None else _path(landmarks), _path(table),
                                    _path(output), layout, intensity, reach, grid, side_by_side, animate, fps,
                                    allow_folds, _model(shape_model))


def render_svg(what=None, mask=None, face: Union[PathLike, Face, Rig] = "default", field: bool = False,
               labels: bool = False, title: str = "", frame: Union[None, int, str] = None, **landmarks) -> str:
    """An SVG picture, as ``fapkit render`` draws it: a table (an :class:`Fdt` or a (16, 12)
    array) on the face, through its dense field with ``field``; one frame's FAP values (68,) with
    ``mask``; or, with nothing, the face alone. ``labels`` writes each point's id.

    A path is drawn as the command draws it, its kind told from its content: a face, a table, a
    stream's frame ``frame`` (an index, "apex" or "plateau"; default 0), or a landmark file's set
    ``frame`` (``landmarks``: how it is read, as for ``classify``); the legend names the file."""
    prepared = _rig_for(face)
    rig = prepared._rig
    # A face from a file is labelled as fapkit render labels it.
    label = _fapkit._face_label(prepared.face.name, _path(face)) if _is_path(face) else ""
    if _is_path(what):
        if title:
            raise InvalidArgument("a file's picture is titled with its name: give no title")
        return rig.render_file(_path(what), dict(landmarks, frame=frame, field=field, labels=labels), label)
    if frame is not None or landmarks:
        raise InvalidArgument("frame and the landmark options are for a file: give its path")
    if what is None:
        return rig.render(None, None, None, field, labels, title, label)
    if isinstance(what, Fdt) or _np.shape(what) == _TABLE_SHAPE:
        return rig.render(_as_fdt(what), None, None, field, labels, title, label)
    values = _np.asarray(what, dtype=_np.float64)
    return rig.render(None, values, None if mask is None else _np.asarray(mask, dtype=bool), field, labels, title, label)


def player_html(stream, face: Union[PathLike, Face, Rig] = "default", title: Optional[str] = None) -> str:
    """The player page of a stream (a :class:`FapStream` or the path of a .fap file, read in one
    pass), as ``fapkit player`` writes it: one self-contained HTML file."""
    rig = _rig_for(face)._rig
    if isinstance(stream, (str, _os.PathLike)):
        return rig.player_of_file(_path(stream), title or "")
    return rig.player_of_arrays(_np.asarray(stream.values, dtype=_np.float64), _np.asarray(stream.mask, dtype=bool),
                                _np.asarray(stream.frame_numbers, dtype=_np.int64), stream.fps,
                                stream.name if title is None else title)


# The API: what `from fapkit import *` gives and what a reader of `dir(fapkit)` sees; the modules
# fapkit uses for itself are imported under private names (test_namespace.py).
__all__ = [
    "ACTION_UNITS", "AuEstimate", "Classification", "EXPRESSIONS", "ExpressionMatch", "FAP_COUNT",
    "FDT_FORMATS", "FEATURE_POINT_IDS", "Face", "FapChunk", "FapIOError", "FapStream", "FapWarning",
    "FapkitError", "Fdt", "Finding", "InvalidArgument", "LAYOUTS", "LandmarkSet", "LandmarkTrack",
    "PARAMETER_NAMES", "ParseError", "PathLike", "REGION_COUNT", "Rig", "ValidationReport", "animate",
    "animate_script", "StreamComparison", "apply_fdt", "au_file_to_fap", "au_to_fap", "classify", "classify_segments", "compare_streams",
    "convert_stream", "default_rig",
    "detect_landmarks", "estimate_aus", "evaluate_expressions", "expand_fap2", "expression_library",
    "face_from_points", "fap_to_fdt", "fdt_to_fap", "iter_fap", "landmarks_to_fdt", "load_face", "load_fdt",
    "player_html", "read_fap", "read_image", "read_landmark_track", "read_landmarks", "render_svg",
    "save_fdt", "stream_to_fdt", "track_to_fap", "track_to_fdt", "track_video", "track_video_file", "train_expressions", "validate", "warp",
    "warp_file", "write_fap", "write_png",
]
del annotations  # the name of the __future__ import above, not the API
