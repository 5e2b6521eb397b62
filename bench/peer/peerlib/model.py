"""The equations of motion of MODEL.md sections 2-4, vectorised over the stations.

Degrees of freedom (deviations from static equilibrium): X bounce of the CG (m, up),
theta pitch (rad, nose down), phi roll (rad, left up), psi_k arm rotation (rad, bump) for
every station in the case's order. State y = [X, theta, phi, psi_1..psi_K, then their rates].

The paper's force balances give A(q) q'' = f(t, q, q') with A dense in its first three rows
and columns and diagonal in the arm block: each arm row is solved for psi_k'' in terms of
the hull accelerations and substituted into the hull rows (a Schur complement on the 3x3
hull block), then psi'' follows.
"""

from __future__ import annotations

import numpy as np

from .case import Case, stop_torque, stroke_and_arm


# Trial stages of a step that the error control is about to reject can compress a unit
# past its gas volume; the volume is floored at this fraction of V_c there, so that the
# pressure stays finite and the step is rejected. A step that is accepted with a volume at
# or below zero ends the run (the event in run.py).
VOLUME_FLOOR = 1e-6


class Model:
    """Precomputed station constants and the acceleration function."""

    def __init__(self, case: Case):
        st = case.st
        self.case = case
        self.k = case.stations
        self.dof = 3 + self.k
        self.m = st["unsprung_mass_kg"]
        self.arm = st["arm_length_m"]
        self.kt = st["pad_stiffness_n_per_m"]
        self.rho = st["static_arm_angle_rad"]
        self.load = st["static_load_n"]
        self.b = st["lateral_offset_m"]
        self.d = st["pivot_below_cg_m"]
        self.ahead = st["pivot_from_rear_m"] - case.cg_from_rear  # l_i - l_CG
        self.cos_rho_l = self.arm * np.cos(self.rho)
        self.area = st["piston_area_m2"]
        self.vc = st["gas_volume_full_rebound_m3"]
        self.v_static = st["static_gas_volume_m3"]
        self.patm = st["atmospheric_pressure_pa"]
        self.p_static_abs = st["static_gas_pressure_pa"] + self.patm
        self.n_ride = st["n_ride"]
        self.damper = st["damper_n_s_per_m"]
        self.net_static = self.load - self.m * case.gravity  # N_k - m g
        self.inertia = np.diag([case.hull_mass, case.pitch_inertia, case.roll_inertia])
        self.lift_off = case.lift_off

    def gas_volume_fraction(self, y: np.ndarray) -> np.ndarray:
        """V / V_c of every unit at state y (zero or below: the gas is exhausted)."""
        stroke, _ = stroke_and_arm(self.case, self.rho + y[3 : self.dof])
        return (self.vc - self.area * stroke) / self.vc

    def accelerations(self, y: np.ndarray, road: np.ndarray, arm_torque=0.0) -> np.ndarray:
        """q'' (3 + K) at state y with the ground heights `road` under the wheels (m).
        `arm_torque` (N m per station, +gamma sense, between arm and hull like the stops) is
        an extra input for linearisations; 0 in a ride run."""
        k, dof = self.k, self.dof
        x, theta, phi = y[0], y[1], y[2]
        thetad = y[dof + 1]
        psi = y[3:dof]
        psid = y[dof + 3 : 2 * dof]
        m, arm = self.m, self.arm

        gamma = self.rho + psi
        s = arm * np.sin(gamma)
        c = arm * np.cos(gamma)
        dist = self.ahead - s  # D_k, wheel centre ahead of the CG
        x_w = x - dist * theta + self.b * phi  # hull point above the wheel
        x_psi = self.cos_rho_l - c  # wheel rise relative to the hull
        pad = self.kt * (x_w + x_psi - road)  # F_k, less ground force when positive
        if self.lift_off:
            pad = np.minimum(pad, self.load)

        # hydro-gas unit: ride law about the static state, torque about the pivot
        stroke, moment_arm = stroke_and_arm(self.case, gamma)
        volume = np.maximum(self.vc - self.area * stroke, VOLUME_FLOOR * self.vc)
        p_abs = self.p_static_abs * (self.v_static / volume) ** self.n_ride
        gas = (p_abs - self.patm) * self.area * moment_arm
        t_static = self.net_static * s  # T_st,k(gamma) = (N_k - m g) L sin gamma
        damping = self.damper * moment_arm * moment_arm * psid
        arm_load = gas - t_static + damping + pad * s - stop_torque(self.case, gamma) - arm_torque

        # X_w'' = e.u + C theta psi'' + g,  a = X_w'' + X_psi'',  u = [X'', theta'', phi'']
        e = np.vstack((np.ones(k), -dist, self.b))
        g = 2.0 * c * psid * thetad - s * psid * psid * theta
        a0 = g + c * psid * psid  # the velocity part of a_k
        h = c * theta + s  # coefficient of psi'' in a_k
        lever_psi = c + self.d  # L_psi, CG down to the wheel centre

        hull = self.inertia + (m * e) @ e.T
        couple = m * h * e
        couple[1] += m * lever_psi * c  # pitch: m Y_psi'' L_psi, Y_psi'' = C psi'' - S psi'^2
        rhs = -((m * a0 + pad) * e).sum(axis=1)
        rhs[1] += (m * lever_psi * s * psid * psid).sum()

        # arm k: m (L^2 + S C theta) psi'' + m S e.u = -(m S g + arm load)
        diag = m * (arm * arm + s * c * theta)
        row = m * s * e
        f = -(m * s * g + arm_load)
        reduced = hull - (couple / diag) @ row.T
        u = np.linalg.solve(reduced, rhs - couple @ (f / diag))
        psidd = (f - row.T @ u) / diag
        out = np.empty(dof)
        out[:3] = u
        out[3:] = psidd
        return out

    def driver_acceleration(self, qdd: np.ndarray) -> float:
        """a_d = X'' - x_d theta'' + y_d phi'' (m/s^2), MODEL.md section 7."""
        return float(qdd[0] - self.case.driver_x * qdd[1] + self.case.driver_y * qdd[2])
