#include "config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

namespace jumpsim {

ConfigError::ConfigError(std::string source, std::string key, std::string value,
                         std::string expected, int line, int column)
    : std::runtime_error([&] {
        std::string where = source;
        if (line > 0) where += fmt::format(":{}:{}", line, column);
        if (key.empty()) return fmt::format("{}: {}", where, expected);
        return fmt::format("{}: {} = '{}': {}", where, key, value, expected);
      }()),
      source_(std::move(source)),
      key_(std::move(key)),
      value_(std::move(value)),
      line_(line) {}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.141592653589793;

struct Entry {
  KeySpec spec;
  double lo = -kInf, hi = kInf;  // valid range of a number
  bool lo_open = true, hi_open = true;
  std::function<double&(Params&)> num;  // number and integer keys
  std::function<std::string(const Params&)> get_choice;
  std::function<void(Params&, const std::string&)> set_choice;
};

std::string range_text(double lo, double hi, bool lo_open, bool hi_open) {
  auto n = [](double v) { return fmt::format("{}", v); };
  if (lo == -kInf && hi == kInf) return "any finite number";
  if (hi == kInf) return fmt::format("{} {}", lo_open ? ">" : ">=", n(lo));
  if (lo == -kInf) return fmt::format("{} {}", hi_open ? "<" : "<=", n(hi));
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", n(lo), n(hi), hi_open ? ")" : "]");
}

Entry number(std::string path, std::string unit, std::string meaning, double lo, double hi,
             bool lo_open, bool hi_open, std::function<double&(Params&)> ref) {
  Entry e;
  e.spec = KeySpec{std::move(path), KeyKind::number, std::move(unit), std::move(meaning),
                   range_text(lo, hi, lo_open, hi_open), {}};
  e.lo = lo;
  e.hi = hi;
  e.lo_open = lo_open;
  e.hi_open = hi_open;
  e.num = std::move(ref);
  return e;
}

void add_link(std::vector<Entry>& t, const std::string& name, Link Biped::*link) {
  const std::string p = "biped." + name + ".";
  t.push_back(number(p + "length", "m", "length l_i of the " + name, 0, kInf, true, true,
                     [link](Params& x) -> double& { return (x.biped.*link).length; }));
  t.push_back(number(p + "mass", "kg", "mass m_i of the " + name, 0, kInf, true, true,
                     [link](Params& x) -> double& { return (x.biped.*link).mass; }));
  t.push_back(number(p + "inertia", "kg·m^2", "moment of inertia I_i about its centre of mass", 0,
                     kInf, true, true,
                     [link](Params& x) -> double& { return (x.biped.*link).inertia; }));
  t.push_back(number(p + "com", "m", "distance s_i of its centre of mass from the lower joint, in (0, length)",
                     0, kInf, true, true,
                     [link](Params& x) -> double& { return (x.biped.*link).com; }));
}

std::vector<Entry> build_table() {
  std::vector<Entry> t;
  t.push_back(number("biped.gravity", "m/s^2", "gravitational acceleration g", 0, kInf, true, true,
                     [](Params& x) -> double& { return x.biped.gravity; }));
  add_link(t, "shin", &Biped::shin);
  add_link(t, "thigh", &Biped::thigh);
  add_link(t, "trunk", &Biped::trunk);
  auto ctl = [&](std::string key, std::string unit, std::string meaning, double lo, double hi,
                 bool lo_open, bool hi_open, double ControlParams::*field) {
    t.push_back(number("control." + key, std::move(unit), std::move(meaning), lo, hi, lo_open,
                       hi_open, [field](Params& x) -> double& { return x.control.*field; }));
  };
  ctl("kp", "N·m/rad", "proportional gain k_p of the PD knee law (19), every phase", 0, kInf, true,
      true, &ControlParams::kp);
  ctl("kv", "N·m·s/rad", "derivative gain k_v of (19)", 0, kInf, true, true, &ControlParams::kv);
  ctl("crouch.knee_angle", "rad", "knee angle phi_b^d the crouch PD drives to", 0, kPi, true, false,
      &ControlParams::crouch_knee_angle);
  ctl("crouch.torque_floor", "N·m", "lower limit of the crouch knee torque (keeps R_y > 0)", -kInf,
      0, true, false, &ControlParams::crouch_torque_floor);
  ctl("crouch.switch_delta", "rad^2", "Delta of the crouch -> thrust test (phi_b - phi_b^d)^2 + gamma dphi_b^2 < Delta",
      0, kInf, true, true, &ControlParams::switch_delta);
  ctl("crouch.switch_gamma", "s^2", "gamma of that test", 0, kInf, false, true,
      &ControlParams::switch_gamma);
  ctl("thrust_torque", "N·m", "constant knee torque Gamma_bp of the thrust (20)", -1e7, 1e7, false,
      false, &ControlParams::thrust_torque);
  ctl("touchdown_knee_angle", "rad", "knee angle phi_b^d from the apex to touchdown", 0, kPi, true,
      false, &ControlParams::touchdown_knee_angle);
  ctl("straight_knee_angle", "rad", "knee angle phi_b^d after take-off and after touchdown", 0, kPi,
      true, false, &ControlParams::straight_knee_angle);
  ctl("torque_limit", "N·m", "optional |knee actuator torque| limit outside the crouch; 0 = off", 0,
      kInf, false, true, &ControlParams::torque_limit);
  t.push_back(number("springs.k_knee", "N·m/rad", "knee spring stiffness k_b^s (22)", 0, kInf, false,
                     true, [](Params& x) -> double& { return x.springs.k_knee; }));
  t.push_back(number("springs.k_hip", "N·m/rad", "hip spring stiffness k_c^s (22)", 0, kInf, false,
                     true, [](Params& x) -> double& { return x.springs.k_hip; }));
  {
    Entry e;
    e.spec = KeySpec{"landing.contact", KeyKind::choice, "",
                     "bilateral: feet stay down after touchdown (R_y < 0 is reported); "
                     "unilateral: the biped may leave the ground again",
                     "bilateral | unilateral", {"bilateral", "unilateral"}};
    e.get_choice = [](const Params& x) {
      return std::string(x.sim.contact == ContactModel::bilateral ? "bilateral" : "unilateral");
    };
    e.set_choice = [](Params& x, const std::string& v) {
      x.sim.contact = v == "bilateral" ? ContactModel::bilateral : ContactModel::unilateral;
    };
    t.push_back(std::move(e));
  }
  auto sim = [&](std::string key, std::string unit, std::string meaning, double lo, double hi,
                 bool lo_open, bool hi_open, double SimOptions::*field) {
    t.push_back(number("simulation." + key, std::move(unit), std::move(meaning), lo, hi, lo_open,
                       hi_open, [field](Params& x) -> double& { return x.sim.*field; }));
  };
  sim("t_end", "s", "end time of the run", 0, 1e4, true, false, &SimOptions::t_end);
  {
    Entry e;
    e.spec = KeySpec{"simulation.integrator", KeyKind::choice, "",
                     "odeint dense-output stepper: dopri5 (Dormand-Prince 5(4)) or bulirsch_stoer",
                     "dopri5 | bulirsch_stoer", {"dopri5", "bulirsch_stoer"}};
    e.get_choice = [](const Params& x) {
      return std::string(x.sim.integrator == Integrator::dopri5 ? "dopri5" : "bulirsch_stoer");
    };
    e.set_choice = [](Params& x, const std::string& v) {
      x.sim.integrator = v == "dopri5" ? Integrator::dopri5 : Integrator::bulirsch_stoer;
    };
    t.push_back(std::move(e));
  }
  sim("rtol", "", "relative error tolerance of the stepper", 0, 1, true, true, &SimOptions::rtol);
  sim("atol", "", "absolute error tolerance of the stepper (state units)", 0, 1, true, true,
      &SimOptions::atol);
  sim("sample_rate", "Hz", "rows of timeseries.csv per second (events always get a row)", 0, 1e7,
      true, false, &SimOptions::sample_rate);
  sim("max_step", "s", "largest integration step", 0, kInf, true, true, &SimOptions::max_step);
  {
    // The one integer key; set_checked() and get_value() handle it by kind.
    Entry e;
    e.spec = KeySpec{"simulation.max_steps", KeyKind::integer, "",
                     "step-count limit; more is a numerical failure", "[1, 1e12]", {}};
    e.lo = 1;
    e.hi = 1e12;
    e.lo_open = e.hi_open = false;
    t.push_back(std::move(e));
  }
  return t;
}

const std::vector<Entry>& table() {
  static const std::vector<Entry> t = build_table();
  return t;
}

const Entry* find_entry(std::string_view path) {
  for (const Entry& e : table())
    if (e.spec.path == path) return &e;
  return nullptr;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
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

// Sections are every proper prefix of a key path ("control", "control.crouch", ...).
bool is_section(std::string_view path) {
  for (const Entry& e : table()) {
    const std::string& k = e.spec.path;
    if (k.size() > path.size() && k.compare(0, path.size(), path) == 0 && k[path.size()] == '.')
      return true;
  }
  return false;
}

void set_checked(Params& p, const Entry& e, std::string_view raw, const std::string& origin,
                 int line, int col) {
  const std::string value = trim(raw);
  const std::string& key = e.spec.path;
  if (value.empty())
    throw ConfigError(origin, key, value, "missing value: expected " + e.spec.range, line, col);
  if (e.spec.kind == KeyKind::choice) {
    const auto& ch = e.spec.choices;
    if (std::find(ch.begin(), ch.end(), value) == ch.end())
      throw ConfigError(origin, key, value, "expected one of: " + e.spec.range, line, col);
    e.set_choice(p, value);
    return;
  }
  const auto v = parse_number(value);
  if (!v)
    throw ConfigError(origin, key, value,
                      fmt::format("expected a finite decimal number{}{}",
                                  e.spec.unit.empty() ? "" : " in ", e.spec.unit),
                      line, col);
  const bool below = e.lo_open ? !(*v > e.lo) : !(*v >= e.lo);
  const bool above = e.hi_open ? !(*v < e.hi) : !(*v <= e.hi);
  if (below || above)
    throw ConfigError(origin, key, value,
                      fmt::format("out of range: expected {}{}{}", e.spec.range,
                                  e.spec.unit.empty() ? "" : " ", e.spec.unit),
                      line, col);
  if (e.spec.kind == KeyKind::integer) {
    if (*v != std::floor(*v))
      throw ConfigError(origin, key, value, "expected a whole number", line, col);
    p.sim.max_steps = static_cast<std::int64_t>(*v);
    return;
  }
  e.num(p) = *v;
}

std::string unknown_key_message(const std::string& path) {
  if (auto s = suggest_key(path)) return fmt::format("unknown key (did you mean '{}'?)", *s);
  return "unknown key (see the configuration reference in README.md)";
}

void walk(Params& p, const YAML::Node& node, const std::string& prefix, const std::string& source) {
  const auto m = node.Mark();
  if (!node.IsMap()) {
    throw ConfigError(source, prefix, node.IsScalar() ? node.Scalar() : "",
                      prefix.empty() ? "the top level must be a mapping of sections"
                                     : "expected a mapping (a section of keys)",
                      m.line + 1, m.column + 1);
  }
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const std::string path = prefix.empty() ? name : prefix + "." + name;
    const auto km = kv.first.Mark();
    // yaml-cpp 0.7 keeps the first of duplicate keys silently: refuse them.
    if (!seen.insert(name).second)
      throw ConfigError(source, path, "", "duplicate key", km.line + 1, km.column + 1);
    if (const Entry* e = find_entry(path)) {
      const YAML::Node& v = kv.second;
      const auto vm = v.Mark();
      if (v.IsNull())
        throw ConfigError(source, path, "", "missing value: expected " + e->spec.range,
                          km.line + 1, km.column + 1);
      if (!v.IsScalar())
        throw ConfigError(source, path, "", "expected a single value, not a list or mapping",
                          vm.line + 1, vm.column + 1);
      set_checked(p, *e, v.Scalar(), source, vm.line + 1, vm.column + 1);
    } else if (is_section(path)) {
      if (kv.second.IsNull()) continue;  // an empty section keeps its defaults
      walk(p, kv.second, path, source);
    } else {
      throw ConfigError(source, path, "", unknown_key_message(path), km.line + 1, km.column + 1);
    }
  }
}

void apply_overrides(Params& p, const std::vector<std::string>& overrides,
                     const std::string& source) {
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const std::string origin = fmt::format("--set '{}' (over {})", o, source);
    if (eq == std::string::npos)
      throw ConfigError(origin, "", "", "expected key.path=value");
    set_value(p, trim(std::string_view(o).substr(0, eq)), std::string_view(o).substr(eq + 1),
              origin);
  }
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
  const std::string s = trim(text);
  if (s.empty()) return std::nullopt;
  // Decimal only: no hex (yaml-cpp reads 0x10 as 16), no nan/inf spellings.
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
          c == '+' || c == '-'))
      return std::nullopt;
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return std::nullopt;
  return v;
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

std::optional<std::string> suggest_key(std::string_view wrong) {
  std::optional<std::string> best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  auto consider = [&](const std::string& cand, std::string_view against) {
    const std::size_t d = edit_distance(against, cand);
    if (d < best_d) {
      best_d = d;
      best = cand;
    }
  };
  // Compare full paths, and leaf names within the same section.
  const auto dot = wrong.rfind('.');
  const std::string_view leaf = dot == std::string_view::npos ? wrong : wrong.substr(dot + 1);
  for (const Entry& e : table()) {
    consider(e.spec.path, wrong);
    const auto d2 = e.spec.path.rfind('.');
    const std::string eleaf = e.spec.path.substr(d2 + 1);
    if (edit_distance(leaf, eleaf) <= 2 && edit_distance(leaf, eleaf) < best_d) {
      best_d = edit_distance(leaf, eleaf);
      best = e.spec.path;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, wrong.size() / 4);
  if (best && best_d <= limit) return best;
  return std::nullopt;
}

void set_value(Params& p, std::string_view path, std::string_view value, const std::string& origin) {
  const Entry* e = find_entry(path);
  if (!e) {
    const std::string k(path);
    throw ConfigError(origin, k, std::string(value),
                      is_section(k) ? "is a section, not a key" : unknown_key_message(k));
  }
  set_checked(p, *e, value, origin, -1, -1);
}

std::string get_value(const Params& p, std::string_view path) {
  const Entry* e = find_entry(path);
  if (!e) return "";
  if (e->spec.kind == KeyKind::choice) return e->get_choice(p);
  if (e->spec.kind == KeyKind::integer) return fmt::format("{}", p.sim.max_steps);
  return fmt::format("{}", e->num(const_cast<Params&>(p)));
}

std::optional<double> get_number(const Params& p, std::string_view path) {
  const Entry* e = find_entry(path);
  if (!e || e->spec.kind == KeyKind::choice) return std::nullopt;
  if (e->spec.kind == KeyKind::integer) return static_cast<double>(p.sim.max_steps);
  return e->num(const_cast<Params&>(p));
}

void validate(const Params& p, const std::string& source) {
  auto link = [&](const char* name, const Link& l) {
    if (!(l.com < l.length))
      throw ConfigError(source, fmt::format("biped.{}.com", name), fmt::format("{}", l.com),
                        fmt::format("must lie in (0, biped.{}.length = {}) m", name, l.length));
  };
  link("shin", p.biped.shin);
  link("thigh", p.biped.thigh);
  link("trunk", p.biped.trunk);
  if (!(p.control.crouch_knee_angle < p.control.straight_knee_angle))
    throw ConfigError(source, "control.crouch.knee_angle",
                      fmt::format("{}", p.control.crouch_knee_angle),
                      fmt::format("must be below control.straight_knee_angle = {} rad (the knee "
                                  "bends to crouch)",
                                  p.control.straight_knee_angle));
}

Params load_config_string(const std::string& yaml, const std::string& source,
                          const std::vector<std::string>& overrides) {
  Params p;
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source, "", "", "YAML syntax error: " + e.msg, e.mark.line + 1,
                      e.mark.column + 1);
  }
  if (root && !root.IsNull()) walk(p, root, "", source);
  apply_overrides(p, overrides, source);
  validate(p, source);
  return p;
}

Params load_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "", "cannot open the configuration file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path, "", "", "cannot read the configuration file");
  return load_config_string(ss.str(), path, overrides);
}

}  // namespace jumpsim
