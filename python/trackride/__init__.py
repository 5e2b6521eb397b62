"""trackride from Python: ride dynamics of tracked vehicles (a hull on trailing-arm road-wheel
stations, terrain, ride comfort), NumPy in and out, parametric studies on all cores or on a
Dask cluster. The same library as the `trackride` command line: the same numbers, bit for
bit, and the same error messages.

    import trackride
    run = trackride.simulate("examples/paper-calibrated-case-a.toml", speed_kmh=25)
    run.summary["driver_acc_rms_g"]          # summary.json's keys and values
    run.series["driver_acc"]                 # timeseries.csv's columns, full precision
"""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Union

import numpy as np

from . import _inputs
from ._core import InputError, SimulationError, __version__
from . import _core

__all__ = [
    "InputError",
    "SimulationError",
    "Run",
    "simulate",
    "Simulator",
    "static",
    "modes",
    "comfort",
    "terrain",
    "sweep",
    "DEFAULT_SCENARIO",
    "__version__",
]

PathLike = Union[str, "os.PathLike[str]"]
Source = Union[PathLike, Mapping[str, Any]]

#: The scenario run when none is given: the paper's case A on the road calibrated to its
#: Table 2 (built in: it runs from any directory).
DEFAULT_SCENARIO = "examples/paper-calibrated-case-a.toml"


class Run:
    """A finished run.

    `summary`: a dict with exactly the keys and values of the command line's `summary.json`
    (the wall-clock keys `realtime_factor` and `wall_time_s` aside, which measure this run).
    `series`: every `timeseries.csv` column by name, a read-only 1-D float64 array in full
    precision (SI units, gas pressures in bar gauge; docs/OUTPUTS.md).
    """

    __slots__ = ("summary", "series", "engine_time_s")

    def __init__(self, summary: Dict[str, Any], series: Dict[str, np.ndarray], engine_time_s: float):
        self.summary = summary
        self.series = series
        #: Wall time spent inside the library for this call (GIL released), s.
        self.engine_time_s = engine_time_s

    @property
    def columns(self) -> List[str]:
        """The time-series column names, in `timeseries.csv` order."""
        return list(self.series)

    @property
    def warnings(self) -> List[str]:
        """The ride warnings (a flying vehicle, a hull past 15°), as `simulate` prints them."""
        return list(self.summary.get("warnings", []))

    def to_pandas(self) -> "Any":
        """The time series as a pandas DataFrame, one column per series (needs pandas)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Run.to_pandas needs pandas: pip install pandas") from None
        return pd.DataFrame(self.series, columns=self.columns)

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<trackride.Run {s.get('inputs', {}).get('scenario_name', '?')}: "
            f"{s.get('duration_s', 0):.1f} s at {s.get('speed_kmh', 0):.1f} km/h, "
            f"driver RMS {s.get('driver_acc_rms_g', float('nan')):.3f} g, "
            f"{len(self.series)} series>"
        )


def _split_overrides(overrides: Optional[Mapping[str, Any]], dotted: Mapping[str, Any]) -> list:
    merged: Dict[str, Any] = {}
    if overrides is not None:
        if not isinstance(overrides, Mapping):
            raise InputError(
                f"overrides: expected a dict of dotted keys, got {type(overrides).__name__}"
            )
        merged.update(overrides)
    merged.update(dotted)
    return _inputs.assignments(merged)


def simulate(
    scenario: Optional[Source] = None,
    *,
    vehicle: Optional[Source] = None,
    duration_s: Optional[float] = None,
    speed_kmh: Optional[float] = None,
    seed: Optional[int] = None,
    terrain_file: Optional[PathLike] = None,
    envelope: Optional[str] = None,
    model: Optional[str] = None,
    overrides: Optional[Mapping[str, Any]] = None,
    series: bool = True,
    **dotted: Any,
) -> Run:
    """Run a scenario, as `trackride simulate` does.

    `scenario`: a scenario file (relative paths in it are relative to it; a missing
    `examples/paper-*.toml` is the built-in copy) or a dict of a scenario file's contents
    (relative paths relative to the working directory), whose `vehicle` may itself be a dict;
    default: DEFAULT_SCENARIO. `vehicle`: the vehicle, a path or a dict, instead of the one
    the scenario names.

    The keyword settings mirror the command-line flags (`--duration`, `--speed-kmh`,
    `--seed`, `--terrain-file`, `--envelope none|moving-average|disc`,
    `--model paper|multibody`), with the same range checks, and are recorded the same way in
    `summary["inputs"]["overrides"]`. Any other key of the scenario or vehicle file is set by
    its dotted path, in `overrides={"damper.coefficient_n_s_per_m": 3e5}` or as a keyword
    (`**{"terrain.class": "D"}`), before the files are validated.

    `series=False` keeps no time series (the summary only).

    Raises InputError for a bad file, key or value; SimulationError when the run itself
    fails (e.g. a unit's gas exhausted in an impact).
    """
    if scenario is None:
        scenario = DEFAULT_SCENARIO
    sp, sj, vp, vj = _inputs.scenario_sources(scenario, vehicle)
    if not isinstance(series, bool):
        raise InputError(f"series: expected True or False, got {series!r}")
    summary_json, names, columns, engine_s = _core.simulate(
        sp,
        sj,
        vp,
        vj,
        _split_overrides(overrides, dotted),
        _inputs.text(terrain_file, "terrain_file"),
        _inputs.text(envelope, "envelope"),
        _inputs.number(duration_s, "duration_s"),
        _inputs.number(speed_kmh, "speed_kmh"),
        _inputs.whole(seed, "seed"),
        _inputs.text(model, "model"),
        series,
    )
    for c in columns:
        c.flags.writeable = False
    return Run(json.loads(summary_json), dict(zip(names, columns)) if series else {}, engine_s)


def static(vehicle: Source, *, overrides: Optional[Mapping[str, Any]] = None, **dotted: Any) -> Dict[str, Any]:
    """The static equilibrium on flat ground, as `trackride static --json` gives it: per
    station the arm angle, wheel rise, bump travel, load and unit state; the hull's pitch,
    roll and heave; the weight and the largest residual."""
    vp, vj = _inputs.source(vehicle, "vehicle")
    return json.loads(_core.statics(vp, vj, _split_overrides(overrides, dotted)))


def modes(
    vehicle: Source,
    *,
    speed_kmh: float = 35.0,
    model: str = "paper",
    overrides: Optional[Mapping[str, Any]] = None,
    **dotted: Any,
) -> Dict[str, Any]:
    """The linear modes about static equilibrium (damped and undamped, labelled) and the
    driver's transmissibility, as `trackride modes --json` gives them."""
    vp, vj = _inputs.source(vehicle, "vehicle")
    speed = _inputs.number(speed_kmh, "speed_kmh")
    return json.loads(
        _core.modes(vp, vj, _split_overrides(overrides, dotted), speed, _inputs.text(model, "model"))
    )


def comfort(
    acc: Any,
    rate_hz: float,
    *,
    signal: str = "vertical",
    skip_s: float = 0.0,
) -> Dict[str, Any]:
    """Ride comfort of a uniformly sampled acceleration record, as `trackride comfort --json`
    gives it: `signal="vertical"` (m/s²: ISO 2631-1 Wk weighted RMS, VDV, MTVV, the FDP
    exposure, absorbed power, one-third-octave bands) or "pitch", "roll", "yaw" (rad/s²:
    ISO 2631-1 We). `acc`: any 1-D array of real numbers (integer arrays are converted,
    non-contiguous ones copied); a NaN or infinity is refused. `skip_s` leaves out the start.
    """
    values = _inputs.samples(acc, "acc")
    rate = _inputs.number(rate_hz, "rate_hz")
    skip = _inputs.number(skip_s, "skip_s")
    return json.loads(_core.comfort(values, rate, _inputs.text(signal, "signal"), skip))


def terrain(
    scenario: Optional[Source] = None,
    *,
    vehicle: Optional[Source] = None,
    length_m: Optional[float] = None,
    overrides: Optional[Mapping[str, Any]] = None,
    **dotted: Any,
) -> Dict[str, np.ndarray]:
    """The scenario's raw and enveloped terrain profiles (the columns of `trackride terrain`'s
    terrain.csv: `distance_m`, `left_m`, `right_m`, `left_enveloped_m`, `right_enveloped_m`),
    over `length_m` or the length its run needs."""
    if scenario is None:
        scenario = DEFAULT_SCENARIO
    sp, sj, vp, vj = _inputs.scenario_sources(scenario, vehicle)
    _, columns = _core.terrain(
        sp, sj, vp, vj, _split_overrides(overrides, dotted), _inputs.number(length_m, "length_m")
    )
    return dict(columns)


def sweep(
    study: PathLike,
    out: Optional[PathLike] = None,
    client: Any = None,
    chunk_size: Optional[int] = None,
    *,
    threads: Optional[int] = None,
    charts: bool = True,
    max_runs: int = 10_000,
    progress: Optional[Callable[[int, int], None]] = None,
) -> List[Dict[str, Any]]:
    """Run a study file (docs/STUDIES.md) into `out` (default `out/<study name>`), writing
    the `results.jsonl`, `results.csv`, `cases.csv` and `study.json` that `trackride sweep`
    writes, byte for byte, and the charts unless `charts=False`; returns every row
    (`results.jsonl`'s objects) in (case, seed) order.

    Without `client` the runs use all cores of this machine (or `threads`). With a
    `dask.distributed.Client`, they run on its workers in chunks of `chunk_size` runs (default:
    about four chunks per worker thread); rows are stored here as chunks finish. Either way
    the sweep is resumable: rerun it after an interruption and only the missing runs are
    made. `progress(done, total)` is called as rows are stored (with a client).
    """
    path = _inputs.text(study, "study")
    if path is None:
        raise InputError("study: expected the path of a study file")
    out_dir = _inputs.text(out, "out")
    limit = _inputs.whole(max_runs, "max_runs", 1)
    if not isinstance(charts, bool):
        raise InputError(f"charts: expected True or False, got {charts!r}")
    if client is None:
        n = _inputs.whole(threads, "threads", 1, 4096)
        _, rows = _core.sweep_local(path, out_dir, n, charts, limit)
        return json.loads(rows)
    from ._cluster import sweep_on_client

    size = _inputs.whole(chunk_size, "chunk_size", 1)
    return sweep_on_client(client, path, out_dir, size, charts, limit, progress)


class Simulator:
    """A scenario's vehicle advanced from outside, one communication step at a time
    (docs/COSIM.md): a co-simulation master, a driving simulator or a controller written in
    Python drives it with the speed and, optionally, the ground under each wheel.

        sim = trackride.Simulator("examples/paper-braking.toml")
        for i in range(1000):
            out = sim.step(1e-3, speed_m_s=10.0)   # 1 ms, reaching 10 m/s at its end
        out["driver_acc_m_s2"], out["pad_force_n"]  # floats; float64 arrays a station

    The scenario is loaded as `simulate` loads it (`vehicle`, `overrides` and dotted keys
    likewise); the vehicle starts at rest at static equilibrium at t = 0 at the scenario's
    initial speed, on its terrain, with its integrator and its controller. Stepped with the
    scenario's own speeds, it gives `simulate`'s time histories to the integration error
    (docs/COSIM.md). The GIL is released during a step.
    """

    __slots__ = ("_sim",)

    def __init__(
        self,
        scenario: Optional[Source] = None,
        *,
        vehicle: Optional[Source] = None,
        overrides: Optional[Mapping[str, Any]] = None,
        **dotted: Any,
    ):
        if scenario is None:
            scenario = DEFAULT_SCENARIO
        sp, sj, vp, vj = _inputs.scenario_sources(scenario, vehicle)
        self._sim = _core.Simulator(sp, sj, vp, vj, _split_overrides(overrides, dotted))

    @property
    def stations(self) -> List[str]:
        """Station names (left 1..n, then right 1..n), the order of the per-station arrays."""
        return self._sim.stations

    @property
    def outputs(self) -> Dict[str, Any]:
        """The outputs at the current time (the keys `step` returns)."""
        return self._sim.outputs()

    def step(
        self, h_s: float, speed_m_s: Optional[float] = None, ground_m: Any = None
    ) -> Dict[str, Any]:
        """Advance by `h_s` seconds (> 0), reaching `speed_m_s` (m/s, ≥ 0; default: the
        current speed) linearly at the step's end; `ground_m`, one height a wheel in m (left
        1..n, then right 1..n), holds the ground over the step instead of the terrain.
        Returns the outputs at the step's end: `t_s`, `distance_m`, `speed_m_s`, the hull's
        `bounce_m`, `pitch_rad`, `roll_rad`, their rates and accelerations,
        `driver_acc_m_s2`, `driver_disp_m`, and the arrays `arm_angle_rad`, `pad_force_n`,
        `gas_gauge_pressure_pa`, `spring_torque_n_m`, `ground_m`.

        Raises InputError for a bad step or input (the simulator stays where it was) and
        SimulationError when the motion breaks the model (the simulator stops).
        """
        h = _inputs.number(h_s, "h_s")
        if h is None:
            raise InputError("h_s: expected a number of seconds")
        v = _inputs.number(speed_m_s, "speed_m_s")
        if v is None:
            v = self._sim.outputs()["speed_m_s"]
        ground = None if ground_m is None else _inputs.samples(ground_m, "ground_m")
        return self._sim.step(h, v, ground)

    def __repr__(self) -> str:
        o = self._sim.outputs()
        return (
            f"<trackride.Simulator at t = {o['t_s']:.4f} s, {o['speed_m_s']:.2f} m/s, "
            f"{len(self.stations)} stations>"
        )
