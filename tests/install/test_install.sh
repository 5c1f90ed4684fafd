#!/usr/bin/env bash
# Installs the build (component jumpsim) into a temporary prefix and uses it from another
# directory: the binary in PREFIX/bin plots with PREFIX/share/jumpsim/scripts (proved by a failing
# stub put there), and the Python package under PREFIX/share/jumpsim/python runs a bundled config.
set -euo pipefail
build=${JUMPSIM_BUILD_DIR:?}
cmake=${CMAKE_COMMAND:-cmake}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "test_install: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" --component jumpsim >/dev/null
share=$prefix/share/jumpsim
for f in bin/jumpsim share/jumpsim/scripts/plot_run.py share/jumpsim/scripts/plot_sweep.py \
         share/jumpsim/scripts/plot_forward_sweep.py share/jumpsim/scripts/jumpsim_plot/forward_sweep.py \
         share/jumpsim/scripts/jumpsim_plotlib.py share/jumpsim/scripts/jumpsim_plot/__init__.py \
         share/jumpsim/scripts/jumpsim_plot/stick.py share/jumpsim/configs/paper.yaml \
         share/jumpsim/configs/springs.yaml share/jumpsim/python/jumpsim/__init__.py \
         share/jumpsim/python/jumpsim/configs/springs.yaml; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done
ls "$share"/python/jumpsim/_jumpsim*.so >/dev/null || fail "not installed: the extension _jumpsim"
[ ! -e "$share/scripts/jumpsim_plot/__pycache__" ] || fail "__pycache__ installed"

# The installed binary, from a directory of its own: the run and its figures.
work=$tmp/elsewhere
mkdir -p "$work"
cd "$work"
"$prefix/bin/jumpsim" run "$share/configs/paper.yaml" --quiet --plot --out run \
  || fail "installed run --plot failed (rc $?)"
[ -f run/figures/fig5_rise.png ] || fail "no figures from the installed binary"

# It is the installed plot_run.py that ran: a failing one there is exit 6 with its message.
mv "$share/scripts/plot_run.py" "$tmp/plot_run.py.saved"
printf 'import sys\nsys.exit("installed stub ran")\n' > "$share/scripts/plot_run.py"
rc=0
"$prefix/bin/jumpsim" run "$share/configs/paper.yaml" --quiet --plot --out run2 2>err.txt || rc=$?
[ "$rc" = 6 ] || fail "expected exit 6 from the stub, got $rc: $(cat err.txt)"
grep -q "installed stub ran" err.txt || fail "the stub did not run: $(cat err.txt)"
mv "$tmp/plot_run.py.saved" "$share/scripts/plot_run.py"

# The Python example from elsewhere, with the installed package and a bundled config.
PYTHONPATH="$share/python" /usr/bin/python3 - "$share" <<'PY' || fail "the Python example failed"
import sys
import jumpsim
share = sys.argv[1]
assert jumpsim.__file__.startswith(share), jumpsim.__file__
cfg = jumpsim.Config.bundled("springs").set("control.thrust_torque", 600)
assert cfg["springs.k_knee"] == 75.0, cfg["springs.k_knee"]
r = jumpsim.run(cfg)
assert r.status == "ok", r.status
r.write("py_out")
PY
for f in timeseries.csv events.csv summary.json; do
  [ -s "py_out/$f" ] || fail "the Python example wrote no py_out/$f"
done
echo "test_install: ok ($prefix)"
