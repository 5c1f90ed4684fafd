// Parameter sweeps: the grid (a Cartesian product of axes over config keys) and the thread pool
// that evaluates its points and hands the outcomes back in grid order. Knows nothing of files or
// of the config schema: the CLI validates keys and values, and writes the rows.
#pragma once

#include <atomic>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "metrics.hpp"
#include "simulation.hpp"

namespace jumpsim {

// A bad --grid spec. key() is the axis key when it could be read ("" otherwise).
class GridError : public std::invalid_argument {
 public:
  GridError(std::string spec, std::string key, const std::string& why);
  const std::string& spec() const { return spec_; }
  const std::string& key() const { return key_; }
  const std::string& why() const { return why_; }  // the problem alone

 private:
  std::string spec_, key_, why_;
};

// One axis: a config key path and the values it takes, in order.
struct GridAxis {
  std::string key;
  std::vector<double> values;
};

// The values start + i·step, i = 0, 1, ..., n−1, with n the largest count whose last value does
// not pass stop by more than 1e-9·|step| (so stop is included when a whole number of steps reaches
// it, e.g. 0:1:0.1 gives 11 values). Each value is computed from i, never accumulated. A step
// whose sign points away from stop, a zero step or more than `max_count` values throw
// std::invalid_argument.
std::vector<double> range_values(double start, double stop, double step,
                                 std::size_t max_count = 100000000);

// Parses "KEY=start:stop:step" or "KEY=v1,v2,..." (a single value is a list of one). Numbers are
// decimal, finite, the whole field. Throws GridError naming the key and the offending field.
GridAxis parse_grid_axis(std::string_view spec);

// The Cartesian product of the axes, first axis slowest (row-major in the order given).
struct Grid {
  std::vector<GridAxis> axes;

  std::size_t size() const;  // product of the axis lengths (1 when no axes)
  std::vector<std::size_t> coordinates(std::size_t index) const;  // per-axis value indices
  std::vector<double> point(std::size_t index) const;             // per-axis values
};

// Parses every spec; a key given twice, or a grid of more than `max_points` points, throws
// GridError.
Grid parse_grid(const std::vector<std::string>& specs, std::size_t max_points = 1000000000);

// The crouch checkpoints of a sweep's runs (simulation.hpp): a run whose crouch parameters match a
// kept checkpoint continues from it, any other runs its crouch first and keeps it (the newest
// `capacity`). simulate(p) returns what jumpsim::simulate(p) does, bit for bit; over Γbp, say,
// every point after the first skips the crouch. Thread-safe.
class CrouchCache {
 public:
  explicit CrouchCache(std::size_t capacity = 16) : capacity_(capacity) {}
  Result simulate(const Params& p);
  std::size_t hits() const;  // runs continued from a kept checkpoint

 private:
  mutable std::mutex mu_;
  std::deque<CrouchCheckpoint> kept_;  // newest first
  std::size_t capacity_;
  std::size_t hits_ = 0;
};

// What a sweep keeps of one run: the status, the reason, and the sweep's metric columns in their
// order (metric_columns: metrics(), then the forward jump's for a sweep of forward jumps).
struct PointOutcome {
  std::string status;   // status_name(), or "invalid_config" / "error" for points that never ran
  std::string message;  // the failure reason, then any warnings ("; "-separated); "" when clean
  std::vector<double> metrics;
};
// Each of `columns` read from r: NaN where the run did not reach it (a `slip` keeps those it did).
PointOutcome outcome_of(const Result& r, const MetricColumns& columns = metric_columns(false));
// An outcome for a point that could not be simulated (each of `columns` metrics NaN).
PointOutcome failed_outcome(std::string status, std::string message,
                            std::size_t columns = metrics().size());

struct SweepProgress {
  std::size_t done = 0, total = 0;
  double elapsed_s = 0;
};

struct PoolOptions {
  unsigned threads = 0;    // 0: std::thread::hardware_concurrency()
  std::size_t window = 0;  // reorder buffer: at most this many outcomes held; 0: 4·threads + 4
  double progress_interval_s =
      0.2;  // least time between two progress calls (the last is always made)
  // When given and set (e.g. by a SIGINT handler: a lock-free atomic store is async-signal-safe),
  // no further job is started; the jobs already running finish and every outcome up to the first
  // job not done is consumed. Polled every `cancel_poll_s`.
  const std::atomic<bool>* cancel = nullptr;
  double cancel_poll_s = 0.02;
};

// Evaluates jobs 0..count−1 on a pool of std::threads. Workers take job numbers from an atomic
// counter; a worker never runs more than `window` jobs ahead of the next one to be consumed, so
// memory stays bounded whatever `count`. `consume(job, outcome)` is called on the calling thread
// in increasing job order (the order is the same for any thread count). `progress` is called on
// the calling thread too. An exception thrown by `evaluate` or `consume` stops the pool and is
// rethrown here once every worker has joined. Returns the number of jobs consumed: `count`, or
// fewer when `options.cancel` was set.
std::size_t run_ordered(std::size_t count, const PoolOptions& options,
                        const std::function<PointOutcome(std::size_t job)>& evaluate,
                        const std::function<void(std::size_t job, PointOutcome&& outcome)>& consume,
                        const std::function<void(const SweepProgress&)>& progress = {});

// Number of jobs of shard K of N over `total` points: the indices i < total with i mod N == K.
std::size_t shard_size(std::size_t total, std::size_t k, std::size_t n);

}  // namespace jumpsim
