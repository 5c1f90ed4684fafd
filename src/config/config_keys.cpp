// The key table (config_keys.hpp): the core's parameter table as config keys, each range and choice
// list told as `jumpsim keys` shows it; the schema and near misses.
#include "config_keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace jumpsim {

namespace {

Entry entry(const ParamRow& r) {
  std::vector<std::string> choices(r.choices.begin(), r.choices.end());
  std::string range;
  if (r.kind != ParamKind::choice)
    range = r.range_shown.empty() ? range_text(r.range, NumberSpelling::fmt) : r.range_shown;
  for (const std::string& c : choices) range += (range.empty() ? "" : " | ") + c;
  return Entry{KeySpec{r.path, r.kind, r.unit, r.meaning, std::move(range), std::move(choices)},
               &r};
}

}  // namespace

const std::vector<Entry>& table() {
  static const std::vector<Entry> t = [] {
    std::vector<Entry> out;
    for (const ParamRow& r : param_table())
      if (r.config_key) out.push_back(entry(r));
    return out;
  }();
  return t;
}

const Entry* find_entry(std::string_view path) {
  for (const Entry& e : table())
    if (e.spec.path == path) return &e;
  return nullptr;
}

std::string expected_text(const Entry& e) {
  if (e.spec.kind == KeyKind::choice) return "one of: " + e.spec.range;
  const bool interval = e.spec.range[0] == '(' || e.spec.range[0] == '[';
  return fmt::format("{}{}{}{}{}", e.spec.kind == KeyKind::integer ? "a whole number" : "a number",
                     interval ? " in " : " ", e.spec.range, e.spec.unit.empty() ? "" : " ",
                     e.spec.unit);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

// |a| − |b| in size: a lower bound of their edit distance.
std::size_t length_gap(std::string_view a, std::string_view b) {
  return a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
}

}  // namespace

bool is_section(std::string_view path) {
  for (const Entry& e : table()) {
    const std::string& k = e.spec.path;
    if (k.size() > path.size() && k.compare(0, path.size(), path) == 0 && k[path.size()] == '.')
      return true;
  }
  return false;
}

std::string first_key_in(const std::string& section) {
  for (const Entry& e : table())
    if (e.spec.path.compare(0, section.size() + 1, section + ".") == 0) return e.spec.path;
  return section;
}

const std::vector<KeySpec>& config_schema() {
  static const std::vector<KeySpec> s = [] {
    std::vector<KeySpec> out;
    for (const Entry& e : table()) out.push_back(e.spec);
    return out;
  }();
  return s;
}

const KeySpec* find_key(std::string_view path) {
  const Entry* e = find_entry(path);
  return e ? &e->spec : nullptr;
}

std::optional<std::string> suggest_name(std::string_view wrong,
                                        const std::vector<std::string>& names) {
  std::optional<std::string> best;
  std::size_t best_d = std::max<std::size_t>(2, wrong.size() / 4) + 1;
  for (const std::string& n : names)
    if (const std::size_t d = length_gap(wrong, n) < best_d ? edit_distance(wrong, n) : best_d;
        d < best_d) {
      best_d = d;
      best = n;
    }
  return best;
}

std::optional<std::string> suggest_key(std::string_view wrong) {
  // Candidates: every key and every section. Distance: the edit distance of the whole path, or
  // that of the last component plus 2 when the sections differ (a key put in the wrong section).
  auto split = [](std::string_view path) {
    const auto dot = path.rfind('.');
    return dot == std::string_view::npos ? std::pair<std::string_view, std::string_view>{"", path}
                                         : std::pair<std::string_view, std::string_view>{
                                               path.substr(0, dot), path.substr(dot + 1)};
  };
  const auto [wparent, wleaf] = split(wrong);
  std::vector<std::string> cands;
  for (const Entry& e : table()) {
    const std::string& k = e.spec.path;
    for (auto dot = k.find('.'); dot != std::string::npos; dot = k.find('.', dot + 1))
      if (std::find(cands.begin(), cands.end(), k.substr(0, dot)) == cands.end())
        cands.push_back(k.substr(0, dot));
    cands.push_back(k);
  }
  std::optional<std::string> best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : cands) {
    const auto [cparent, cleaf] = split(c);
    // Each comparison counts only within its own limit: about one edit in four characters.
    // A length gap beyond the limit is a distance beyond it: no need to compute it (a pasted
    // 100 kB key would cost seconds of edit distances).
    std::size_t d = std::numeric_limits<std::size_t>::max();
    if (const std::size_t lim = std::max<std::size_t>(2, wrong.size() / 4);
        length_gap(wrong, c) <= lim)
      if (const std::size_t df = edit_distance(wrong, c); df <= lim) d = df;
    if (cparent != wparent) {
      if (const std::size_t lim = std::max<std::size_t>(1, wleaf.size() / 4);
          length_gap(wleaf, cleaf) <= lim)
        if (const std::size_t dl = edit_distance(wleaf, cleaf); dl <= lim) d = std::min(d, dl + 2);
    }
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  if (best && best_d > 0) return best;
  return std::nullopt;
}

}  // namespace jumpsim
