// The config-key pieces of sweep, solve and optimize (design_runs.hpp).
#include "design_runs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "number_text.hpp"

namespace jumpsim {

namespace {

std::string metric_names() {
  std::string s;
  for (const auto* list : {&metrics(), &forward_metrics()})
    for (const Metric& m : *list) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

double require_number(const std::string& option, const std::string& what, const std::string& text) {
  const auto v = parse_decimal(text);
  if (!v) throw ConfigError(option, what, text, "expected a finite decimal number");
  return *v;
}

}  // namespace

const Metric& require_metric(const std::string& option, const std::string& name) {
  const Metric* m = find_metric(name);
  if (!m) throw ConfigError(option, name, "", "unknown metric; expected one of: " + metric_names());
  return *m;
}

const KeySpec& require_numeric_key(const std::string& option, const std::string& key) {
  const KeySpec* k = find_key(key);
  if (!k) throw ConfigError(option, key, "", unknown_key_reason(key));
  if (k->kind == KeyKind::choice)
    throw ConfigError(option, key, "",
                      "is a choice key (" + k->range + "); only numeric keys can be varied");
  return *k;
}

std::pair<const Metric*, double> parse_metric_target(const std::string& option,
                                                     const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos)
    throw ConfigError(option + " '" + spec + "'", "", "",
                      "expected METRIC=VALUE, e.g. max_com_rise_m=0.0913");
  const std::string name = spec.substr(0, eq);
  const Metric& m = require_metric(option, name);
  return {&m, require_number(option, name, spec.substr(eq + 1))};
}

std::pair<double, double> parse_interval(const std::string& option, const std::string& what,
                                         const std::string& spec) {
  const auto c = spec.find(':');
  if (c == std::string::npos || spec.find(':', c + 1) != std::string::npos)
    throw ConfigError(option, what, spec, "expected lo:hi");
  const double lo = require_number(option, what, spec.substr(0, c));
  const double hi = require_number(option, what, spec.substr(c + 1));
  if (!(lo < hi)) throw ConfigError(option, what, spec, "expected lo < hi");
  return {lo, hi};
}

void check_interval(const std::string& option, const std::string& what, double lo, double hi) {
  const std::string text = number_text(lo) + ":" + number_text(hi);
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw ConfigError(option, what, text, "expected a finite decimal number");
  if (!(lo < hi)) throw ConfigError(option, what, text, "expected lo < hi");
}

KeyVar config_key_var(const std::string& path, const StopHook& stop) {
  // The hook is shared by the copies of the KeyVar that the search makes.
  auto hook = std::make_shared<StopHook>(stop);
  return {path, [path, hook](Params& p, double v) {
            if (*hook && (*hook)()) throw std::runtime_error("stopped (interrupted)");
            set_number(p, path, v, "search");
          }};
}

SweepSetup config_sweep(const Params& base, Grid grid,
                        const std::function<std::string(std::size_t)>& origin) {
  SweepSetup s;
  for (std::size_t a = 0; a < grid.axes.size(); ++a) {
    const GridAxis& ax = grid.axes[a];
    const std::string where = origin(a);
    require_numeric_key(where, ax.key);
    for (double v : ax.values) {
      Params p = base;
      set_number(p, ax.key, v, where);
    }
    s.axes.push_back(
        {ax.key, [key = ax.key](Params& p, double v) { set_number(p, key, v, "--grid"); }});
  }
  s.base = base;
  s.grid = std::move(grid);
  s.check = [](const Params& p, std::size_t index) {
    validate(p, fmt::format("grid point {}", index));
  };
  s.columns = sweep_columns(s);
  return s;
}

}  // namespace jumpsim
