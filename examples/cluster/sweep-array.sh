#!/usr/bin/env bash
# A trackride study as a Slurm job array: array task i of N runs shard i/N of the study's
# (case, seed) runs into OUT/shard-i-of-N (docs/CLUSTER.md). Submit with the array size you
# want, numbered from 1:
#
#   jid=$(sbatch --parsable --array=1-16 examples/cluster/sweep-array.sh \
#         examples/study-pressure-speed.toml out/pressure-speed)
#   sbatch --dependency=afterok:$jid examples/cluster/merge.sh out/pressure-speed
#
# A task that is killed or times out is resumed by resubmitting that index
# (sbatch --array=7 ...): its shard keeps every run it had stored.
#SBATCH --job-name=trackride-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

study=${1:?usage: sbatch --array=1-N sweep-array.sh STUDY.toml OUT_DIR}
out=${2:?usage: sbatch --array=1-N sweep-array.sh STUDY.toml OUT_DIR}
i=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}
n=${SLURM_ARRAY_TASK_COUNT:?not an array task: submit with sbatch --array=1-N}
trackride=${TRACKRIDE:-trackride}

exec "$trackride" sweep "$study" --shard "$i/$n" --out "$out/shard-$i-of-$n" \
    --threads "${SLURM_CPUS_PER_TASK:-1}" --no-charts
