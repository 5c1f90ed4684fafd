#!/usr/bin/env bash
# Regenerates data/: the sweeps behind the paper's Figs. 11-13, the optimum hip spring per knee
# spring (Fig. 12), the Section 4 spring design (solve), the 300/600 N·m cases and the forward
# jump's Fig. 11 (docs/forward.md).
# usage: scripts/reproduce_figures.sh [OUTDIR=data]   (JUMPSIM=path/to/jumpsim, THREADS=N)
set -euo pipefail

usage() { echo "usage: $0 [OUTDIR]   (env: JUMPSIM=build/jumpsim, THREADS=<hardware>)" >&2; exit 2; }
[[ $# -le 1 ]] || usage
[[ "${1:-}" == "-h" || "${1:-}" == "--help" ]] && usage

root=$(cd "$(dirname "$0")/.." && pwd)
bin=${JUMPSIM:-$root/build/jumpsim}
[[ -x "$bin" ]] || { echo "$0: no jumpsim binary at $bin (build it or set JUMPSIM)" >&2; exit 2; }
out=${1:-$root/data}
threads=${THREADS:-0}
paper=$root/configs/paper.yaml
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3

sweep_of() {  # sweep_of CONFIG NAME ARGS...
  local config=$1 name=$2; shift 2
  "$bin" sweep "$config" --quiet --threads "$threads" --out "$work/$name" "$@"
  cp "$work/$name/results.csv" "$out/$name.csv"
  echo "wrote $out/$name.csv" >&2
}
sweep() { sweep_of "$paper" "$@"; }  # sweep NAME ARGS...

# Fig. 11: W vs thrust torque, no springs.
sweep fig11_energy_vs_thrust --grid control.thrust_torque=200:1600:100
# Fig. 12: W vs hip spring, one line per knee spring, Γbp = 300 N·m.
sweep fig12_energy_vs_khip --grid springs.k_knee=0,25,50,75,100 --grid springs.k_hip=0:100:5
# Fig. 13: rise vs knee spring, hip spring 61 N·m/rad.
sweep fig13_rise_vs_kknee --grid springs.k_hip=61 --grid springs.k_knee=0:100:5
# The paper's two cases without springs.
sweep paper_cases --grid control.thrust_torque=300,600
# The forward jump's Fig. 11 (docs/forward.md): distance and rise vs W, Γbp x acceleration.
sweep_of "$root/configs/forward.yaml" forward_fig11_distance_rise_vs_energy \
  --grid control.thrust_torque=150:600:50 --grid control.forward.acceleration=0.5:2.5:0.5

# Fig. 12 optimum: the hip spring that minimises W for each knee spring (Brent on [0, 150]).
echo "k_knee,k_hip_opt,W_opt_J,W_khip0_J,saving_pct" > "$work/opt.csv"
for kb in 0 25 50 75 100; do
  "$bin" optimize "$paper" --quiet --minimize energy_total_J --vary springs.k_hip=0:150 \
    --tol 1e-4 --set springs.k_knee=$kb --out "$work/opt$kb"
  "$bin" sweep "$paper" --quiet --grid springs.k_hip=0 --set springs.k_knee=$kb --out "$work/zero$kb"
  $py - "$work/opt$kb/optimize.json" "$work/zero$kb/results.csv" $kb >> "$work/opt.csv" <<'PY'
import csv, json, sys
j = json.load(open(sys.argv[1]))
row = next(csv.DictReader(open(sys.argv[2])))
w0 = float(row["energy_total_J"])
k, w = j["variables"][0]["value"], j["objective"]
print(f"{sys.argv[3]},{k!r},{w!r},{w0!r},{100 * (w0 - w) / w0!r}")
PY
done
cp "$work/opt.csv" "$out/fig12_optimum.csv"
echo "wrote $out/fig12_optimum.csv" >&2

# Section 4: the thrust torque giving the no-spring rise (paper: 0.0913 m) with springs 75/61.
springs=$root/configs/springs.yaml
echo "case,target_rise_m,thrust_torque_Nm,k_knee,k_hip,rise_m,W_J,W_no_springs_300_J,saving_pct" > "$work/s4.csv"
w300=$($py -c 'import csv,sys; r=[x for x in csv.DictReader(open(sys.argv[1])) if x["control.thrust_torque"]=="300"][0]; print(r["energy_total_J"])' "$out/paper_cases.csv")
rise300=$($py -c 'import csv,sys; r=[x for x in csv.DictReader(open(sys.argv[1])) if x["control.thrust_torque"]=="300"][0]; print(r["max_com_rise_m"])' "$out/paper_cases.csv")
for target in 0.0913 "$rise300"; do
  "$bin" solve "$springs" --quiet --target max_com_rise_m=$target --vary control.thrust_torque \
    --tol 1e-8 --out "$work/s4_$target"
  $py - "$work/s4_$target/solve.json" "$target" "$w300" >> "$work/s4.csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
m = j["metrics_at_solution"]
w300 = float(sys.argv[3])
case = "paper target 0.0913 m" if sys.argv[2] == "0.0913" else "same rise as Gamma_bp=300 no springs"
w = m["energy_total_J"]
print(f"{case},{sys.argv[2]},{j['value']!r},75,61,{m['max_com_rise_m']!r},{w!r},{w300!r},{100 * (w300 - w) / w300!r}")
PY
done
cp "$work/s4.csv" "$out/section4.csv"
echo "wrote $out/section4.csv" >&2
