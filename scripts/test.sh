#!/usr/bin/env bash
# The test command (README, .ci/run): deps; the Release build (-Werror) of the executable and the
# Python module with the script tests (plots, sweeps on GNU parallel and SLURM, install) on it; the
# whole GoogleTest/CTest suite under ASan+UBSan; the Release and sanitizer builds' outputs compared
# byte for byte; a bounded fuzz run. The C++ suite runs once, under the sanitizers: compiling it
# twice was a third of CI's time (docs/testing.md, "Where CI's time goes").
#   scripts/test.sh [--quick]    # --quick: the whole suite on the Release build only
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

bash scripts/deps.sh

cmake -S . -B build-test -G Ninja -DCMAKE_BUILD_TYPE=Release -DJUMPSIM_WERROR=ON >/dev/null
if [ "${1:-}" = "--quick" ]; then
  echo "== Release build (-Werror) and tests"
  cmake --build build-test -j"$jobs"
  ctest --test-dir build-test --output-on-failure -j"$jobs"
  exit 0
fi

echo "== Release build (-Werror)"
cmake --build build-test -j"$jobs" --target jumpsim _jumpsim

# The script tests run beside the sanitizer build: they are Python processes and SLURM's
# scheduling (waits more than CPU), and none of them times itself. Their report follows the build.
echo "== the script tests on the Release build (beside the ASan+UBSan build)"
scripts_log="$(mktemp)"
trap 'rm -f "$scripts_log"' EXIT
ctest --test-dir build-test --output-on-failure -j"$jobs" -L "plots|scripts|install" \
  >"$scripts_log" 2>&1 &
scripts_pid=$!

echo "== ASan+UBSan build and tests"
JUMPSIM_SANITIZE_BUILD_ONLY=1 bash scripts/sanitize.sh
scripts_rc=0
wait "$scripts_pid" || scripts_rc=$?
cat "$scripts_log"
[ "$scripts_rc" -eq 0 ] || { echo "test.sh: the script tests failed" >&2; exit "$scripts_rc"; }
bash scripts/sanitize.sh

echo "== the Release and sanitizer builds' outputs"
bash scripts/cross_check.sh build-test/jumpsim "${JUMPSIM_ASAN_BUILD:-build-asan}/jumpsim"

if [ -f scripts/fuzz.sh ]; then
  echo "== config-loader fuzzing (bounded)"
  bash scripts/fuzz.sh "${JUMPSIM_FUZZ_SECONDS:-30}"
fi
echo "== all tests passed"
