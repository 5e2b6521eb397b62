"""Reference values for the quarter-car LQR tests (tests/riccati.rs), from SciPy.

Run: python3 quarter_car.py   (numpy, scipy). Prints Rust constants.
Quarter car with an ideal actuator between body and wheel (force u, N, up on the body):
state x = [zs - zu (m), zs' (m/s), zu - zr (m), zu' (m/s)].
"""
import numpy as np
import scipy
from scipy.linalg import solve_continuous_are

ms, mu, ks, cs, kt = 250.0, 35.0, 16000.0, 1000.0, 160000.0
A = np.array([
    [0.0, 1.0, 0.0, -1.0],
    [-ks / ms, -cs / ms, 0.0, cs / ms],
    [0.0, 0.0, 0.0, 1.0],
    [ks / mu, cs / mu, -kt / mu, -cs / mu],
])
B = np.array([[0.0], [1.0 / ms], [0.0], [-1.0 / mu]])

# body acceleration zs'' = c x + d u, weighted with travel and tyre deflection: cross term
c = np.array([[-ks / ms, -cs / ms, 0.0, cs / ms]])
d = np.array([[1.0 / ms]])
Q1 = c.T @ c + np.diag([1e4, 0.0, 1e5, 0.0])
N1 = c.T @ d
R1 = d.T @ d + np.array([[1e-6]])
# diagonal weights, no cross term
Q2 = np.diag([1e4, 10.0, 1e5, 1.0])
R2 = np.array([[1e-6]])


def show(name, m):
    rows = ", ".join(repr(float(v)) for v in np.asarray(m).ravel())
    print(f"const {name}: [f64; {np.asarray(m).size}] = [{rows}];")


print(f"// scipy {scipy.__version__}, numpy {np.__version__}")
for tag, Q, R, N in [("CROSS", Q1, R1, N1), ("DIAG", Q2, R2, None)]:
    X = solve_continuous_are(A, B, Q, R, s=N)
    K = np.linalg.solve(R, B.T @ X + (0 if N is None else N.T))
    ev = np.linalg.eigvals(A - B @ K)
    ev = sorted(ev, key=lambda z: (abs(z), z.imag))
    show(f"{tag}_X", X)
    show(f"{tag}_K", K)
    show(f"{tag}_EIG_RE", [z.real for z in ev])
    show(f"{tag}_EIG_IM", [z.imag for z in ev])
