#!/usr/bin/env bash
# The shell-scripted sweep: one `jumpsim run` per thrust torque, the summary.json numbers collected
# into a CSV. A baseline for `jumpsim sweep` (which does the same in-process, threaded and ordered).
# usage: scripts/sweep_gbp.sh CONFIG START STOP STEP OUT.csv [--set KEY=VALUE ...]
#   e.g. scripts/sweep_gbp.sh configs/paper.yaml 200 1600 100 gbp.csv   (JUMPSIM=path/to/jumpsim)
set -euo pipefail

usage() { echo "usage: $0 CONFIG START STOP STEP OUT.csv [--set KEY=VALUE ...]" >&2; exit 2; }
[[ $# -ge 5 ]] || usage
config=$1 start=$2 stop=$3 step=$4 out=$5
shift 5
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${JUMPSIM:-$root/build/jumpsim}
[[ -x "$bin" ]] || { echo "$0: no jumpsim binary at $bin (set JUMPSIM)" >&2; exit 2; }
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The values start + i*step (no accumulated drift), stop included within 1e-9 of a step.
values=$($py -c '
import math, sys
a, b, s = map(float, sys.argv[1:4])
if s == 0 or (b - a) / s < -1e-9: sys.exit("bad range: need a step of the right sign")
n = math.floor((b - a) / s + 1e-9) + 1
v = [a + i * s for i in range(n)]
print(" ".join(str(int(x)) if x.is_integer() else repr(x) for x in v))' "$start" "$stop" "$step") || usage

echo "control.thrust_torque,status,max_com_rise_m,energy_total_J,takeoff_s,thrust_duration_s" > "$work/out.csv"
for g in $values; do
  rc=0
  "$bin" run "$config" --quiet --no-timeseries --out "$work/run" --set control.thrust_torque="$g" "$@" \
    2> "$work/err" || rc=$?
  if [[ $rc -ge 5 || $rc == 1 || $rc == 2 ]]; then cat "$work/err" >&2; exit "$rc"; fi
  $py - "$work/run/summary.json" "$g" >> "$work/out.csv" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
def f(v): return "" if v is None else repr(v)
j, e, ev = s["jump"], s["energy"], s.get("events", {})
t = ev.get("takeoff_s") if isinstance(ev, dict) else None
print(",".join([sys.argv[2], s["status"], f(j.get("max_com_rise_m")), f(e.get("total_J")), f(t),
                f(j.get("thrust_duration_s"))]))
PY
done
mv "$work/out.csv" "$out"
echo "wrote $out" >&2
