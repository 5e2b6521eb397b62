"""The road: a CSV with a header naming distance_m, left_m, right_m (any order, other columns
ignored, lines starting with # skipped), distance strictly increasing, heights in m.
Heights are interpolated linearly and held at the end values outside the profile (the
convention of trackride's profiles, MODEL.md section 6).
"""

from __future__ import annotations

import csv
import math

import numpy as np

from .errors import PeerError

COLUMNS = ("distance_m", "left_m", "right_m")
MAX_ROWS = 100_000_000


class Road:
    """Left and right tracks sampled at increasing distances."""

    def __init__(self, distance: np.ndarray, left: np.ndarray, right: np.ndarray):
        self.distance = distance
        self.tracks = (left, right)

    @property
    def length(self) -> float:
        return float(self.distance[-1])

    def heights(self, at_m: np.ndarray, track: np.ndarray) -> np.ndarray:
        """Height under each wheel: `at_m[k]` on track `track[k]` (0 left, 1 right)."""
        left = np.interp(at_m, self.distance, self.tracks[0])
        right = np.interp(at_m, self.distance, self.tracks[1])
        return np.where(track == 0, left, right)


def load(path: str) -> Road:
    try:
        with open(path, newline="", encoding="utf-8") as f:
            return _read(f, path)
    except OSError as e:
        raise PeerError(f"{path}: cannot read: {e.strerror}") from None


def _read(f, path: str) -> Road:
    rows = (line for line in f if not line.lstrip().startswith("#") and line.strip())
    reader = csv.reader(rows)
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise PeerError(f"{path}: empty; a header line naming {','.join(COLUMNS)} is required") from None
    col = {}
    for name in COLUMNS:
        hits = [i for i, h in enumerate(header) if h == name]
        if not hits:
            raise PeerError(f"{path}: the header has no column {name}")
        if len(hits) > 1:
            raise PeerError(f"{path}: the header names column {name} twice")
        col[name] = hits[0]
    data = {name: [] for name in COLUMNS}
    for row_no, row in enumerate(reader, start=2):
        if len(data["distance_m"]) >= MAX_ROWS:
            raise PeerError(f"{path}: more than {MAX_ROWS} rows")
        for name in COLUMNS:
            i = col[name]
            if i >= len(row):
                raise PeerError(f"{path}: data row {row_no}, column {name}: no cell")
            text = row[i].strip()
            try:
                v = float(text)
            except ValueError:
                raise PeerError(f"{path}: data row {row_no}, column {name}: `{text}` is not a number") from None
            if not math.isfinite(v):
                raise PeerError(f"{path}: data row {row_no}, column {name}: `{text}` is not finite")
            data[name].append(v)
    d = np.array(data["distance_m"])
    if d.size < 2:
        raise PeerError(f"{path}: a profile needs at least 2 data rows, found {d.size}")
    steps = np.diff(d)
    if np.any(steps <= 0):
        i = int(np.argmax(steps <= 0))
        raise PeerError(f"{path}: distance {d[i + 1]} m (data row {i + 3}) does not increase on {d[i]} m")
    return Road(d, np.array(data["left_m"]), np.array(data["right_m"]))
