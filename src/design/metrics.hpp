// Named scalar results of a run: the columns of results.csv, the targets of `solve`, the
// objectives of `optimize` (one table, so that those three spell them the same way). summary.json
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
// `optimize`, but not columns of results.csv, where they would change every sweep's file; NaN
// for a run that is not a forward jump.
const std::vector<Metric>& forward_metrics();
// The metric of either list with that name, or nullptr.
const Metric* find_metric(std::string_view name);

}  // namespace jumpsim
