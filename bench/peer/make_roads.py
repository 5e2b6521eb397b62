"""Validation roads for the peer (README.md): flat 25 m, blended over 10 m into (1) sines
of 5 and 4 cm, 8 and 5.5 m wavelengths, or (2) first-order filtered noise (a = 0.404 1/m,
sigma 6 cm, seed 7), on a 0.05 m grid to 200 m. Writes road_sine.csv and road_random.csv
into the directory given (default: the current one)."""
import os, sys
import numpy as np
out = sys.argv[1] if len(sys.argv) > 1 else "."
s = np.arange(0, 200.0001, 0.05)
w = np.clip((s - 25.0) / 10.0, 0, 1)
left = 0.05 * w * np.sin(2 * np.pi * (s - 25.0) / 8.0)
right = 0.04 * w * np.sin(2 * np.pi * (s - 25.0) / 5.5 + 1.0)
def write(path, l, r):
    with open(path, "w") as f:
        f.write("distance_m,left_m,right_m\n")
        for a, b, c in zip(s.tolist(), l.tolist(), r.tolist()):
            f.write(f"{a!r},{b!r},{c!r}\n")
write(os.path.join(out, "road_sine.csv"), left, right)
# random: shaping-filter-like first-order noise, seeded, 0.05 m grid, flat 25 m then blended
rng = np.random.default_rng(7)
a, sig = 0.404, 0.06
z = np.zeros((2, s.size))
for j in range(1, s.size):
    z[:, j] = np.exp(-a * 0.05) * z[:, j - 1] + sig * np.sqrt(1 - np.exp(-2 * a * 0.05)) * rng.standard_normal(2)
write(os.path.join(out, "road_random.csv"), w * z[0], w * z[1])
