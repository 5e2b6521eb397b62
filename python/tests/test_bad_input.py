"""Bad input: clear InputErrors (the command line's messages for the same files), a failed
run a SimulationError, never a crash."""

import math
import subprocess

import numpy as np
import pytest

import trackride
from conftest import EXAMPLES

CASE_A = str(EXAMPLES / "paper-calibrated-case-a.toml")


def message(excinfo):
    return str(excinfo.value)


def test_wrong_types_name_the_argument():
    with pytest.raises(trackride.InputError, match=r"speed_kmh: expected a number, got str 'fast'"):
        trackride.simulate(CASE_A, speed_kmh="fast")
    with pytest.raises(trackride.InputError, match=r"seed: expected an integer, got float"):
        trackride.simulate(CASE_A, seed=1.5)
    with pytest.raises(trackride.InputError, match=r"scenario: expected a path .* got int"):
        trackride.simulate(42)
    with pytest.raises(trackride.InputError, match=r"envelope: expected one of"):
        trackride.simulate(CASE_A, envelope="round")
    # a string for a number in a file value, by dotted key and in a dict
    with pytest.raises(trackride.InputError) as e:
        trackride.simulate(CASE_A, **{"damper.coefficient_n_s_per_m": "3e5"})
    assert "paper-calibrated-a.toml" in message(e) and "coefficient_n_s_per_m" in message(e)
    assert "string" in message(e)
    with pytest.raises(trackride.InputError) as e:
        trackride.simulate({"vehicle": str(EXAMPLES / "paper-vehicle-a.toml"), "speed_kmh": "fast"})
    assert "<scenario dict>" in message(e) and "speed_kmh" in message(e), message(e)
    with pytest.raises(trackride.InputError, match=r"None is not a value"):
        trackride.simulate(CASE_A, **{"terrain.seed": None})
    with pytest.raises(trackride.InputError, match=r"not a finite number"):
        trackride.simulate(CASE_A, **{"damper.coefficient_n_s_per_m": math.nan})


def test_out_of_range_overrides_give_the_command_line_s_message(cli, tmp_path):
    with pytest.raises(trackride.InputError) as e:
        trackride.simulate(CASE_A, speed_kmh=1000.0)
    p = cli("simulate", CASE_A, "--speed-kmh", "1000", "--out", tmp_path / "x", check=False)
    assert p.returncode == 1
    assert p.stderr.strip() == f"error: {message(e)}"


def test_unknown_dotted_keys_say_what_was_meant():
    with pytest.raises(trackride.InputError, match=r"did you mean `coefficient_n_s_per_m`\?"):
        trackride.simulate(CASE_A, **{"damper.coefficent_n_s_per_m": 3e5})
    with pytest.raises(trackride.InputError, match=r"did you mean `damper`\?"):
        trackride.simulate(CASE_A, **{"dampr.coefficient_n_s_per_m": 3e5})
    with pytest.raises(trackride.InputError, match=r"did you mean `speed_kmh`\?"):
        trackride.simulate(CASE_A, sped_kmh=20.0)


def test_a_bad_file_gives_the_command_line_s_message(cli, tmp_path):
    text = (EXAMPLES / "paper-vehicle-a.toml").read_text().replace("mass_kg = 50200.0", "mas_kg = 50200.0", 1)
    (tmp_path / "v.toml").write_text(text)
    (tmp_path / "s.toml").write_text('vehicle = "v.toml"\nspeed_kmh = 35.0\nduration_s = 8.0\n')
    with pytest.raises(trackride.InputError) as e:
        trackride.simulate(str(tmp_path / "s.toml"))
    assert "did you mean `mass_kg`" in message(e)
    p = cli("simulate", tmp_path / "s.toml", "--out", tmp_path / "o", check=False)
    assert p.returncode == 1 and p.stderr.strip() == f"error: {message(e)}"
    with pytest.raises(trackride.InputError) as e:
        trackride.static(str(tmp_path / "v.toml"))
    p = cli("static", tmp_path / "v.toml", check=False)
    assert p.stderr.strip() == f"error: {message(e)}"
    with pytest.raises(trackride.InputError, match=r"cannot read .*no-such\.toml"):
        trackride.simulate(str(tmp_path / "no-such.toml"))


def test_a_run_that_breaks_is_a_simulation_error():
    # the flying road at fixed 2 ms steps: a bump-stop impact exhausts a unit's gas
    with pytest.raises(trackride.SimulationError, match=r"simulation failed"):
        trackride.simulate(
            str(EXAMPLES / "paper-case-a.toml"),
            duration_s=16,
            series=False,
            **{"integrator.method": "rk4", "integrator.step_s": 0.002},
        )


def test_bad_acceleration_records_are_refused_clearly():
    acc = np.zeros(5000)
    acc[12] = np.nan
    with pytest.raises(trackride.InputError, match=r"acc: sample 12 \(0-based\) is NaN"):
        trackride.comfort(acc, 500.0)
    with pytest.raises(trackride.InputError, match=r"1-D array, got shape \(2, 2500\)"):
        trackride.comfort(np.zeros((2, 2500)), 500.0)
    with pytest.raises(trackride.InputError, match=r"real numbers"):
        trackride.comfort(np.array(["a", "b"]), 500.0)
    with pytest.raises(trackride.InputError, match=r"real numbers"):
        trackride.comfort(np.zeros(5000, dtype=complex), 500.0)
    with pytest.raises(trackride.InputError, match=r"rate_hz: must be a positive number"):
        trackride.comfort(np.zeros(5000), -1.0)
    with pytest.raises(trackride.InputError, match=r"signal: expected"):
        trackride.comfort(np.zeros(5000), 500.0, signal="sideways")


def test_a_bad_modes_speed_names_the_keyword_argument(cli):
    vehicle = str(EXAMPLES / "paper-vehicle-a.toml")
    with pytest.raises(trackride.InputError) as e:
        trackride.modes(vehicle, speed_kmh=0.0)
    assert message(e) == "speed_kmh: must be a positive number, got 0"
    p = cli("modes", vehicle, "--speed-kmh", "0", check=False)
    assert p.returncode == 1
    assert p.stderr.strip() == "error: --speed-kmh: must be a positive number, got 0"


def test_bad_sweeps_are_refused(tmp_path):
    with pytest.raises(trackride.InputError, match=r"chunk_size: must be from 1"):
        trackride.sweep(str(EXAMPLES / "study-damper.toml"), out=str(tmp_path), client=object(), chunk_size=0)
    with pytest.raises(trackride.InputError, match=r"client: expected a dask.distributed.Client"):
        trackride.sweep(str(EXAMPLES / "study-damper.toml"), out=str(tmp_path / "c"), client=object())
    with pytest.raises(trackride.InputError, match=r"cannot read .*nothing\.toml"):
        trackride.sweep(str(tmp_path / "nothing.toml"))


def test_errors_never_take_the_interpreter_down():
    # a subprocess survives a series of bad calls and exits normally
    code = (
        "import trackride, numpy as np\n"
        "bad = [lambda: trackride.simulate({'vehicle': 1}), lambda: trackride.comfort([], 500.0),\n"
        "       lambda: trackride.static({}), lambda: trackride.modes({'hull': 3})]\n"
        "for f in bad:\n"
        "    try: f()\n"
        "    except (trackride.InputError, trackride.SimulationError): pass\n"
        "print('alive')\n"
    )
    import sys

    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode == 0 and p.stdout.strip() == "alive", p.stderr
