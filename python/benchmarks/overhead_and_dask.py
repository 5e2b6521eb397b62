"""Speed of the Python package against the library and the command line (docs/PERFORMANCE.md):

1. Python overhead of `trackride.simulate` on the 40 s paper case (the calibrated case A):
   the call's wall time against the time spent inside the library (`Run.engine_time_s`:
   loading, statics, terrain, integration, comfort, summary; the GIL released), median of
   REPEATS calls, series kept (the full 80-column time series as NumPy arrays).
2. Two Python threads calling `simulate` at once against one after the other (the GIL is
   released, so they overlap).
3. A sweep of CASES cases (40 s each) on a two-worker Dask LocalCluster (processes) against
   `trackride sweep --threads 2` of the same study, interleaved, median of ROUNDS; the two
   results are checked byte-identical.

    python python/benchmarks/overhead_and_dask.py [--cases 200] [--rounds 3] [--repeats 15]

The command line is TRACKRIDE_BIN, else the repository's target/ci/trackride.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import trackride

REPO = Path(__file__).resolve().parents[2]
CASE_A = str(REPO / "examples" / "paper-calibrated-case-a.toml")


def overhead(repeats):
    trackride.simulate(CASE_A)  # warm: FFT plans, page cache
    walls, engines = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        run = trackride.simulate(CASE_A)
        walls.append(time.perf_counter() - t)
        engines.append(run.engine_time_s)
    over = [(w - e) / e for w, e in zip(walls, engines)]
    print(f"simulate, 40 s case A, {len(run.series)} series of {len(run.series['t'])} samples, {repeats} calls:")
    print(f"  wall per call: median {statistics.median(walls) * 1e3:.1f} ms (min {min(walls) * 1e3:.1f})")
    print(f"  inside the library: median {statistics.median(engines) * 1e3:.1f} ms")
    print(f"  Python overhead: median {statistics.median(over) * 100:.2f} % (max {max(over) * 100:.2f} %), "
          f"{statistics.median([w - e for w, e in zip(walls, engines)]) * 1e3:.2f} ms a call")


def threads(calls=8):
    def work(n):
        for _ in range(n):
            trackride.simulate(CASE_A, series=False)

    t = time.perf_counter()
    work(calls)
    serial = time.perf_counter() - t
    ts = [threading.Thread(target=work, args=(calls // 2,)) for _ in range(2)]
    t = time.perf_counter()
    for x in ts:
        x.start()
    for x in ts:
        x.join()
    two = time.perf_counter() - t
    print(f"{calls} simulate calls: one thread {serial:.2f} s, two threads {two:.2f} s: {serial / two:.2f}x")


STUDY = """name = "bench-{cases}"
scenario = "{scenario}"
seeds = [1]

[[parameter]]
path = "speed_kmh"
range = {{ from = 20.0, to = 40.0, steps = {cases} }}
"""


def dask_against_cli(cases, rounds):
    from dask.distributed import Client, LocalCluster

    cli = os.environ.get("TRACKRIDE_BIN") or str(REPO / "target" / "ci" / "trackride")
    tmp = Path(tempfile.mkdtemp(prefix="trackride-bench-"))
    study = tmp / "study.toml"
    study.write_text(STUDY.format(cases=cases, scenario=CASE_A))
    t = time.perf_counter()
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                           host="127.0.0.1")
    client = Client(cluster)
    start = time.perf_counter() - t
    t_cli, t_dask = [], []
    for r in range(rounds):
        a, b = tmp / f"cli-{r}", tmp / f"dask-{r}"
        t = time.perf_counter()
        subprocess.run([cli, "sweep", str(study), "--out", str(a), "--threads", "2", "--no-charts"],
                       check=True, capture_output=True)
        t_cli.append(time.perf_counter() - t)
        t = time.perf_counter()
        trackride.sweep(str(study), out=str(b), client=client, charts=False)
        t_dask.append(time.perf_counter() - t)
        for name in ("results.jsonl", "results.csv", "cases.csv"):
            assert (a / name).read_bytes() == (b / name).read_bytes(), name
    client.close()
    cluster.close()
    c, d = statistics.median(t_cli), statistics.median(t_dask)
    print(f"sweep of {cases} cases × 40 s ({rounds} rounds, interleaved; LocalCluster start {start:.1f} s, not counted):")
    print(f"  trackride sweep --threads 2: {c:.2f} s ({cases / c:.1f} runs/s)  [{', '.join(f'{x:.2f}' for x in t_cli)}]")
    print(f"  Dask, 2 worker processes:    {d:.2f} s ({cases / d:.1f} runs/s)  [{', '.join(f'{x:.2f}' for x in t_dask)}]")
    print(f"  Dask throughput: {100 * c / d:.0f} % of the command line's; files byte-identical")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--repeats", type=int, default=15)
    a = ap.parse_args()
    print(f"{os.cpu_count()} CPUs, Python {sys.version.split()[0]}, trackride {trackride.__version__}")
    overhead(a.repeats)
    threads()
    dask_against_cli(a.cases, a.rounds)


if __name__ == "__main__":
    main()
