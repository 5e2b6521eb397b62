#!/usr/bin/env python3
"""Compares the peer's driver acceleration with trackride's timeseries.csv (or another peer
result) on the same output times: the RMS and the largest difference, both absolute (m/s^2)
and relative to the reference's RMS.

    python3 bench/peer/compare.py result.csv out/run/timeseries.csv [--from 2.0]
"""

import argparse
import csv
import json

import numpy as np


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    t_col = head.index("t_s") if "t_s" in head else head.index("t")
    a_col = head.index("driver_acc_m_s2") if "driver_acc_m_s2" in head else head.index("driver_acc")
    data = np.array([[float(r[t_col]), float(r[a_col])] for r in rows[1:]])
    return data[:, 0], data[:, 1]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("result")
    p.add_argument("reference")
    p.add_argument("--from", dest="start", type=float, default=0.0, help="compare from this time, s")
    a = p.parse_args()
    t1, a1 = read(a.result)
    t2, a2 = read(a.reference)
    if t1.size != t2.size or np.max(np.abs(t1 - t2)) > 1e-9:
        raise SystemExit("the two files have different output times")
    keep = t1 >= a.start
    d = a1[keep] - a2[keep]
    ref_rms = float(np.sqrt(np.mean(a2[keep] ** 2)))
    out = {
        "samples": int(keep.sum()),
        "reference_rms_m_s2": ref_rms,
        "reference_peak_m_s2": float(np.max(np.abs(a2[keep]))),
        "rms_difference_m_s2": float(np.sqrt(np.mean(d**2))),
        "max_difference_m_s2": float(np.max(np.abs(d))),
        "relative_rms_difference": float(np.sqrt(np.mean(d**2)) / ref_rms),
        "relative_max_difference": float(np.max(np.abs(d)) / ref_rms),
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
