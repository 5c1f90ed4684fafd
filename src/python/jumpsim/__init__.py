"""jumpsim: the vertical jump of a planar biped (Aoustin & Formalskii) in Python.

The simulator of the ``jumpsim`` command line, without files in between::

    import jumpsim
    cfg = jumpsim.Config.paper().set("control.thrust_torque", 600)
    r = jumpsim.run(cfg)                 # one jump: r.status, r.summary, r.events, r.timeseries
    r.write("out/paper")                 # the CLI's three files, byte for byte
    table = jumpsim.sweep(cfg, grid={"control.thrust_torque": range(200, 601, 10)}, threads=2)

Configs are immutable values: ``set`` and ``with_values`` return a new Config. Every check of the
CLI (unknown keys with their near miss, ranges, the rules across keys) raises
:class:`ConfigError`, a ``ValueError`` with ``.key`` and ``.value``. A run that fails physically
(no take-off, a fall, ...) is a :class:`Result` whose ``status`` says so, not an exception.
See docs/python.md.
"""

from __future__ import annotations

from typing import (Any, Dict, Iterable, List, Mapping, NamedTuple, Optional, Sequence, Tuple,
                    Union)

from pathlib import Path

import numpy as np

from . import _jumpsim
from ._jumpsim import Config, Dynamics, Impact, Model, Result

__version__: str = _jumpsim.__version__

__all__ = [
    "Config", "ConfigError", "Dynamics", "GridSpec", "Impact", "Key", "Metric", "Model", "PHASES",
    "Result", "Value",
    "__version__", "keys", "metrics", "optimize", "run", "solve", "sweep",
]


class ConfigError(ValueError):
    """A bad configuration key, value or type: the CLI's message, plus where it went wrong.

    Attributes: ``key`` (the key path, "" when the error is not about one key), ``value`` (the
    offending value as text, "" when none), ``source`` (the file or call that gave it) and ``line``
    (1-based line in the YAML file, or None).
    """

    def __init__(self, message: str, key: str = "", value: str = "", source: str = "",
                 line: Optional[int] = None) -> None:
        super().__init__(message, key, value, source, line)
        self.key = key
        self.value = value
        self.source = source
        self.line = line

    def __str__(self) -> str:
        return str(self.args[0])


_jumpsim._register_config_error(ConfigError)

#: The phase names; the ``phase`` column of ``Result.timeseries`` holds their indices.
PHASES: Tuple[str, ...] = tuple(_jumpsim._phases())


#: A config value: a float (number keys), an int (integer keys) or a str (choice keys).
Value = Union[float, int, str]


class Key(NamedTuple):
    """One configuration key (``jumpsim keys``)."""

    name: str
    kind: str  # "number", "integer" or "choice"
    unit: str  # SI unit, "" when dimensionless
    default: Union[float, int, str]
    range: str  # the valid range, in words
    meaning: str
    choices: Tuple[str, ...]  # for choice keys


class Metric(NamedTuple):
    """One metric of a run: a results column, a target of solve, an objective of optimize."""

    name: str
    meaning: str


def keys() -> List[Key]:
    """The key table, in the order of configs/paper.yaml (as ``jumpsim keys``)."""
    return [Key(*k) for k in _jumpsim.keys()]


def metrics() -> List[Metric]:
    """The metrics, in the order of results.csv's columns."""
    return [Metric(*m) for m in _jumpsim.metrics()]


# --- Config ----------------------------------------------------------------------------------


def _paper() -> Config:
    """The bundled defaults: the paper's jump (configs/paper.yaml), Γbp = 300 N·m, no springs."""
    return Config()


def _bundled(name: str) -> Config:
    """A bundled config by name ("paper", "springs", "high_jump"): configs/NAME.yaml, shipped
    inside the package, so that it loads from any directory, build tree or installed."""
    folder = Path(__file__).resolve().parent / "configs"
    names = sorted(p.stem for p in folder.glob("*.yaml"))
    if name not in names:
        raise ConfigError(f"Config.bundled: '{name}' is not a bundled config; expected one of: "
                          + ", ".join(names), value=str(name), source="Config.bundled")
    return Config.from_yaml(str(folder / f"{name}.yaml"))


def _config_repr(self: Config) -> str:
    return "jumpsim.Config.from_yaml_text('''\n" + self.to_yaml() + "''')"


Config.paper = staticmethod(_paper)  # type: ignore[attr-defined]
Config.bundled = staticmethod(_bundled)  # type: ignore[attr-defined]
Config.__repr__ = _config_repr  # type: ignore[assignment]


# --- Result ----------------------------------------------------------------------------------


def _to_pandas(self: Result) -> Any:
    """The time series as a pandas DataFrame (a copy), ``phase`` as a Categorical of names.

    Needs pandas; raises ValueError for a run made with ``timeseries=False``.
    """
    import pandas as pd

    ts = self.timeseries
    if ts is None:
        raise ValueError("this Result has no time series (run with timeseries=True)")
    df = pd.DataFrame({name: np.array(ts[name]) for name in ts.dtype.names})
    df["phase"] = pd.Categorical.from_codes(df["phase"].to_numpy(), categories=list(PHASES))
    return df


def _events_pandas(self: Result) -> Any:
    """The event table (events.csv) as a pandas DataFrame."""
    import pandas as pd

    return pd.DataFrame(self.events)


def _result_repr(self: Result) -> str:
    s = self.summary
    return (f"<jumpsim.Result status={self.status!r} "
            f"max_com_rise_m={s['jump']['max_com_rise_m']!r} "
            f"energy_total_J={s['energy']['total_J']!r}>")


Result.to_pandas = _to_pandas  # type: ignore[attr-defined]
Result.events_pandas = _events_pandas  # type: ignore[attr-defined]
Result.__repr__ = _result_repr  # type: ignore[assignment]

def run(config: Config, timeseries: bool = True) -> Result:
    """Simulates one jump, as ``jumpsim run``.

    Args:
        config: the configuration (``Config.paper()``, ``Config.from_yaml(path)``, ...).
        timeseries: keep the time series (``Result.timeseries``, timeseries.csv); False is what
            ``--no-timeseries`` does and is cheaper.

    Returns:
        A Result. A physical or numerical failure (no take-off, a fall, the step limit) is a
        Result whose ``status`` names it, not an exception. The GIL is released while it runs.
    """
    if not isinstance(config, Config):
        raise TypeError(f"run() needs a jumpsim.Config, got {type(config).__name__}")
    return _jumpsim.run(config, timeseries)


# --- sweep, solve, optimize ------------------------------------------------------------------

GridSpec = Union[str, Iterable[float], "np.ndarray[Any, Any]"]


def sweep(config: Config, grid: Mapping[str, GridSpec], threads: int = 0,
          as_pandas: bool = False) -> Any:
    """Runs a grid of jumps, as ``jumpsim sweep`` (results.csv's rows, in grid order).

    Args:
        config: the base configuration.
        grid: key path → values: an array or iterable of numbers, or a --grid spec string
            ("start:stop:step", stop included, or "v1,v2,..."). The Cartesian product, first key
            slowest. Every value is checked as the CLI does (ConfigError before anything runs);
            points that break a rule across keys come back as status "invalid_config".
        threads: worker threads (0: the hardware's concurrency).
        as_pandas: return a pandas DataFrame instead of a numpy structured array.

    Returns:
        results.csv's columns: the axis keys, ``status``, the metrics (NaN where undefined; in a
        sweep of forward jumps, one whose base or an axis has control.forward.acceleration != 0,
        also distance_m, takeoff_com_velocity_x_mps, takeoff_angle_rad, peak_friction_ratio),
        ``message``. The GIL is released while the runs go; Ctrl-C stops the pool and raises
        KeyboardInterrupt, whose ``partial`` attribute holds the rows finished so far (the
        first ones in grid order, of the same type as the return value).
    """
    if not isinstance(config, Config):
        raise TypeError(f"sweep() needs a jumpsim.Config, got {type(config).__name__}")
    if not isinstance(grid, Mapping):
        raise TypeError("grid must be a mapping of key path → values")
    axes = []
    for key, spec in grid.items():
        if not isinstance(key, str):
            raise ConfigError(f"grid: {key!r}: a key is a string", key=repr(key), source="grid")
        if isinstance(spec, np.ndarray):
            spec = spec.ravel().tolist()
        elif not isinstance(spec, str):
            try:
                spec = list(spec)
            except TypeError:
                raise ConfigError(f"grid['{key}']: {key}: expected a sequence of numbers or a "
                                  "'start:stop:step' string", key=key, value=repr(spec),
                                  source="grid") from None
        axes.append((key, spec))
    if int(threads) < 0:
        raise ValueError("threads must be >= 0")
    columns, values, statuses, messages, done, interrupted = _jumpsim._sweep(config, axes,
                                                                              int(threads))
    if interrupted:
        err = KeyboardInterrupt(f"jumpsim.sweep interrupted: {done} of {len(statuses)} points "
                                "finished, kept in err.partial")
        err.partial = _sweep_rows(columns, values[:done], statuses[:done], messages[:done],
                                  len(axes), as_pandas)
        raise err
    return _sweep_rows(columns, values, statuses, messages, len(axes), as_pandas)


def _sweep_rows(columns: List[str], values: np.ndarray, statuses: List[str],
                messages: List[str], naxes: int, as_pandas: bool) -> Any:
    """results.csv's rows as a numpy structured array or a pandas DataFrame."""
    numeric = columns[:naxes] + columns[naxes + 1:-1]
    if as_pandas:
        import pandas as pd

        df = pd.DataFrame(values, columns=numeric)
        df.insert(naxes, "status", statuses)
        df["message"] = messages
        return df
    width_s = max([1] + [len(s) for s in statuses])
    width_m = max([1] + [len(s) for s in messages])
    dtype = np.dtype([(c, "<f8") for c in columns[:naxes]] + [("status", f"U{width_s}")]
                     + [(c, "<f8") for c in columns[naxes + 1:-1]] + [("message", f"U{width_m}")])
    out = np.empty(len(statuses), dtype=dtype)
    for i, c in enumerate(numeric):
        out[c] = values[:, i]
    out["status"] = statuses
    out["message"] = messages
    return out


def _metric_target(what: str, spec: Any) -> Tuple[str, float]:
    if isinstance(spec, str):
        name, eq, value = spec.partition("=")
        if not eq:
            raise ConfigError(f"{what} '{spec}': expected METRIC=VALUE, e.g. "
                              "max_com_rise_m=0.0913", value=spec, source=what)
        try:
            return name, float(value)
        except ValueError:
            raise ConfigError(f"{what}: {name} = '{value}': expected a finite decimal number",
                              key=name, value=value, source=what) from None
    if isinstance(spec, Mapping):
        if len(spec) != 1:
            raise ConfigError(f"{what}: expected one metric and its value", source=what)
        ((name, value),) = spec.items()
        return str(name), _number(what, str(name), value)
    if isinstance(spec, tuple) and len(spec) == 2:
        return str(spec[0]), _number(what, str(spec[0]), spec[1])
    raise ConfigError(f"{what}: expected 'METRIC=VALUE', (metric, value) or {{metric: value}}",
                      value=repr(spec), source=what)


def _number(what: str, key: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.number)):
        raise ConfigError(f"{what}: {key} = '{value!r}': expected a number", key=key,
                          value=repr(value), source=what)
    return float(value)


def _interval(what: str, key: str, spec: Any) -> Optional[Tuple[float, float]]:
    if spec is None:
        return None
    if isinstance(spec, str):
        lo, colon, hi = spec.partition(":")
        if not colon:
            raise ConfigError(f"{what}: {key} = '{spec}': expected lo:hi", key=key, value=spec,
                              source=what)
        spec = (lo, hi)
    try:
        lo, hi = spec
        return float(lo), float(hi)
    except (TypeError, ValueError):
        raise ConfigError(f"{what}: {key} = '{spec!r}': expected (lo, hi)", key=key,
                          value=repr(spec), source=what) from None


def solve(config: Config, target: Union[str, Tuple[str, float], Mapping[str, float]], vary: str,
          bracket: Union[None, str, Tuple[float, float]] = None, tol: float = 0.0,
          max_iter: int = 100) -> Dict[str, Any]:
    """Finds the value of one key at which a metric reaches a target, as ``jumpsim solve``.

    Brackets a sign change of metric − target (from `bracket`, else expanding from the config's
    value in 10 % steps, doubling), then refines it with TOMS 748.

    Args:
        config: the base configuration.
        target: "max_com_rise_m=0.0913", ("max_com_rise_m", 0.0913) or {"max_com_rise_m": 0.0913}.
        vary: the numeric key to adjust, e.g. "control.thrust_torque".
        bracket: (lo, hi) or "lo:hi", the search interval.
        tol: |metric − target| tolerance (0: 1e-9·|target|).
        max_iter: TOMS 748 iteration limit.

    Returns:
        solve.json's fields (without "config" and "set"): "vary", "target", "converged", "value"
        (the key's value found; None when not converged and nothing was found), "metric_value", "iterations", "evaluations", "bracket",
        "message", "metrics_at_solution", plus "last_failure" (the last failed run, "" if none).
        Not converging is ``converged == False``, not an exception (the CLI exits 3).
    """
    metric, value = _metric_target("solve: target", target)
    report: Dict[str, Any] = _jumpsim._solve(config, metric, value, vary,
                                             _interval("solve: bracket", vary, bracket),
                                             float(tol), int(max_iter))
    # solve.json has no "value" when nothing was found: here it is None, so that r["value"] holds.
    report.setdefault("value", None)
    # The search's message speaks the CLI's option; here the argument is bracket=.
    report["message"] = report.get("message", "").replace("give --bracket",
                                                          "give bracket=(lo, hi)")
    return report


def optimize(config: Config, minimize: str,
             vary: Union[Mapping[str, Union[str, Tuple[float, float]]], Sequence[str]],
             subject_to: Union[None, str, Tuple[str, float], Mapping[str, float]] = None,
             adjust: Optional[str] = None,
             adjust_bracket: Union[None, str, Tuple[float, float]] = None, tol: float = 1e-6,
             max_iter: int = 200) -> Dict[str, Any]:
    """Minimises a metric over one or more keys, as ``jumpsim optimize``.

    One key: Brent on [lo, hi]; several: NLopt Subplex in the box. With `subject_to` and `adjust`,
    every evaluation first solves `adjust` so that the constraint metric holds (nested TOMS 748).

    Args:
        config: the base configuration.
        minimize: the metric to minimise, e.g. "energy_total_J".
        vary: {key: (lo, hi) or "lo:hi"} or a list of "KEY=lo:hi" (as --vary).
        subject_to: "METRIC=VALUE", (metric, value) or {metric: value}: an equality constraint.
        adjust: the key solved for the constraint.
        adjust_bracket: its interval, (lo, hi) or "lo:hi" (else it expands from its value).
        tol: relative tolerance on the varied keys.
        max_iter: iteration limit per Brent search.

    Returns:
        optimize.json's fields (without "config" and "set"), plus "last_failure".
    """
    ranges: List[Tuple[str, float, float]] = []
    if isinstance(vary, Mapping):
        items = list(vary.items())
    else:
        if isinstance(vary, str):
            vary = [vary]
        items = []
        for v in vary:
            key, eq, spec = str(v).partition("=")
            if not eq:
                raise ConfigError(f"optimize: vary '{v}': expected KEY=lo:hi", value=str(v),
                                  source="optimize: vary")
            items.append((key, spec))
    for key, spec in items:
        iv = _interval(f"optimize: vary['{key}']", key, spec)
        assert iv is not None
        ranges.append((key, iv[0], iv[1]))
    st = None if subject_to is None else _metric_target("optimize: subject_to", subject_to)
    return _jumpsim._optimize(config, minimize, ranges, st, adjust or "",
                              _interval("optimize: adjust_bracket", adjust or "", adjust_bracket),
                              float(tol), int(max_iter))


def __dir__() -> List[str]:
    """The API (``__all__``), not the names the module imports for itself (typing, numpy)."""
    return sorted(__all__)
