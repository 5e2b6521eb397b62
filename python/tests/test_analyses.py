"""static, modes, comfort and terrain against the command line's documents."""

import csv
import json

import numpy as np

import trackride
from conftest import EXAMPLES

VEHICLE = EXAMPLES / "paper-vehicle-a.toml"
M113 = EXAMPLES / "m113-vehicle.toml"
CASE_A = EXAMPLES / "paper-calibrated-case-a.toml"


def test_static_equals_static_json(cli):
    for v in (VEHICLE, M113):
        assert trackride.static(str(v)) == json.loads(cli("static", v, "--json").stdout)


def test_modes_equal_modes_json(cli):
    ours = trackride.modes(str(M113), speed_kmh=20.0)
    assert ours == json.loads(cli("modes", M113, "--json", "--speed-kmh", "20").stdout)
    assert ours["modes"][0]["frequency_hz"] > 0


def test_comfort_of_the_run_s_record_is_the_summary_s(cli, tmp_path):
    run = trackride.simulate(str(CASE_A), duration_s=12)
    start = run.summary["statistics_from_s"]
    t = run.series["t"]
    window = run.series["driver_acc"][t >= start - 1e-9]
    assert len(window) == run.summary["samples"]
    assert trackride.comfort(window, 500.0) == run.summary["comfort"]
    # and the command line's comfort of the written record (7 digits) agrees closely
    out = tmp_path / "r"
    cli("simulate", CASE_A, "--duration", "12", "--out", out)
    theirs = json.loads(
        cli("comfort", out / "timeseries.csv", "--column", "driver_acc", "--skip-s", str(start), "--json").stdout
    )
    ours = trackride.comfort(run.series["driver_acc"], 500.0, skip_s=start)
    assert abs(ours["aw_wk"] - theirs["aw_wk"]) <= 1e-5 * theirs["aw_wk"]
    pitch = trackride.comfort(run.series["pitch_acc"][t >= start - 1e-9], 500.0, signal="pitch")
    assert pitch["axis"] == "pitch" and pitch["k_m_per_rad"] == 0.4


def test_any_array_of_numbers_is_accepted():
    rng = np.random.default_rng(1)
    acc = rng.normal(0.0, 1.0, 6000)
    ref = trackride.comfort(acc, 500.0)
    strided = np.repeat(acc, 2)[::2]  # not contiguous
    assert not strided.flags.c_contiguous
    assert trackride.comfort(strided, 500.0) == ref
    assert trackride.comfort(list(acc), 500.0) == ref
    ints = (acc * 100).astype(np.int64)
    assert trackride.comfort(ints, 500.0) == trackride.comfort(ints.astype(np.float64), 500.0)


def test_terrain_equals_terrain_csv(cli, tmp_path):
    cli("terrain", CASE_A, "--out", tmp_path / "t")
    with open(tmp_path / "t" / "terrain.csv", newline="") as f:
        rows = list(csv.reader(f))
    table = np.array(rows[1:], dtype=float)
    ours = trackride.terrain(str(CASE_A))
    assert list(ours) == rows[0]
    for k, name in enumerate(rows[0]):
        np.testing.assert_array_equal(ours[name], table[:, k], err_msg=name)
