#!/usr/bin/env python3
"""SciPy peer of trackride's ride model: integrates the case over the profile and writes the
driver's vertical acceleration at the output times. Interface and schema: README.md.

    python3 bench/peer/peer.py --input case.json --profile road.csv \
        --rtol 1e-3 --atol 1e-4 --out result.csv

Writes result.csv (t_s, driver_acc_m_s2) and result.json (wall time of the integration,
evaluations, settings), and prints the latter on stdout. Exit status 1 on any error, with
the file, field and reason on stderr; no output file is left half-written.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy  # noqa: E402
import scipy  # noqa: E402

from peerlib import case as case_file  # noqa: E402
from peerlib import road as road_file  # noqa: E402
from peerlib.errors import PeerError  # noqa: E402
from peerlib.run import METHODS, simulate  # noqa: E402

RESULT_SCHEMA = "trackride-peer-result/1"


def tolerance(flag: str, text: str, lo: float, hi: float) -> float:
    try:
        v = float(text)
    except ValueError:
        raise PeerError(f"{flag}: `{text}` is not a number") from None
    if not (math.isfinite(v) and lo <= v <= hi):
        raise PeerError(f"{flag}: {text} is outside [{lo}, {hi}]")
    return v


def write_atomic(path: str, text: str) -> None:
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".peer-", dir=directory)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--input", required=True, help="case file (JSON, schema trackride-peer-case/1)")
    p.add_argument("--profile", required=True, help="road CSV: distance_m,left_m,right_m")
    p.add_argument("--rtol", default="1e-3", help="relative tolerance of solve_ivp [1e-3]")
    p.add_argument("--atol", default="1e-4", help="absolute tolerance of solve_ivp, state units [1e-4]")
    p.add_argument("--method", default="RK45", choices=METHODS, help="solve_ivp method [RK45]")
    p.add_argument("--max-step", default="inf", help="largest step, s [no limit]")
    p.add_argument("--out", required=True, help="result CSV; the summary goes beside it as .json")
    a = p.parse_args(argv)
    try:
        rtol = tolerance("--rtol", a.rtol, 1e-13, 0.1)
        atol = tolerance("--atol", a.atol, 1e-15, 1.0)
        max_step = math.inf if a.max_step == "inf" else tolerance("--max-step", a.max_step, 1e-7, 3600.0)
        if not a.out.endswith(".csv"):
            raise PeerError(f"--out: `{a.out}` must end in .csv")
        case = case_file.load(a.input)
        road = road_file.load(a.profile)
        result = simulate(case, road, rtol, atol, a.method, max_step)
        rows = ["t_s,driver_acc_m_s2"]
        rows += [f"{t!r},{v!r}" for t, v in zip(result.t.tolist(), result.driver_acc.tolist())]
        summary = {
            "schema": RESULT_SCHEMA,
            "case": case.name,
            "method": a.method,
            "rtol": rtol,
            "atol": atol,
            "max_step_s": None if math.isinf(max_step) else max_step,
            "samples": int(result.t.size),
            "wall_time_s": result.wall_time_s,
            "output_pass_time_s": result.output_pass_s,
            "rhs_evaluations": result.rhs_evaluations,
            "python": platform.python_version(),
            "numpy": numpy.__version__,
            "scipy": scipy.__version__,
        }
        text = json.dumps(summary, indent=2) + "\n"
        write_atomic(a.out, "\n".join(rows) + "\n")
        write_atomic(a.out[: -len(".csv")] + ".json", text)
    except PeerError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"error: {e.filename}: {e.strerror}", file=sys.stderr)
        return 1
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
