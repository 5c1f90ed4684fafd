// What a command will cost before it runs: the bytes and seconds it is about to spend, in words,
// and the refusals (ConfigError, exit 2, naming the figure) of a job too large for the machine.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace jumpsim {

struct Grid;

// 1234567 → "1.23 MB" (decimal units, three significant digits); 12 → "12 B".
std::string bytes_text(double bytes);
// 42 → "42 s", 125 → "2 min 5 s", 75600 → "21 h 0 min".
std::string duration_text(double seconds);
// MemAvailable of /proc/meminfo in bytes; nullopt when unknown.
std::optional<double> available_memory_bytes();

// The memory a sweep's axes take before any point runs (each value as a double twice and its
// JSON copies in sweep.json and the checkpoint), from the value counts alone.
double grid_memory_bytes(const Grid& grid);
// One results row, estimated from the text of the axis values (number_text), the number of metric
// columns (sweep_columns) and an index column when `sharded` over `total` points.
double results_row_bytes(const Grid& grid, bool sharded, std::size_t total,
                         std::size_t metric_columns);
// timeseries.csv of a run: (sample_rate · t_end + 1) rows of `columns` numbers.
double timeseries_bytes(double sample_rate, double t_end, std::size_t columns);

// The refusals; `force` lets each through. Each names what it needs and what there is.
void refuse_grid_memory(double need, std::optional<double> available, bool force);
void refuse_results_disk(const std::string& file, double need, std::size_t points, double row_bytes,
                         std::optional<double> free, const std::string& dir, bool force);
inline constexpr double kMaxTimeseriesBytes = 1e9;  // `run` refuses more without --force
// What the timeseries refusal blames: the --set that gave sample_rate or t_end last, else the
// file's sample_rate.
struct TimeseriesOrigin {
  std::string source, key, value;
};
void refuse_timeseries(const TimeseriesOrigin& origin, double need, double sample_rate,
                       double t_end, bool force);

}  // namespace jumpsim
