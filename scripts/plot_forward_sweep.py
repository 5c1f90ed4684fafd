#!/usr/bin/python3
"""The forward jump's Fig. 11 from the results of a jumpsim sweep of forward jumps.

usage: scripts/plot_forward_sweep.py results.csv [--out FIGDIR] [--format png,svg] [--dpi 100]

results.csv: a sweep of forward jumps (docs/forward.md), e.g.
    jumpsim sweep configs/forward.yaml --grid control.thrust_torque=200:500:50 \\
        --grid control.forward.acceleration=0.5:2.5:0.5 --out DIR
whose rows have the forward columns (distance_m, takeoff_com_velocity_x_mps, ...).
Writes into FIGDIR (default: the CSV's directory/figures), one file per --format:
  forward_fig11_distance_rise_vs_energy   distance and max CoM rise vs W, a curve per
                                          control.forward.acceleration along control.thrust_torque;
                                          slip rows marked, other failures counted in the title
Bad input (a missing file or column, a sweep of vertical jumps): one line on stderr naming the
file and the problem, exit status 2.
This file is the command line; the figure is drawn by scripts/jumpsim_plot/forward_sweep.py.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import jumpsim_plotlib as jl  # noqa: E402  (checks numpy/matplotlib, selects Agg)
from jumpsim_plot import forward_sweep, style  # noqa: E402

PROG = "plot_forward_sweep.py"


def parse_args(argv):
    return jl.parse_sweep_figure_args(PROG, "Draw the forward jump's Fig. 11 from jumpsim sweep results.", argv,
                                      style.DEFAULT_DPI)


def main(argv=None):
    args = parse_args(argv)
    table, axes = forward_sweep.read_results(args.results)
    figdir = args.out or os.path.join(os.path.dirname(os.path.abspath(args.results)), "figures")
    style.paper_style()
    fig = forward_sweep.draw(table, axes, args.results)
    jl.ensure_dir(figdir)
    written = jl.save_figure(fig, figdir, forward_sweep.NAME, args.formats, args.dpi)
    if not args.quiet:
        for p in written:
            print(p)
    return 0


if __name__ == "__main__":
    sys.exit(jl.run_main(PROG, main))
