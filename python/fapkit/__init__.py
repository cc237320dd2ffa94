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

import os
from dataclasses import dataclass, field
from typing import Iterator, Optional, Sequence, Tuple, Union

import numpy as np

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
FDT_FORMATS: Tuple[str, ...] = tuple(_fapkit._fdt_formats())

PathLike = Union[str, os.PathLike]


def _path(path: PathLike) -> str:
    return os.fspath(path)


# --- streams ---


@dataclass
class FapStream:
    """A FAP stream in memory. ``visemes`` rows: (frame index, select1, select2, blend, def);
    ``expressions`` rows: (frame index, select1, intensity1, select2, intensity2, init_face, def)."""

    values: np.ndarray
    mask: np.ndarray
    frame_numbers: np.ndarray
    fps: float = 25.0
    name: str = ""
    version: str = "2.1"
    dialect: str = ""
    quirks: Tuple[str, ...] = ()
    visemes: np.ndarray = field(default_factory=lambda: np.zeros((0, 5), dtype=np.int64))
    expressions: np.ndarray = field(default_factory=lambda: np.zeros((0, 7), dtype=np.int64))
    has_header: bool = True
    declared_frames: Optional[int] = None

    def __len__(self) -> int:
        return int(self.values.shape[0])

    def fap(self, number: int) -> np.ndarray:
        """The values of FAP ``number`` (1..68) in every frame."""
        if not 1 <= number <= FAP_COUNT:
            raise InvalidArgument(f"FAP {number} is outside 1..68")
        return self.values[:, number - 1]


@dataclass
class FapChunk:
    """Consecutive frames of a stream read by :func:`iter_fap`; ``first_index`` is the index
    of its first frame in the stream, and record rows count frames within the chunk."""

    values: np.ndarray
    mask: np.ndarray
    frame_numbers: np.ndarray
    first_index: int
    visemes: np.ndarray
    expressions: np.ndarray


def _records(rows: Sequence[Sequence[int]], width: int) -> np.ndarray:
    return np.asarray(rows, dtype=np.int64).reshape(-1, width)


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


def write_fap(path: PathLike, values, mask=None, fps: float = 25, dialect: str = "mpeg4", name: str = "",
              frame_numbers=None) -> None:
    """Writes frames x 68 values (integers, as every peer reads them; decimals are rounded with
    a warning) as a .fap file, whole or not at all. Without a mask every low-level FAP 3..68 is
    set (FAP 1 and 2 only where a mask sets them). dialect: ``"mpeg4"`` (canonical 2.1) or ``"greta"``."""
    values = np.asarray(values, dtype=np.float64)
    if values.ndim == 1:
        values = values.reshape(1, -1)
    if mask is not None:
        mask = np.asarray(mask, dtype=bool)
        if mask.ndim == 1:
            mask = mask.reshape(1, -1)
    if frame_numbers is not None:
        frame_numbers = np.asarray(frame_numbers, dtype=np.int64)
    _fapkit._write_fap(_path(path), values, mask, float(fps), dialect, name, frame_numbers)


@dataclass
class Finding:
    """One finding of :func:`validate`: its stable code, severity and first place."""

    code: str
    severity: str
    file: str
    line: int
    column: int
    message: str
    occurrences: int = 1


@dataclass
class ValidationReport:
    file: str
    frames: int
    findings: Tuple[Finding, ...]
    summary: str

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
                            summary=data["summary"])


# --- faces ---


@dataclass
class Face:
    """A neutral face: ``points`` is (84, 3), rows in FEATURE_POINT_IDS order, NaN where absent;
    MPEG-4 axes (+x the subject's left, +y up, +z forward)."""

    name: str
    points: np.ndarray
    fapu: Optional[dict] = None
    problems: Tuple[str, ...] = ()
    source: str = ""

    def point(self, point_id: str) -> Optional[np.ndarray]:
        """The position of a feature point ("3.5"), or None when the face lacks it."""
        row = self.points[FEATURE_POINT_IDS.index(point_id)]
        return None if np.isnan(row[0]) else row

    def as_dict(self) -> dict:
        """The points the face has, by id."""
        return {pid: row.copy() for pid, row in zip(FEATURE_POINT_IDS, self.points) if not np.isnan(row[0])}


def _face_of(data: dict) -> Face:
    return Face(name=data["name"], points=data["points"], fapu=data["fapu"], problems=tuple(data["problems"]),
                source=data["source"])


def load_face(path: PathLike = "default") -> Face:
    """Reads a face (the project's XML or CSV, Greta *_FDPs.txt, visage .fdp); "default" is the built-in one."""
    return _face_of(_fapkit._load_face(_path(path)))


def face_from_points(points, name: str = "face") -> Face:
    """A face from an (84, 3) or (84, 2) array in FEATURE_POINT_IDS order (NaN where absent)."""
    return _face_of(_fapkit._check_face_points(name, np.asarray(points, dtype=np.float64)))


# --- tables ---


@dataclass
class Fdt:
    """A Facial Deformation Table: ``parameters`` (16, 12), row k - 1 for region k, columns a1..a6, b1..b6."""

    parameters: np.ndarray
    std: Optional[np.ndarray] = None
    expression: str = ""
    subjects: Optional[int] = None
    points: Optional[str] = None  # what it was fitted on: "fap" (FAP-carried points), "dense", or unknown
    # The neutral each region was fitted on: 16 lists of (name, x, y) in its pupil frame, or None
    # (FDT format version 3; docs/fitting.md).
    reference: Optional[list] = None

    @staticmethod
    def identity(expression: str = "neutral") -> "Fdt":
        return Fdt(np.tile(np.asarray(_fapkit._identity_map()), (REGION_COUNT, 1)), expression=expression)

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


def _reference(table):
    return table.reference if isinstance(table, Fdt) else None


def _parameters(table) -> np.ndarray:
    return np.asarray(table.parameters if isinstance(table, Fdt) else table, dtype=np.float64)


def load_fdt(path: PathLike) -> Fdt:
    """Reads an FDT in any of its formats (.fdt/.xml, .csv, the .txt text table)."""
    return _fdt_of(_fapkit._load_fdt(_path(path)))


def save_fdt(table: Fdt, path: PathLike, format: Optional[str] = None) -> None:
    """Writes an FDT whole or not at all; the format follows the extension unless given."""
    _fapkit._save_fdt(_path(path), table.expression, table.subjects, _parameters(table), table.std, table.points, format,
                      table.reference)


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
        self.neutral: np.ndarray = info["neutral"]  # (84, 2) pupil-normalised frontal points, NaN where absent
        self.representable_faps: Tuple[int, ...] = tuple(info["representable_faps"])

    def fap_to_fdt(self, values, mask=None, shared_points: bool = False, out: Optional[np.ndarray] = None,
                   min_jacobian: Optional[float] = None) -> np.ndarray:
        """FAP values of one frame (68,) -> (16, 12), or of frames (n, 68) -> (n, 16, 12).
        mask: which FAPs each frame sets (default: all of 3..68); only set in-plane FAPs enter the fit.
        out: an array of the result's shape (float64, C-contiguous) to write into and return.
        min_jacobian: keep each map from folding between its points (``fap2fdt --min-jacobian``)."""
        values = np.asarray(values, dtype=np.float64)
        return self._rig.fap_to_fdt(values, None if mask is None else np.asarray(mask, dtype=bool), shared_points, out,
                                    min_jacobian)

    def fdt_to_fap(self, table) -> Tuple[np.ndarray, np.ndarray]:
        """The FAP values (68,) a table gives this face, unrounded, and the mask of those it sets."""
        return self._rig.fdt_to_fap(_parameters(table), _reference(table))

    def animate(self, table: Fdt, fps: float = 25, onset: float = 0.5, hold: float = 1.0, offset: float = 0.5,
                intensity: float = 1.0) -> FapStream:
        """The table as an animation: raised-cosine onset, hold, offset; integer FAP values."""
        expression = table.expression if isinstance(table, Fdt) else ""
        return _stream_of(self._rig.animate(_parameters(table), expression, fps, onset, hold, offset, intensity,
                                            _reference(table)))

    def stream_to_fdt(self, path: PathLike, frame: Union[str, int] = "apex",
                      shared_points: bool = False, min_jacobian: Optional[float] = None) -> Tuple[Fdt, dict]:
        """The FDT of one frame of a .fap file, read in one streaming pass: frame is "apex",
        "plateau" or a frame index. Returns the table and how it was chosen and fitted."""
        choice, index = ("index", int(frame)) if isinstance(frame, int) else (frame, 0)
        data = self._rig.stream_to_fdt(_path(path), choice, index, shared_points, min_jacobian)
        return _fdt_of(data.pop("table")), data

    def compare(self, a, b, fap_points_only: bool = False) -> dict:
        """How far apart two tables move this face's owned points (RMS, normalised units), per region."""
        return self._rig.compare(_parameters(a), _parameters(b), fap_points_only, _reference(a), _reference(b))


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
               out: Optional[np.ndarray] = None, min_jacobian: Optional[float] = None) -> np.ndarray:
    """FAP values to FDT parameters on a face: (68,) -> (16, 12), (n, 68) -> (n, 16, 12); see Rig.fap_to_fdt."""
    return _rig_for(face).fap_to_fdt(values, mask, shared_points, out, min_jacobian)


def fdt_to_fap(table, face: Union[PathLike, Face, Rig] = "default") -> Tuple[np.ndarray, np.ndarray]:
    """An FDT (an Fdt or a (16, 12) array) to FAP values (68,) and their mask on a face."""
    return _rig_for(face).fdt_to_fap(table)


def animate(table: Fdt, face: Union[PathLike, Face, Rig] = "default", **timing) -> FapStream:
    """An FDT as a FAP animation on a face (fps, onset, hold, offset, intensity as in ``fapkit fdt2fap``)."""
    return _rig_for(face).animate(table, **timing)


def stream_to_fdt(path: PathLike, frame: Union[str, int] = "apex", face: Union[PathLike, Face, Rig] = "default",
                  shared_points: bool = False, min_jacobian: Optional[float] = None) -> Tuple[Fdt, dict]:
    """The FDT of a stream's apex, plateau or indexed frame, as ``fapkit fap2fdt``."""
    return _rig_for(face).stream_to_fdt(path, frame, shared_points, min_jacobian)


# --- landmarks ---

LAYOUTS: Tuple[str, ...] = tuple(_fapkit._layout_names())


@dataclass
class LandmarkSet:
    """One set of landmarks: ``points`` (n, 2) in fapkit's frame (+x the image's right, +y up;
    image files are flipped on reading), NaN where the set lacks a point."""

    points: np.ndarray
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
                     coordinates: str = "image", min_jacobian: Optional[float] = None) -> Tuple[Fdt, list]:
    """The paper's procedure on one subject: neutral and expressive landmark arrays (n, 2) or
    (n, 3) of one layout (by default the one their count gives: 68 -> ibug68, 468/478 ->
    mediapipe478) -> the FDT of every region, fitted on every landmark the region holds, and
    the fit report per region. coordinates: "image" (pixels, y down, as trackers write them)
    or "fapkit" (y up). z is not used: frontalise 3D points first."""
    if coordinates not in ("image", "fapkit"):
        raise InvalidArgument(f'coordinates must be "image" or "fapkit", not "{coordinates}"')
    data = _fapkit._landmarks_to_fdt(np.asarray(neutral, dtype=np.float64), np.asarray(expressive, dtype=np.float64),
                                     layout, coordinates == "image", min_jacobian)
    return _fdt_of(data["table"]), data["report"]


def apply_fdt(table, points, layout: Optional[str] = None, intensity: float = 1.0,
              coordinates: str = "image") -> np.ndarray:
    """A person's landmark set (n, 2) deformed by a table (an :class:`Fdt`, a (16, 12) array or a
    path), as ``fapkit fdt apply`` does: each region's map evaluated where the table was fitted
    (its reference neutral; docs/fitting.md), scaled by ``intensity``. Returns the moved set in
    the same coordinates ("image": y down, or "fapkit": y up)."""
    if coordinates not in ("image", "fapkit"):
        raise InvalidArgument(f'coordinates must be "image" or "fapkit", not "{coordinates}"')
    table = load_fdt(table) if isinstance(table, (str, os.PathLike)) else table
    return _fapkit._apply_fdt(_parameters(table), _reference(table), np.asarray(points, dtype=np.float64), layout,
                              intensity, coordinates == "image")


@dataclass
class LandmarkTrack:
    """Every usable set of a landmark file: ``points`` (frames, n, 2) in fapkit's frame,
    ``times`` in seconds (NaN where the file has none), ``head_rotation`` (frames, 3) as
    pitch, yaw, roll in radians (FAPs 48-50; NaN where the file has none). ``fps`` is the rate
    the timestamps give where they are regular and a video's (1..240), else 30 and ``fps_note``
    says why."""

    points: np.ndarray
    frame_numbers: np.ndarray
    times: np.ndarray
    head_rotation: np.ndarray
    fps: float
    fps_note: str
    format: str
    skipped: int = 0


def read_landmark_track(path: PathLike, frontalise: bool = True, model: Optional[PathLike] = None) -> LandmarkTrack:
    """Reads a tracked sequence (OpenFace CSV, frame,fp CSV) or a single set as a one-frame
    track. OpenFace rows that failed tracking are skipped (counted in ``skipped``); with
    frontalise, OpenFace's 3D landmarks are turned frontal by undoing the head pose. A video or
    a photograph is tracked on the way (:func:`track_video`)."""
    return LandmarkTrack(**_fapkit._read_landmark_track(_path(path), frontalise, _model(model), 0, True))


def _model(model: Optional[PathLike]) -> str:
    return _fapkit.default_shape_model if model is None else _path(model)


def track_video(path: PathLike, every: int = 0, smooth: bool = True, model: Optional[PathLike] = None) -> LandmarkTrack:
    """A video's face tracked a frame at a time (as ``fapkit track``: dlib's detector and 68-point
    shape predictor, FFmpeg to decode, One Euro smoothing unless ``smooth`` is false, the whole
    frame searched every ``every`` frames too), as the arrays the track readers give: frames
    without a face are left out (counted in ``skipped``), points in fapkit's frame (y up) of the
    ibug68 layout, times from the container. ``model``: dlib's shape predictor (default: where
    Debian's libdlib-data installs it)."""
    return LandmarkTrack(**_fapkit._read_landmark_track(_path(path), False, _model(model), every, smooth))


def detect_landmarks(image, all_faces: bool = True, model: Optional[PathLike] = None) -> np.ndarray:
    """The faces of an image (a (height, width[, channels]) uint8 array or a PNG/JPEG path) and
    their 68 landmarks, largest face first, as (faces, 68, 2) pixels (x right, y down);
    (0, 68, 2) when there is no face. Only the largest face unless ``all_faces``."""
    pixels = read_image(image) if isinstance(image, (str, os.PathLike)) else np.asarray(image, dtype=np.uint8)
    return _fapkit._detect_landmarks(pixels, all_faces, _model(model))


def track_to_fap(track, neutral_index: Optional[int] = None, layout: Optional[str] = None,
                 face: Union[PathLike, Face, Rig] = "default", direct: bool = False, fps: Optional[float] = None,
                 model: Optional[PathLike] = None) -> FapStream:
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
    track's, else 30)."""
    rig = _rig_for(face)._rig
    if isinstance(track, (str, os.PathLike)):
        return _stream_of(rig.track_file_to_fap(_path(track), neutral_index, layout, direct, fps, _model(model)))
    head = track.head_rotation if isinstance(track, LandmarkTrack) else None
    rate = fps if fps is not None else (track.fps if isinstance(track, LandmarkTrack) else 30.0)
    points = track.points if isinstance(track, LandmarkTrack) else track
    return _stream_of(rig.track_to_fap(np.asarray(points, dtype=np.float64),
                                       None if head is None else np.asarray(head, dtype=np.float64),
                                       neutral_index or 0, layout, direct, rate))


# --- expressions ---

EXPRESSIONS: Tuple[str, ...] = tuple(_fapkit.expressions)


def expression_library(folder: Optional[PathLike] = None) -> dict:
    """The expression tables by name: the built-in library (the six basic expressions and contempt), or every
    ``*.fdt`` directly in ``folder``."""
    tables, _origin = _fapkit._expression_library(None if folder is None else _path(folder))
    return {table.expression: table for table in map(_fdt_of, tables)}


@dataclass
class ExpressionMatch:
    """How near one library table comes to an input: ``distance`` |u - s v| / |u| (0 a perfect
    match, 1 nothing explained) at the best ``intensity`` s >= 0, over ``points`` points."""

    expression: str
    distance: float
    intensity: float
    points: int


@dataclass
class Classification:
    """Which expression an input shows. ``ranking`` is nearest first; ``neutral`` when no known
    point moves ``threshold`` or more (``motion`` is the largest move, normalised units)."""

    neutral: bool
    motion: float
    margin: float
    ranking: Tuple[ExpressionMatch, ...]
    unknown: bool = False  # the nearest table leaves more of the motion unexplained than its limit
    tied: int = 1  # tables sharing the nearest distance
    part: str = "table"  # "table", "frame", "plateau", "segment" or "no_segment"
    frames: Optional[Tuple[int, int]] = None  # the stream frames (from 0) of a plateau or segment
    plateau: Optional[Tuple[int, int]] = None  # the frames whose per-FAP median was classified

    @property
    def expression(self) -> str:
        """The verdict: the nearest table's expression, "neutral", "unknown", or tied names joined
        by "|" (docs/recognition.md)."""
        if self.neutral:
            return "neutral"
        if self.unknown or not self.ranking:
            return "unknown"
        return "|".join(match.expression for match in self.ranking[:max(1, self.tied)])


def _classification_of(data: dict, **where) -> Classification:
    ranking = tuple(ExpressionMatch(**match) for match in data["ranking"])
    return Classification(neutral=data["neutral"], motion=data["motion"], margin=data["margin"], ranking=ranking,
                          unknown=data["unknown"], tied=data["tied"], **where)


def classify(what, mask=None, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
             threshold: float = 0.02, weights: str = "per_region", model: Optional[PathLike] = None):
    """Which expression of the library ``what`` shows, as ``fapkit classify`` finds it:

    - an :class:`Fdt` (its ``points`` say where it was fitted) or a (16, 12) array;
    - FAP values of one frame (68,), with ``mask`` (default: every FAP 3..68 set);
    - the path of a .fap stream: its plateau around the apex;
    - a (neutral, expressive) pair of landmark file paths: the subject's own neutral deformed by
      each table (``fapkit classify --pair``).

    ``model``: a folder :func:`train_expressions` wrote, instead of ``library``: a pair is named
    by its discriminant, tables and streams by its tables.
    Returns a :class:`Classification`; for all of a stream's segments see :func:`classify_segments`.
    weights: "per_region" (every region counts once) or "per_point"."""
    if model is not None and library is not None:
        raise InvalidArgument("give library or model, not both")
    if model is not None:
        library = model
    folder = None if library is None else _path(library)
    if isinstance(what, tuple) and len(what) == 2 and all(isinstance(p, (str, os.PathLike)) for p in what):
        return _classification_of(_fapkit._classify_pair(_path(what[0]), _path(what[1]), folder, model is not None,
                                                         threshold), part="pair")
    rig = _rig_for(face)._rig
    if isinstance(what, (str, os.PathLike)):
        (part,) = rig.classify_stream(_path(what), False, folder, threshold, weights, 0)
        return _classification_of(part["classification"], part="plateau", frames=(part["first"], part["last"]),
                                  plateau=part["plateau"])
    if isinstance(what, Fdt) or np.shape(what) == _TABLE_SHAPE:
        points = what.points if isinstance(what, Fdt) else None
        return _classification_of(rig.classify_table(_parameters(what), points, folder, threshold, weights,
                                                     _reference(what)))
    values = np.asarray(what, dtype=np.float64)
    data = rig.classify_frame(values, None if mask is None else np.asarray(mask, dtype=bool), folder, threshold, weights)
    return _classification_of(data, part="frame")


def train_expressions(pairs: PathLike, output: Optional[PathLike] = None) -> dict:
    """Tables trained on labelled landmark pairs (``fapkit expressions train``): ``pairs`` is a
    CSV with the header subject,neutral,expressive,label (paths relative to it) or a CK+ folder
    (Landmarks/, Emotion/). Returns one mean +- std :class:`Fdt` per label; with ``output``, writes
    the model folder there (the tables and discriminant.xml), for ``classify(..., model=output)``."""
    tables, _has_discriminant = _fapkit._train_expressions(_path(pairs), None if output is None else _path(output))
    return {table.expression: table for table in map(_fdt_of, tables)}


def evaluate_expressions(pairs: PathLike, leave_one_subject_out: bool = True, nearest_table: bool = False) -> dict:
    """Leave-one-subject-out recognition over labelled pairs (``fapkit expressions evaluate
    --leave-one-subject-out``): a dict of recognised, total, accuracy, labels and confusion
    (rows: the pair's label, columns: recognised as), as its json."""
    if not leave_one_subject_out:
        raise InvalidArgument("only leave_one_subject_out=True is evaluated: a subject in its own training fold "
                              "measures nothing")
    return _fapkit._evaluate_expressions(_path(pairs), nearest_table)


def classify_segments(path: PathLike, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
                      threshold: float = 0.02, min_frames: int = 5, weights: str = "per_region") -> list:
    """Each segment of a stream (a run of at least ``min_frames`` frames moving ``threshold`` or
    more), classified by its plateau, as ``fapkit classify --all``. A stream without a segment
    gives one neutral classification of its apex (part "no_segment")."""
    folder = None if library is None else _path(library)
    parts = _rig_for(face)._rig.classify_stream(_path(path), True, folder, threshold, weights, min_frames)
    return [_classification_of(part["classification"], part=part["part"], frames=(part["first"], part["last"]),
                               plateau=part["plateau"]) for part in parts]


# --- action units ---

# The action units of the library (docs/action-units.md), in the order of every intensity array.
ACTION_UNITS: Tuple[str, ...] = tuple(_fapkit._action_units())


def _au_intensities(aus) -> np.ndarray:
    if isinstance(aus, dict):
        unknown = [name for name in aus if name not in ACTION_UNITS]
        if unknown:
            raise InvalidArgument(f"no action unit {unknown[0]!r} in the library (it has {', '.join(ACTION_UNITS)})")
        return np.array([float(aus.get(name, 0.0)) for name in ACTION_UNITS])
    return np.asarray(aus, dtype=np.float64)


def au_to_fap(aus, face: Union[PathLike, Face, Rig] = "default") -> np.ndarray:
    """FAP values of action-unit intensities, as ``fapkit au2fap`` blends them (displacements
    add, the fold bound and the FAP ranges hold, values rounded): ``aus`` is a dict
    ``{"AU12": 1.0}``, an array (20,) in :data:`ACTION_UNITS` order, or (frames, 20); 1 is a
    unit's table at the intensity its source calls full. Returns (68,) or (frames, 68) values
    (FAP n at index n - 1; 0 where no table moves the FAP)."""
    return _rig_for(face)._rig.au_to_fap(_au_intensities(aus))


@dataclass
class AuEstimate:
    """Action-unit intensities (in :data:`ACTION_UNITS` order; (20,) or (frames, 20)) and the
    residual each leaves, relative to the input's motion (float or (frames,))."""
    intensity: np.ndarray
    residual: Any

    def as_dict(self) -> dict:
        """One estimate as {"AU01": ..., ...}."""
        return dict(zip(ACTION_UNITS, (float(v) for v in self.intensity)))


def estimate_aus(what, mask=None, face: Union[PathLike, Face, Rig] = "default", all_frames: bool = False) -> AuEstimate:
    """Action-unit intensities that ``what`` shows, as ``fapkit aus`` estimates them (the
    non-negative combination of the units' point motions nearest its motion, region-weighted):

    - FAP values (68,) or (frames, 68), with ``mask`` of the same shape (default: FAPs 3..68 set);
    - an :class:`Fdt` or a (16, 12) array;
    - the path of a .fap stream: its plateau, or every frame with ``all_frames``."""
    rig = _rig_for(face)._rig
    if isinstance(what, (str, os.PathLike)):
        return AuEstimate(**rig.estimate_aus_stream(_path(what), all_frames))
    if isinstance(what, Fdt) or np.shape(what) == _TABLE_SHAPE:
        points = what.points if isinstance(what, Fdt) else None
        return AuEstimate(**rig.estimate_aus_table(_parameters(what), points, _reference(what)))
    values = np.asarray(what, dtype=np.float64)
    return AuEstimate(**rig.estimate_aus_frames(values, None if mask is None else np.asarray(mask, dtype=bool)))


def expand_fap2(path: PathLike, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
                combine: str = "add") -> FapStream:
    """A stream with its FAP 2 (expression) records replaced by the library's low-level FAPs, as
    ``fapkit expand``; combine: "add", "frame" or "expression" (where both set a FAP)."""
    folder = None if library is None else _path(library)
    return _stream_of(_rig_for(face)._rig.expand_fap2(_path(path), folder, combine))


def animate_script(path: PathLike, library: Optional[PathLike] = None, face: Union[PathLike, Face, Rig] = "default",
                   fps: float = 25) -> FapStream:
    """The FAP stream of an animation script (docs/animation-scripts.md), as ``fapkit animate``."""
    folder = None if library is None else _path(library)
    return _stream_of(_rig_for(face)._rig.animate_script(_path(path), folder, fps))



# --- pictures ---


def read_image(path: PathLike) -> np.ndarray:
    """A PNG or JPEG as a (height, width, channels) uint8 array (channels 1-4)."""
    return _fapkit._read_image(_path(path))


def write_png(path: PathLike, image) -> None:
    """Writes a (height, width) or (height, width, 1-4) uint8 array as a PNG, whole or not at all."""
    _fapkit._write_png(np.asarray(image, dtype=np.uint8), _path(path))


def warp(image, landmarks, table, layout: Optional[str] = None, intensity: float = 1.0, reach: float = 0.6,
         grid: bool = False, side_by_side: bool = False, allow_folds: bool = False) -> Tuple[np.ndarray, dict]:
    """A face image deformed by a table through its dense field, as ``fapkit warp``.

    image: a (height, width[, channels]) uint8 array or a PNG/JPEG path; landmarks: (n, 2) pixel
    positions (x right, y down; any layout of the landmark path, by default from n) or a landmark
    file (.pts, CK+, OpenFace, MediaPipe); table: an :class:`Fdt`, a (16, 12) array or a path.
    Returns the picture (the input's size; twice as wide with ``side_by_side``) and the fold
    check: min_jacobian, worst (x, y), fold_free_intensity, max_displacement (pixels), folds and
    fold_refusal (why a field that folds is refused, as ``fapkit warp`` says it; empty otherwise).
    A field that folds the image raises InvalidArgument unless ``allow_folds``."""
    pixels = read_image(image) if isinstance(image, (str, os.PathLike)) else np.asarray(image, dtype=np.uint8)
    table = load_fdt(table) if isinstance(table, (str, os.PathLike)) else table
    parameters = _parameters(table)
    if isinstance(landmarks, (str, os.PathLike)):
        points, landmark_file = None, _path(landmarks)
    else:
        points, landmark_file = np.asarray(landmarks, dtype=np.float64), None
    picture, check = _fapkit._warp(pixels, points, landmark_file, layout, parameters, intensity, reach, grid, side_by_side,
                                   _reference(table))
    if check["folds"] and not allow_folds:
        raise InvalidArgument(check["fold_refusal"] + ": lower intensity, or allow_folds=True")
    if pixels.ndim == 2 and picture.shape[2] == 1:
        picture = picture[:, :, 0]
    return picture, check


def render_svg(what=None, mask=None, face: Union[PathLike, Face, Rig] = "default", field: bool = False,
               labels: bool = False, title: str = "") -> str:
    """An SVG picture, as ``fapkit render`` draws it: a table (an :class:`Fdt`, a (16, 12) array
    or a path) on the face, through its dense field with ``field``; one frame's FAP values (68,)
    with ``mask``; or, with nothing, the face alone. ``labels`` writes each point's id."""
    prepared = _rig_for(face)
    rig = prepared._rig
    # A face from a file is labelled as fapkit render labels it.
    label = _fapkit._face_label(prepared.face.name, _path(face)) if isinstance(face, (str, os.PathLike)) else ""
    if isinstance(what, (str, os.PathLike)):
        what = load_fdt(what)
    if what is None:
        return rig.render(None, "", None, None, field, labels, title, label)
    if isinstance(what, Fdt) or np.shape(what) == _TABLE_SHAPE:
        expression = what.expression if isinstance(what, Fdt) else ""
        return rig.render(_parameters(what), expression, None, None, field, labels, title, label, _reference(what))
    values = np.asarray(what, dtype=np.float64)
    return rig.render(None, "", values, None if mask is None else np.asarray(mask, dtype=bool), field, labels, title,
                      label)


def player_html(stream, face: Union[PathLike, Face, Rig] = "default", title: Optional[str] = None) -> str:
    """The player page of a stream (a :class:`FapStream` or the path of a .fap file, read in one
    pass), as ``fapkit player`` writes it: one self-contained HTML file."""
    rig = _rig_for(face)._rig
    if isinstance(stream, (str, os.PathLike)):
        return rig.player_of_file(_path(stream), title or "")
    return rig.player_of_arrays(np.asarray(stream.values, dtype=np.float64), np.asarray(stream.mask, dtype=bool),
                                np.asarray(stream.frame_numbers, dtype=np.int64), stream.fps,
                                stream.name if title is None else title)
