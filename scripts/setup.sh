#!/usr/bin/env bash
# Sets jumpsim up on a fresh Debian 12 machine: Debian packages, then a Release build in build/.
#   scripts/setup.sh            # deps + configure + build
#   scripts/setup.sh --deps     # deps only
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
[ "${1:-}" = "--deps" ] && exit 0

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DJUMPSIM_BUILD_TESTS=OFF >/dev/null
cmake --build build -j"$(nproc)"
echo "setup: built build/jumpsim ($(build/jumpsim --version))"
