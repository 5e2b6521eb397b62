# %% [markdown]
# # trackride from Python: the paper's case A, its driver PSD, and a small sweep on Dask
#
# Run as a script (`python python/examples/paper_case.py` from the repository), or cell by
# cell in an editor that reads `# %%` cells. Needs `pip install ./python matplotlib
# "dask[distributed]"`. Writes its figures and the sweep into `out/python-example/`.
#
# Dask starts its worker processes by re-importing this file, so the work sits in functions
# and runs under `if __name__ == "__main__"` (in a notebook, call the functions in cells).

# %%
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt
import numpy as np

import trackride

REPO = Path(__file__).resolve().parents[2]
OUT = Path("out/python-example")


# %% [markdown]
# ## The paper's case A (85/75 bar, 35 km/h, 40 s) on the road calibrated to its Table 2


# %%
def paper_case() -> trackride.Run:
    run = trackride.simulate(str(REPO / "examples/paper-calibrated-case-a.toml"))
    s = run.summary
    print(run)
    print(
        f"driver acceleration: peak {s['driver_acc_peak_g']:.3f} g, "
        f"RMS {s['driver_acc_rms_g']:.3f} g (the paper's Table 2: 0.19 g RMS)"
    )
    print(f"ISO 2631-1 weighted RMS a_w = {s['comfort']['aw_wk']:.3f} m/s²: {s['comfort']['comfort']}")
    return run


# %% [markdown]
# ## The driver's acceleration PSD over the statistics window (Welch: Hann, 50 % overlap)


# %%
def driver_psd(run: trackride.Run, segment: int = 4096) -> Path:
    t = run.series["t"]
    fs = 1.0 / (t[1] - t[0])
    x = run.series["driver_acc"][t >= run.summary["statistics_from_s"]]
    hann = np.hanning(segment)
    spectra = [
        np.abs(np.fft.rfft((x[i : i + segment] - x[i : i + segment].mean()) * hann)) ** 2
        for i in range(0, len(x) - segment + 1, segment // 2)
    ]
    psd = 2.0 * np.mean(spectra, axis=0) / (fs * np.sum(hann**2))
    f = np.fft.rfftfreq(segment, 1.0 / fs)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.loglog(f[1:], psd[1:])
    ax.set_xlim(0.2, 80)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("driver acceleration PSD ((m/s²)²/Hz)")
    ax.set_title("Case A on the calibrated road, 35 km/h")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    path = OUT / "driver-psd.png"
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")
    return path


# %% [markdown]
# ## A small sweep on a Dask LocalCluster: both pressure sets at five speeds, three seeds
# (the shipped `examples/study-pressure-speed.toml`, 30 runs of 40 s)


# %%
def small_sweep() -> Path:
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            rows = trackride.sweep(
                str(REPO / "examples/study-pressure-speed.toml"),
                out=str(OUT / "pressure-speed"),
                client=client,
            )
    by_set: dict = {}
    for r in rows:
        speed = float(r["parameters"]["speed_kmh"])
        by_set.setdefault(r["parameters"]["pressure set"], {}).setdefault(speed, []).append(
            r["metrics"]["driver_acc_rms_g"]
        )
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, speeds in sorted(by_set.items()):
        v = sorted(speeds)
        ax.errorbar(
            v,
            [np.mean(speeds[x]) for x in v],
            yerr=[np.std(speeds[x], ddof=1) for x in v],
            marker="o",
            capsize=3,
            label=f"pressure set {label}",
        )
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("driver acceleration RMS (g)")
    ax.legend()
    fig.tight_layout()
    path = OUT / "sweep-driver-rms.png"
    fig.savefig(path, dpi=120)
    print(f"{len(rows)} runs in {OUT / 'pressure-speed'}; wrote {path}")
    return path


# %%
if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    driver_psd(paper_case())
    small_sweep()
