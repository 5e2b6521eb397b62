"""`trackride.simulate` against the command line: the same summary.json, bit for bit (but
for the wall-clock keys), and series equal to timeseries.csv to its 7 significant digits."""

import csv
import json
import sys
import threading
import time

import numpy as np
import pytest

import trackride
from conftest import EXAMPLES

CASE_A = EXAMPLES / "paper-calibrated-case-a.toml"
M113 = EXAMPLES / "m113-case.toml"
#: Keys that measure the run's own wall-clock time.
WALL_CLOCK = ("realtime_factor", "wall_time_s")


def timeless(summary):
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK}


def cli_run(cli, tmp_path, scenario, *flags):
    out = tmp_path / "cli"
    cli("simulate", scenario, "--out", out, *flags)
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "timeseries.csv", newline="") as f:
        rows = list(csv.reader(f))
    return summary, rows[0], np.array(rows[1:], dtype=float)


@pytest.mark.parametrize(
    "scenario,flags,kwargs",
    [
        (CASE_A, ["--duration", "8", "--seed", "2", "--speed-kmh", "30"],
         dict(duration_s=8, seed=2, speed_kmh=30.0)),
        (M113, ["--duration", "6", "--envelope", "none"], dict(duration_s=6.0, envelope="none")),
    ],
)
def test_simulate_equals_the_command_line(cli, tmp_path, scenario, flags, kwargs):
    summary, header, table = cli_run(cli, tmp_path, scenario, *flags)
    run = trackride.simulate(str(scenario), **kwargs)
    # every key and value but the wall-clock ones, to the bit (JSON numbers are shortest
    # round-trip text, so equal floats mean equal bits)
    assert timeless(run.summary) == timeless(summary)
    assert set(run.summary) == set(summary)
    assert run.summary["inputs"]["overrides"] == summary["inputs"]["overrides"]

    assert run.columns == header
    for k, name in enumerate(header):
        py, text = run.series[name], table[:, k]
        assert py.dtype == np.float64 and py.ndim == 1 and len(py) == len(text)
        if name in ("t", "distance"):
            np.testing.assert_array_equal(py, text, err_msg=name)
        else:
            # %.7g: within half a unit of the 7th significant digit
            bad = np.abs(py - text) > 5.0000001e-7 * np.abs(py)
            assert not bad.any(), f"{name}: {py[bad][:3]} against {text[bad][:3]}"


def test_dotted_keys_equal_a_changed_file(cli, tmp_path):
    vehicle = (EXAMPLES / "paper-calibrated-a.toml").read_text()
    lines = []
    for line in vehicle.splitlines():
        if line.strip().startswith("coefficient_n_s_per_m"):
            line = "coefficient_n_s_per_m = 300000.0"
        lines.append(line)
    (tmp_path / "v.toml").write_text("\n".join(lines) + "\n")
    scenario = CASE_A.read_text().replace('vehicle = "paper-calibrated-a.toml"', 'vehicle = "v.toml"')
    assert 'vehicle = "v.toml"' in scenario
    scenario = scenario.replace("speed_kmh = 35.0", "speed_kmh = 25.0")
    (tmp_path / "s.toml").write_text(scenario)
    summary, _, _ = cli_run(cli, tmp_path, tmp_path / "s.toml", "--duration", "8")
    run = trackride.simulate(
        str(CASE_A),
        duration_s=8,
        overrides={"damper.coefficient_n_s_per_m": 3e5},
        **{"speed_kmh": 25.0},
    )
    ours, theirs = timeless(run.summary), timeless(summary)
    for k in ("scenario", "vehicle", "inputs"):
        ours.pop(k), theirs.pop(k)
    assert ours == theirs
    base = trackride.simulate(str(CASE_A), duration_s=8, speed_kmh=25.0, series=False)
    assert base.summary["driver_acc_rms_g"] != run.summary["driver_acc_rms_g"]


def test_a_dict_scenario_and_vehicle_give_the_file_s_run():
    tomllib = pytest.importorskip("tomllib") if sys.version_info >= (3, 11) else pytest.importorskip("tomli")
    scenario = tomllib.loads(CASE_A.read_text())
    scenario["vehicle"] = tomllib.loads((EXAMPLES / "paper-calibrated-a.toml").read_text())
    from_dict = trackride.simulate(scenario, duration_s=8, series=False)
    from_file = trackride.simulate(str(CASE_A), duration_s=8, series=False)
    a, b = timeless(from_dict.summary), timeless(from_file.summary)
    assert a["scenario"] == "<scenario dict>" and a["vehicle"] == "<vehicle dict>"
    for k in ("scenario", "vehicle"):
        a.pop(k), b.pop(k)
    assert a == b
    assert from_dict.series == {}


def test_to_pandas_has_every_series():
    pd = pytest.importorskip("pandas")
    run = trackride.simulate(str(CASE_A), duration_s=5)
    df = run.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == run.columns
    np.testing.assert_array_equal(df["driver_acc"].to_numpy(), run.series["driver_acc"])
    assert not run.series["t"].flags.writeable


def test_the_gil_is_released_while_the_core_runs():
    """A second thread keeps counting while simulate runs: each of its steps sleeps (no GIL)
    and then needs the GIL to count, which it can only get during the call if the call let
    it go. Holding the GIL, the call would allow at most the one step already under way."""
    counted = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counted[0] += 1
            time.sleep(0.0005)

    t = threading.Thread(target=count)
    t.start()
    try:
        time.sleep(0.01)
        before = counted[0]
        run = trackride.simulate(str(CASE_A), duration_s=100, series=False)
        during = counted[0] - before
    finally:
        stop.set()
        t.join()
    assert run.engine_time_s > 0.02
    assert during >= 5, f"the counting thread made {during} steps during a {run.engine_time_s:.3f} s call"
