"""The Slurm job-array scripts of docs/CLUSTER.md, run as Slurm would run them (each array
task with its SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT; bash reads #SBATCH lines as
comments), then the merge job: the files of the plain sweep, byte for byte."""

import os
import subprocess

from conftest import REPO, STUDY, assert_same_files

SCRIPTS = REPO / "examples" / "cluster"


def bash(script, *args, env):
    p = subprocess.run(["bash", str(SCRIPTS / script), *map(str, args)], env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p


def test_the_job_array_and_the_merge_give_the_plain_sweep(cli_path, reference, tmp_path):
    out = tmp_path / "small"
    for i in (3, 1, 4, 2):
        env = {**os.environ, "TRACKRIDE": cli_path, "SLURM_ARRAY_TASK_ID": str(i), "SLURM_ARRAY_TASK_COUNT": "4",
               "SLURM_CPUS_PER_TASK": "1"}
        bash("sweep-array.sh", STUDY, out, env=env)
        assert (out / f"shard-{i}-of-4" / "shard.json").exists()
    bash("merge.sh", out, "--no-charts", env={**os.environ, "TRACKRIDE": cli_path})
    assert_same_files(reference, out)


def test_the_array_script_refuses_to_run_outside_an_array(cli_path, tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
    env["TRACKRIDE"] = cli_path
    p = subprocess.run(["bash", str(SCRIPTS / "sweep-array.sh"), str(STUDY), str(tmp_path)], env=env,
                       capture_output=True, text=True)
    assert p.returncode != 0 and "sbatch --array=1-N" in p.stderr
