"""Checks of the SciPy peer: the static state is a rest state, a symmetric vehicle on
identical tracks does not roll, the command line writes complete results, and bad input is
refused with the file, field and reason. Run: python3 -m pytest bench/peer/tests
"""

import copy
import json
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
PEER = os.path.dirname(HERE)
sys.path.insert(0, PEER)

import peer  # noqa: E402
from peerlib import case as case_file  # noqa: E402
from peerlib.errors import PeerError  # noqa: E402
from peerlib.road import Road  # noqa: E402
from peerlib.run import simulate  # noqa: E402

CASE_A = os.path.join(PEER, "cases", "paper-case-a.json")
SYMMETRIC = os.path.join(PEER, "cases", "paper-symmetric.json")


def raw(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def flat_road(length=1000.0):
    d = np.array([0.0, length])
    return Road(d, np.zeros(2), np.zeros(2))


def sine_road(left_amp, right_amp, length=200.0):
    """Flat for 10 m, then a 6 m wavelength sine on each track."""
    s = np.arange(0.0, length, 0.05)
    shape = np.where(s > 10.0, np.sin(2 * np.pi * (s - 10.0) / 6.0), 0.0)
    return Road(s, left_amp * shape, right_amp * shape)


def test_the_static_state_is_at_rest_on_flat_ground():
    c = case_file.parse(dict(raw(CASE_A), duration_s=2.0))
    r = simulate(c, flat_road(), rtol=1e-6, atol=1e-9, max_step=0.01)
    assert np.max(np.abs(r.y)) < 1e-9
    assert np.max(np.abs(r.qdd)) < 1e-8
    assert np.max(np.abs(r.driver_acc)) < 1e-8


def test_a_symmetric_vehicle_on_identical_tracks_does_not_roll():
    c = case_file.parse(dict(raw(SYMMETRIC), duration_s=3.0))
    r = simulate(c, sine_road(0.03, 0.03), rtol=1e-8, atol=1e-10)
    pitch, roll = r.y[1], r.y[2]
    pitch_acc, roll_acc = r.qdd[1], r.qdd[2]
    assert np.max(np.abs(pitch)) > 1e-3  # the road does excite the vehicle
    assert np.max(np.abs(roll)) < 1e-9 * np.max(np.abs(pitch))
    assert np.max(np.abs(roll_acc)) < 1e-8 * np.max(np.abs(pitch_acc))
    # while different tracks do roll it
    r = simulate(c, sine_road(0.03, -0.03), rtol=1e-8, atol=1e-10)
    assert np.max(np.abs(r.y[2])) > 1e-3


def test_the_command_line_writes_the_result_and_its_summary(tmp_path, capsys):
    case = tmp_path / "case.json"
    case.write_text(json.dumps(dict(raw(CASE_A), duration_s=1.0, output_rate_hz=100.0)))
    road = tmp_path / "road.csv"
    s = np.arange(0.0, 20.0, 0.05)
    z = np.where(s > 5.0, 0.02 * np.sin(s - 5.0), 0.0)
    road.write_text("# a comment line\ndistance_m,right_m,left_m\n" + "".join(f"{a!r},{b!r},{b!r}\n" for a, b in zip(s.tolist(), z.tolist())))
    out = tmp_path / "result.csv"
    code = peer.main(["--input", str(case), "--profile", str(road), "--rtol", "1e-4", "--atol", "1e-6", "--out", str(out)])
    assert code == 0
    lines = out.read_text().splitlines()
    assert lines[0] == "t_s,driver_acc_m_s2"
    assert len(lines) == 1 + 101
    t_last, a_last = map(float, lines[-1].split(","))
    assert t_last == 1.0 and np.isfinite(a_last)
    summary = json.loads((tmp_path / "result.json").read_text())
    assert summary["schema"] == "trackride-peer-result/1"
    assert summary["samples"] == 101 and summary["wall_time_s"] > 0 and summary["output_pass_time_s"] > 0 and summary["rhs_evaluations"] > 0
    assert json.loads(capsys.readouterr().out) == summary
    assert sorted(p.name for p in tmp_path.iterdir()) == ["case.json", "result.csv", "result.json", "road.csv"]


def run_failing(tmp_path, capsys, case_obj, road_text="distance_m,left_m,right_m\n0,0,0\n500,0,0\n", extra=()):
    case = tmp_path / "case.json"
    case.write_text(json.dumps(case_obj))
    road = tmp_path / "road.csv"
    road.write_text(road_text)
    out = tmp_path / "result.csv"
    code = peer.main(["--input", str(case), "--profile", str(road), "--out", str(out), *extra])
    assert code == 1
    assert not out.exists()
    return capsys.readouterr().err


def test_bad_input_is_refused_with_the_field_and_reason(tmp_path, capsys):
    good = raw(CASE_A)
    bad = copy.deepcopy(good)
    del bad["stations"][3]["piston_area_m2"]
    err = run_failing(tmp_path, capsys, bad)
    assert "stations[3]: missing field `piston_area_m2`" in err

    bad = copy.deepcopy(good)
    bad["hull"]["mass_kg"] = -5.0
    assert "hull.mass_kg: -5.0 is outside the plausible range" in run_failing(tmp_path, capsys, bad)

    bad = copy.deepcopy(good)
    bad["stations"][0]["kinematics"] = "cam"
    assert "stations[0].kinematics: must be one of lever, constant-arm" in run_failing(tmp_path, capsys, bad)

    bad = copy.deepcopy(good)
    bad["speed_m_s"] = "fast"
    assert "speed_m_s: must be a number" in run_failing(tmp_path, capsys, bad)

    err = run_failing(tmp_path, capsys, good, extra=("--rtol", "2"))
    assert "--rtol: 2 is outside" in err

    err = run_failing(tmp_path, capsys, good, road_text="distance_m,left_m,right_m\n0,0,0\n50,0,0\n")
    assert "the profile ends at 50.0 m" in err

    err = run_failing(tmp_path, capsys, good, road_text="distance_m,left_m\n0,0\n")
    assert "no column right_m" in err

    err = run_failing(tmp_path, capsys, good, road_text="distance_m,left_m,right_m\n0,0,0\n0,1,0\n")
    assert "does not increase" in err


def test_statics_that_do_not_balance_are_refused():
    bad = raw(CASE_A)
    bad["stations"][2]["static_gas_pressure_pa"] *= 1.01
    with pytest.raises(PeerError, match=r"stations\[2\].static_gas_pressure_pa: the gas moment"):
        case_file.parse(bad)
    bad = raw(CASE_A)
    bad["stations"][5]["static_load_n"] += 100.0
    with pytest.raises(PeerError, match="stations"):
        case_file.parse(bad)
    bad = raw(CASE_A)
    bad["stations"][0]["static_gas_volume_m3"] *= 1.001
    with pytest.raises(PeerError, match=r"stations\[0\].static_gas_volume_m3"):
        case_file.parse(bad)

