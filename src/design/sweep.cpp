// Parameter sweeps (sweep.hpp): the grid, its axes from --grid specs, the crouch cache, the point
// outcomes and the ordered thread pool.
#include "sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "metrics.hpp"
#include "number_text.hpp"
#include "param_table.hpp"

namespace jumpsim {

namespace {

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (;;) {
    const auto e = s.find(sep, b);
    out.emplace_back(s.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b));
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  return out;
}

}  // namespace

GridError::GridError(std::string spec, std::string key, const std::string& why)
    : std::invalid_argument(key.empty() ? "--grid '" + spec + "': " + why
                                        : "--grid '" + spec + "': " + key + ": " + why),
      spec_(std::move(spec)),
      key_(std::move(key)),
      why_(why) {}

std::vector<double> range_values(double start, double stop, double step, std::size_t max_count) {
  if (!(std::isfinite(start) && std::isfinite(stop) && std::isfinite(step)))
    throw std::invalid_argument("start, stop and step must be finite");
  if (step == 0) throw std::invalid_argument("step must not be 0");
  // Number of whole steps from start to stop; stop counts when within 1e-9 of a step.
  const double ratio = (stop - start) / step;
  if (ratio < -1e-9)
    throw std::invalid_argument(step > 0 ? "stop is below start for a positive step"
                                         : "stop is above start for a negative step");
  const double whole = std::floor(ratio + 1e-9);
  if (!(whole + 1 <= static_cast<double>(max_count)))
    throw std::invalid_argument("more than " + std::to_string(max_count) + " values");
  const auto n = static_cast<std::size_t>(whole) + 1;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = start + static_cast<double>(i) * step;
  return v;
}

GridAxis parse_grid_axis(std::string_view spec_view) {
  const std::string spec(spec_view);
  const auto eq = spec.find('=');
  if (eq == std::string::npos)
    throw GridError(spec, "", "expected KEY=start:stop:step or KEY=v1,v2,...");
  GridAxis axis;
  axis.key = trim(std::string_view(spec).substr(0, eq));
  if (axis.key.empty()) throw GridError(spec, "", "missing key before '='");
  // A choice key has no numbers to step through: say so before its values read as bad numbers.
  for (const ParamRow& row : param_table())
    if (row.path == axis.key && row.kind == ParamKind::choice) {
      std::string choices;
      for (std::string_view c : row.choices)
        choices += (choices.empty() ? "" : ", ") + std::string(c);
      throw GridError(spec, axis.key,
                      "is a choice key (" + choices +
                          "); only numeric keys can be varied: run one sweep per choice with "
                          "--set " +
                          axis.key + "=VALUE");
    }
  const std::string rhs = trim(std::string_view(spec).substr(eq + 1));
  if (rhs.empty()) throw GridError(spec, axis.key, "missing values after '='");
  const bool is_range = rhs.find(':') != std::string::npos;
  if (is_range && rhs.find(',') != std::string::npos)
    throw GridError(spec, axis.key, "use either start:stop:step or a comma list, not both");
  if (is_range) {
    const auto parts = split(rhs, ':');
    if (parts.size() != 3)
      throw GridError(spec, axis.key,
                      "a range needs exactly start:stop:step (got " + std::to_string(parts.size()) +
                          " fields)");
    double v[3];
    const char* names[3] = {"start", "stop", "step"};
    for (int i = 0; i < 3; ++i) {
      const auto x = parse_decimal(parts[i]);
      if (!x)
        throw GridError(
            spec, axis.key,
            std::string(names[i]) + " '" + trim(parts[i]) + "' is not a finite decimal number");
      v[i] = *x;
    }
    try {
      axis.values = range_values(v[0], v[1], v[2]);
    } catch (const std::invalid_argument& e) {
      throw GridError(spec, axis.key, e.what());
    }
  } else {
    for (const std::string& f : split(rhs, ',')) {
      const auto x = parse_decimal(f);
      if (!x)
        throw GridError(spec, axis.key,
                        f.find_first_not_of(" \t") == std::string::npos
                            ? std::string("empty value in the list")
                            : "'" + trim(f) + "' is not a finite decimal number");
      axis.values.push_back(*x);
    }
  }
  return axis;
}

std::size_t Grid::size() const {
  std::size_t n = 1;
  for (const GridAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::size_t> Grid::coordinates(std::size_t index) const {
  std::vector<std::size_t> c(axes.size());
  // Last axis fastest.
  for (std::size_t k = axes.size(); k-- > 0;) {
    const std::size_t n = axes[k].values.size();
    c[k] = index % n;
    index /= n;
  }
  return c;
}

std::vector<double> Grid::point(std::size_t index) const {
  const auto c = coordinates(index);
  std::vector<double> v(axes.size());
  for (std::size_t k = 0; k < axes.size(); ++k) v[k] = axes[k].values[c[k]];
  return v;
}

Grid parse_grid(const std::vector<std::string>& specs, std::size_t max_points) {
  Grid g;
  double points = 1;
  for (const std::string& s : specs) {
    GridAxis a = parse_grid_axis(s);
    for (const GridAxis& b : g.axes)
      if (b.key == a.key) throw GridError(s, a.key, "this key already has an axis");
    points *= static_cast<double>(a.values.size());
    if (points > static_cast<double>(max_points))
      throw GridError(s, a.key,
                      "the grid would have more than " + std::to_string(max_points) + " points");
    g.axes.push_back(std::move(a));
  }
  return g;
}

Result CrouchCache::simulate(const Params& p) {
  std::optional<CrouchCheckpoint> found;
  {
    std::lock_guard lk(mu_);
    for (const CrouchCheckpoint& c : kept_)
      if (shares_crouch(p, c.params())) {
        found = c;
        ++hits_;
        break;
      }
  }
  if (!found) {
    found = run_crouch(p);  // outside the lock: other points go on meanwhile
    std::lock_guard lk(mu_);
    kept_.push_front(*found);
    if (kept_.size() > capacity_) kept_.pop_back();
  }
  return jumpsim::simulate(p, *found);
}

std::size_t CrouchCache::hits() const {
  std::lock_guard lk(mu_);
  return hits_;
}

PointOutcome outcome_of(const Result& r, const MetricColumns& columns) {
  PointOutcome o;
  o.status = std::string(status_name(r.status));
  o.message = r.message;
  for (const std::string& w : r.warnings) {
    if (!o.message.empty()) o.message += "; ";
    o.message += "warning: " + w;
  }
  o.metrics.reserve(columns.size());
  for (const Metric* m : columns) o.metrics.push_back(m->get(r));
  return o;
}

PointOutcome failed_outcome(std::string status, std::string message, std::size_t columns) {
  PointOutcome o;
  o.status = std::move(status);
  o.message = std::move(message);
  o.metrics.assign(columns, NAN);
  return o;
}

std::size_t shard_size(std::size_t total, std::size_t k, std::size_t n) {
  return k < total ? (total - k + n - 1) / n : 0;
}

namespace {

// The state run_ordered shares between its workers and the consumer.
class OrderedPool {
 public:
  using Clock = std::chrono::steady_clock;
  using Evaluate = std::function<PointOutcome(std::size_t)>;
  using Consume = std::function<void(std::size_t, PointOutcome&&)>;
  using Progress = std::function<void(const SweepProgress&)>;

  OrderedPool(std::size_t count, const PoolOptions& o, unsigned threads)
      : count_(count),
        options_(o),
        window_(o.window ? o.window : 4 * std::size_t(threads) + 4),
        running_(threads) {}

  bool cancelled() const {
    return options_.cancel && options_.cancel->load(std::memory_order_relaxed);
  }

  void worker(const Evaluate& evaluate) {
    for (;;) {
      if (cancelled()) break;
      const std::size_t job = next_job_.fetch_add(1);
      if (job >= count_) break;
      if (!wait_for_window(job)) break;
      PointOutcome o;
      try {
        o = evaluate(job);
      } catch (...) {
        fail(std::current_exception());
        break;
      }
      std::lock_guard lk(mu_);
      buffer_.emplace(job, std::move(o));
      ready_.notify_all();
    }
    std::lock_guard lk(mu_);
    --running_;
    ready_.notify_all();
  }

  // Consumes in job order until every job is consumed, the pool stops on a failure, or a cancel
  // has let the running jobs finish. Returns the number consumed.
  std::size_t consume_all(const Consume& consume, const Progress& progress) {
    const auto t0 = Clock::now();
    auto last_progress = t0;
    const auto interval = std::chrono::duration<double>(options_.progress_interval_s);
    auto report = [&] {
      progress({consumed_, count_, std::chrono::duration<double>(Clock::now() - t0).count()});
      last_progress = Clock::now();
    };
    try {
      while (consumed_ < count_) {
        std::optional<PointOutcome> o = next_outcome(progress, interval, last_progress, report);
        if (!o) break;
        consume(consumed_, std::move(*o));
        {
          std::lock_guard lk(mu_);
          ++consumed_;
        }
        advanced_.notify_all();
        if (progress && (consumed_ == count_ || Clock::now() - last_progress >= interval)) report();
      }
    } catch (...) {
      fail(std::current_exception());
    }
    if (progress && consumed_ < count_ && !failure_) report();  // the last call, when cancelled
    return consumed_;
  }

  void finish() {
    {
      std::lock_guard lk(mu_);
      if (failure_) stop_ = true;
    }
    advanced_.notify_all();
  }
  std::exception_ptr failure() const { return failure_; }

 private:
  // False when the worker must not run `job` (stop or cancel).
  bool wait_for_window(std::size_t job) {
    // The worker holding job == consumed never waits, so this cannot deadlock.
    std::unique_lock lk(mu_);
    const auto poll = std::chrono::duration<double>(options_.cancel_poll_s);
    while (!stop_ && !cancelled() && job >= consumed_ + window_) {
      if (options_.cancel)
        advanced_.wait_for(lk, poll);
      else
        advanced_.wait(lk);
    }
    return !stop_ && !cancelled();
  }

  void fail(std::exception_ptr e) {
    std::lock_guard lk(mu_);
    if (!failure_) failure_ = std::move(e);
    stop_ = true;
    ready_.notify_all();
    advanced_.notify_all();
  }

  // The outcome of job `consumed_`, or nullopt when the pool stopped or was cancelled without it.
  template <class Report>
  std::optional<PointOutcome> next_outcome(const Progress& progress,
                                           std::chrono::duration<double> interval,
                                           Clock::time_point& last_progress, Report& report) {
    std::unique_lock lk(mu_);
    const auto poll = std::chrono::duration<double>(options_.cancel_poll_s);
    while (!stop_ && (buffer_.empty() || buffer_.begin()->first != consumed_)) {
      if (running_ == 0) return std::nullopt;  // cancelled: nobody will deliver it
      if (progress || options_.cancel) {
        ready_.wait_for(lk,
                        progress ? std::min(interval, options_.cancel ? poll : interval) : poll);
        if (progress && Clock::now() - last_progress >= interval) {
          lk.unlock();
          report();
          lk.lock();
        }
      } else {
        ready_.wait(lk);
      }
    }
    if (stop_) return std::nullopt;
    PointOutcome o = std::move(buffer_.begin()->second);
    buffer_.erase(buffer_.begin());
    return o;
  }

  const std::size_t count_;
  const PoolOptions& options_;
  const std::size_t window_;
  std::atomic<std::size_t> next_job_{0};
  std::mutex mu_;
  std::condition_variable ready_;               // an outcome arrived, a worker ended or failed
  std::condition_variable advanced_;            // the consumer moved on, or stop
  std::map<std::size_t, PointOutcome> buffer_;  // finished jobs not yet consumed (≤ window)
  std::size_t consumed_ = 0;
  unsigned running_;  // workers not yet ended
  bool stop_ = false;
  std::exception_ptr failure_;
};

}  // namespace

std::size_t run_ordered(std::size_t count, const PoolOptions& options,
                        const std::function<PointOutcome(std::size_t)>& evaluate,
                        const std::function<void(std::size_t, PointOutcome&&)>& consume,
                        const std::function<void(const SweepProgress&)>& progress) {
  unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
  if (threads == 0) threads = 1;
  if (count < threads) threads = static_cast<unsigned>(std::max<std::size_t>(count, 1));
  OrderedPool pool(count, options, threads);
  std::vector<std::thread> workers;
  workers.reserve(threads);
  for (unsigned i = 0; i < threads; ++i) workers.emplace_back([&] { pool.worker(evaluate); });
  const std::size_t consumed = pool.consume_all(consume, progress);
  pool.finish();
  for (std::thread& t : workers) t.join();
  if (pool.failure()) std::rethrow_exception(pool.failure());
  return consumed;
}

}  // namespace jumpsim
