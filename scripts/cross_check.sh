#!/usr/bin/env bash
# The Release build against the sanitizer build: the bundled configs run with each integrator and
# contact model, and a sweep, by both executables; their outputs must be the same bytes.
#   scripts/cross_check.sh RELEASE_BIN SANITIZED_BIN
# CI (scripts/test.sh) runs the C++ suite once, under ASan+UBSan; this is what ties the optimised,
# link-time-optimised executable that users run to the results that suite checked. The two builds
# do the same IEEE operations (no -ffast-math, no -march), so any difference is a bug of one.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || { echo "usage: scripts/cross_check.sh RELEASE_BIN SANITIZED_BIN" >&2; exit 2; }
release=$1 sanitized=$2
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

runs=()
for cfg in configs/*.yaml; do
  name="$(basename "$cfg" .yaml)"
  for integrator in rodas5p rosenbrock4_eigen rosenbrock4 dopri5 bulirsch_stoer; do
    runs+=("$name-$integrator|run $cfg --set simulation.integrator=$integrator")
  done
  for contact in unilateral compliant; do
    runs+=("$name-$contact|run $cfg --set landing.contact=$contact")
  done
done
runs+=("sweep|sweep configs/paper.yaml --grid control.thrust_torque=200:580:60 --grid springs.k_knee=0:80:40 --threads 2")

# Each run's status, its stdout and stderr and its files are compared: a config that one build
# refuses must be refused by the other in the same words.
run_all() {  # BIN DIR
  local bin=$1 dir=$2 entry name args rc
  for entry in "${runs[@]}"; do
    name=${entry%%|*} args=${entry#*|}
    mkdir -p "$dir/$name"
    # shellcheck disable=SC2086
    set +e
    "$bin" $args --quiet --out "$dir/$name/out" >"$dir/$name/stdout" 2>"$dir/$name/stderr"
    rc=$?
    set -e
    echo "$rc" >"$dir/$name/rc"
  done
}
run_all "$release" "$tmp/release"
run_all "$sanitized" "$tmp/sanitized"

if diff -r "$tmp/release" "$tmp/sanitized" >"$tmp/diff"; then
  echo "cross_check: ${#runs[@]} runs, the Release and the sanitizer builds' outputs are identical"
else
  echo "cross_check: the Release and the sanitizer builds differ:" >&2
  head -n 40 "$tmp/diff" >&2
  exit 1
fi
