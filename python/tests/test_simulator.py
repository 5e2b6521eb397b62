"""`trackride.Simulator`, the step API: stepped with a scenario's own speeds it gives
`simulate`'s histories (docs/COSIM.md), it is deterministic, holds the ground it is given, and
refuses bad steps and inputs with the library's messages."""

import numpy as np
import pytest

import trackride
from conftest import EXAMPLES

BRAKING = str(EXAMPLES / "paper-braking.toml")
#: Where a_x jumps in paper-braking.toml, s (the run and a step report opposite sides there).
JUMPS = (3.0, 6.703703703703703)


def stepped(h, steps, speeds, **kwargs):
    sim = trackride.Simulator(BRAKING, **kwargs)
    out = [sim.outputs]
    for i in range(steps):
        out.append(sim.step(h, speeds[i + 1]))
    return out


def test_stepping_gives_the_runs_histories():
    run = trackride.simulate(BRAKING)
    rate = 500.0
    h = 0.01
    per = int(round(h * rate))
    speeds = run.series["speed"][::per]
    steps = len(speeds) - 1
    out = stepped(h, steps, speeds)
    t = np.array([o["t_s"] for o in out])
    np.testing.assert_allclose(t, run.series["t"][::per], rtol=0, atol=1e-9)
    pitch = np.array([o["pitch_rad"] for o in out])
    acc = np.array([o["driver_acc_m_s2"] for o in out])
    ref_pitch = run.series["pitch"][::per]
    ref_acc = run.series["driver_acc"][::per]
    keep = np.array([all(abs(x - j) > h + 1e-9 for j in JUMPS) for x in t])
    peak = np.max(np.abs(ref_pitch))
    assert peak > 1e-3, "the braking pitches the hull"
    assert np.max(np.abs(pitch - ref_pitch)[keep]) < 0.01 * peak
    rms = lambda x: float(np.sqrt(np.mean(x * x)))
    assert abs(rms(acc[keep]) - rms(ref_acc[keep])) < 5e-3 * rms(ref_acc[keep])
    assert len(out[-1]["pad_force_n"]) == len(trackride.Simulator(BRAKING).stations) == 14


def test_stepping_is_deterministic():
    speeds = np.full(201, 11.0)
    a = stepped(1e-3, 200, speeds)
    b = stepped(1e-3, 200, speeds)
    assert [o["driver_acc_m_s2"] for o in a] == [o["driver_acc_m_s2"] for o in b]
    assert all(np.array_equal(x["pad_force_n"], y["pad_force_n"]) for x, y in zip(a, b))


def test_the_ground_from_outside_is_held():
    sim = trackride.Simulator(BRAKING)
    n = len(sim.stations)
    for _ in range(50):
        o = sim.step(1e-3, ground_m=np.zeros(n))
    assert abs(o["bounce_m"]) < 1e-12 and abs(o["pitch_rad"]) < 1e-12
    bump = np.zeros(n)
    bump[0] = 0.05
    for _ in range(100):
        o = sim.step(1e-3, ground_m=bump)
    assert o["ground_m"][0] == 0.05 and o["bounce_m"] > 1e-4


def test_bad_steps_and_inputs_are_refused():
    sim = trackride.Simulator(BRAKING)
    n = len(sim.stations)
    for h in (0.0, -1e-3, float("nan")):
        with pytest.raises(trackride.InputError, match="communication step"):
            sim.step(h)
    with pytest.raises(trackride.InputError, match="speed"):
        sim.step(1e-3, speed_m_s=-1.0)
    ground = np.zeros(n)
    ground[3] = np.nan
    with pytest.raises(trackride.InputError, match="L4"):
        sim.step(1e-3, ground_m=ground)
    with pytest.raises(trackride.InputError, match="heights"):
        sim.step(1e-3, ground_m=np.zeros(n - 1))
    # refused inputs leave the simulator where it was
    assert sim.outputs["t_s"] == 0.0
    assert sim.step(1e-3)["t_s"] == 1e-3
    with pytest.raises(trackride.InputError, match="duraton"):
        trackride.Simulator(BRAKING, duraton_s=3.0)
