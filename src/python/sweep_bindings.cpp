// jumpsim._jumpsim: sweep, solve and optimize with the CLI's semantics: the checks of
// io/design_runs.hpp, the thread pool, crouch cache and point run of design/sweep.hpp and
// design/sweep_point.hpp, the searches of design/constrained_search.hpp and the JSON of
// io/reports.hpp. The GIL is released while the runs go; the calling thread polls for Ctrl-C and
// stops them.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "common.hpp"
#include "config.hpp"
#include "constrained_search.hpp"
#include "design_runs.hpp"
#include "number_text.hpp"
#include "reports.hpp"
#include "results_csv.hpp"
#include "sweep.hpp"

namespace jumpsim::python {

namespace {

// One axis from Python: a --grid spec string ("start:stop:step" or "v1,v2,...") or numbers.
GridAxis axis_of(const std::string& key, const py::object& spec, const std::string& origin) {
  if (py::isinstance<py::str>(spec)) {
    const std::string text = py::cast<std::string>(spec);
    try {
      return parse_grid_axis(key + "=" + text);
    } catch (const GridError& e) {
      throw ConfigError(origin, key, text, e.why());
    }
  }
  GridAxis ax;
  ax.key = key;
  for (py::handle v : py::reinterpret_borrow<py::iterable>(spec)) {
    if (PyBool_Check(v.ptr()) || !PyNumber_Check(v.ptr()))
      throw ConfigError(origin, key, py::str(py::repr(v)), "expected a number");
    const double x = PyFloat_AsDouble(v.ptr());
    if (x == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw ConfigError(origin, key, py::str(py::repr(v)), "expected a number");
    }
    if (!std::isfinite(x))
      throw ConfigError(origin, key, number_text(x), "expected a finite decimal number");
    ax.values.push_back(x);
  }
  if (ax.values.empty()) throw ConfigError(origin, key, "", "expected at least one value");
  return ax;
}

Grid grid_of(const std::vector<std::pair<std::string, py::object>>& axes) {
  Grid grid;
  double points = 1;
  for (const auto& [key, spec] : axes) {
    const std::string origin = fmt::format("grid['{}']", key);
    require_numeric_key(origin, key);
    for (const GridAxis& a : grid.axes)
      if (a.key == key) throw ConfigError(origin, key, "", "given twice");
    grid.axes.push_back(axis_of(key, spec, origin));
    points *= static_cast<double>(grid.axes.back().values.size());
    if (points > 1e9) throw ConfigError(origin, key, "", "the grid has more than 1e9 points");
  }
  return grid;
}

// Returns (columns of results.csv, values[points, axes + metrics], statuses, messages, done,
// interrupted): on Ctrl-C the pool stops and the first `done` rows (in grid order) are complete;
// the Python side raises KeyboardInterrupt carrying them.
py::tuple sweep(const py::object& cfg, const std::vector<std::pair<std::string, py::object>>& axes,
                unsigned threads) {
  const Params base = as_params(cfg);
  const SweepSetup setup = config_sweep(
      base, grid_of(axes), [&](std::size_t a) { return fmt::format("grid['{}']", axes[a].first); });
  const Grid& grid = setup.grid;
  std::vector<std::string> keys;
  for (const GridAxis& a : grid.axes) keys.push_back(a.key);
  std::vector<std::string> columns;
  for (const std::string& c : split_csv_header(results_header(keys, false, setup.columns)))
    columns.push_back(c);

  const std::size_t total = grid.size();
  const std::size_t width = grid.axes.size() + setup.columns.size();
  py::array_t<double> values({total, width});
  double* out = values.mutable_data();
  std::vector<std::string> statuses(total), messages(total);
  std::size_t done = 0;
  bool interrupted = false;
  {
    py::gil_scoped_release nogil;
    PoolOptions pool;
    pool.threads = threads;
    pool.progress_interval_s = 0.05;  // how often the calling thread looks for Ctrl-C
    CrouchCache crouches;
    SignalPoll poll;
    try {
      run_ordered(
          total, pool, [&](std::size_t index) { return run_point(setup, index, crouches); },
          [&](std::size_t index, PointOutcome&& o) {
            const auto pt = grid.point(index);
            double* row = out + index * width;
            std::copy(pt.begin(), pt.end(), row);
            std::copy(o.metrics.begin(), o.metrics.end(), row + pt.size());
            statuses[index] = std::move(o.status);
            messages[index] = std::move(o.message);
            done = index + 1;  // rows come in grid order
            poll();
          },
          [&](const SweepProgress&) { poll(); });
    } catch (const Interrupted&) {
      py::gil_scoped_acquire gil;
      PyErr_Clear();  // the KeyboardInterrupt is raised again, with the finished rows
      interrupted = true;
    }
  }
  return py::make_tuple(columns, values, statuses, messages, done, interrupted);
}

// Runs `search(stop)` without the GIL; `stop` looks for Ctrl-C (taking the GIL for it) before every
// run, and a KeyboardInterrupt is raised once the search has ended.
template <class F>
auto without_gil(F&& search) {
  bool interrupted = false;
  py::gil_scoped_release nogil;
  SignalPoll poll(std::chrono::milliseconds(0));
  const StopHook stop = [&] {
    if (interrupted) return true;
    try {
      poll();
    } catch (const Interrupted&) {
      interrupted = true;
    }
    return interrupted;
  };
  CrouchCache crouches;
  auto out = search(crouches, stop);
  if (interrupted) {
    py::gil_scoped_acquire gil;
    throw py::error_already_set();
  }
  return out;
}

// A report's JSON (solve.json, optimize.json) without the "config" and "set" of the CLI's.
py::object report_dict(const std::string& json_text, const std::string& last_failure) {
  py::dict d = json_loads(json_text);
  for (const char* k : {"config", "set"})
    if (d.contains(k)) PyDict_DelItemString(d.ptr(), k);
  if (!d.contains("last_failure")) d["last_failure"] = last_failure;
  return d;
}

py::object solve(const py::object& cfg, const std::string& metric, double target,
                 const std::string& vary, std::optional<std::pair<double, double>> bracket,
                 double tol, int max_iter) {
  const Params base = as_params(cfg);
  SolveProblem pb;
  pb.metric = &require_metric("solve: target", metric);
  if (!std::isfinite(target))
    throw ConfigError("solve: target", metric, number_text(target),
                      "expected a finite decimal number");
  require_numeric_key("solve: vary", vary);
  if (!(tol >= 0) || !std::isfinite(tol))
    throw ConfigError("solve: tol", "tol", number_text(tol), "expected a tolerance >= 0");
  if (max_iter < 0)
    throw ConfigError("solve: max_iter", "max_iter", std::to_string(max_iter),
                      "expected a count >= 0");
  if (bracket) check_interval("solve: bracket", vary, bracket->first, bracket->second);
  pb.root.target = target;
  pb.root.start = *get_number(base, vary);
  pb.root.tol = tol;
  pb.root.max_iterations = max_iter;
  pb.root.bracket = bracket;
  const SolveOutcome out = without_gil([&](CrouchCache& crouches, const StopHook& stop) {
    SolveProblem p = pb;
    p.vary = config_key_var(vary, stop);
    return solve_key(crouches, base, p);
  });
  pb.vary = config_key_var(vary);
  return report_dict(solve_json_text({"", {}}, pb, out), out.last_failure);
}

using VaryRange = std::tuple<std::string, double, double>;

// The problem of optimize() as the CLI's parse_vary and parse_constraint build it.
OptimizeProblem optimize_problem(const Params& base, const std::string& minimize,
                                 const std::vector<VaryRange>& vary,
                                 std::optional<std::pair<std::string, double>> subject_to,
                                 const std::string& adjust,
                                 std::optional<std::pair<double, double>> adjust_bracket) {
  OptimizeProblem pb;
  pb.objective = &require_metric("optimize: minimize", minimize);
  if (vary.empty()) throw ConfigError("optimize: vary", "", "", "expected at least one key");
  for (const auto& [key, lo, hi] : vary) {
    const std::string origin = fmt::format("optimize: vary['{}']", key);
    require_numeric_key(origin, key);
    check_interval(origin, key, lo, hi);
    for (double x : {lo, hi}) {  // the ends must be valid values of the key
      Params p = base;
      set_number(p, key, x, origin);
    }
    for (const KeyVar& k : pb.vars)
      if (k.path == key) throw ConfigError("optimize: vary", key, "", "given twice");
    pb.vars.push_back(config_key_var(key));
    pb.box.push_back({lo, hi});
    pb.start.push_back(std::clamp(*get_number(base, key), lo, hi));
  }
  if (subject_to.has_value() == adjust.empty())
    throw ConfigError("optimize: subject_to/adjust", adjust, "", "give both or neither");
  if (!subject_to) return pb;
  Constraint c;
  c.metric = &require_metric("optimize: subject_to", subject_to->first);
  c.value = subject_to->second;
  if (!std::isfinite(c.value))
    throw ConfigError("optimize: subject_to", subject_to->first, number_text(c.value),
                      "expected a finite decimal number");
  require_numeric_key("optimize: adjust", adjust);
  for (const KeyVar& k : pb.vars)
    if (k.path == adjust) throw ConfigError("optimize: adjust", adjust, "", "is also a vary key");
  if (adjust_bracket)
    check_interval("optimize: adjust_bracket", adjust, adjust_bracket->first,
                   adjust_bracket->second);
  c.bracket = adjust_bracket;
  c.adjust = config_key_var(adjust);
  c.adjust_start = *get_number(base, adjust);
  pb.constraint = std::move(c);
  return pb;
}

py::object optimize(const py::object& cfg, const std::string& minimize,
                    const std::vector<VaryRange>& vary,
                    std::optional<std::pair<std::string, double>> subject_to,
                    const std::string& adjust,
                    std::optional<std::pair<double, double>> adjust_bracket, double tol,
                    int max_iter) {
  const Params base = as_params(cfg);
  OptimizeProblem pb = optimize_problem(base, minimize, vary, subject_to, adjust, adjust_bracket);
  if (!(tol > 0 && tol < 1))
    throw ConfigError("optimize: tol", "tol", number_text(tol), "expected 0 < tol < 1");
  if (max_iter < 1)
    throw ConfigError("optimize: max_iter", "max_iter", std::to_string(max_iter),
                      "expected a count >= 1");
  pb.options.x_rel_tol = tol;
  pb.options.max_iterations = max_iter;
  pb.options.max_evaluations = 30 * max_iter;
  const OptimizeOutcome out = without_gil([&](CrouchCache& crouches, const StopHook& stop) {
    OptimizeProblem p = pb;
    for (KeyVar& k : p.vars) k = config_key_var(k.path, stop);
    if (p.constraint) p.constraint->adjust = config_key_var(adjust, stop);
    return optimize_keys(crouches, base, p);
  });
  return report_dict(optimize_json_text({"", {}}, pb, out), out.last_failure);
}

}  // namespace

void bind_design(py::module_& m) {
  m.def("_sweep", &sweep, py::arg("config"), py::arg("axes"), py::arg("threads") = 0);
  m.def("_solve", &solve, py::arg("config"), py::arg("metric"), py::arg("target"), py::arg("vary"),
        py::arg("bracket") = std::nullopt, py::arg("tol") = 0.0, py::arg("max_iter") = 100);
  m.def("_optimize", &optimize, py::arg("config"), py::arg("minimize"), py::arg("vary"),
        py::arg("subject_to") = std::nullopt, py::arg("adjust") = "",
        py::arg("adjust_bracket") = std::nullopt, py::arg("tol") = 1e-6, py::arg("max_iter") = 200);
}

}  // namespace jumpsim::python
