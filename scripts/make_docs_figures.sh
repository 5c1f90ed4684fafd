#!/usr/bin/env bash
# Regenerates docs/figures/ from the build and writes docs/figures/MANIFEST:
#   build/jumpsim run configs/paper.yaml --out TMP/paper --quiet
#   scripts/plot_run.py TMP/paper --out docs/figures --format png   (+ jump.gif, jump.html)
#   scripts/plot_sweep.py data/fig1{1,2,3}_*.csv                    (Figs. 11-13, docs/validation.md)
#   scripts/plot_forward_sweep.py data/forward_fig11_*.csv          (the forward jump's Fig. 11)
# MANIFEST holds a fingerprint of the data the figures plot (not the images' bytes: matplotlib's
# PNG bytes differ between versions), the sha256 of the plotting scripts and of data/*.csv, and
# the sha256 of each image written; tests/scripts/test_docs.py re-runs the paper's jump and fails
# when a figure is stale (a plotted value moved by more than 1e-4 of its range, an event time by
# more than 1 us, a script or an image changed).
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

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run configs/paper.yaml --out "$tmp/paper" --quiet
mkdir -p docs/figures
manifest=docs/figures/MANIFEST
{
  echo "# docs/figures/MANIFEST: written by scripts/make_docs_figures.sh, checked by tests/scripts/test_docs.py."
  echo "# column/event/summary: the data the figures of configs/paper.yaml plot (min, max and 32 bin means"
  echo "# of each column); script/data: sha256 of the plotting scripts and of data/*.csv (Figs. 11-13,"
  echo "# the forward jump's Fig. 11);"
  echo "# image: sha256 of each file in docs/figures. Regenerate with scripts/make_docs_figures.sh."
} > "$tmp/MANIFEST"
# Only the files this script makes are replaced; 100 dpi PNGs, a 25 fps real-time GIF (~0.1 MB).
"$py" scripts/plot_run.py "$tmp/paper" --out docs/figures --format png --dpi 100 \
  --anim gif,html --fps 25 --speed 1 --quiet --manifest "$tmp/run.manifest"
cat "$tmp/run.manifest" >> "$tmp/MANIFEST"
for fig in fig11_energy_vs_thrust fig12_energy_vs_khip fig13_rise_vs_kknee; do
  "$py" scripts/plot_sweep.py "data/$fig.csv" --out "$tmp/$fig" --format png --quiet 2>/dev/null  # "skipped" notes
  cp "$tmp/$fig/$fig.png" docs/figures/
  echo "data data/$fig.csv $(sha256sum "data/$fig.csv" | cut -d' ' -f1)" >> "$tmp/MANIFEST"
done
echo "script scripts/plot_sweep.py $(sha256sum scripts/plot_sweep.py | cut -d' ' -f1)" >> "$tmp/MANIFEST"
fwd=forward_fig11_distance_rise_vs_energy  # the forward jump's Fig. 11 (docs/forward.md)
"$py" scripts/plot_forward_sweep.py "data/$fwd.csv" --out "$tmp/$fwd" --format png --quiet
cp "$tmp/$fwd/$fwd.png" docs/figures/
echo "data data/$fwd.csv $(sha256sum "data/$fwd.csv" | cut -d' ' -f1)" >> "$tmp/MANIFEST"
echo "script scripts/plot_forward_sweep.py $(sha256sum scripts/plot_forward_sweep.py | cut -d' ' -f1)" >> "$tmp/MANIFEST"
for f in docs/figures/*; do
  name=$(basename "$f")
  [ "$name" = MANIFEST ] && continue
  echo "image $name $(sha256sum "$f" | cut -d' ' -f1)" >> "$tmp/MANIFEST"
done
cp "$tmp/MANIFEST" "$manifest"
echo "make_docs_figures.sh: wrote docs/figures/ ($(du -sh docs/figures | cut -f1)) and $manifest"
