"""The forward jump's Fig. 11 (docs/forward.md): distance and CoM rise against the energy W, one
curve per forward acceleration over the knee's thrust torque Gamma_b^p, from the results.csv of
a sweep of forward jumps (`jumpsim sweep configs/forward.yaml --grid control.thrust_torque=...
--grid control.forward.acceleration=...`, whose rows have the forward columns distance_m, ...).

Rows with status ok are the curves; rows that ended `slip` are marked (a red x) where their value
is defined, and counted in the title; rows of any other status are left out and counted by
status.
"""

import numpy as np

from jumpsim_plotlib import InputError, plt, read_csv_table
from jumpsim_plot import style

NAME = "forward_fig11_distance_rise_vs_energy"
FIGSIZE = style.FORWARD_SWEEP_FIGSIZE
THRUST, ACCEL = "control.thrust_torque", "control.forward.acceleration"
ENERGY, DISTANCE, RISE = "energy_total_J", "distance_m", "max_com_rise_m"
REQUIRED = ["status", ENERGY, DISTANCE, RISE]
SHORT = {THRUST: r"$\Gamma_b^p$", ACCEL: "a"}
UNITS = {THRUST: "N·m", ACCEL: "m/s²"}


def axis_value(col, v):
    """'a = 1.5 m/s²': an axis column's value with its symbol and unit."""
    unit = UNITS.get(col)
    return f"{SHORT.get(col, col)} = {v:g}" + (f" {unit}" if unit else "")


def read_results(path):
    """(table, axis columns) of a forward sweep's results.csv; InputError when it is not one."""
    try:
        table = read_csv_table(path, REQUIRED, string_columns=("status", "message"),
                               allow_empty_fields=True)
    except InputError as exc:
        if DISTANCE in exc.problem:
            raise InputError(path, exc.problem + " (not a sweep of forward jumps: its base or "
                             f"an axis needs {ACCEL} != 0, e.g. configs/forward.yaml)") from None
        raise
    header = table["__header__"]
    axes = [c for c in header[:header.index("status")] if c != "index"]
    if not axes:
        raise InputError(path, f"no axis columns before 'status' (expected {THRUST}, {ACCEL})")
    return table, axes


def curves(table, axes, mask):
    """The curves: (label, row indices in order along the curve). A curve per value of every
    axis but Gamma_b^p (the acceleration first), along Gamma_b^p when it is an axis, else along W.
    """
    keys = [c for c in axes if c != THRUST]
    keys.sort(key=lambda c: c != ACCEL)
    rows = np.flatnonzero(mask)
    combos = sorted({tuple(table[k][i] for k in keys) for i in rows})
    out = []
    along = table[THRUST] if THRUST in axes else table[ENERGY]
    for combo in combos:
        m = [i for i in rows if all(table[k][i] == v for k, v in zip(keys, combo))]
        m = sorted(m, key=lambda i: along[i])
        out.append((", ".join(axis_value(k, v) for k, v in zip(keys, combo)) or "jumpsim", m))
    return out


def notes(table, axes):
    """The title's last line: the Gamma_b^p range, the slip rows, the other statuses left out."""
    status = np.array(table["status"])
    parts = []
    if THRUST in axes:
        g = np.unique(table[THRUST][np.isfinite(table[THRUST])])
        parts.append(f"along each curve {SHORT[THRUST]} = {g.min():g} … {g.max():g} "
                     f"{UNITS[THRUST]} ({g.size} values)")
    slips = int(np.count_nonzero(status == "slip"))
    if slips:
        parts.append(f"x: {slips} slip row(s)")
    others = {}
    for s in status:
        if s not in ("ok", "slip"):
            others[s] = others.get(s, 0) + 1
    if others:
        parts.append("left out: " + ", ".join(f"{n} {s}" for s, n in sorted(others.items())))
    return "; ".join(parts)


def draw(table, axes, path):
    """The figure, or InputError naming the file (`path`) and why there is nothing to draw."""
    status = np.array(table["status"])
    energy = table[ENERGY]
    ok = (status == "ok") & np.isfinite(energy)
    if not (ok & np.isfinite(table[DISTANCE])).any():
        raise InputError(path, "no rows with status ok and a distance_m (a sweep of "
                                    "vertical jumps, or every forward jump failed)")
    slip = (status == "slip") & np.isfinite(energy)
    fig, (ax_d, ax_r) = plt.subplots(2, 1, figsize=FIGSIZE, sharex=True)
    line_styles = style.SWEEP_LINE_STYLES
    for n, (label, rows) in enumerate(curves(table, axes, ok)):
        for ax, col in ((ax_d, DISTANCE), (ax_r, RISE)):
            ax.plot(energy[rows], table[col][rows], line_styles[n % len(line_styles)],
                    markersize=4, label=label, color=f"C{n % 7}")
    for ax, col in ((ax_d, DISTANCE), (ax_r, RISE)):
        m = slip & np.isfinite(table[col])
        if m.any():
            ax.plot(energy[m], table[col][m], label="slip", **style.SLIP_MARKER)
    ax_d.set_ylabel("distance (toes), m")
    ax_r.set_ylabel("max CoM rise, m")
    ax_r.set_xlabel("W, J")
    ax_d.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8)
    text = "Forward jump: distance and CoM rise vs energy, a curve per acceleration"
    sub = notes(table, axes)
    if sub:
        text += "\n" + sub
    fig.suptitle(text, fontsize=style.SWEEP_TITLE_FONTSIZE)
    fig.tight_layout()
    return fig
