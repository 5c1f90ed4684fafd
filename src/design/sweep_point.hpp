// One point of a sweep, from numbers to numbers: the base parameters with each axis key set to
// the point's value (a number, through the axis' setter), the checks across keys, the run (shared
// crouches), and its outcome as a results row's status, message and metrics. The keys' setters
// and the checks come from the caller (the config layer's, io/design_runs.hpp): this layer knows
// no config schema.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "constrained_search.hpp"
#include "metrics.hpp"
#include "simulation.hpp"
#include "sweep.hpp"

namespace jumpsim {

struct SweepSetup {
  Params base;
  Grid grid;
  std::vector<KeyVar> axes;  // the setter of each grid axis, in the grid's order
  // The checks across keys of a point's parameters (index: the point's grid index, for the
  // message); throws a std::exception, whose text is the reason, when they fail.
  std::function<void(const Params&, std::size_t index)> check;
  // The metric columns of every row (results.csv's, the Python module's): set by the caller
  // from sweep_columns once the base, the grid and the setters are known.
  MetricColumns columns = metric_columns(false);
};

// Whether the sweep is of forward jumps (docs/forward.md): the base, or the base with one axis at
// one of its values, has control.forward.acceleration != 0 (forward_jump). Read from the base and
// the setters before any point runs, never from the runs, so that every row, every shard, a
// resumed run and its merge have the same columns; a value a setter refuses does not count.
bool sweeps_forward_jumps(const SweepSetup& setup);
// metric_columns(sweeps_forward_jumps(setup)).
const MetricColumns& sweep_columns(const SweepSetup& setup);

// Grid point `index`: "invalid_config" (every metric NaN) when a setter or the check refuses,
// "error" when simulate throws, else outcome_of(the run, setup.columns).
PointOutcome run_point(const SweepSetup& setup, std::size_t index, CrouchCache& crouches);

}  // namespace jumpsim
