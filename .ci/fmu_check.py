"""The trackride FMU checked by a real importer (FMPy): validation, a simulation driven by a
speed input compared with `trackride simulate` of the same scenario, and bad input.

Usage: fmu_check.py TRACKRIDE_BINARY SCENARIO WORK_DIR

For the scenario, `trackride fmu` writes the FMU and `trackride simulate` its reference run;
FMPy validates the FMU, simulates it in 1 ms communication steps with `speed_m_s` fed the
scenario's own speed at each step's end (the input is the speed reached at the end of the
step), and the outputs are compared with the run's time series at its output times: the
driver's acceleration RMS over the statistics window within 1 %, and every sample of the
driver's acceleration and the pitch within a tenth and a hundredth of their peaks. Then a
broken resource, a missing resource, a NaN input and a step of 0 must each give an FMI error
status (an exception in FMPy) with the reason in the log, never a crash.
"""

import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

STEP_S = 1e-3


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[i]) for r in body]) for i, name in enumerate(header)}


def speed_profile(series):
    """The run's speed at its output times (the `speed` column, or constant)."""
    if "speed" in series:
        return series["t"], series["speed"]
    return None


def simulate(fmu, stop_s, speed_at, start_values=None):
    """FMPy's co-simulation with speed_m_s = the speed to reach at each step's end."""
    t = np.arange(0.0, stop_s + STEP_S / 2, STEP_S)
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("speed_m_s", np.float64)])
    signal["time"] = t
    # the input applied at t is the speed at t + h (FMPy interpolates the table linearly)
    signal["speed_m_s"] = speed_at(np.minimum(t + STEP_S, stop_s))
    return simulate_fmu(
        fmu,
        stop_time=stop_s,
        step_size=STEP_S,
        output_interval=STEP_S,
        input=signal,
        start_values=start_values or {},
        output=["driver_acc_m_s2", "pitch_rad", "bounce_m", "distance_m"],
    )


def expect_error(what, action, log_must_contain):
    messages = []

    def logger(environment, status, category, message):
        messages.append(message.decode("utf-8", "replace"))

    try:
        action(logger)
    except Exception as e:  # FMPy raises on an FMI error status
        text = " ".join(messages) + " " + str(e)
        if log_must_contain not in text:
            fail(f"{what}: the error does not say `{log_must_contain}`: {text}")
        print(f"ok: {what}: refused ({str(e)[:80]})")
        return
    fail(f"{what}: no error")


def raw_instance(fmu_dir, logger):
    md = read_model_description(fmu_dir)
    s = FMU3Slave(
        guid=md.guid,
        unzipDirectory=fmu_dir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="check",
    )
    s.instantiate(loggingOn=True, logMessage=logger)
    return md, s


def main():
    trackride, scenario, work = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(work, exist_ok=True)
    fmu = os.path.join(work, "scenario.fmu")
    run_dir = os.path.join(work, "run")
    subprocess.run([trackride, "fmu", scenario, "--out", fmu], check=True)
    subprocess.run([trackride, "simulate", scenario, "--out", run_dir], check=True,
                   stdout=subprocess.DEVNULL)
    problems = validate_fmu(fmu)
    if problems:
        fail(f"fmpy.validate_fmu: {problems}")
    print("ok: fmpy.validate_fmu finds no problem")

    series = read_series(os.path.join(run_dir, "timeseries.csv"))
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    stop_s = float(series["t"][-1])
    profile = speed_profile(series)
    if profile is None:
        v0 = summary["speed_kmh"] / 3.6
        speed_at = lambda t: np.full_like(t, v0)
    else:
        speed_at = lambda t: np.interp(t, profile[0], profile[1])
    result = simulate(fmu, stop_s, speed_at)

    # the FMU's samples at the run's output times
    rate = summary["inputs"]["output_rate_hz"] if "output_rate_hz" in summary.get("inputs", {}) else 500.0
    index = np.rint(series["t"] / STEP_S).astype(int)
    if index[-1] >= len(result):
        fail(f"the FMU stopped early: {len(result)} samples")
    fmu_acc = result["driver_acc_m_s2"][index]
    fmu_pitch = result["pitch_rad"][index]
    window = series["t"] >= summary["statistics_from_s"]
    if profile is not None:
        # where a_x steps the accelerations jump (docs/COSIM.md): leave out a step either side
        for tb in profile[0][1:][np.abs(np.diff(np.diff(profile[1]), prepend=0.0)) > 1e-9]:
            window &= np.abs(series["t"] - tb) > 2 * STEP_S
    ref_acc, ref_pitch = series["driver_acc"], series["pitch"]
    rms = lambda x: math.sqrt(float(np.mean(x * x)))
    rms_ref, rms_fmu = rms(ref_acc[window]), rms(fmu_acc[window])
    rel = abs(rms_fmu - rms_ref) / rms_ref
    acc_worst = float(np.max(np.abs(fmu_acc[window] - ref_acc[window]))) / float(np.max(np.abs(ref_acc[window])))
    pitch_worst = float(np.max(np.abs(fmu_pitch - ref_pitch))) / max(float(np.max(np.abs(ref_pitch))), 1e-12)
    print(f"driver acceleration RMS: FMU {rms_fmu:.6f} m/s², simulate {rms_ref:.6f} m/s² ({100 * rel:.3f} %)")
    print(f"worst driver acceleration sample: {100 * acc_worst:.2f} % of its peak; "
          f"worst pitch sample: {100 * pitch_worst:.3f} % of its peak")
    if not rel < 0.01:
        fail(f"driver RMS differs by {100 * rel:.3f} %")
    if not acc_worst < 0.1:
        fail(f"driver acceleration history differs by {100 * acc_worst:.2f} % of its peak")
    if not pitch_worst < 0.01:
        fail(f"pitch history differs by {100 * pitch_worst:.3f} % of its peak")
    distance = float(result["distance_m"][-1])
    print(f"distance: FMU {distance:.3f} m")

    # bad input: the importer gets an error status and a message, and goes on
    unzipped = tempfile.mkdtemp(dir=work)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(unzipped)
    res = os.path.join(unzipped, "resources")

    def init_and_step(logger, h=STEP_S, speed=None):
        md, s = raw_instance(unzipped, logger)
        s.enterInitializationMode()
        s.exitInitializationMode()
        if speed is not None:
            vr = {v.name: v.valueReference for v in md.modelVariables}
            s.setFloat64([vr["speed_m_s"]], [speed])
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)

    expect_error("a NaN speed input", lambda lg: init_and_step(lg, speed=float("nan")), "speed")
    expect_error("a step of 0 s", lambda lg: init_and_step(lg, h=0.0), "communication step")
    shutil.copy(os.path.join(res, "scenario.toml"), os.path.join(work, "scenario.toml.kept"))
    with open(os.path.join(res, "scenario.toml"), "a") as f:
        f.write("\nduration_s = -1\n")
    expect_error("a broken resource", init_and_step, "scenario.toml")
    os.remove(os.path.join(res, "vehicle.toml"))
    shutil.copy(os.path.join(work, "scenario.toml.kept"), os.path.join(res, "scenario.toml"))
    expect_error("a missing resource", init_and_step, "vehicle.toml")
    print("ok: every bad input refused with its reason")


if __name__ == "__main__":
    main()
