"""Checks and conversions of the Python layer: dicts of file contents to JSON text, override
values, numbers, paths and arrays, each refused with an `InputError` that names the argument
and the reason."""

from __future__ import annotations

import json
import math
import numbers
import os
from collections.abc import Mapping, Sequence
from typing import Any, Optional, Tuple

import numpy as np

from ._core import InputError

#: How a dict scenario's vehicle is named when it is itself a dict.
VEHICLE_DICT = "<vehicle dict>"


def _plain(value: Any, where: str) -> Any:
    """`value` as JSON-ready Python data, or an InputError naming `where`."""
    if isinstance(value, bool) or isinstance(value, str):
        return value
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        x = float(value)
        if not math.isfinite(x):
            raise InputError(f"{where}: {x} is not a finite number")
        return x
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, np.ndarray):
        return _plain(value.tolist(), where)
    if isinstance(value, Mapping):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise InputError(f"{where}: keys must be strings, got {k!r}")
            out[k] = _plain(v, f"{where}[{k!r}]")
        return out
    if isinstance(value, Sequence) and not isinstance(value, (bytes, bytearray)):
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if value is None:
        raise InputError(f"{where}: None is not a value a file can hold: leave the key out")
    raise InputError(f"{where}: {type(value).__name__} is not a value a file can hold")


def table_json(value: Mapping, where: str) -> str:
    """The JSON text of a dict of a file's contents."""
    return json.dumps(_plain(value, where), allow_nan=False)


def source(value: Any, what: str) -> Tuple[Optional[str], Optional[str]]:
    """A scenario or vehicle argument as (path, None) or (None, JSON text)."""
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value), None
    if isinstance(value, Mapping):
        return None, table_json(value, what)
    raise InputError(
        f"{what}: expected a path (str or os.PathLike) or a dict of the file's contents, "
        f"got {type(value).__name__}"
    )


def scenario_sources(scenario: Any, vehicle: Any) -> Tuple[Any, Any, Any, Any]:
    """(scenario path, scenario JSON, vehicle path, vehicle JSON); a dict scenario may hold
    its vehicle as a dict under `vehicle`."""
    if isinstance(scenario, Mapping) and isinstance(scenario.get("vehicle"), Mapping):
        if vehicle is not None:
            raise InputError("vehicle: given twice, in the scenario dict and as vehicle=")
        vehicle = scenario["vehicle"]
        scenario = {**scenario, "vehicle": VEHICLE_DICT}
    sp, sj = source(scenario, "scenario")
    vp, vj = (None, None) if vehicle is None else source(vehicle, "vehicle")
    return sp, sj, vp, vj


def assignments(dotted: Mapping) -> list:
    """Dotted-key overrides as (key, JSON text of the value) pairs."""
    out = []
    for key, value in dotted.items():
        if not isinstance(key, str):
            raise InputError(f"overrides: keys must be dotted paths as strings, got {key!r}")
        out.append((key, json.dumps(_plain(value, f"override `{key}`"), allow_nan=False)))
    return out


def number(value: Any, name: str) -> Optional[float]:
    """A real number (not a bool), or None."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(f"{name}: expected a number, got {type(value).__name__} {value!r}")
    return float(value)


def whole(value: Any, name: str, lo: int = 0, hi: int = 2**64 - 1) -> Optional[int]:
    """An integer within [lo, hi] (not a bool), or None."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InputError(f"{name}: expected an integer, got {type(value).__name__} {value!r}")
    v = int(value)
    if not lo <= v <= hi:
        raise InputError(f"{name}: must be from {lo} to {hi}, got {v}")
    return v


def text(value: Any, name: str) -> Optional[str]:
    """A string (or a path, for names of files), or None."""
    if value is None:
        return None
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if not isinstance(value, str):
        raise InputError(f"{name}: expected a string, got {type(value).__name__} {value!r}")
    return value


def samples(values: Any, name: str) -> np.ndarray:
    """A 1-D, contiguous float64 copy or view of a record of numbers: integer arrays are
    converted (exactly, up to 2**53), anything else that is not real numbers is refused."""
    try:
        a = np.asarray(values)
    except Exception as e:  # ragged lists and the like
        raise InputError(f"{name}: not an array of numbers ({e})") from None
    if a.dtype.kind not in "iuf":
        raise InputError(
            f"{name}: expected real numbers (a float or integer array), got dtype {a.dtype}"
        )
    if a.ndim != 1:
        raise InputError(f"{name}: expected a 1-D array, got shape {a.shape}")
    return np.ascontiguousarray(a, dtype=np.float64)
