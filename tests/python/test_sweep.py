"""jumpsim.sweep against `jumpsim sweep`: results.csv's columns and values; threads, GIL, Ctrl-C."""

import math
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from conftest import cli, config_path, number, read_csv, same_numbers


def assert_equals_results_csv(table, path):
    rows = read_csv(path)
    assert list(table.dtype.names) == list(rows[0].keys())
    assert len(table) == len(rows)
    for col in table.dtype.names:
        if col in ("status", "message"):
            assert list(table[col]) == [row[col] for row in rows], col
        else:
            assert same_numbers(table[col], [number(row[col]) for row in rows]), col


def test_sweep_equals_results_csv(jumpsim, tmp_path):
    # Γbp from too weak to lift off through a high jump, with and without knee springs, and a
    # shin whose centre of mass is outside it (invalid_config) on a second axis
    cli("sweep", config_path("paper"), "--grid", "control.thrust_torque=40:600:40", "--grid",
        "springs.k_knee=0,75", "--grid", "biped.shin.com=0.18,0.6", "--out", str(tmp_path),
        "--threads", "2", "--quiet")
    cfg = jumpsim.Config.paper()
    table = jumpsim.sweep(cfg, grid={"control.thrust_torque": np.arange(40, 601, 40),
                                     "springs.k_knee": [0, 75], "biped.shin.com": "0.18,0.6"},
                          threads=2)
    assert_equals_results_csv(table, tmp_path / "results.csv")
    statuses = set(table["status"])
    assert {"ok", "invalid_config"} <= statuses and len(statuses) >= 3  # failures too
    assert all(m for s, m in zip(table["status"], table["message"]) if s != "ok")


def test_sweep_spec_strings_and_pandas(jumpsim, tmp_path):
    pd = pytest.importorskip("pandas")
    cli("sweep", config_path("springs"), "--grid", "springs.k_hip=0:100:25", "--out",
        str(tmp_path), "--quiet", "-j", "1")
    cfg = jumpsim.Config.from_yaml(config_path("springs"))
    table = jumpsim.sweep(cfg, grid={"springs.k_hip": "0:100:25"}, threads=1)
    assert_equals_results_csv(table, tmp_path / "results.csv")
    df = jumpsim.sweep(cfg, grid={"springs.k_hip": "0:100:25"}, threads=1, as_pandas=True)
    assert isinstance(df, pd.DataFrame) and list(df.columns) == list(table.dtype.names)
    assert same_numbers(df["max_com_rise_m"], table["max_com_rise_m"])


def test_a_forward_sweep_has_the_forward_columns_as_results_csv(jumpsim, tmp_path):
    # configs/forward.yaml over a = 0 (the jump with feet), 1.5 and 2.5 (the centre of pressure
    # leaves the sole), lowered friction: the a = 1.5 points slip after their touchdown (the
    # landing's ratio 0.2 > 0.16), the a = 1 points stay below it (0.158)
    grid = ["--grid", "control.thrust_torque=250,300", "--grid",
            "control.forward.acceleration=0,1,1.5,2.5", "--set", "landing.friction=0.16"]
    cli("sweep", config_path("forward"), *grid, "--out", str(tmp_path), "--quiet", "-j", "2")
    cfg = jumpsim.Config.from_yaml(config_path("forward"), overrides=["landing.friction=0.16"])
    table = jumpsim.sweep(cfg, {"control.thrust_torque": [250, 300],
                                "control.forward.acceleration": [0, 1, 1.5, 2.5]}, threads=2)
    assert_equals_results_csv(table, tmp_path / "results.csv")
    names = list(table.dtype.names)
    forward = ["distance_m", "takeoff_com_velocity_x_mps", "takeoff_angle_rad",
               "peak_friction_ratio"]
    assert names[-5:] == forward + ["message"]
    a = table["control.forward.acceleration"]
    assert np.isnan(table["distance_m"][a == 0]).all()
    assert (table["status"][a == 1] == "ok").all() and (table["distance_m"][a == 1] > 0).all()
    slip = table[table["status"] == "slip"]
    assert len(slip) == 2 and (slip["control.forward.acceleration"] == 1.5).all()
    assert (slip["peak_friction_ratio"] > 0.16).all() and (slip["distance_m"] > 0).all()
    assert (table["status"][a == 2.5] == "cop_outside_foot").all()
    # a single forward run's metrics are its row's columns, the forward ones included
    r = jumpsim.run(cfg.with_values({"control.thrust_torque": 300,
                                     "control.forward.acceleration": 1}), timeseries=False)
    assert list(r.metrics) == names[names.index("status") + 1:-1]
    row = table[(table["control.thrust_torque"] == 300) & (a == 1)][0]
    for name, value in r.metrics.items():
        assert same_numbers([row[name]], [value]), name
    assert list(jumpsim.run(jumpsim.Config.paper(), timeseries=False).metrics)[-1] != "distance_m"
    # a sweep of vertical jumps: the columns it always had
    paper = jumpsim.sweep(jumpsim.Config.paper(), {"control.thrust_torque": [300]}, threads=1)
    assert "distance_m" not in paper.dtype.names


def test_sweep_rows_do_not_depend_on_threads(jumpsim):
    cfg = jumpsim.Config.paper()
    grid = {"control.thrust_torque": np.linspace(250, 350, 9), "springs.k_hip": [0, 30]}
    one = jumpsim.sweep(cfg, grid, threads=1)
    two = jumpsim.sweep(cfg, grid, threads=2)
    assert one.tobytes() == two.tobytes()
    # each point is the single run's metrics
    r = jumpsim.run(cfg.with_values({"control.thrust_torque": 287.5, "springs.k_hip": 30}),
                    timeseries=False)
    row = one[(one["control.thrust_torque"] == 287.5) & (one["springs.k_hip"] == 30)][0]
    for name, value in r.metrics.items():
        assert same_numbers([row[name]], [value]), name


@pytest.mark.parametrize("grid, key, words", [
    ({"control.thrust_torqe": [1]}, "control.thrust_torqe", "did you mean"),
    ({"landing.contact": [1]}, "landing.contact", "choice key"),
    ({"springs.k_knee": [0, -1]}, "springs.k_knee", ">= 0"),
    ({"springs.k_knee": "0:10:-1"}, "springs.k_knee", "step"),
    ({"springs.k_knee": "a,b"}, "springs.k_knee", ""),
    ({"springs.k_knee": []}, "springs.k_knee", "at least one"),
    ({"springs.k_knee": [float("nan")]}, "springs.k_knee", "finite"),
    ({"springs.k_knee": ["1"]}, "springs.k_knee", "number"),
    ({"springs.k_knee": [True]}, "springs.k_knee", "number"),
    ({"springs.k_knee": 5}, "springs.k_knee", "sequence"),
    ({"simulation.max_steps": [10.5]}, "simulation.max_steps", "whole number"),
])
def test_bad_grids_raise_config_error_before_running(jumpsim, grid, key, words):
    with pytest.raises(jumpsim.ConfigError) as e:
        jumpsim.sweep(jumpsim.Config.paper(), grid)
    assert e.value.key == key and key in str(e.value) and words in str(e.value)


def test_sweep_argument_types(jumpsim):
    with pytest.raises(TypeError):
        jumpsim.sweep("paper", {"springs.k_knee": [0]})
    with pytest.raises(TypeError):
        jumpsim.sweep(jumpsim.Config.paper(), [("springs.k_knee", [0])])
    with pytest.raises(ValueError):
        jumpsim.sweep(jumpsim.Config.paper(), {"springs.k_knee": [0]}, threads=-1)


def test_sweep_releases_the_gil(jumpsim):
    """A Python thread keeps running while a sweep goes."""
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    t0 = time.perf_counter()
    jumpsim.sweep(jumpsim.Config.paper(), {"control.thrust_torque": np.arange(200, 600, 0.5)},
                  threads=1)
    t1 = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if t0 < x < t1]
    assert t1 - t0 > 0.2
    # holding the GIL, the C++ loop would let the ticker run not at all (it never yields)
    assert len(during) >= 10


def test_ctrl_c_stops_a_sweep_promptly(jumpsim):
    """SIGINT in a child running a long sweep: KeyboardInterrupt within a fraction of a second."""
    code = """
import sys, time, jumpsim, numpy as np
cfg = jumpsim.Config.paper()
print("start", flush=True)
t0 = time.perf_counter()
try:
    jumpsim.sweep(cfg, {"control.thrust_torque": np.arange(200, 600, 0.01)}, threads=2)
    print("finished")
except KeyboardInterrupt:
    print("interrupted", flush=True)
    t = time.perf_counter()
    print(t, flush=True)
"""
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "start"
    time.sleep(1.0)
    sent = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    done = time.perf_counter()
    assert p.returncode == 0
    assert out.splitlines()[0] == "interrupted"
    assert done - sent < 2.0  # the sweep has 40000 points (≈ 20 s): it did not run to the end


def test_an_interrupted_sweep_keeps_its_finished_rows(jumpsim):
    """Ctrl-C: the KeyboardInterrupt carries the rows finished so far (err.partial), the first in
    grid order, equal to an uninterrupted sweep's; as a numpy array and as a DataFrame."""
    code = """
import sys, jumpsim, numpy as np
cfg = jumpsim.Config.paper().set("simulation.t_end", 1.2)
values = np.arange(200, 600, 0.01)
as_pandas = sys.argv[1] == "pandas"
print("start", flush=True)
try:
    jumpsim.sweep(cfg, {"control.thrust_torque": values}, threads=2, as_pandas=as_pandas)
    print("finished")
except KeyboardInterrupt as err:
    part = err.partial
    n = len(part)
    assert 0 < n < len(values), n
    assert "err.partial" in str(err), str(err)
    whole = jumpsim.sweep(cfg, {"control.thrust_torque": values[:n]}, threads=1,
                          as_pandas=as_pandas)
    names = list(part.columns) if as_pandas else list(part.dtype.names)
    assert names == (list(whole.columns) if as_pandas else list(whole.dtype.names))
    for c in names:
        a, b = np.asarray(part[c]), np.asarray(whole[c])
        if a.dtype.kind == "f":
            np.testing.assert_array_equal(a, b)
        else:
            assert list(a) == list(b), c
    print("kept", n, flush=True)
"""
    for kind in ("numpy", "pandas"):
        if kind == "pandas":
            pytest.importorskip("pandas")
        p = subprocess.Popen([sys.executable, "-c", code, kind], stdout=subprocess.PIPE,
                             text=True)
        assert p.stdout.readline().strip() == "start"
        time.sleep(0.5)
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=60)
        assert p.returncode == 0, out
        assert out.startswith("kept "), out
