#!/usr/bin/env bash
# Slurm job array: one shard of a pararoll ensemble per array task, then a dependent merge.
#
#   sbatch --array=0-$((SHARDS-1)) --export=ALL,CONFIG=ensemble.toml,SHARDS=16,OUT=results \
#          deploy/slurm/pararoll-shards.sbatch
#   sbatch --dependency=afterok:<array job id> --export=ALL,OUT=results,MERGE=1 \
#          deploy/slurm/pararoll-shards.sbatch
#
# Every shard runs realisations I, I+N, …; the merged summary equals a single-machine run with
# the same seed byte for byte (tested in crates/cli/tests/shard_cli.rs).
#SBATCH --job-name=pararoll
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=pararoll-%A_%a.log
set -euo pipefail
: "${OUT:?set OUT to a shared directory}"
mkdir -p "$OUT"
if [[ "${MERGE:-0}" == "1" ]]; then
    pararoll merge "$OUT"/part-*.json > "$OUT/summary.json"
    exit 0
fi
: "${CONFIG:?set CONFIG to the simulation TOML}"
: "${SHARDS:?set SHARDS to the array size}"
I="${SLURM_ARRAY_TASK_ID:?run as an array job}"
RAYON_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}" \
    pararoll simulate --config "$CONFIG" --shard "$I/$SHARDS" > "$OUT/part-$I.json.tmp"
mv "$OUT/part-$I.json.tmp" "$OUT/part-$I.json"
