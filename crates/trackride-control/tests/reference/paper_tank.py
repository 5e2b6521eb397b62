"""Reference for tests/riccati.rs: the paper tank (case A) linearised about its statics by
the SciPy peer (bench/peer), 34 states [X, theta, phi, psi_1..14, rates], 14 inputs (a
torque on each arm, N m), cost = driver acceleration^2 (with its feedthrough: a cross term)
+ 1e2 per rad^2/m^2 on positions + 1e-2 on rates, R = D'D + 1e-10 I. Solved by SciPy's
solve_continuous_are. Run from the repository root: python3 crates/trackride-control/tests/reference/paper_tank.py
"""
import os
import sys

import numpy as np
import scipy
from scipy.linalg import solve_continuous_are

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "bench", "peer"))
from peerlib import case as case_file  # noqa: E402
from peerlib.model import Model  # noqa: E402

case = case_file.load(os.path.join(ROOT, "bench", "peer", "cases", "paper-case-a.json"))
model = Model(case)
dof, k = model.dof, case.stations
n = 2 * dof
road = np.zeros(k)


def f(y, u):
    dy = np.empty_like(y)
    dy[:dof] = y[dof:]
    dy[dof:] = model.accelerations(y, road, u)
    return dy


a = np.zeros((n, n))
b = np.zeros((n, k))
for j in range(n):
    e = np.zeros(n)
    e[j] = 1e-7
    a[:, j] = (f(e, 0.0) - f(-e, 0.0)) / 2e-7
for j in range(k):
    e = np.zeros(k)
    e[j] = 1.0
    b[:, j] = (f(np.zeros(n), e) - f(np.zeros(n), -e)) / 2.0
driver = np.array([1.0, -case.driver_x, case.driver_y])
c = a[dof : dof + 3].T @ driver
d = b[dof : dof + 3].T @ driver
q = np.outer(c, c) + np.diag(np.r_[np.full(dof, 1e2), np.full(dof, 1e-2)])
q = (q + q.T) / 2
nn = np.outer(c, d)
r = np.outer(d, d) + 1e-10 * np.eye(k)
r = (r + r.T) / 2
x = solve_continuous_are(a, b, q, r, s=nn)
gain = np.linalg.solve(r, b.T @ x + nn.T)
out = os.path.join(os.path.dirname(__file__), "paper_tank")
os.makedirs(out, exist_ok=True)
for name, m in [("a", a), ("b", b), ("q", q), ("r", r), ("n", nn), ("x", x), ("k", gain)]:
    np.savetxt(os.path.join(out, f"{name}.csv"), m, delimiter=",", fmt="%.17e",
               header=f"scipy {scipy.__version__}, numpy {np.__version__}")
