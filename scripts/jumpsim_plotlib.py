#!/usr/bin/python3
"""Shared helpers for jumpsim's plotting scripts (plot_run.py, plot_sweep.py).

Only the standard library (csv, json), numpy and matplotlib are used. Every problem with the
input raises InputError, which the scripts turn into one line on stderr and exit status 2.
"""

import csv
import json
import math
import os
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
except ImportError as _exc:  # e.g. run with a python3 that does not see Debian's packages
    print(f"{os.path.basename(sys.argv[0]) or 'jumpsim plots'}: error: {sys.executable}: cannot "
          f"import {_exc.name or 'numpy/matplotlib'}; run the script with /usr/bin/python3 "
          "(Debian python3-matplotlib python3-numpy python3-pil; scripts/setup.sh installs them)",
          file=sys.stderr)
    sys.exit(2)

EXIT_BAD_INPUT = 2

TIMESERIES_COLUMNS = [
    "t_s", "phase", "alpha1_rad", "alpha2_rad", "alpha3_rad", "x_m", "y_m",
    "dalpha1_radps", "dalpha2_radps", "dalpha3_radps", "dx_mps", "dy_mps",
    "phi_b_rad", "phi_c_rad", "dphi_b_radps", "dphi_c_radps",
    "x_G_m", "y_G_m", "dx_G_mps", "dy_G_mps", "com_rise_m", "foot_rise_m",
    "Gamma_b_Nm", "Gamma_c_Nm", "Gamma_bs_Nm", "Gamma_cs_Nm", "Gamma_b_act_Nm", "Gamma_c_act_Nm",
    "R_x_N", "R_y_N", "T_J", "V_J", "V_s_J", "W_J", "P_b_W", "P_c_W", "H_G_kgm2ps",
]
# The columns plot_run.py actually needs (a file may have more columns, in any order).
TIMESERIES_REQUIRED = [
    "t_s", "phase", "alpha1_rad", "alpha2_rad", "alpha3_rad", "x_m", "y_m",
    "phi_b_rad", "x_G_m", "y_G_m", "dy_G_mps", "com_rise_m", "foot_rise_m",
    "Gamma_b_Nm", "Gamma_c_Nm", "R_y_N", "T_J", "V_J", "V_s_J", "W_J", "P_b_W", "P_c_W",
]
EVENTS_REQUIRED = ["event", "t_s"]
LINKS = ("shin", "thigh", "trunk")

PHASES = ("crouch", "thrust", "flight_ascent", "flight_descent", "straighten")
# The events of a run that went as planned (src/sim/phase_table.hpp: the phase switches and the
# markers); any other event of events.csv is a failure, where the run stopped.
FAILURE_FREE_EVENTS = {
    "start", "crouch_floor_off", "crouch_floor_on", "thrust_start", "takeoff", "foot_apex",
    "apex", "touchdown", "liftoff", "max_penetration", "feet_leave", "feet_return", "end",
    # the jump with feet (docs/feet.md, src/sim/feet_phases.hpp)
    "heel_off", "touchdown_toe", "touchdown_heel", "heel_strike", "toe_strike",
    # its compliant landing's markers (src/sim/feet_compliant.cpp)
    "max_penetration_toe", "max_penetration_heel", "toe_leave", "heel_leave", "toe_return",
    "heel_return",
}


class InputError(Exception):
    """A problem with an input file: the message names the file and the problem."""

    def __init__(self, path, problem):
        super().__init__(f"{path}: {problem}")
        self.path = path
        self.problem = problem


def run_main(prog, main, argv=None):
    """Run main(argv); turn InputError (and any other failure) into one stderr line + exit 2."""
    try:
        rc = main(argv)
    except InputError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # never a traceback for the user; JUMPSIM_PLOT_DEBUG=1 shows it
        if os.environ.get("JUMPSIM_PLOT_DEBUG"):
            raise
        msg = " ".join(str(exc).split()) or type(exc).__name__
        print(f"{prog}: error: {type(exc).__name__}: {msg}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return rc or 0


# ----------------------------------------------------------------------------------------------
# Reading input


def read_csv_table(path, required, string_columns=(), allow_empty_fields=False):
    """Read a CSV with a header row into {column: numpy array}.

    Columns in string_columns stay lists of str; every other column is parsed as float
    (empty fields become NaN when allow_empty_fields, else they are an error).
    Raises InputError for a missing/unreadable file, a missing column, no data rows, or a
    non-numeric value.
    """
    if not os.path.exists(path):
        raise InputError(path, "file not found")
    if os.path.isdir(path):
        raise InputError(path, "is a directory, expected a CSV file")
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(path, f"cannot read CSV: {exc}") from None
    rows = [r for r in rows if r and any(field.strip() for field in r)]
    if not rows:
        raise InputError(path, "empty file (no header row)")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(path, "missing column(s): " + ", ".join(missing))
    data = rows[1:]
    if not data:
        raise InputError(path, "no data rows after the header")
    ncol = len(header)
    for lineno, r in enumerate(data, start=2):
        if len(r) != ncol:
            raise InputError(path, f"line {lineno}: {len(r)} fields, header has {ncol}")
    table = {"__header__": header, "__nrows__": len(data)}
    for j, name in enumerate(header):
        if name in table:
            raise InputError(path, f"duplicate column '{name}'")
        col = [r[j].strip() for r in data]
        if name in string_columns:
            table[name] = col
            continue
        values = np.empty(len(col))
        for i, field in enumerate(col):
            if field == "":
                if allow_empty_fields:
                    values[i] = np.nan
                    continue
                raise InputError(path, f"line {i + 2}: empty value in column '{name}'")
            try:
                values[i] = float(field)
            except ValueError:
                if allow_empty_fields:
                    values[i] = np.nan
                    continue
                raise InputError(path, f"line {i + 2}: column '{name}': not a number: "
                                       f"'{field[:40]}'") from None
        table[name] = values
    return table


def read_json(path):
    if not os.path.exists(path):
        raise InputError(path, "file not found")
    try:
        with open(path, encoding="utf-8") as fh:
            doc = json.load(fh)
    except json.JSONDecodeError as exc:
        raise InputError(path, f"malformed JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") \
            from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(path, f"cannot read: {exc}") from None
    if not isinstance(doc, dict):
        raise InputError(path, "expected a JSON object at the top level")
    return doc


def json_get(doc, keypath, path, kind=None, allow_null=False):
    """doc['a']['b']... for keypath 'a.b...'; InputError naming the key when it is missing."""
    cur = doc
    for key in keypath.split("."):
        if not isinstance(cur, dict) or key not in cur:
            raise InputError(path, f"missing key '{keypath}'")
        cur = cur[key]
    if cur is None and allow_null:
        return None
    if kind == "number":
        if isinstance(cur, bool) or not isinstance(cur, (int, float)) or not math.isfinite(cur):
            raise InputError(path, f"key '{keypath}' must be a finite number, got {cur!r}")
        return float(cur)
    return cur


def read_run(outdir):
    """Read a jumpsim run directory: returns (timeseries table, events list, summary dict)."""
    if not os.path.exists(outdir):
        raise InputError(outdir, "output directory not found")
    if not os.path.isdir(outdir):
        raise InputError(outdir, "not a directory (expected a jumpsim run output directory)")
    ts_path = os.path.join(outdir, "timeseries.csv")
    ev_path = os.path.join(outdir, "events.csv")
    sm_path = os.path.join(outdir, "summary.json")
    summary = read_json(sm_path)
    ts = read_csv_table(ts_path, TIMESERIES_REQUIRED, string_columns=("phase", "feet_phase"))
    t = ts["t_s"]
    if not np.all(np.isfinite(t)):
        raise InputError(ts_path, "non-finite time value in column 't_s'")
    if np.any(np.diff(t) < 0):
        raise InputError(ts_path, "column 't_s' is not non-decreasing")
    ev = read_csv_table(ev_path, EVENTS_REQUIRED,
                        string_columns=("event", "phase_from", "phase_to"), allow_empty_fields=True)
    events = []
    for i in range(ev["__nrows__"]):
        events.append({"event": ev["event"][i], "t_s": float(ev["t_s"][i])})
    for k in ("biped.shin", "biped.thigh", "biped.trunk"):
        for q in ("length", "mass", "com"):
            json_get(summary, f"config.{k}.{q}", sm_path, kind="number")
    return ts, events, summary


def link_params(summary, path="summary.json"):
    """(lengths, masses, com distances) of (shin, thigh, trunk) from summary['config']['biped']."""
    lengths = tuple(json_get(summary, f"config.biped.{k}.length", path, "number") for k in LINKS)
    masses = tuple(json_get(summary, f"config.biped.{k}.mass", path, "number") for k in LINKS)
    coms = tuple(json_get(summary, f"config.biped.{k}.com", path, "number") for k in LINKS)
    return lengths, masses, coms


def foot_params(summary):
    """(heel, toe, height) of the feet (config.biped.foot, docs/feet.md), or None without feet."""
    foot = summary.get("config", {}).get("biped", {}).get("foot")
    if not isinstance(foot, dict) or not foot.get("mass"):
        return None
    return tuple(float(foot.get(k, 0.0)) for k in ("heel", "toe", "height"))


def event_times(events, name):
    return [e["t_s"] for e in events if e["event"] == name and math.isfinite(e["t_s"])]


def first_event(events, name):
    times = event_times(events, name)
    return times[0] if times else None


def failure_events(events):
    return [e for e in events if e["event"] not in FAILURE_FREE_EVENTS]


# ----------------------------------------------------------------------------------------------
# Kinematics


def joint_positions(row, lengths, foot=None):
    """Forward kinematics of the model (docs/model.md).

    row: a mapping with alpha1_rad, alpha2_rad, alpha3_rad, x_m, y_m (scalars or numpy arrays);
    lengths: (l1, l2, l3) = shin, thigh, trunk lengths.
    Returns {'a': leg tips, 'b': knee, 'c': hip, 'd': head}, each a numpy array of shape (2,)
    (or (2, n) for array input): b = a + l1(-sin a1, cos a1), c = b + l2(-sin a2, cos a2),
    d = c + l3(-sin a3, cos a3). With foot = (heel, toe, height) and a beta_rad in row (a run with
    feet, docs/feet.md: a is the ankle) also 'heel' and 'toe', a - h n + s u with
    u = (cos beta, sin beta), n = (-sin beta, cos beta), s = -heel and toe.
    """
    l1, l2, l3 = lengths
    a1 = np.asarray(row["alpha1_rad"], dtype=float)
    a2 = np.asarray(row["alpha2_rad"], dtype=float)
    a3 = np.asarray(row["alpha3_rad"], dtype=float)
    a = np.array([np.asarray(row["x_m"], dtype=float), np.asarray(row["y_m"], dtype=float)])
    b = a + l1 * np.array([-np.sin(a1), np.cos(a1)])
    c = b + l2 * np.array([-np.sin(a2), np.cos(a2)])
    d = c + l3 * np.array([-np.sin(a3), np.cos(a3)])
    pts = {"a": a, "b": b, "c": c, "d": d}
    if foot is not None and "beta_rad" in row:
        heel, toe, h = foot
        be = np.asarray(row["beta_rad"], dtype=float)
        u, n = np.array([np.cos(be), np.sin(be)]), np.array([-np.sin(be), np.cos(be)])
        pts["heel"] = a - h * n - heel * u
        pts["toe"] = a - h * n + toe * u
    return pts


def table_row(table, i):
    """Row i of a table from read_csv_table as a dict of scalars."""
    return {k: (v[i]) for k, v in table.items() if not k.startswith("__")}


# ----------------------------------------------------------------------------------------------
# Writing figures (their look: scripts/jumpsim_plot/style.py)


def parse_formats(text, allowed=("png", "svg", "pdf")):
    fmts = [f.strip().lower().lstrip(".") for f in text.split(",") if f.strip()]
    bad = [f for f in fmts if f not in allowed]
    if not fmts or bad:
        raise InputError("--format", f"unsupported format(s) {', '.join(bad) or '(none)'}; "
                                     f"choose from {', '.join(allowed)}")
    return list(dict.fromkeys(fmts))


def parse_sweep_figure_args(prog, description, argv, default_dpi):
    """The command line of a figure drawn from a sweep's results.csv (plot_sweep.py,
    plot_forward_sweep.py): the CSV, --out, --format, --dpi and --quiet; a bad --dpi or --format
    is an InputError."""
    import argparse

    p = argparse.ArgumentParser(prog=prog, description=description)
    p.add_argument("results", metavar="results.csv", help="sweep results CSV")
    p.add_argument("--out", metavar="FIGDIR", help="output directory (default: next to the "
                                                   "CSV, in figures/)")
    p.add_argument("--format", default="png,svg", help="comma-separated: png, svg, pdf "
                                                       "(default png,svg)")
    p.add_argument("--dpi", type=float, default=default_dpi, help="raster resolution")
    p.add_argument("--quiet", action="store_true", help="do not list the files written")
    args = p.parse_args(argv)
    if not (args.dpi > 0 and math.isfinite(args.dpi)):
        raise InputError("--dpi", "must be a positive number")
    args.formats = parse_formats(args.format)
    return args


def ensure_dir(path):
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise InputError(path, f"cannot create output directory: {exc.strerror}") from None
    if not os.path.isdir(path):
        raise InputError(path, "output path exists and is not a directory")


def save_figure(fig, figdir, name, formats, dpi):
    """Save fig as figdir/name.<fmt> for each format; returns the paths written.

    No bbox_inches='tight': the PNG is exactly figsize*dpi pixels."""
    written = []
    for fmt in formats:
        path = os.path.join(figdir, f"{name}.{fmt}")
        try:
            fig.savefig(path, format=fmt, dpi=dpi)
        except OSError as exc:
            raise InputError(path, f"cannot write figure: {exc.strerror}") from None
        written.append(path)
    plt.close(fig)
    return written
