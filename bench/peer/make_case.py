#!/usr/bin/env python3
"""Builds a peer case file from a trackride vehicle file and its static solution:

    trackride static examples/paper-vehicle-a.toml --json > static.json
    python3 bench/peer/make_case.py --vehicle examples/paper-vehicle-a.toml \
        --static static.json --speed-kmh 35 --duration 12 --rate 500 --out case.json

The mapping is the one `trackride bench --peer` makes from the Rust statics (README.md):
per-station values in the vehicle file are one number, a list front to rear (both sides),
or {left = [...], right = [...]}; degrees, bar and litres become rad, Pa and m^3.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tomllib

BAR = 1e5


def per_station(value, n: int, side: str, i: int, name: str) -> float:
    if isinstance(value, dict):
        value = value[side]
    if isinstance(value, list):
        if len(value) != n:
            sys.exit(f"{name}: {len(value)} values for {n} stations")
        return float(value[i])
    return float(value)


def build(vehicle: dict, static: dict, speed_m_s: float, duration_s: float, rate_hz: float) -> dict:
    hull, stations, susp = vehicle["hull"], vehicle["stations"], vehicle["suspension"]
    damper = vehicle["damper"]
    n = len(stations["pivot_from_rear_m"])
    solved = {(s["side"], s["station"]): s for s in static["stations"]}
    out = []
    for side in ("left", "right"):
        for i in range(n):
            st = solved[(side, i + 1)]

            def v(section, key):
                return per_station(section[key], n, side, i, key)

            arm = v(stations, "arm_length_m")
            rho = math.radians(st["arm_angle_deg"])
            b = hull["cg_from_left_m"] if side == "left" else -(hull["track_width_m"] - hull["cg_from_left_m"])
            out.append(
                {
                    "side": side,
                    "index": i + 1,
                    "track": side,
                    "lateral_offset_m": b,
                    "pivot_from_rear_m": v(stations, "pivot_from_rear_m"),
                    "pivot_below_cg_m": v(stations, "pivot_below_cg_m"),
                    "arm_length_m": arm,
                    "unsprung_mass_kg": v(stations, "unsprung_mass_kg"),
                    "pad_stiffness_n_per_m": v(stations, "pad_stiffness_n_per_m"),
                    "rebound_angle_rad": math.radians(v(stations, "rebound_angle_deg")),
                    "bump_angle_rad": math.radians(v(stations, "bump_angle_deg")),
                    "stop_stiffness_n_m_per_rad": v(susp, "stop_stiffness_n_m_per_rad"),
                    "static_arm_angle_rad": rho,
                    "static_load_n": st["wheel_load_n"],
                    "kinematics": susp.get("kinematics", "lever"),
                    "lever_arm_m": v(susp, "lever_arm_m"),
                    "piston_area_m2": v(susp, "piston_area_m2"),
                    "gas_volume_full_rebound_m3": v(susp, "gas_volume_l") * 1e-3,
                    "static_gas_volume_m3": st["gas_volume_l"] * 1e-3,
                    "static_gas_pressure_pa": st["gas_pressure_bar"] * BAR,
                    "atmospheric_pressure_pa": v(susp, "atmospheric_pressure_bar") * BAR,
                    "n_ride": v(susp, "n_ride"),
                    "damper_n_s_per_m": v(damper, "coefficient_n_s_per_m"),
                    "_wheel_from_rear_m": v(stations, "pivot_from_rear_m") - arm * math.sin(rho),
                }
            )
    lead = max(s["_wheel_from_rear_m"] for s in out)
    for s in out:
        s["delay_m"] = lead - s.pop("_wheel_from_rear_m")
    return {
        "schema": "trackride-peer-case/1",
        "name": vehicle.get("name", ""),
        "gravity_m_s2": vehicle.get("gravity_m_s2", 9.81),
        "lift_off": vehicle.get("lift_off", True),
        "speed_m_s": speed_m_s,
        "duration_s": duration_s,
        "output_rate_hz": rate_hz,
        "hull": {
            "mass_kg": hull["mass_kg"],
            "pitch_inertia_kg_m2": hull["pitch_inertia_kg_m2"],
            "roll_inertia_kg_m2": hull["roll_inertia_kg_m2"],
            "cg_from_rear_m": hull["cg_from_rear_m"],
        },
        "driver": {"x_m": vehicle["driver"]["x_m"], "y_m": vehicle["driver"]["y_m"]},
        "stations": out,
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--vehicle", required=True)
    p.add_argument("--static", required=True, help="output of `trackride static VEHICLE --json`")
    p.add_argument("--speed-kmh", type=float, required=True)
    p.add_argument("--duration", type=float, required=True, help="s")
    p.add_argument("--rate", type=float, default=500.0, help="output rate, Hz")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    with open(a.vehicle, "rb") as f:
        vehicle = tomllib.load(f)
    with open(a.static, encoding="utf-8") as f:
        static = json.load(f)
    case = build(vehicle, static, a.speed_kmh / 3.6, a.duration, a.rate)
    with open(a.out, "w", encoding="utf-8") as f:
        json.dump(case, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
