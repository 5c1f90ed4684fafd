#!/usr/bin/env bash
# A sweep as a SLURM job array: one shard per array task, then a merge job that runs after every
# task succeeded. Submit from the repository root:
#   scripts/slurm_sweep.sbatch CONFIG OUT -- SWEEP-ARGS...        (submits itself; 16 shards)
#   SHARDS=64 scripts/slurm_sweep.sbatch configs/paper.yaml out/fig12 -- \
#       --grid springs.k_knee=0:100:1 --grid springs.k_hip=0:100:1
# Each task runs `jumpsim sweep --shard $SLURM_ARRAY_TASK_ID/$SHARDS --resume`, so a requeued or
# resubmitted array redoes only the shards whose results file is missing.
#SBATCH --job-name=jumpsim-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

usage() { echo "usage: $0 CONFIG OUT -- SWEEP-ARGS...   (env: SHARDS=16, JUMPSIM=build/jumpsim)" >&2; exit 2; }
[[ $# -ge 3 && "$3" == "--" ]] || usage
config=$1 out=$2
shift 3
shards=${SHARDS:-16}
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: SHARDS must be a positive whole number" >&2; exit 2; }
root=${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
bin=${JUMPSIM:-$root/build/jumpsim}
self=$root/scripts/slurm_sweep.sbatch

if [[ -z "${SLURM_JOB_ID:-}" ]]; then
  # On the login node: submit the array, then the merge depending on it.
  command -v sbatch > /dev/null || { echo "$0: sbatch not found (not a SLURM cluster?)" >&2; exit 2; }
  [[ -x "$bin" ]] || { echo "$0: no jumpsim binary at $bin (set JUMPSIM)" >&2; exit 2; }
  mkdir -p "$out"
  array=$(sbatch --parsable --array=0-$((shards - 1)) --export=ALL,SHARDS="$shards",JUMPSIM="$bin",MODE=shard \
          "$self" "$config" "$out" -- "$@")
  sbatch --parsable --dependency=afterok:"$array" --cpus-per-task=1 --job-name=jumpsim-merge \
         --export=ALL,MODE=merge,JUMPSIM="$bin" "$self" "$config" "$out" -- "$@"
  echo "submitted array $array ($shards shards) and its merge into $out/results.csv" >&2
  exit 0
fi

case "${MODE:-shard}" in
  shard)
    "$bin" sweep "$config" --quiet --resume --threads "${SLURM_CPUS_PER_TASK:-1}" \
      --shard "$SLURM_ARRAY_TASK_ID/$shards" --out "$out" "$@" ;;
  merge)
    "$bin" merge "$out" ;;
  *) echo "$0: unknown MODE '$MODE'" >&2; exit 2 ;;
esac
