// The config-key pieces of `sweep`, `solve` and `optimize`, shared by the CLI's commands and the
// Python module (so that both give the same messages): the option checks, the KeyVar of a config
// key for constrained_search.hpp (with a hook that can stop a search: Ctrl-C), and a sweep's
// setters and checks for design's run_point (sweep_point.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "config.hpp"
#include "constrained_search.hpp"
#include "metrics.hpp"
#include "sweep.hpp"
#include "sweep_point.hpp"

namespace jumpsim {

// Polled before each run of a search; true ends it (every later point is undefined).
using StopHook = std::function<bool()>;

// A metric by name, or ConfigError naming `option` and listing the metrics.
const Metric& require_metric(const std::string& option, const std::string& name);
// A numeric config key (number or integer), or ConfigError (unknown: the config's near miss).
const KeySpec& require_numeric_key(const std::string& option, const std::string& key);
// "METRIC=VALUE" (as --target and --subject-to).
std::pair<const Metric*, double> parse_metric_target(const std::string& option,
                                                     const std::string& spec);
// "lo:hi" with lo < hi (as --bracket, --vary's range).
std::pair<double, double> parse_interval(const std::string& option, const std::string& what,
                                         const std::string& spec);
// lo < hi, both finite, else ConfigError.
void check_interval(const std::string& option, const std::string& what, double lo, double hi);

// The key `path` as a search variable (set_number: its range checked). With `stop`, a setter
// called once stop() has said true throws, so that the search treats every later point as
// undefined and ends without running it.
KeyVar config_key_var(const std::string& path, const StopHook& stop = {});

// --- sweep
// The sweep of `grid` over `base` with the config's setters and checks: every key checked by
// require_numeric_key and every value of every axis by set_number against `base` (range, integer
// keys), ConfigError naming origin(axis index); then each point's axes are set by set_number
// ("--grid") and its checks across keys are validate's ("grid point N"); its columns are
// sweep_columns' (the forward jump's metrics too for a sweep of forward jumps).
SweepSetup config_sweep(const Params& base, Grid grid,
                        const std::function<std::string(std::size_t)>& origin);

}  // namespace jumpsim
