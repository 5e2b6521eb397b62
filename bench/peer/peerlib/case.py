"""The case file (JSON, schema "trackride-peer-case/1"): vehicle constants per station with
the static solution already resolved, the run settings and the wheel paths.

Every field is SI (kg, m, rad, N, Pa, m^3, s). Each value is checked against a plausible
range; an error names the file, the field and the reason. README.md documents the schema.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import numpy as np

from .errors import PeerError

SCHEMA = "trackride-peer-case/1"

# (field, low, high, low inclusive): plausible ranges, documented in README.md
TOP_LEVEL = {
    "gravity_m_s2": (9.0, 10.5, True),
    "speed_m_s": (0.0, 50.0, True),
    "duration_s": (0.0, 3600.0, False),
    "output_rate_hz": (1.0, 100000.0, True),
}
HULL = {
    "mass_kg": (100.0, 1e6, True),
    "pitch_inertia_kg_m2": (1.0, 1e8, True),
    "roll_inertia_kg_m2": (1.0, 1e8, True),
    "cg_from_rear_m": (0.0, 20.0, True),
}
DRIVER = {
    "x_m": (-20.0, 20.0, True),
    "y_m": (-5.0, 5.0, True),
}
STATION = {
    "delay_m": (0.0, 20.0, True),
    "lateral_offset_m": (-5.0, 5.0, True),
    "pivot_from_rear_m": (-1.0, 20.0, True),
    "pivot_below_cg_m": (-2.0, 3.0, True),
    "arm_length_m": (0.05, 2.0, True),
    "unsprung_mass_kg": (1.0, 5000.0, True),
    "pad_stiffness_n_per_m": (1e3, 1e10, True),
    "rebound_angle_rad": (0.0, math.pi, True),
    "bump_angle_rad": (0.0, math.pi, True),
    "stop_stiffness_n_m_per_rad": (0.0, 1e10, True),
    "static_arm_angle_rad": (0.0, math.pi, True),
    "static_load_n": (0.0, 1e7, True),
    "lever_arm_m": (0.001, 2.0, True),
    "piston_area_m2": (1e-6, 1.0, True),
    "gas_volume_full_rebound_m3": (1e-7, 1.0, True),
    "static_gas_volume_m3": (1e-9, 1.0, True),
    "static_gas_pressure_pa": (0.0, 1e9, True),
    "atmospheric_pressure_pa": (0.5e5, 1.5e5, True),
    "n_ride": (1.0, 1.67, True),
    "damper_n_s_per_m": (0.0, 1e8, True),
}
KINEMATICS = ("lever", "constant-arm")
SIDES = ("left", "right")
MAX_STATIONS_PER_SIDE = 12
MIN_STATIONS_PER_SIDE = 2
# relative tolerance of the static consistency checks
STATIC_TOLERANCE = 1e-6


@dataclass
class Case:
    """A validated case; per-station arrays in the order of the file (left 1..n, right 1..n
    is the convention, any order works)."""

    name: str
    gravity: float
    lift_off: bool
    speed: float
    duration: float
    output_rate: float
    hull_mass: float
    pitch_inertia: float
    roll_inertia: float
    cg_from_rear: float
    driver_x: float
    driver_y: float
    side: list
    index: list
    track: np.ndarray  # 0 left, 1 right
    lever: np.ndarray  # True: lever kinematics, False: constant arm
    st: dict  # field name -> np.ndarray over stations

    @property
    def stations(self) -> int:
        return len(self.side)


def _number(where: str, obj: dict, field: str, rng) -> float:
    if field not in obj:
        raise PeerError(f"{where}: missing field `{field}`")
    v = obj[field]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise PeerError(f"{where}.{field}: must be a number, got {json.dumps(v)}")
    v = float(v)
    if not math.isfinite(v):
        raise PeerError(f"{where}.{field}: must be finite, got {v}")
    lo, hi, lo_inclusive = rng
    if v > hi or v < lo or (v == lo and not lo_inclusive):
        bracket = "[" if lo_inclusive else "("
        raise PeerError(f"{where}.{field}: {v} is outside the plausible range {bracket}{lo}, {hi}]")
    return v


def _object(where: str, obj: dict, field: str) -> dict:
    if field not in obj:
        raise PeerError(f"{where}: missing field `{field}`")
    v = obj[field]
    if not isinstance(v, dict):
        raise PeerError(f"{where}.{field}: must be an object")
    return v


def _choice(where: str, obj: dict, field: str, choices, default=None) -> str:
    if field not in obj:
        if default is not None:
            return default
        raise PeerError(f"{where}: missing field `{field}`")
    v = obj[field]
    if v not in choices:
        raise PeerError(f"{where}.{field}: must be one of {', '.join(choices)}, got {json.dumps(v)}")
    return v


def load(path: str) -> Case:
    """Reads and validates a case file."""
    try:
        with open(path, encoding="utf-8") as f:
            raw = json.load(f)
    except OSError as e:
        raise PeerError(f"{path}: cannot read: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise PeerError(f"{path}: not valid JSON: {e}") from None
    return parse(raw, path)


def parse(raw, path: str = "case") -> Case:
    """Validates a case already decoded from JSON."""
    if not isinstance(raw, dict):
        raise PeerError(f"{path}: the top level must be an object")
    if raw.get("schema") != SCHEMA:
        raise PeerError(f"{path}.schema: must be \"{SCHEMA}\", got {json.dumps(raw.get('schema'))}")
    known = {"schema", "name", "lift_off", "hull", "driver", "stations", *TOP_LEVEL}
    for key in raw:
        if key not in known:
            raise PeerError(f"{path}: unknown field `{key}`")
    name = raw.get("name", "")
    if not isinstance(name, str):
        raise PeerError(f"{path}.name: must be a string")
    top = {k: _number(path, raw, k, r) for k, r in TOP_LEVEL.items()}
    lift_off = raw.get("lift_off", True)
    if not isinstance(lift_off, bool):
        raise PeerError(f"{path}.lift_off: must be true or false")
    hull_raw = _object(path, raw, "hull")
    hull = {k: _number(f"{path}.hull", hull_raw, k, r) for k, r in HULL.items()}
    driver_raw = _object(path, raw, "driver")
    driver = {k: _number(f"{path}.driver", driver_raw, k, r) for k, r in DRIVER.items()}

    stations = raw.get("stations")
    if not isinstance(stations, list):
        raise PeerError(f"{path}: missing field `stations` (a list of station objects)")
    per_side = {s: 0 for s in SIDES}
    values = {k: [] for k in STATION}
    side, index, track, lever = [], [], [], []
    station_known = {"side", "index", "track", "kinematics", *STATION}
    for i, st in enumerate(stations):
        where = f"{path}.stations[{i}]"
        if not isinstance(st, dict):
            raise PeerError(f"{where}: must be an object")
        for key in st:
            if key not in station_known:
                raise PeerError(f"{where}: unknown field `{key}`")
        s = _choice(where, st, "side", SIDES)
        per_side[s] += 1
        idx = st.get("index")
        if isinstance(idx, bool) or not isinstance(idx, int) or not 1 <= idx <= MAX_STATIONS_PER_SIDE:
            raise PeerError(f"{where}.index: must be an integer 1..{MAX_STATIONS_PER_SIDE} (1 = front)")
        side.append(s)
        index.append(idx)
        track.append(SIDES.index(_choice(where, st, "track", SIDES, default=s)))
        lever.append(_choice(where, st, "kinematics", KINEMATICS) == "lever")
        for k, r in STATION.items():
            values[k].append(_number(where, st, k, r))
    for s in SIDES:
        n = per_side[s]
        if not MIN_STATIONS_PER_SIDE <= n <= MAX_STATIONS_PER_SIDE:
            raise PeerError(
                f"{path}.stations: {n} stations on the {s} side; "
                f"{MIN_STATIONS_PER_SIDE} to {MAX_STATIONS_PER_SIDE} are needed"
            )
    seen = set()
    for i, key in enumerate(zip(side, index)):
        if key in seen:
            raise PeerError(f"{path}.stations[{i}]: station {key[1]} on the {key[0]} side appears twice")
        seen.add(key)
    st = {k: np.array(v, dtype=float) for k, v in values.items()}
    case = Case(
        name=name,
        gravity=top["gravity_m_s2"],
        lift_off=lift_off,
        speed=top["speed_m_s"],
        duration=top["duration_s"],
        output_rate=top["output_rate_hz"],
        hull_mass=hull["mass_kg"],
        pitch_inertia=hull["pitch_inertia_kg_m2"],
        roll_inertia=hull["roll_inertia_kg_m2"],
        cg_from_rear=hull["cg_from_rear_m"],
        driver_x=driver["x_m"],
        driver_y=driver["y_m"],
        side=side,
        index=index,
        track=np.array(track, dtype=int),
        lever=np.array(lever, dtype=bool),
        st=st,
    )
    _check_statics(case, path)
    return case


def stroke_and_arm(case: Case, gamma: np.ndarray):
    """Piston stroke from full rebound x(gamma) (0 below full rebound) and moment arm
    r(gamma) = dx/dgamma, MODEL.md section 3."""
    st = case.st
    alpha, l0 = st["rebound_angle_rad"], st["lever_arm_m"]
    x = np.where(case.lever, l0 * (np.cos(alpha) - np.cos(gamma)), l0 * (gamma - alpha))
    x = np.maximum(x, 0.0)
    r = np.where(case.lever, l0 * np.sin(gamma), l0)
    return x, r


def stop_torque(case: Case, gamma: np.ndarray) -> np.ndarray:
    """Rebound and bump stop torque about the pivot in the +gamma sense, N m."""
    st = case.st
    alpha, bump, k = st["rebound_angle_rad"], st["bump_angle_rad"], st["stop_stiffness_n_m_per_rad"]
    return np.where(gamma < alpha, k * (alpha - gamma), 0.0) - np.where(gamma > bump, k * (gamma - bump), 0.0)


def _check_statics(case: Case, path: str) -> None:
    """The static values must describe a vehicle at rest: the gas volume follows the
    stroke, each arm balances, and the loads carry the weight with no pitch or roll moment.
    """
    st = case.st
    g = case.gravity
    for i in range(case.stations):
        if st["bump_angle_rad"][i] <= st["rebound_angle_rad"][i]:
            raise PeerError(f"{path}.stations[{i}].bump_angle_rad: must exceed rebound_angle_rad")
    rho = st["static_arm_angle_rad"]
    x, r = stroke_and_arm(case, rho)
    volume = st["gas_volume_full_rebound_m3"] - st["piston_area_m2"] * x
    for i in np.nonzero(np.abs(volume - st["static_gas_volume_m3"]) > STATIC_TOLERANCE * st["gas_volume_full_rebound_m3"])[0]:
        raise PeerError(
            f"{path}.stations[{i}].static_gas_volume_m3: {st['static_gas_volume_m3'][i]} m^3 does not follow "
            f"the stroke at static_arm_angle_rad ({volume[i]} m^3 expected)"
        )
    m = st["unsprung_mass_kg"]
    sin_rho = st["arm_length_m"] * np.sin(rho)
    net = st["static_load_n"] - m * g
    moment = net * sin_rho
    gas = st["static_gas_pressure_pa"] * st["piston_area_m2"] * r - stop_torque(case, rho)
    scale = np.abs(moment) + np.abs(gas)
    for i in np.nonzero(np.abs(gas - moment) > STATIC_TOLERANCE * scale + 1e-6)[0]:
        raise PeerError(
            f"{path}.stations[{i}].static_gas_pressure_pa: the gas moment {gas[i]} N m does not balance "
            f"the static load's moment {moment[i]} N m at static_arm_angle_rad"
        )
    weight = (case.hull_mass + m.sum()) * g
    loads = st["static_load_n"].sum()
    if abs(loads - weight) > STATIC_TOLERANCE * weight:
        raise PeerError(f"{path}.stations: the static loads sum to {loads} N, not the weight {weight} N")
    arm_ahead = st["pivot_from_rear_m"] - case.cg_from_rear - sin_rho
    for what, lever in (("pitch", arm_ahead), ("roll", st["lateral_offset_m"])):
        unbalanced = float((net * lever).sum())
        if abs(unbalanced) > STATIC_TOLERANCE * float(np.abs(net * lever).sum()) + 1e-3:
            raise PeerError(f"{path}.stations: the static loads leave a {what} moment of {unbalanced} N m")
