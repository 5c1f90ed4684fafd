#!/usr/bin/env bash
# Regenerates the README's figures in docs/figures/ from the paper's run:
#   build/jumpsim run configs/paper.yaml --out out/paper --quiet
#   scripts/plot_run.py out/paper --out docs/figures --format png   (+ jump.gif, jump.html)
# Usage: scripts/make_docs_figures.sh        (JUMPSIM_BIN overrides build/jumpsim)
# Needs a built jumpsim (scripts/setup.sh) and Debian's /usr/bin/python3 with python3-matplotlib,
# python3-numpy and python3-pil (scripts/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."

bin="${JUMPSIM_BIN:-build/jumpsim}"
py=/usr/bin/python3
if [ ! -x "$bin" ]; then
  echo "make_docs_figures.sh: error: $bin not found or not executable; build it first" \
       "(scripts/setup.sh, or cmake -S . -B build -G Ninja && cmake --build build)" >&2
  exit 2
fi
if ! "$py" -c 'import matplotlib, numpy, PIL' 2>/dev/null; then
  echo "make_docs_figures.sh: error: $py lacks matplotlib/numpy/PIL;" \
       "apt-get install python3-matplotlib python3-numpy python3-pil" >&2
  exit 2
fi

"$bin" run configs/paper.yaml --out out/paper --quiet
mkdir -p docs/figures
# Only the files this script makes are replaced; 100 dpi PNGs, a 25 fps real-time GIF (~0.1 MB).
"$py" scripts/plot_run.py out/paper --out docs/figures --format png --dpi 100 \
  --anim gif,html --fps 25 --speed 1 --quiet
echo "make_docs_figures.sh: wrote docs/figures/ ($(du -sh docs/figures | cut -f1)):"
ls docs/figures
