// results.csv of a sweep: one row per grid point, in grid order. Header: the axis key paths, then
// `status`, the sweep's metric columns (metric_columns: metrics(), then the forward jump's for a
// sweep of forward jumps), `message`. Shards (`--shard K/N`) write
// results.shard-K-of-N.csv with a leading `index` column (the grid index); merging them gives a
// results.csv byte-identical to an unsharded sweep. Numbers are number_text (shortest round-trip),
// NaN is an empty field, the message is quoted as RFC 4180 asks when it needs to be.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "atomic_file.hpp"
#include "metrics.hpp"
#include "sweep.hpp"

namespace jumpsim {

// One CSV field: quoted (with "" for ") when it holds a comma, quote, CR/LF or edge blanks.
std::string csv_field(std::string_view text);
// number_text(v); "" for NaN.
std::string csv_number(double v);

std::string results_header(const std::vector<std::string>& axis_keys, bool with_index,
                           const MetricColumns& columns = metric_columns(false));
// One row, newline included. `index` is written first when given (shard files).
std::string results_row(const std::vector<double>& axis_values, const PointOutcome& outcome,
                        std::optional<std::size_t> index = std::nullopt);

// Splits one CSV record (no trailing newline) into fields, undoing the quoting. Throws
// std::invalid_argument for an unterminated quote or text after a closing quote.
std::vector<std::string> parse_csv_record(std::string_view record);
// Reads one record (several lines when a quoted field holds a newline) without its newline.
// Returns false at the end of the input.
bool read_csv_record(std::istream& in, std::string& record);

// "results.shard-K-of-N.csv" and its parse (nullopt for any other name).
std::string shard_file_name(std::size_t k, std::size_t n);
std::optional<std::pair<std::size_t, std::size_t>> parse_shard_file_name(std::string_view name);
// The shard files in `dir`, ordered by K (then N).
std::vector<std::filesystem::path> find_shard_files(const std::filesystem::path& dir);

// Streams rows into an AtomicFile (buffered); nothing appears at `target` before commit().
class ResultsWriter {
 public:
  ResultsWriter(const std::filesystem::path& target, const std::string& header);
  void write_row(const std::string& row);
  void commit();

 private:
  AtomicFile file_;
  fmt::memory_buffer buf_;
};

// Data rows of an existing results file whose header equals `header`; nullopt when the file is
// missing, unreadable, or has another header.
std::optional<std::size_t> count_rows_if_header(const std::filesystem::path& file,
                                                const std::string& header);

// What merge_shards (shard_merge.hpp) wrote.
struct MergeSummary {
  std::size_t rows = 0;
  std::string header;                         // of the merged file (no index column)
  std::map<std::string, std::size_t> counts;  // rows by status
};

// sweep.json: what was swept, over what, and how it went.
struct SweepInfo {
  std::string config;                                       // path as given
  std::vector<std::string> sets;                            // --set overrides
  std::vector<std::pair<std::string, std::string>> params;  // every key, base values (text)
  Grid grid;
  std::size_t points_total = 0;                              // of the whole grid
  std::optional<std::pair<std::size_t, std::size_t>> shard;  // K, N
  std::size_t points_in_file = 0;
  std::map<std::string, std::size_t> counts;
};
std::string sweep_json_text(const SweepInfo& info);
// The sweep.json of a merged sweep, from one shard's: shard null, counts of the merged rows.
std::optional<std::string> merged_sweep_json_text(const std::filesystem::path& shard_json,
                                                  const MergeSummary& merged);
// "sweep.json" or "sweep.shard-K-of-N.json", beside the results file.
std::string sweep_json_name(std::optional<std::pair<std::size_t, std::size_t>> shard);
// points_total from a sweep.json; nullopt when absent or unreadable.
std::optional<std::size_t> read_points_total(const std::filesystem::path& json_file);
// Does the sweep.json at `json_file` describe the same sweep (config values, sets, axes, shard)?
bool same_sweep(const std::filesystem::path& json_file, const SweepInfo& info);
// What names a sweep: config path and sets, every base value, the axes, the size and the shard.
nlohmann::ordered_json sweep_identity(const SweepInfo& info);
// Does `j` (a sweep.json or a checkpoint's "sweep") name the same sweep as `info`? The config path
// may be spelt differently; its values, the axes, the size and the shard may not.
bool same_identity(const nlohmann::ordered_json& j, const SweepInfo& info);

}  // namespace jumpsim
