"""Sweeps on a Dask cluster: the runs go to the workers in chunks (Dask's per-task overhead is
milliseconds, a run tens of milliseconds), each worker loads the study once and computes its
rows, and this process stores them as chunks finish, in the study's results directory as
`trackride sweep` keeps it (locked, resumable, rewritten in (case, seed) order at the end)."""

from __future__ import annotations

import json
import math
import os
from typing import Any, Callable, Dict, List, Optional

from . import _core
from ._core import InputError


def run_chunk(study_path: str, runs: List[int], identity: str, max_runs: int) -> List[str]:
    """On a worker: the rows (JSON text) of `runs` of the study, whose identity must match."""
    return _core.run_chunk(study_path, runs, identity, max_runs)


def _threads(client: Any) -> int:
    try:
        return max(1, sum(client.nthreads().values()))
    except Exception:
        raise InputError(
            f"client: expected a dask.distributed.Client, got {type(client).__name__}"
        ) from None


def sweep_on_client(
    client: Any,
    study_path: str,
    out: Optional[str],
    chunk_size: Optional[int],
    charts: bool,
    max_runs: int,
    progress: Optional[Callable[[int, int], None]],
) -> List[Dict[str, Any]]:
    from dask.distributed import as_completed

    threads = _threads(client)
    session = _core.StudySession(study_path, out, max_runs)
    try:
        todo = session.todo()
        # workers may run in other directories: they get the study by its absolute path
        where = os.path.abspath(study_path)
        size = chunk_size or max(1, math.ceil(len(todo) / (4 * threads)))
        chunks = [todo[i : i + size] for i in range(0, len(todo), size)]
        futures = [
            client.submit(run_chunk, where, c, session.identity, max_runs, pure=False)
            for c in chunks
        ]
        try:
            for future in as_completed(futures):
                session.append(future.result())
                if progress is not None:
                    progress(session.done, session.total)
        except BaseException:
            client.cancel(futures)
            raise
        return json.loads(session.finish(charts))
    finally:
        session.close()
