#!/usr/bin/python3
"""The paper's Figs. 11-13 from the results of a jumpsim parameter sweep.

usage: scripts/plot_sweep.py results.csv [--out FIGDIR] [--format png,svg] [--dpi 100]

results.csv: a header row; first the axis columns named by their config key path
(control.thrust_torque, springs.k_hip, springs.k_knee, ...), then status, max_com_rise_m,
energy_total_J, ... Rows whose status is not "ok", or whose needed value is empty, are skipped.

Writes into FIGDIR (default: the CSV's directory/figures), one file per --format:
  fig11_energy_vs_thrust   W vs control.thrust_torque                  (Fig. 11)
  fig12_energy_vs_khip     W vs springs.k_hip, one line per springs.k_knee (Fig. 12)
  fig13_rise_vs_kknee      max CoM rise vs springs.k_knee                (Fig. 13)
A figure whose x axis column does not vary in the CSV is skipped, and the script says so. Of a
grid over more axes a figure draws the slice nearest the paper's conditions (e.g. Fig. 13 at
Γbp = 300 N·m) and its title names it, with the grid's values on that axis; the other axes are
one line each. Values the paper states as numbers are overlaid as markers labelled "paper".
Bad input: one line on stderr naming the file and the problem, exit status 2.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import jumpsim_plotlib as jl  # noqa: E402  (checks numpy/matplotlib, selects Agg)
import numpy as np  # noqa: E402
from jumpsim_plotlib import InputError, plt  # noqa: E402
from jumpsim_plot import style  # noqa: E402

PROG = "plot_sweep.py"
REQUIRED = ["status", "max_com_rise_m", "energy_total_J"]
THRUST, KHIP, KKNEE = "control.thrust_torque", "springs.k_hip", "springs.k_knee"
FIGSIZE = style.SWEEP_FIGSIZE

AXIS_LABELS = {
    THRUST: r"$\Gamma_b^p$, N·m",
    KHIP: r"$k_c^s$, N·m/rad",
    KKNEE: r"$k_b^s$, N·m/rad",
}
SHORT = {THRUST: r"$\Gamma_b^p$", KHIP: r"$k_c^s$", KKNEE: r"$k_b^s$"}
UNITS = {THRUST: "N·m", KHIP: "N·m/rad", KKNEE: "N·m/rad"}


def axis_value(col, v):
    """'Γbp = 300 N·m': an axis column's value with its symbol and unit (the unit of a key not
    known here is left out rather than guessed)."""
    unit = UNITS.get(col)
    return f"{SHORT.get(col, col)} = {v:g}" + (f" {unit}" if unit else "")


def axis_range(col, vals):
    """'15 values, 200 … 1600 N·m': the values of an axis column in the grid."""
    unit = UNITS.get(col)
    return f"{vals.size} values, {vals.min():g} … {vals.max():g}" + (f" {unit}" if unit else "")

# name, x column, y column, y label, title, preferred values of the other axes (the paper's
# conditions: the slice closest to them is drawn), line-per column (if it varies)
FIGURES = [
    ("fig11_energy_vs_thrust", THRUST, "energy_total_J", "W, J",
     "Fig. 11 Energy consumed in the hip and knee joints vs thrust torque",
     {KKNEE: 0.0, KHIP: 0.0}, None),
    ("fig12_energy_vs_khip", KHIP, "energy_total_J", "W, J",
     "Fig. 12 Energy consumed in the joints vs hip spring, one line per knee spring",
     {THRUST: 300.0}, KKNEE),
    ("fig13_rise_vs_kknee", KKNEE, "max_com_rise_m", "max CoM rise, m",
     "Fig. 13 Maximum rise of the centre of mass vs knee spring",
     {THRUST: 300.0, KHIP: 61.0}, None),
]


def parse_args(argv):
    return jl.parse_sweep_figure_args(PROG, "Draw the paper's Figs. 11-13 from jumpsim sweep results.", argv,
                                      style.DEFAULT_DPI)


def read_results(path):
    table = jl.read_csv_table(path, REQUIRED, string_columns=("status", "message"),
                              allow_empty_fields=True)
    header = table["__header__"]
    # axis columns: those before "status", less a leading "index" (shard files have one)
    axes = [c for c in header[:header.index("status")] if c != "index"]
    if not axes:
        raise InputError(path, "no axis columns before 'status' (expected e.g. "
                               "control.thrust_torque, springs.k_hip, springs.k_knee)")
    for a in axes:
        if np.all(np.isnan(table[a])):
            raise InputError(path, f"axis column '{a}' has no numeric values")
    ok = np.array([s == "ok" for s in table["status"]])
    return table, axes, ok


def varying(table, col, mask):
    v = table[col][mask]
    v = v[np.isfinite(v)]
    return np.unique(v).size > 1


# The axes whose value must equal the paper's for the paper markers to be comparable
# (the hip spring does not change the motion, so it does not matter for the rise).
MARKER_CONDITIONS = {
    "fig11_energy_vs_thrust": (KKNEE, KHIP),
    "fig12_energy_vs_khip": (THRUST,),
    "fig13_rise_vs_kknee": (THRUST,),
}


def slice_mask(table, axes, mask, prefer, x_col, line_col):
    """Rows of the slice nearest the paper's conditions.

    Returns (mask, description list, columns where the slice is not the paper's value). The
    description names each column held at one value: 'slice at' it, with the grid's values, when
    the grid has several (the figure draws one slice of a 2-D grid), else the value itself."""
    desc, inexact = [], []
    for col, target in prefer.items():
        if col not in axes or col in (x_col, line_col):
            continue
        vals = np.unique(table[col][mask & np.isfinite(table[col])])
        if vals.size == 0:
            continue
        pick = vals[np.argmin(np.abs(vals - target))]
        mask = mask & (table[col] == pick)
        if vals.size > 1:
            desc.append(f"slice at {axis_value(col, pick)} of the grid's {axis_range(col, vals)}")
        else:
            desc.append(axis_value(col, pick))
        if pick != target:
            inexact.append(col)
    return mask, desc, inexact


def group_keys(table, axes, mask, x_col, line_col):
    """Columns (besides x) whose values vary within mask: one line per combination."""
    cols = [c for c in axes if c != x_col and varying(table, c, mask)]
    if line_col in cols:
        cols.remove(line_col)
        cols.insert(0, line_col)
    return cols


def paper_overlay(ax, name, table, axes, mask, lines):
    """Markers for the values the paper states as numbers; returns True when any were drawn."""
    drawn = False
    mk = style.PAPER_MARKER
    if name == "fig11_energy_vs_thrust":
        ax.plot([300.0], [635.5], label="paper: W = 635.5 J at 300 N·m", **mk)
        drawn = True
    elif name == "fig12_energy_vs_khip":
        # W(k_b^s = 0, k_c^s = 0) = 635.5 J; optimum k_c^s ~ 61 for every k_b^s.
        ax.plot([0.0], [635.5], label="paper: W = 635.5 J\n" r"at $k_b^s = k_c^s = 0$ N·m/rad", **mk)
        ax.axvline(61.0, **style.PAPER_LINE,
                   label="paper: optimum\n" r"$k_c^s \approx 61$ N·m/rad")
        drawn = True
    elif name == "fig13_rise_vs_kknee":
        ax.plot([0.0], [0.0913], label=r"paper: 0.0913 m at $k_b^s = 0$ N·m/rad", **mk)
        drawn = True
    return drawn


def draw(name, x_col, y_col, ylabel, head, prefer, line_col, table, axes, ok, path):
    """Draw one figure; returns (figure or None, reason skipped)."""
    if x_col not in axes:
        return None, f"no '{x_col}' axis column"
    usable = ok & np.isfinite(table[x_col]) & np.isfinite(table[y_col])
    if not usable.any():
        return None, f"no rows with status ok and a value of {y_col}"
    if not varying(table, x_col, usable):
        return None, f"'{x_col}' does not vary"
    mask, desc, inexact = slice_mask(table, axes, usable, prefer, x_col, line_col)
    keys = group_keys(table, axes, mask, x_col, line_col)
    fig = plt.figure(figsize=FIGSIZE)
    ax = fig.add_subplot(111)
    combos = sorted({tuple(table[k][i] for k in keys) for i in np.flatnonzero(mask)})
    styles = style.SWEEP_LINE_STYLES
    lines = []
    for n, combo in enumerate(combos):
        m = mask.copy()
        for k, v in zip(keys, combo):
            m &= table[k] == v
        x, y = table[x_col][m], table[y_col][m]
        order = np.argsort(x)
        label = ", ".join(axis_value(k, v) for k, v in zip(keys, combo)) or "jumpsim"
        color = "k" if len(combos) == 1 else None
        (ln,) = ax.plot(x[order], y[order], styles[n % len(styles)], markersize=4, color=color,
                        label=label if len(combos) > 1 else "jumpsim")
        lines.append(ln)
        if name == "fig12_energy_vs_khip" and y.size > 2:
            i = int(np.argmin(y))
            ax.plot([x[i]], [y[i]], "o", markersize=8, markerfacecolor="none",
                    color=ln.get_color(), zorder=4)
    on_paper_slice = not any(c in MARKER_CONDITIONS[name] for c in inexact) and \
        not any(k != line_col for k in keys)
    if on_paper_slice:
        paper_overlay(ax, name, table, axes, mask, lines)
    ax.set_xlabel(AXIS_LABELS.get(x_col, x_col))
    ax.set_ylabel(ylabel)
    if name == "fig12_energy_vs_khip":
        # One line per k_b^s: W rises with k_b^s, so a legend inside covers the upper lines
        # (k_b^s = 75, 100); it goes to the right of the axes, its long entries on two lines.
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8)
    else:
        ax.legend(loc="best", fontsize=8)
    sub = "; ".join(desc)
    notes = []
    if name == "fig12_energy_vs_khip":
        notes.append("open circles: minimum of each line")
    if not on_paper_slice:
        notes.append("paper markers omitted: not the paper's conditions")
    skipped = int(np.count_nonzero(~ok))
    if skipped:
        notes.append(f"{skipped} row(s) with status != ok skipped")
    text = head
    if sub:
        text += f"\n({sub})"
    if notes:
        text += "\n" + "; ".join(notes)
    fig.suptitle(text, fontsize=style.SWEEP_TITLE_FONTSIZE)
    fig.tight_layout()
    return fig, None


def main(argv=None):
    args = parse_args(argv)
    table, axes, ok = read_results(args.results)
    figdir = args.out or os.path.join(os.path.dirname(os.path.abspath(args.results)), "figures")
    jl.ensure_dir(figdir)
    style.paper_style()
    written, skipped = [], []
    for name, x_col, y_col, ylabel, head, prefer, line_col in FIGURES:
        fig, why = draw(name, x_col, y_col, ylabel, head, prefer, line_col, table, axes, ok,
                        args.results)
        if fig is None:
            skipped.append(f"{name} ({why})")
            continue
        written += jl.save_figure(fig, figdir, name, args.formats, args.dpi)
    if not args.quiet:
        for p in written:
            print(p)
    for s in skipped:
        print(f"{PROG}: skipped {s}", file=sys.stderr)
    if not written:
        print(f"{PROG}: nothing to draw from {args.results}: none of {THRUST}, {KHIP}, {KKNEE} "
              "varies over rows with status ok", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(jl.run_main(PROG, main))
