// `jumpsim sweep`: a grid of runs into DIR/results.csv (or one shard of it), each point run by
// design's run_point (sweep_point.hpp) and its row written by io. Says what it will cost before it
// starts, holds a lock on its results file (one writer at a time), keeps every completed row when
// SIGINT or SIGTERM stops it (exit 130 / 143; sweep_signals.hpp), continues from there with
// --resume (the finished file is byte-identical to an uninterrupted run's), and discards no kept
// rows or another sweep's results without --force.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "atomic_file.hpp"
#include "cli.hpp"
#include "cli_cost.hpp"
#include "config.hpp"
#include "config_keys.hpp"
#include "design_runs.hpp"
#include "dir_lock.hpp"
#include "metrics.hpp"
#include "param_table.hpp"
#include "partial_results.hpp"
#include "plural.hpp"
#include "results_csv.hpp"
#include "sweep.hpp"
#include "sweep_point.hpp"
#include "sweep_signals.hpp"

namespace jumpsim {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct SweepOptions {
  std::string config, out, shard;
  std::vector<std::string> grid, sets;
  unsigned threads = 0;
  bool resume = false, quiet = false, force = false;
};

// Test-only hooks (docs/cluster.md), from the environment:
//   JUMPSIM_TEST_INTERRUPT=rows:N | before-rename | before-json, optionally followed by ",TERM":
//     the process sends itself SIGINT (or SIGTERM) after writing N rows in this run, or just
//     before that step of the final write;
//   JUMPSIM_TEST_POINT_DELAY_US=U: every point sleeps U µs first (a slow sweep to interrupt).
struct TestHooks {
  std::optional<std::size_t> after_rows;
  std::string step;
  int sig = SIGINT;
  long delay_us = 0;

  static TestHooks from_env() {
    TestHooks h;
    if (const char* d = std::getenv("JUMPSIM_TEST_POINT_DELAY_US")) h.delay_us = std::atol(d);
    const char* e = std::getenv("JUMPSIM_TEST_INTERRUPT");
    if (!e) return h;
    std::string s = e;
    if (const auto comma = s.find(','); comma != std::string::npos) {
      if (s.substr(comma + 1) == "TERM") h.sig = SIGTERM;
      s.resize(comma);
    }
    if (s.rfind("rows:", 0) == 0)
      h.after_rows = std::stoul(s.substr(5));
    else
      h.step = s;
    return h;
  }
  void at_step(const char* name) const {
    if (step == name) ::kill(::getpid(), sig);
  }
  void after_row(std::size_t written) const {
    if (after_rows && written == *after_rows) ::kill(::getpid(), sig);
  }
};

// ---------------------------------------------------------------------------------------------
// The sweep, its files, and what it will cost

std::optional<std::pair<std::size_t, std::size_t>> parse_shard(const std::string& s) {
  if (s.empty()) return std::nullopt;
  const auto slash = s.find('/');
  auto whole = [](const std::string& t) -> std::optional<std::size_t> {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos)
      return std::nullopt;
    return std::stoul(t);
  };
  std::optional<std::size_t> k, n;
  if (slash != std::string::npos) {
    k = whole(s.substr(0, slash));
    n = whole(s.substr(slash + 1));
  }
  if (!k || !n || *n == 0 || *k >= *n)
    throw ConfigError("--shard", "", "",
                      fmt::format("expected K/N with whole numbers 0 <= K < N, got '{}'", s));
  return std::make_pair(*k, *n);
}

struct Sweep {
  SweepSetup setup;  // the base, the grid, the config's setters and checks
  std::optional<std::pair<std::size_t, std::size_t>> shard;
  std::size_t total = 0, k = 0, n = 1, jobs = 0;
  fs::path dir, csv, json;
  std::string header;
  SweepInfo info;
};

Sweep prepare(const SweepOptions& o) {
  Sweep s;
  const Params base = load_config_file(o.config, o.sets);
  Grid grid;
  try {
    grid = parse_grid(o.grid);
  } catch (const GridError& e) {
    throw ConfigError(fmt::format("--grid '{}'", e.spec()), "", "",
                      e.key().empty() ? e.why() : e.key() + ": " + e.why());
  }
  // Before the values are checked: a grid whose axes alone would fill the memory is refused.
  refuse_grid_memory(grid_memory_bytes(grid), available_memory_bytes(), o.force);
  // Every value of every axis through the config's own checks (range, integer keys).
  s.setup = config_sweep(base, std::move(grid),
                         [&](std::size_t a) { return fmt::format("--grid '{}'", o.grid[a]); });
  const Grid& g = s.setup.grid;
  s.shard = parse_shard(o.shard);
  s.total = g.size();
  s.k = s.shard ? s.shard->first : 0;
  s.n = s.shard ? s.shard->second : 1;
  s.jobs = shard_size(s.total, s.k, s.n);
  s.dir = o.out;
  s.csv = s.dir / (s.shard ? shard_file_name(s.k, s.n) : std::string("results.csv"));
  s.json = s.dir / sweep_json_name(s.shard);
  std::vector<std::string> keys;
  for (const GridAxis& a : g.axes) keys.push_back(a.key);
  s.header = results_header(keys, s.shard.has_value(), s.setup.columns);
  s.info.config = o.config;
  s.info.sets = o.sets;
  const WrittenKeys shown =
      written_keys(base);  // feet, forward keys where used: sweep.json's bytes
  for (const Entry& e : table())
    if (shown.shows(*e.row)) s.info.params.emplace_back(e.spec.path, get_value(base, e.spec.path));
  s.info.grid = g;
  s.info.points_total = s.total;
  s.info.shard = s.shard;
  s.info.points_in_file = s.jobs;
  return s;
}

// Refuses (exit 2) results that would not fit on the output's file system, unless --force.
void check_disk(const SweepOptions& o, const Sweep& s, double row_bytes, double results_bytes) {
  std::error_code ec;
  const auto space = fs::space(s.dir, ec);
  refuse_results_disk(
      s.csv.filename().string(), results_bytes, s.jobs, row_bytes,
      ec ? std::nullopt : std::optional<double>(static_cast<double>(space.available)),
      s.dir.string(), o.force);
}

// Progress on stderr when it is a terminal: points done, rate, ETA.
void draw_progress(const SweepProgress& p) {
  const double rate = p.elapsed_s > 0 ? static_cast<double>(p.done) / p.elapsed_s : 0;
  const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0;
  const int width = 30;
  const int fill = p.total ? static_cast<int>(width * p.done / p.total) : width;
  std::cerr << fmt::format("\r[{:<{}}] {}/{} {:5.1f} runs/s ETA {:.0f} s   ",
                           std::string(static_cast<std::size_t>(fill), '#'), width, p.done, p.total,
                           rate, eta)
            << std::flush;
  if (p.done == p.total) std::cerr << "\n";
}

// ---------------------------------------------------------------------------------------------
// Resume

// What --resume finds. `done`: the exit code when nothing is left to run; else `from` is the
// checkpoint to continue (nullopt: start over).
struct ResumePlan {
  std::optional<int> done;
  std::optional<Checkpoint> from;
};

void write_sweep_json(const Sweep& s, SweepInfo info, const std::map<std::string, std::size_t>& c) {
  info.counts = c;
  AtomicFile jf(s.json);
  jf.write(sweep_json_text(info));
  jf.commit();
}

ResumePlan plan_resume(const SweepOptions& o, const Sweep& s) {
  ResumePlan r;
  std::string why;
  r.from = read_checkpoint(s.csv, s.info, s.header, why);
  const bool have_partial = fs::exists(partial_path(s.csv));
  if (r.from && !have_partial && r.from->rows == s.jobs &&
      count_rows_if_header(s.csv, s.header) == s.jobs) {
    // Stopped after the final rename: only sweep.json is left to write.
    write_sweep_json(s, s.info, r.from->counts);
    remove_checkpoint(s.csv);
    if (!o.quiet)
      std::cerr << fmt::format("jumpsim sweep: {} was complete; wrote {} (--resume)\n",
                               s.csv.string(), s.json.filename().string());
    r.done = kExitOk;
    return r;
  }
  if (r.from && have_partial) return r;
  r.from.reset();
  if (!why.empty())
    throw ConfigError(
        "--resume", "", "",
        fmt::format("{}; remove it, or start over with --force instead of --resume", why));
  if (fs::exists(s.csv)) {
    const auto rows = count_rows_if_header(s.csv, s.header);
    if (rows && *rows == s.jobs && same_sweep(s.json, s.info)) {
      if (!o.quiet)
        std::cout << fmt::format("jumpsim sweep: {} is complete ({} rows), skipped (--resume)\n",
                                 s.csv.string(), s.jobs);
      r.done = kExitOk;
      return r;
    }
    throw ConfigError(
        "--resume", "", "",
        fmt::format(
            "{} exists but is not this sweep's complete output (header, row "
            "count or {} differ); remove it, or replace it with --force instead of --resume",
            s.csv.string(), s.json.filename().string()));
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Running

int interrupted(const Sweep& s, PartialResults& out, bool bar) {
  out.checkpoint();
  const int sig = sweep_signal() ? sweep_signal() : SIGINT;
  std::cerr << fmt::format(
      "{}jumpsim sweep: interrupted ({}): {} of {} points kept in {}; run the same command with "
      "--resume to continue\n",
      bar ? "\n" : "", sweep_signal_name(), out.rows(), s.jobs, partial_path(s.csv).string());
  return 128 + sig;
}

void print_plan(const Sweep& s, double results_bytes, std::size_t resumed, unsigned threads) {
  std::string what = fmt::format("{} points", s.jobs);
  if (s.shard) what += fmt::format(" (shard {}/{} of {})", s.k, s.n, s.total);
  if (resumed) what += fmt::format(", resuming after {} kept", resumed);
  std::cerr << fmt::format("jumpsim sweep: {}, {}; results about {} -> {}\n", what,
                           count_of(threads, "thread"), bytes_text(results_bytes), s.csv.string())
            << std::flush;
}

// The estimate printed once a sweep has run for a while.
void print_estimate(std::size_t done, std::size_t left, double secs, bool bar) {
  const double rate = static_cast<double>(done) / secs;
  const double eta = static_cast<double>(left) / rate;
  std::cerr << fmt::format(
                   "{}jumpsim sweep: {} points in {:.1f} s ({:.0f} runs/s): about {} for the "
                   "remaining {}{}\n",
                   bar ? "\r\x1b[K" : "", done, secs, rate, duration_text(eta), left,
                   eta > 3600 ? " (split it over machines: --shard K/N, docs/cluster.md)" : "")
            << std::flush;
}

// The final write: the partial file renamed over the results, then sweep.json; a signal before
// either step stops there (the checkpoint holds; --resume finishes).
int finish(const Sweep& s, PartialResults& out, const TestHooks& hooks) {
  hooks.at_step("before-rename");
  if (g_sweep_cancel.load()) return interrupted(s, out, false);
  // An older sweep.json must not be left to describe the new results.csv.
  std::error_code ec;
  fs::remove(s.json, ec);
  out.rename_into_place();
  hooks.at_step("before-json");
  if (g_sweep_cancel.load()) {
    std::cerr << fmt::format(
        "jumpsim sweep: interrupted ({}) after writing {}, before {}; run the same command with "
        "--resume to finish\n",
        sweep_signal_name(), s.csv.string(), s.json.filename().string());
    return 128 + sweep_signal();
  }
  write_sweep_json(s, s.info, out.counts());
  remove_checkpoint(s.csv);
  return kExitOk;
}

// After a resume the time and rate are this run's points only, and the kept ones are counted apart.
void print_summary(const Sweep& s, const PartialResults& out, double secs, std::size_t ran,
                   std::size_t kept, unsigned threads) {
  std::string counts;
  for (const auto& [st, c] : out.counts())
    counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", c, st);
  const double rate = secs > 0 ? static_cast<double>(ran) / secs : 0.0;
  if (kept == 0) {
    std::cout << fmt::format("jumpsim sweep: {} points ({}) in {:.2f} s, {}, {:.1f} runs/s -> {}\n",
                             s.jobs, counts.empty() ? "none" : counts, secs,
                             count_of(threads, "thread"), rate, s.csv.string());
    return;
  }
  std::cout << fmt::format(
      "jumpsim sweep: {} points ({}): {} computed in {:.2f} s, {}, {:.1f} runs/s, {} taken "
      "from {} -> {}\n",
      s.jobs, counts.empty() ? "none" : counts, ran, secs, count_of(threads, "thread"), rate, kept,
      partial_path(s.csv).filename().string(), s.csv.string());
}

int run_sweep(const SweepOptions& o, Sweep& s, const std::optional<Checkpoint>& from) {
  // A resumed partial file first: the rows a hard stop wrote after the checkpoint count as done.
  std::optional<PartialResults> out;
  if (from) {
    out.emplace(s.csv, s.info, s.header, &*from);
    if (out->rows() > s.jobs)
      throw IoError(
          fmt::format("{} holds {} rows, more than the sweep's {}; remove it to start over",
                      partial_path(s.csv).string(), out->rows(), s.jobs));
    if (out->recovered() && !o.quiet)
      std::cerr << fmt::format(
          "jumpsim sweep: {} more rows recovered from {} after its checkpoint\n", out->recovered(),
          partial_path(s.csv).filename().string());
  }
  const std::size_t first = out ? out->rows() : 0;  // jobs already done
  const std::size_t left = s.jobs - first;
  const double row_bytes =
      results_row_bytes(s.setup.grid, s.shard.has_value(), s.total, s.setup.columns.size());
  const double results_bytes =
      static_cast<double>(s.header.size()) + static_cast<double>(left) * row_bytes;
  check_disk(o, s, row_bytes, results_bytes);
  const unsigned threads =
      o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  if (!o.quiet) print_plan(s, results_bytes, first, threads);

  const TestHooks hooks = TestHooks::from_env();
  if (!out) out.emplace(s.csv, s.info, s.header, nullptr);
  SweepSignals::set_hard_stop_line(fmt::format(
      "\njumpsim sweep: stopped at once (a second signal); the rows written so far are in {}: run "
      "the same command with --resume to keep them\n",
      partial_path(s.csv).string()));
  PoolOptions pool;
  pool.threads = o.threads;
  pool.cancel = &g_sweep_cancel;
  CrouchCache crouches;  // the points of a Γbp (or landing) axis share one crouch
  const bool bar = !o.quiet && ::isatty(STDERR_FILENO);
  const auto t0 = Clock::now();
  auto last_checkpoint = t0, last_flush = t0;
  double checkpoint_every = 2.0;  // s; longer when a checkpoint is slow (a large identity)
  bool estimated = o.quiet;
  std::size_t written = 0;
  run_ordered(
      left, pool,
      [&](std::size_t job) {
        if (hooks.delay_us > 0)
          std::this_thread::sleep_for(std::chrono::microseconds(hooks.delay_us));
        return run_point(s.setup, s.k + (first + job) * s.n, crouches);
      },
      [&](std::size_t job, PointOutcome&& r) {
        const std::size_t index = s.k + (first + job) * s.n;
        out->write_row(results_row(s.setup.grid.point(index), r,
                                   s.shard ? std::optional<std::size_t>(index) : std::nullopt),
                       r.status);
        hooks.after_row(++written);
        const auto now = Clock::now();
        if (!estimated && now - t0 >= std::chrono::seconds(2)) {
          estimated = true;
          print_estimate(written, left - written, std::chrono::duration<double>(now - t0).count(),
                         bar);
        }
        // Written every 0.1 s (a hard stop or SIGKILL then loses only the points in flight:
        // --resume recovers the rows after the checkpoint), synced and checkpointed every 2 s.
        if (now - last_flush >= std::chrono::milliseconds(100)) {
          out->flush();
          last_flush = now;
        }
        if (std::chrono::duration<double>(now - last_checkpoint).count() >= checkpoint_every) {
          out->checkpoint();
          last_checkpoint = Clock::now();
          checkpoint_every =
              std::max(2.0, 50 * std::chrono::duration<double>(last_checkpoint - now).count());
        }
      },
      bar ? std::function<void(const SweepProgress&)>(draw_progress)
          : std::function<void(const SweepProgress&)>());
  const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  if (g_sweep_cancel.load()) return interrupted(s, *out, bar);
  const int rc = finish(s, *out, hooks);
  if (rc == kExitOk && !o.quiet) print_summary(s, *out, secs, left, first, threads);
  return rc;
}

// Lines after the header of a partial results file (its rows, the last perhaps half-written).
std::size_t data_lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::size_t lines = 0;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    lines += static_cast<std::size_t>(std::count(buf, buf + in.gcount(), '\n'));
    if (!in) break;
  }
  return lines > 0 ? lines - 1 : 0;
}

// Without --resume, nothing is discarded unasked: the rows of an interrupted sweep (this one's or
// another's), or the complete results of another sweep, are refused unless --force. False (the
// refusal said, exit 2) when refused.
bool may_discard(const SweepOptions& o, const Sweep& s) {
  const fs::path partial = partial_path(s.csv);
  if (fs::exists(partial)) {
    std::string why;
    const bool ours = read_checkpoint(s.csv, s.info, s.header, why).has_value();
    const std::size_t rows = data_lines(partial);
    if (rows > 0 && !o.force) {
      std::cerr << fmt::format(
          "jumpsim sweep: {} holds {} rows of an interrupted {}; --resume continues it{}, --force "
          "discards it and starts over\n",
          partial.string(), rows, ours ? "run of this sweep" : "other sweep",
          ours ? "" : " (with the command that started it)");
      return false;
    }
    if (rows > 0 && !o.quiet)
      std::cerr << fmt::format("jumpsim sweep: starting over ({} rows of {} discarded, --force)\n",
                               rows, partial.filename().string());
  }
  if (!o.force && fs::exists(s.csv) && !same_sweep(s.json, s.info)) {
    std::cerr << fmt::format(
        "jumpsim sweep: {} exists and {} does not describe this sweep (another config, grid or "
        "shard, or a write stopped before it); --resume keeps it if it is this sweep's, --force "
        "replaces it\n",
        s.csv.string(), s.json.filename().string());
    return false;
  }
  return true;
}

int do_sweep(const SweepOptions& o) {
  // First: a signal while the sweep is prepared is a clean stop too.
  const SweepSignals signals;
  Sweep s = prepare(o);
  ensure_output_dir(s.dir);
  // One writer per results file, for the whole run; refused before anything changes.
  std::optional<DirLock> lock;
  try {
    lock.emplace(fs::path(s.csv) += ".lock");
  } catch (const LockHeld& e) {
    std::cerr << fmt::format(
        "jumpsim sweep: {} is being written by another jumpsim ({}; lock {}): wait for it or stop "
        "it, or choose another --out\n",
        s.csv.string(), e.holder() ? fmt::format("PID {}", *e.holder()) : "PID unknown",
        e.file().string());
    return kExitUsage;
  }
  std::optional<Checkpoint> from;
  if (o.resume) {
    ResumePlan plan = plan_resume(o, s);
    if (plan.done) return *plan.done;
    from = std::move(plan.from);
  } else if (!may_discard(o, s)) {
    return kExitUsage;
  }
  const int rc = run_sweep(o, s, from);
  if (rc == kExitOk && sweep_signal() != 0)  // it came as the last point was written
    std::cerr << fmt::format(
        "jumpsim sweep: {} came as the sweep finished: all {} points are in {}\n",
        sweep_signal_name(), s.jobs, s.csv.string());
  return rc;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* c = app.add_subcommand(
      "sweep", "Run a grid of jumps (Cartesian product of --grid axes) into DIR/results.csv");
  c->add_option("config", o->config, "YAML configuration (SI units)")->required();
  c->add_option("--grid,-g", o->grid,
                "axis KEY=start:stop:step (stop included) or KEY=v1,v2,...; repeatable, first "
                "axis slowest")
      ->required()
      ->type_name("SPEC");
  c->add_option("--out,-o", o->out, "output directory")->required();
  c->add_option("--set,-s", o->sets, "override a configuration key (repeatable)")
      ->type_name("KEY=VALUE");
  c->add_option("--threads,-j", o->threads, "worker threads [hardware concurrency]");
  c->add_option("--shard", o->shard,
                "run only points i with i mod N == K into results.shard-K-of-N.csv")
      ->type_name("K/N");
  c->add_flag("--resume", o->resume,
              "continue an interrupted run from its RESULTS.partial checkpoint, or skip the run "
              "when its complete output already exists (same sweep); off: refused over kept rows "
              "unless --force");
  c->add_flag("--force", o->force,
              "run even when the results look too large for the free disk space or the axes for "
              "the available memory, or over an interrupted run's rows or another sweep's "
              "results");
  c->add_flag("--quiet,-q", o->quiet, "no plan, estimate, progress bar or summary line");
  c->callback([o, &exit_code] { exit_code = guarded("sweep", [&] { return do_sweep(*o); }); });
}

}  // namespace jumpsim
