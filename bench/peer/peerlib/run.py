"""Integration over the road with scipy.integrate.solve_ivp and the timed result."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from .case import Case
from .errors import PeerError
from .model import Model
from .road import Road

METHODS = ("RK45", "DOP853")


@dataclass
class Result:
    t: np.ndarray  # output times, s
    y: np.ndarray  # states at the output times, (2 dof, samples)
    qdd: np.ndarray  # accelerations at the output times, (dof, samples)
    driver_acc: np.ndarray  # m/s^2
    wall_time_s: float  # solve_ivp alone
    output_pass_s: float  # the accelerations at the output times, after solve_ivp
    rhs_evaluations: int


def output_times(duration_s: float, rate_hz: float) -> np.ndarray:
    """round(duration * rate) + 1 samples at i / rate (trackride's output grid)."""
    count = int(round(duration_s * rate_hz)) + 1
    return np.arange(count) / rate_hz


def simulate(case: Case, road: Road, rtol: float, atol: float, method: str = "RK45", max_step: float = math.inf) -> Result:
    if method not in METHODS:
        raise PeerError(f"--method: must be one of {', '.join(METHODS)}")
    model = Model(case)
    delay = case.st["delay_m"]
    track = case.track
    speed = case.speed
    needed = speed * case.duration
    if needed > road.length * (1 + 1e-9):
        raise PeerError(f"the profile ends at {road.length} m but the leading wheel travels {needed} m")

    def ground(t: float) -> np.ndarray:
        return road.heights(speed * t - delay, track)

    dof = model.dof

    def rhs(t, y):
        dy = np.empty_like(y)
        dy[:dof] = y[dof:]
        dy[dof:] = model.accelerations(y, ground(t))
        return dy

    def exhausted(t, y):
        return float(np.min(model.gas_volume_fraction(y)))

    exhausted.terminal = True
    exhausted.direction = -1

    t_out = output_times(case.duration, case.output_rate)
    y0 = np.zeros(2 * dof)
    start = time.perf_counter()
    sol = solve_ivp(
        rhs, (0.0, t_out[-1]), y0, method=method, t_eval=t_out, rtol=rtol, atol=atol, max_step=max_step, events=exhausted
    )
    wall = time.perf_counter() - start
    if sol.status == 1:
        t_end = float(sol.t_events[0][0])
        i = int(np.argmin(model.gas_volume_fraction(sol.y_events[0][0])))
        raise PeerError(f"station {case.index[i]} on the {case.side[i]} side: the gas volume reached zero at t = {t_end} s")
    if sol.status != 0:
        raise PeerError(f"solve_ivp ({method}) failed: {sol.message}")
    start = time.perf_counter()
    qdd = np.empty((dof, t_out.size))
    for j, t in enumerate(sol.t):
        qdd[:, j] = model.accelerations(sol.y[:, j], ground(t))
    output_pass = time.perf_counter() - start
    driver = qdd[0] - case.driver_x * qdd[1] + case.driver_y * qdd[2]
    if not (np.all(np.isfinite(sol.y)) and np.all(np.isfinite(driver))):
        raise PeerError("the integration produced a non-finite state")
    return Result(sol.t, sol.y, qdd, driver, wall, output_pass, int(sol.nfev))
