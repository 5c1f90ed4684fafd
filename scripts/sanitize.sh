#!/usr/bin/env bash
# ASan + UBSan build (the first report is fatal: -fno-sanitize-recover=all) in build-asan, then the
# whole CTest suite under it.
#   scripts/sanitize.sh [extra ctest args]   # JUMPSIM_SANITIZE_BUILD_ONLY=1: the build alone
set -euo pipefail
cd "$(dirname "$0")/.."
build="${JUMPSIM_ASAN_BUILD:-build-asan}"
jobs="${JUMPSIM_JOBS:-$(nproc)}"

# -Og without -g: the sanitizers need no more. A file compiles in 60-70 % of its -O1 time and the
# suite runs about twice as long, so CI takes about as long either way; a rebuild after an edit is
# the faster (docs/testing.md, "Where CI's time goes").
# A unity build of the layers (CMAKE_UNITY_BUILD: their files compiled eight to a unit, each
# library header and template instantiation once a unit): 40 % less CPU for this build; the tests
# compile file by file (tests/CMakeLists.txt). Not for the Release build: users build file by file.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-Og" \
  -DJUMPSIM_SANITIZE=ON -DJUMPSIM_WERROR=ON -DCMAKE_UNITY_BUILD=ON >/dev/null
cmake --build "$build" -j"$jobs"
[ -n "${JUMPSIM_SANITIZE_BUILD_ONLY:-}" ] && exit 0

# Leaks count; a report aborts the process so that the test fails.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# The plotting scripts are Python (nothing to sanitize) and the sweep scripts drive the Release
# binary's engines (GNU parallel, SLURM): the Release stage runs them (scripts/test.sh). So does the
# install test (it checks where files go; its Python example would need libasan preloaded).
ctest --test-dir "$build" --output-on-failure -j"$jobs" -LE "plots|scripts|install" "$@"
