"""A trackride study on a Slurm cluster through dask-jobqueue (docs/CLUSTER.md): Slurm jobs
become Dask workers, the study's runs go to them in chunks, and this process stores the rows
in OUT as they come back: the same files as `trackride sweep`, resumable.

    pip install ./python "dask[distributed]" dask-jobqueue     # on the login node, in a venv
    python examples/cluster/dask_jobqueue_sweep.py examples/study-pressure-speed.toml out/ps

Every worker must import the same trackride package and see the study's files at the same
path (a shared file system); adapt the queue, account and sizes below to your site.
"""

import sys

from dask.distributed import Client
from dask_jobqueue import SLURMCluster

import trackride


def main(study: str, out: str, jobs: int = 4) -> None:
    cluster = SLURMCluster(
        cores=8,              # worker threads per job: one run each at a time
        processes=8,          # one worker process per core (the runs release the GIL anyway)
        memory="16GB",
        walltime="02:00:00",
        job_extra_directives=["--job-name=trackride-workers"],
    )
    cluster.scale(jobs=jobs)
    with Client(cluster) as client:
        client.wait_for_workers(1)
        rows = trackride.sweep(
            study,
            out=out,
            client=client,
            progress=lambda done, total: print(f"{done}/{total} runs", flush=True),
        )
    failed = [r for r in rows if r["status"] != "ok"]
    print(f"{len(rows)} runs ({len(failed)} failed) in {out}")
    cluster.close()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
