// Named scalar results of a run: the columns of results.csv, the targets of `solve`, the
// objectives of `optimize` (one table, so that those three spell them the same way; the CSV
// writer and the Python module's sweep read its columns from metric_columns). summary.json
// groups the same quantities under names of its own (ground_reaction.peak_N is peak_R_y_N here).
// Each reads the summary as reported (sim's reported_summary.hpp).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "reported_summary.hpp"
#include "simulation.hpp"

namespace jumpsim {

struct Metric {
  std::string name;  // with its unit, e.g. "max_com_rise_m"
  std::string meaning;
  double (*get)(const Result&);
};

// Each metric reads reported_summary(r): NaN where the run did not reach it.
const std::vector<Metric>& metrics();
// The forward jump's (docs/forward.md): targets of `solve`, objectives and constraints of
// `optimize`, and columns of a sweep of forward jumps only (metric_columns), so that every other
// sweep's file stays as it was; NaN for a run that is not a forward jump.
const std::vector<Metric>& forward_metrics();
// The metric columns of a sweep's rows, in order: metrics(), then, for a sweep of forward jumps
// (sweep_point.hpp: sweeps_forward_jumps), forward_metrics().
using MetricColumns = std::vector<const Metric*>;
const MetricColumns& metric_columns(bool forward);
// The metric of either list with that name, or nullptr.
const Metric* find_metric(std::string_view name);

}  // namespace jumpsim
