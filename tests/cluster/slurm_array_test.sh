#!/usr/bin/env bash
# The cluster path of docs/cluster.md on a real Slurm: a one-machine cluster
# (scripts/slurm/local-cluster) runs scripts/slurm/collect.sbatch, the
# documented job array, for a 4-shard primitive collection; one task is
# cancelled mid-run with scancel and resubmitted (it resumes its journal);
# the merge runs as a dependent job; the merged file and its sidecar must be
# byte-identical to one `foothold collect` on one machine.
# Usage: slurm_array_test.sh FOOTHOLD_PROGRAM SOURCE_DIR
set -euo pipefail
foothold=$1
root=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/foothold-slurm-XXXXXX")
cluster=$work/cluster
cleanup() {
  if [ -n "${SLURM_CONF:-}" ]; then scancel --quiet --user="$(id -un)" 2>/dev/null || true; fi
  "$root/scripts/slurm/local-cluster" stop "$cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/logs/*.out "$cluster"/slurmctld.log; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 15 "$log" >&2; }
  done
  exit 1
}
# wait_for SECONDS DESCRIPTION COMMAND...: polls COMMAND every 0.1 s.
wait_for() {
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || fail "timed out after ${seconds} s waiting for $what"
    sleep 0.1
  done
}
job_ended() { [ -z "$(squeue -h -j "$1" 2>/dev/null)" ]; }

conf=$("$root/scripts/slurm/local-cluster" start "$cluster" 2)
export "${conf?}"

cd "$work"
mkdir logs
export FOOTHOLD=$foothold FOOTHOLD_STRATEGY=primitives FOOTHOLD_TRIALS=240 FOOTHOLD_SEED=7 \
  FOOTHOLD_SHARDS=4 FOOTHOLD_PARTS=parts
# One CPU per task: two tasks at a time on the 2-CPU node.
array=$(sbatch --parsable --array=1-4 --cpus-per-task=1 "$root/scripts/slurm/collect.sbatch")
echo "submitted array $array"

# Task 2 mid-run: its journal holds a finished trial, its part is not written.
journal=parts/primitives-2.csv.journal
journaled() { [ -f "$journal" ] && grep -q '^#trial ' "$journal"; }
wait_for 120 "task 2 to journal a trial" journaled
[ ! -f parts/primitives-2.csv ] || fail "task 2 finished before it could be cancelled"
scancel "${array}_2"
echo "cancelled ${array}_2 after $(grep -c '^#trial ' "$journal") trials"
wait_for 300 "the array to end" job_ended "$array"
[ ! -f parts/primitives-2.csv ] || fail "the cancelled task wrote its part"
[ -f "$journal" ] || fail "the cancelled task left no journal"
for k in 1 3 4; do [ -f "parts/primitives-$k.csv" ] || fail "task $k wrote no part"; done

# Resubmitted as documented: the same script, which resumes the journal;
# the merge runs once it has succeeded.
resubmitted=$(sbatch --parsable --array=2 --cpus-per-task=1 \
  --output=logs/%x-%a-resubmitted.out "$root/scripts/slurm/collect.sbatch")
merge=$(sbatch --parsable --dependency=afterok:"$resubmitted" --output=logs/merge.out \
  --wrap "'$foothold' merge parts/primitives-*.csv --out primitives.csv")
wait_for 300 "the merge" job_ended "$merge"
grep -Eq '\(([1-9][0-9]*) resumed' logs/foothold-collect-2-resubmitted.out ||
  fail "the resubmitted task did not resume its journal"
[ ! -f "$journal" ] || fail "the resumed task left its journal"
[ -f primitives.csv ] || fail "the dependent merge wrote no file"

"$foothold" collect --strategy primitives --trials 240 --seed 7 --jobs 2 --out one.csv >/dev/null
cmp primitives.csv one.csv || fail "the merged samples differ from one machine's"
cmp primitives.csv.json one.csv.json || fail "the merged sidecar differs from one machine's"
echo "merged $(($(wc -l <primitives.csv) - 1)) samples: byte-identical to one machine's collect"
