#!/usr/bin/env bash
# Joins the shards that examples/cluster/sweep-array.sh wrote under OUT into OUT itself:
# results.jsonl, results.csv, cases.csv, study.json and the charts, byte for byte those of an
# unsharded `trackride sweep` (docs/CLUSTER.md). Refuses shards of different studies or base
# files, a shard given twice and a missing or unfinished shard.
#
#   sbatch --dependency=afterok:$jid examples/cluster/merge.sh out/pressure-speed
#SBATCH --job-name=trackride-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:20:00
#SBATCH --output=slurm-%j-merge.out
set -euo pipefail

out=${1:?usage: merge.sh OUT_DIR [trackride merge options, e.g. --report]}
shift
trackride=${TRACKRIDE:-trackride}
shopt -s nullglob
shards=("$out"/shard-*-of-*)
if [ ${#shards[@]} -eq 0 ]; then
    echo "error: no shard directories (shard-i-of-N) in $out" >&2
    exit 1
fi
exec "$trackride" merge "${shards[@]}" --out "$out" "$@"
