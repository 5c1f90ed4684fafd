#!/usr/bin/python3
"""Tests of scripts/plot_forward_sweep.py (the forward jump's Fig. 11, scripts/jumpsim_plot/
forward_sweep.py) on a real small sweep of configs/forward.yaml that it makes itself:

    $JUMPSIM_BIN sweep configs/forward.yaml --grid control.thrust_torque=250,300
        --grid control.forward.acceleration=0.5,1,1.5,2.5 --set landing.friction=0.16

(a = 0.5 and 1 ok, a = 1.5 slips after its touchdown, a = 2.5 leaves the sole: cop_outside_foot).
Run with Debian's interpreter: JUMPSIM_BIN=build/jumpsim /usr/bin/python3 THIS. Without
JUMPSIM_BIN it exits 77 (skipped). The last line printed is "N passed, M failed".
"""

import csv
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(REPO, "scripts")
SCRIPT = os.path.join(SCRIPTS, "plot_forward_sweep.py")
PYTHON = sys.executable or "/usr/bin/python3"
sys.path.insert(0, SCRIPTS)

import jumpsim_plotlib as jl  # noqa: E402
from jumpsim_plot import forward_sweep, style  # noqa: E402

JUMPSIM_BIN = os.environ.get("JUMPSIM_BIN", "")
FRICTION = 0.16


class Shared:
    tmp = None
    csv = None


def setUpModule():
    Shared.tmp = tempfile.mkdtemp(prefix="jumpsim_fwd_plot_")
    out = os.path.join(Shared.tmp, "sweep")
    r = subprocess.run([JUMPSIM_BIN, "sweep", "configs/forward.yaml", "--grid",
                        "control.thrust_torque=250,300", "--grid",
                        "control.forward.acceleration=0.5,1,1.5,2.5", "--set",
                        f"landing.friction={FRICTION}", "--out", out, "--quiet", "-j", "2"],
                       cwd=REPO, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise RuntimeError(f"jumpsim sweep failed ({r.returncode}): {r.stderr.strip()}")
    Shared.csv = os.path.join(out, "results.csv")


def tearDownModule():
    if Shared.tmp and not os.environ.get("JUMPSIM_KEEP_TMP"):
        shutil.rmtree(Shared.tmp, ignore_errors=True)


def run_script(*args):
    return subprocess.run([PYTHON, SCRIPT, *args], cwd=REPO, capture_output=True, text=True,
                          timeout=300)


def png_size(path):
    with open(path, "rb") as fh:
        head = fh.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        raise AssertionError(f"{path} is not a PNG")
    return struct.unpack(">II", head[16:24])


def rows():
    with open(Shared.csv, newline="") as fh:
        return list(csv.DictReader(fh))


class ForwardFigure(unittest.TestCase):
    def test_the_sweep_has_what_the_figure_needs(self):
        statuses = {(r["control.forward.acceleration"], r["status"]) for r in rows()}
        self.assertEqual(statuses, {("0.5", "ok"), ("1", "ok"), ("1.5", "slip"),
                                    ("2.5", "cop_outside_foot")})

    def test_png_and_svg_written(self):
        out = os.path.join(Shared.tmp, "figs")
        r = run_script(Shared.csv, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        png = os.path.join(out, forward_sweep.NAME + ".png")
        w, h = forward_sweep.FIGSIZE
        self.assertEqual(png_size(png), (round(w * style.DEFAULT_DPI), round(h * style.DEFAULT_DPI)))
        root = ET.parse(os.path.join(out, forward_sweep.NAME + ".svg")).getroot()
        self.assertTrue(root.tag.endswith("svg"))
        self.assertIn(png, r.stdout)

    def test_default_figdir_is_beside_the_csv(self):
        r = run_script(Shared.csv, "--format", "png", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, "")
        self.assertTrue(os.path.isfile(os.path.join(os.path.dirname(Shared.csv), "figures",
                                                    forward_sweep.NAME + ".png")))

    def test_curves_are_the_ok_rows_per_acceleration_and_slips_are_marked(self):
        table, axes = forward_sweep.read_results(Shared.csv)
        self.assertEqual(axes, [forward_sweep.THRUST, forward_sweep.ACCEL])
        style.paper_style()
        fig = forward_sweep.draw(table, axes, Shared.csv)
        try:
            ax_d, ax_r = fig.axes[:2]
            want = rows()
            for ax, col in ((ax_d, "distance_m"), (ax_r, "max_com_rise_m")):
                lines = {ln.get_label(): ln for ln in ax.get_lines()}
                self.assertEqual(sorted(lines), ["a = 0.5 m/s²", "a = 1 m/s²", "slip"])
                for a in ("0.5", "1"):
                    mine = sorted((r for r in want if r["control.forward.acceleration"] == a),
                                  key=lambda r: float(r["control.thrust_torque"]))
                    ln = lines[f"a = {a} m/s²"]
                    np.testing.assert_array_equal(ln.get_xdata(),
                                                  [float(r["energy_total_J"]) for r in mine])
                    np.testing.assert_array_equal(ln.get_ydata(), [float(r[col]) for r in mine])
                slips = [r for r in want if r["status"] == "slip"]
                self.assertEqual(sorted(lines["slip"].get_ydata()),
                                 sorted(float(r[col]) for r in slips))
            title = fig._suptitle.get_text()
            self.assertIn("2 slip", title)
            self.assertIn("left out: 2 cop_outside_foot", title)
            self.assertIn("250 … 300 N·m", title)
        finally:
            jl.plt.close(fig)

    def test_a_sweep_of_vertical_jumps_is_refused_naming_the_column(self):
        path = os.path.join(Shared.tmp, "vertical.csv")
        with open(Shared.csv, newline="") as src, open(path, "w", newline="") as dst:
            out = csv.writer(dst, lineterminator="\n")
            for f in csv.reader(src):
                out.writerow(f[:-5] + f[-1:])  # the forward columns left out
        r = run_script(path, "--out", os.path.join(Shared.tmp, "none"))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(path, r.stderr)
        self.assertIn("distance_m", r.stderr)
        self.assertIn("forward", r.stderr)
        self.assertNotIn("Traceback", r.stderr)


def main():
    if not JUMPSIM_BIN:
        print("test_plot_forward_sweep.py: JUMPSIM_BIN is not set: skipped", file=sys.stderr)
        return 77
    suite = unittest.defaultTestLoader.loadTestsFromModule(sys.modules[__name__])
    result = unittest.TextTestRunner(verbosity=2, stream=sys.stdout).run(suite)
    failed = len(result.failures) + len(result.errors)
    print(f"{max(0, result.testsRun - failed)} passed, {failed} failed")
    return 0 if result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
