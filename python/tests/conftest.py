"""Fixtures of the package's tests: the repository, the `trackride` command line to compare
against (TRACKRIDE_BIN, else the repository's target/ci, target/release or target/debug
build, else `trackride` on PATH), the plain command-line sweep of a small study, and one
two-worker Dask LocalCluster (processes) shared by the tests that need it."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
DATA = Path(__file__).resolve().parent / "data"
#: 3 cases × 4 seeds of 8 s.
STUDY = DATA / "study-small.toml"
#: The files of a sweep that are a pure function of the study.
FILES = ("results.jsonl", "results.csv", "cases.csv")


def assert_same_files(a, b):
    for name in FILES:
        assert (a / name).read_bytes() == (b / name).read_bytes(), f"{name} differs ({a} against {b})"


@pytest.fixture(scope="session")
def cli_path():
    """The trackride binary; the tests fail (not skip) when there is none."""
    candidates = [os.environ.get("TRACKRIDE_BIN")]
    candidates += [str(REPO / "target" / p / "trackride") for p in ("ci", "release", "debug")]
    candidates.append(shutil.which("trackride"))
    binary = next((c for c in candidates if c and os.access(c, os.X_OK)), None)
    if binary is None:
        pytest.fail(
            "no trackride binary to compare against: set TRACKRIDE_BIN or run "
            "`cargo build --profile ci -p trackride-cli`"
        )
    return binary


@pytest.fixture(scope="session")
def cli(cli_path):
    """`cli(ARGS...)` runs `trackride ARGS...` (failing on a non-zero exit unless check=False)."""

    def run(*args, cwd=None, check=True):
        p = subprocess.run([cli_path, *map(str, args)], cwd=cwd, capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"trackride {' '.join(map(str, args))}: {p.stderr}")
        return p

    return run


@pytest.fixture(scope="session")
def reference(cli, tmp_path_factory):
    """The plain command-line sweep of STUDY."""
    out = tmp_path_factory.mktemp("reference") / "small"
    cli("sweep", STUDY, "--out", out, "--threads", "2", "--no-charts")
    return out


@pytest.fixture(scope="session")
def cluster_client():
    """A Client of a LocalCluster of 2 worker processes, 1 thread each, on loopback."""
    from dask import distributed

    cluster = distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        host="127.0.0.1",
    )
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()
