// One point of a sweep (sweep_point.hpp).
#include "sweep_point.hpp"

#include <exception>
#include <string>

namespace jumpsim {

bool sweeps_forward_jumps(const SweepSetup& setup) {
  if (forward_jump(setup.base.control.forward)) return true;
  for (std::size_t a = 0; a < setup.axes.size() && a < setup.grid.axes.size(); ++a) {
    Params p = setup.base;  // an axis sets one key: each value overwrites the last one's
    for (double v : setup.grid.axes[a].values) {
      try {
        setup.axes[a].set(p, v);
      } catch (const std::exception&) {
        p = setup.base;  // that point is invalid_config whatever its columns
        continue;
      }
      if (forward_jump(p.control.forward)) return true;
    }
  }
  return false;
}

const MetricColumns& sweep_columns(const SweepSetup& setup) {
  return metric_columns(sweeps_forward_jumps(setup));
}

PointOutcome run_point(const SweepSetup& setup, std::size_t index, CrouchCache& crouches) {
  const auto c = setup.grid.coordinates(index);
  Params p = setup.base;
  try {
    for (std::size_t a = 0; a < setup.axes.size(); ++a)
      setup.axes[a].set(p, setup.grid.axes[a].values[c[a]]);
    if (setup.check) setup.check(p, index);
  } catch (const std::exception& e) {
    return failed_outcome("invalid_config", e.what(), setup.columns.size());
  }
  try {
    return outcome_of(crouches.simulate(p), setup.columns);
  } catch (const std::exception& e) {
    return failed_outcome("error", std::string("simulate threw: ") + e.what(),
                          setup.columns.size());
  }
}

}  // namespace jumpsim
