"""Sweeps from Python write what `trackride sweep` writes, byte for byte: on all local cores,
on a Dask LocalCluster (2 worker processes), and after the Dask sweep was killed and rerun."""

import json
import os
import signal
import subprocess
import sys
import textwrap

import pytest

import trackride
from conftest import STUDY, assert_same_files



def lines(path):
    p = path / "results.jsonl"
    return p.read_text().splitlines() if p.exists() else []


def test_a_local_sweep_writes_the_command_line_s_files(reference, tmp_path):
    rows = trackride.sweep(str(STUDY), out=str(tmp_path / "local"), threads=2, charts=False)
    assert_same_files(reference, tmp_path / "local")
    assert rows == [json.loads(l) for l in lines(reference)]
    assert len(rows) == 12 and all(r["status"] == "ok" for r in rows)


def test_a_dask_sweep_writes_the_command_line_s_files(reference, tmp_path, cluster_client):
    seen = []
    rows = trackride.sweep(
        str(STUDY),
        out=str(tmp_path / "dask"),
        client=cluster_client,
        chunk_size=5,
        charts=False,
        progress=lambda done, total: seen.append((done, total)),
    )
    assert_same_files(reference, tmp_path / "dask")
    assert [r["key"] for r in rows] == [json.loads(l)["key"] for l in lines(reference)]
    # 12 runs in chunks of 5: three chunks, stored as each finished
    assert [t for _, t in seen] == [12, 12, 12] and seen[-1][0] == 12
    assert (tmp_path / "dask" / "study.json").exists()


KILLED = textwrap.dedent(
    """
    import os, signal, sys
    from dask.distributed import Client, LocalCluster
    import trackride

    study, out, after = sys.argv[1], sys.argv[2], int(sys.argv[3])

    def progress(done, total):
        if done >= after:  # killed as it stands, with no chance to clean up
            os.kill(os.getpid(), signal.SIGKILL)

    if __name__ == "__main__":
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                               dashboard_address=None, host="127.0.0.1")
        client = Client(cluster)
        trackride.sweep(study, out=out, client=client, chunk_size=1, charts=False,
                        progress=progress)
    """
)


def test_a_killed_dask_sweep_resumes_without_duplicates(reference, tmp_path, cluster_client):
    script = tmp_path / "killed.py"
    script.write_text(KILLED)
    out = tmp_path / "killed"
    p = subprocess.Popen(
        [sys.executable, str(script), str(STUDY), str(out), "4"], start_new_session=True
    )
    try:
        code = p.wait(timeout=120)
    finally:
        # the client ran in a process group of its own (start_new_session): its
        # LocalCluster's worker processes may outlive its SIGKILL: end the whole group
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert code == -signal.SIGKILL
    kept = lines(out)
    assert 4 <= len(kept) < 12, f"{len(kept)} rows stored before the kill"
    rows = trackride.sweep(str(STUDY), out=str(out), client=cluster_client, chunk_size=2, charts=False)
    assert len(rows) == 12
    keys = [(r["key"], r["seed"]) for r in rows]
    assert len(set(keys)) == 12
    assert_same_files(reference, out)


def test_a_session_refuses_a_second_sweep_into_its_directory(tmp_path):
    from trackride import _core

    s = _core.StudySession(str(STUDY), str(tmp_path / "busy"), 10_000)
    try:
        with pytest.raises(trackride.InputError, match=r"another sweep is writing there"):
            trackride.sweep(str(STUDY), out=str(tmp_path / "busy"), charts=False)
        with pytest.raises(trackride.InputError, match=r"0 of the study's 12 runs are stored"):
            s.finish(False)
    finally:
        s.close()
