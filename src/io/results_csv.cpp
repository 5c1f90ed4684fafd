// results.csv and sweep.json of a sweep: rows and shard files (numbers by number_text, NaN
// empty); their merge is shard_merge.cpp.
#include "results_csv.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "json_text.hpp"
#include "metrics.hpp"
#include "number_text.hpp"
#include "plural.hpp"

namespace jumpsim {

std::string csv_field(std::string_view t) {
  const bool quote = t.find_first_of(",\"\r\n") != std::string_view::npos ||
                     (!t.empty() && (t.front() == ' ' || t.back() == ' ' || t.front() == '\t' ||
                                     t.back() == '\t'));
  if (!quote) return std::string(t);
  std::string out = "\"";
  for (char c : t) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_number(double v) { return std::isnan(v) ? std::string() : number_text(v); }

std::string results_header(const std::vector<std::string>& axis_keys, bool with_index,
                           const MetricColumns& columns) {
  std::string h = with_index ? "index," : "";
  for (const std::string& k : axis_keys) {
    h += csv_field(k);
    h += ',';
  }
  h += "status";
  for (const Metric* m : columns) {
    h += ',';
    h += m->name;
  }
  h += ",message\n";
  return h;
}

std::string results_row(const std::vector<double>& axis_values, const PointOutcome& o,
                        std::optional<std::size_t> index) {
  std::string r;
  if (index) {
    r += std::to_string(*index);
    r += ',';
  }
  for (double v : axis_values) {
    r += csv_number(v);
    r += ',';
  }
  r += csv_field(o.status);
  for (double v : o.metrics) {
    r += ',';
    r += csv_number(v);
  }
  r += ',';
  r += csv_field(o.message);
  r += '\n';
  return r;
}

std::vector<std::string> parse_csv_record(std::string_view rec) {
  std::vector<std::string> fields;
  std::string cur;
  std::size_t i = 0;
  for (;;) {
    cur.clear();
    if (i < rec.size() && rec[i] == '"') {
      ++i;
      for (;;) {
        if (i >= rec.size()) throw std::invalid_argument("unterminated quoted field");
        if (rec[i] == '"') {
          if (i + 1 < rec.size() && rec[i + 1] == '"') {
            cur += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        cur += rec[i++];
      }
      if (i < rec.size() && rec[i] != ',')
        throw std::invalid_argument("text after a closing quote");
    } else {
      while (i < rec.size() && rec[i] != ',') cur += rec[i++];
    }
    fields.push_back(cur);
    if (i >= rec.size()) break;
    ++i;  // the comma
  }
  return fields;
}

bool read_csv_record(std::istream& in, std::string& record) {
  record.clear();
  std::string line;
  if (!std::getline(in, line)) return false;
  record = line;
  // An odd number of quotes so far: the record goes on past this newline.
  auto open = [](const std::string& s) { return std::count(s.begin(), s.end(), '"') % 2 == 1; };
  while (open(record) && std::getline(in, line)) {
    record += '\n';
    record += line;
  }
  return true;
}

std::string shard_file_name(std::size_t k, std::size_t n) {
  return fmt::format("results.shard-{}-of-{}.csv", k, n);
}

std::string sweep_json_name(std::optional<std::pair<std::size_t, std::size_t>> shard) {
  return shard ? fmt::format("sweep.shard-{}-of-{}.json", shard->first, shard->second)
               : std::string("sweep.json");
}

std::optional<std::pair<std::size_t, std::size_t>> parse_shard_file_name(std::string_view name) {
  constexpr std::string_view pre = "results.shard-", mid = "-of-", suf = ".csv";
  if (name.size() <= pre.size() + mid.size() + suf.size() || name.substr(0, pre.size()) != pre ||
      name.substr(name.size() - suf.size()) != suf)
    return std::nullopt;
  const std::string_view body = name.substr(pre.size(), name.size() - pre.size() - suf.size());
  const auto m = body.find(mid);
  if (m == std::string_view::npos) return std::nullopt;
  auto whole = [](std::string_view s, std::size_t& v) {
    if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), ::isdigit)) return false;
    v = std::stoull(std::string(s));
    return true;
  };
  std::size_t k = 0, n = 0;
  if (!whole(body.substr(0, m), k) || !whole(body.substr(m + mid.size()), n) || n == 0 || k >= n)
    return std::nullopt;
  return std::make_pair(k, n);
}

std::vector<std::filesystem::path> find_shard_files(const std::filesystem::path& dir) {
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::filesystem::path>> found;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    if (auto kn = parse_shard_file_name(e.path().filename().string()))
      found.emplace_back(std::make_pair(kn->second, kn->first), e.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

ResultsWriter::ResultsWriter(const std::filesystem::path& target, const std::string& header)
    : file_(target) {
  buf_.append(header.data(), header.data() + header.size());
}

void ResultsWriter::write_row(const std::string& row) {
  buf_.append(row.data(), row.data() + row.size());
  if (buf_.size() > (1u << 16)) {
    file_.write(std::string_view(buf_.data(), buf_.size()));
    buf_.clear();
  }
}

void ResultsWriter::commit() {
  file_.write(std::string_view(buf_.data(), buf_.size()));
  buf_.clear();
  file_.commit();
}

std::optional<std::size_t> count_rows_if_header(const std::filesystem::path& file,
                                                const std::string& header) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string rec;
  if (!read_csv_record(in, rec) || rec + "\n" != header) return std::nullopt;
  std::size_t n = 0;
  while (read_csv_record(in, rec))
    if (!rec.empty()) ++n;
  return n;
}

nlohmann::ordered_json sweep_identity(const SweepInfo& info) {
  nlohmann::ordered_json j;
  j["config"] = info.config;
  j["set"] = info.sets;
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& [k, v] : info.params) params[k] = v;
  j["params"] = params;
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (const GridAxis& a : info.grid.axes) {
    nlohmann::ordered_json ax;
    ax["key"] = a.key;
    ax["values"] = a.values;
    axes.push_back(ax);
  }
  j["axes"] = axes;
  j["points_total"] = info.points_total;
  if (info.shard) {
    j["shard"] = {{"k", info.shard->first}, {"n", info.shard->second}};
  } else {
    j["shard"] = nullptr;
  }
  return j;
}

bool same_identity(const nlohmann::ordered_json& j, const SweepInfo& info) {
  const auto want = sweep_identity(info);
  for (const char* k : {"params", "axes", "points_total", "shard"})
    if (!j.is_object() || !j.contains(k) || j[k] != want[k]) return false;
  return true;
}

std::string sweep_json_text(const SweepInfo& info) {
  nlohmann::ordered_json j = sweep_identity(info);
  j["points_in_file"] = info.points_in_file;
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [k, v] : info.counts) counts[k] = v;
  j["counts"] = counts;
  j["results"] = info.shard ? shard_file_name(info.shard->first, info.shard->second)
                            : std::string("results.csv");
  return json_text(j);
}

std::optional<std::string> merged_sweep_json_text(const std::filesystem::path& shard_json,
                                                  const MergeSummary& merged) {
  std::ifstream in(shard_json);
  if (!in) return std::nullopt;
  try {
    auto j = nlohmann::ordered_json::parse(in);
    j["shard"] = nullptr;
    j["points_in_file"] = merged.rows;
    nlohmann::ordered_json counts = nlohmann::ordered_json::object();
    for (const auto& [k, v] : merged.counts) counts[k] = v;
    j["counts"] = counts;
    j["results"] = "results.csv";
    return json_text(j);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<std::size_t> read_points_total(const std::filesystem::path& json_file) {
  std::ifstream in(json_file);
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.at("points_total").get<std::size_t>();
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool same_sweep(const std::filesystem::path& json_file, const SweepInfo& info) {
  std::ifstream in(json_file);
  if (!in) return false;
  try {
    return same_identity(nlohmann::ordered_json::parse(in), info);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace jumpsim
