// What a command will cost (cli_cost.hpp): sizes and durations in words, and the refusals.
#include "cli_cost.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "config.hpp"
#include "metrics.hpp"
#include "number_text.hpp"
#include "sweep.hpp"

namespace jumpsim {

std::string bytes_text(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 1000 && u < 6) {
    b /= 1000;
    ++u;
  }
  return u == 0 ? fmt::format("{:.0f} B", b) : fmt::format("{:.3g} {}", b, units[u]);
}

std::string duration_text(double s) {
  s = std::round(s);
  if (s < 60) return fmt::format("{:.0f} s", s);
  if (s < 3600) return fmt::format("{:.0f} min {:.0f} s", std::floor(s / 60), std::fmod(s, 60));
  return fmt::format("{:.0f} h {:.0f} min", std::floor(s / 3600),
                     std::floor(std::fmod(s, 3600) / 60));
}

std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double kb = 0;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return std::nullopt;
}

double grid_memory_bytes(const Grid& grid) {
  // Two doubles (the grid and SweepInfo's copy) and about 3 × 12 characters of JSON text (the
  // identity kept as text, sweep.json, the checkpoint).
  constexpr double kPerValue = 2 * sizeof(double) + 3 * 12;
  double values = 0;
  for (const GridAxis& a : grid.axes) values += static_cast<double>(a.values.size());
  return values * kPerValue;
}

double results_row_bytes(const Grid& grid, bool sharded, std::size_t total,
                         std::size_t metric_columns) {
  // The metrics at 17 characters with their comma on average (most take about 19, a rigid run's
  // landing peak and time to peak none), "ok", '\n'
  double row = static_cast<double>(metric_columns) * 17 + 4;
  if (sharded) row += static_cast<double>(std::to_string(total).size()) + 1;
  for (const GridAxis& a : grid.axes) {
    double chars = 0;
    for (double v : a.values) chars += static_cast<double>(number_text(v).size());
    row += (a.values.empty() ? 0 : chars / static_cast<double>(a.values.size())) + 1;
  }
  return row;
}

double timeseries_bytes(double sample_rate, double t_end, std::size_t columns) {
  // Measured on configs/paper.yaml: 558 bytes a row of 38 columns (shortest round-trip numbers).
  const double per_number = 15.1;
  return (std::floor(sample_rate * t_end) + 1) * static_cast<double>(columns) * per_number;
}

void refuse_grid_memory(double need, std::optional<double> available, bool force) {
  if (force || !available || need <= 0.8 * *available) return;
  throw ConfigError("--grid", "", "",
                    fmt::format("the grid's axes would take about {} of memory and {} is "
                                "available (fewer values per axis, or --force to try anyway)",
                                bytes_text(need), bytes_text(*available)));
}

void refuse_results_disk(const std::string& file, double need, std::size_t points, double row_bytes,
                         std::optional<double> free, const std::string& dir, bool force) {
  if (force || !free || need <= *free) return;
  throw ConfigError("--out", dir, "",
                    fmt::format("{} would need about {} ({} points at ~{:.0f} bytes) and {} is "
                                "free there (split it with --shard K/N over machines, or --force "
                                "to try anyway)",
                                file, bytes_text(need), points, row_bytes, bytes_text(*free)));
}

void refuse_timeseries(const TimeseriesOrigin& origin, double need, double sample_rate,
                       double t_end, bool force) {
  if (force || need <= kMaxTimeseriesBytes) return;
  throw ConfigError(
      origin.source, origin.key, origin.value,
      fmt::format("timeseries.csv would be about {} (sample_rate {} Hz x t_end {} "
                  "s), over the {} limit; lower simulation.sample_rate or simulation.t_end, use "
                  "--no-timeseries, or --force to write it anyway",
                  bytes_text(need), sample_rate, t_end, bytes_text(kMaxTimeseriesBytes)));
}

}  // namespace jumpsim
