#!/bin/bash
# One shard of a sample collection per task of a Slurm job array
# (docs/cluster.md). Every task runs the same sweep with --shard K/N, K its
# array index; `foothold merge` of the parts gives the file one machine
# would have written. --resume makes a resubmitted (preempted, timed-out,
# cancelled) task continue its journal; on a first run it starts afresh.
#
#   mkdir -p logs
#   sbatch --array=1-10 scripts/slurm/collect.sbatch
#
# The sweep is set through the environment (sbatch passes it on):
#   FOOTHOLD_STRATEGY  random | primitives | families   (default primitives)
#   FOOTHOLD_TRIALS    trials of the whole sweep         (default 2240)
#   FOOTHOLD_SEED      the sweep's seed                  (default 42)
#   FOOTHOLD_SHARDS    N, the array's size               (default 10)
#   FOOTHOLD_PARTS     directory of the parts            (default parts)
#   FOOTHOLD           the foothold program              (default foothold on PATH)
#SBATCH --job-name=foothold-collect
#SBATCH --array=1-10
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --output=logs/%x-%a.out
set -euo pipefail
strategy=${FOOTHOLD_STRATEGY:-primitives}
parts=${FOOTHOLD_PARTS:-parts}
mkdir -p "$parts"
exec "${FOOTHOLD:-foothold}" collect --strategy "$strategy" \
  --trials "${FOOTHOLD_TRIALS:-2240}" --seed "${FOOTHOLD_SEED:-42}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${FOOTHOLD_SHARDS:-10}" --resume \
  --out "$parts/$strategy-${SLURM_ARRAY_TASK_ID}.csv"
