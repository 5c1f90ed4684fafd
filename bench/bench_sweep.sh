#!/usr/bin/env bash
# Sweep throughput and memory: runs/s at 1 and 2 threads and peak RSS (/usr/bin/time -v "Maximum
# resident set size") for sweeps of N points (default 100 and 10000). Not a test.
# usage: bench/bench_sweep.sh [POINTS...]     (env: JUMPSIM=build/jumpsim, THREADS="1 2", AXIS)
# AXIS=thrust (default) varies the thrust torque over 250..350 N·m: every point is a full
# paper-length jump, and the points share one crouch (CrouchCache). AXIS=springs varies the knee
# spring k_b^s over 0..100 N·m/rad instead: every point has a crouch of its own.
set -euo pipefail

usage() { echo "usage: $0 [POINTS...]   (env: JUMPSIM, THREADS=\"1 2\", AXIS=thrust|springs)" >&2; exit 2; }
[[ "${1:-}" == "-h" || "${1:-}" == "--help" ]] && usage
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${JUMPSIM:-$root/build/jumpsim}
[[ -x "$bin" ]] || { echo "$0: no jumpsim binary at $bin (set JUMPSIM)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "$0: /usr/bin/time (GNU time) is needed for -v" >&2; exit 2; }
points=("$@")
[[ ${#points[@]} -gt 0 ]] || points=(100 10000)
threads=${THREADS:-1 2}
case "${AXIS:-thrust}" in
  thrust) key=control.thrust_torque lo=250 hi=350 ;;
  springs) key=springs.k_knee lo=0 hi=100 ;;
  *) usage ;;
esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "axis: $key = $lo..$hi"
printf "%8s %8s %10s %10s %12s\n" points threads seconds runs/s maxRSS_MiB
for n in "${points[@]}"; do
  [[ "$n" =~ ^[1-9][0-9]*$ ]] || usage
  step=$(/usr/bin/python3 -c "import sys; n=int(sys.argv[1]); print(repr(100/(n-1)) if n > 1 else 1)" "$n")  # (hi − lo = 100)
  for t in $threads; do
    /usr/bin/time -v -o "$work/time" "$bin" sweep "$root/configs/paper.yaml" --quiet --threads "$t" \
      --grid "$key=$lo:$hi:$step" --out "$work/out"
    rows=$(($(wc -l < "$work/out/results.csv") - 1))
    secs=$(awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,a,":"); s=0; for(i=1;i<=n;i++) s=s*60+a[i]; print s}' "$work/time")
    rss=$(awk -F': ' '/Maximum resident set size/ {printf "%.1f", $2/1024}' "$work/time")
    rate=$(awk -v r="$rows" -v s="$secs" 'BEGIN {printf "%.1f", (s > 0 ? r / s : 0)}')
    printf "%8s %8s %10s %10s %12s\n" "$rows" "$t" "$secs" "$rate" "$rss"
  done
done
