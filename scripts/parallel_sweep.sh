#!/usr/bin/env bash
# A sweep split into shards run by GNU parallel (one `jumpsim sweep --shard K/N` per job, each
# single-threaded), then merged into OUT/results.csv. Interrupted? Run it again: --resume skips the
# shards whose complete file exists.
# usage: scripts/parallel_sweep.sh CONFIG OUT SHARDS -- SWEEP-ARGS...
#   e.g. scripts/parallel_sweep.sh configs/paper.yaml out/fig12 8 -- \
#          --grid springs.k_knee=0:100:25 --grid springs.k_hip=0:100:5
# env: JUMPSIM (binary), JOBS (parallel -j, default: number of cores)
set -euo pipefail

usage() { echo "usage: $0 CONFIG OUT SHARDS -- SWEEP-ARGS..." >&2; exit 2; }
[[ $# -ge 4 && "$4" == "--" ]] || usage
config=$1 out=$2 shards=$3
shift 4
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: SHARDS must be a positive whole number" >&2; exit 2; }
command -v parallel > /dev/null || { echo "$0: GNU parallel is not installed" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${JUMPSIM:-$root/build/jumpsim}
[[ -x "$bin" ]] || { echo "$0: no jumpsim binary at $bin (set JUMPSIM)" >&2; exit 2; }

mkdir -p "$out"
seq 0 $((shards - 1)) | parallel --halt now,fail=1 -j "${JOBS:-0}" \
  "$bin" sweep "$config" --quiet --threads 1 --resume --shard {}/"$shards" --out "$out" "$@"
"$bin" merge "$out"
