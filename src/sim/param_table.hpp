// The parameter table: every parameter of Params once, with its config key path, unit, meaning,
// valid range, accessors, whether it acts only after the crouch and which phase's tolerance it
// scales. check_params, the crouch checkpoints (simulate.cpp) and the config layer (the loader,
// `jumpsim keys`, summary.json's config, --set, sweeps, the Python module) all read it. The core
// names a parameter by its ParamId; the path text is the config layer's to print. A default is
// Params' own (read through the row's accessor from Params{}).
#pragma once

#include <bitset>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "number_text.hpp"
#include "phase.hpp"
#include "sim_options.hpp"

namespace jumpsim {

enum class ParamKind : std::uint8_t { number, integer, choice };

// One per row of the table, in its order (configs/paper.yaml's, then what is not a config key).
enum class ParamId : std::uint8_t {
  gravity,
  shin_length,
  shin_mass,
  shin_inertia,
  shin_com,
  thigh_length,
  thigh_mass,
  thigh_inertia,
  thigh_com,
  trunk_length,
  trunk_mass,
  trunk_inertia,
  trunk_com,
  foot_mass,
  foot_inertia,
  foot_com,
  foot_heel,
  foot_toe,
  foot_height,
  kp,
  kv,
  crouch_knee_angle,
  crouch_torque_floor,
  switch_delta,
  switch_gamma,
  thrust_torque,
  touchdown_knee_angle,
  straight_knee_angle,
  torque_limit,
  landing_law,
  landing_knee_stiffness,
  landing_knee_damping,
  landing_knee_angle,
  landing_torque_limit,
  ankle_thrust_torque,
  ankle_push_foot_angle,
  ankle_flight_foot_angle,
  ankle_flight_kp,
  ankle_flight_kv,
  ankle_landing_kp,
  ankle_landing_kv,
  ankle_strategy,
  forward_acceleration,
  forward_lean,
  k_knee,
  k_hip,
  contact,
  ground_stiffness,
  ground_exponent,
  ground_damping,
  friction,
  t_end,
  integrator,
  rtol,
  atol,
  tol_scale_crouch,
  tol_scale_thrust,
  tol_scale_flight,
  tol_scale_straighten,
  sample_rate,
  max_step,
  constraint_rate,
  max_steps,
  event_tol,  // not a config key
  count
};

inline constexpr std::size_t kParamCount = static_cast<std::size_t>(ParamId::count);

// The valid range of a number or integer parameter: (lo, hi), [lo, hi], ...; always finite.
struct ParamRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true, hi_open = true;
};
// Whether v is finite and in r.
inline bool in_range(const ParamRange& r, double v) {
  const bool below = r.lo_open ? !(v > r.lo) : !(v >= r.lo);
  const bool above = r.hi_open ? !(v < r.hi) : !(v <= r.hi);
  return std::isfinite(v) && !below && !above;
}

// The range as text: "> 0", "(0, 3.141592653589793]", "any finite number", its numbers spelt as
// `spelling` says (check_params' messages: to_chars; `jumpsim keys`: fmt).
std::string range_text(const ParamRange& r, NumberSpelling spelling = NumberSpelling::to_chars);

struct ParamRow {
  ParamId id;
  ParamKind kind;
  std::string path;  // the config key, e.g. "control.thrust_torque"
  std::string unit;  // SI, "" when dimensionless
  std::string meaning;
  ParamRange range;  // number and integer rows
  // The range as `jumpsim keys` shows it where the config layer's formatting of `range` would
  // not read well ("[1, 1e12]"); "" otherwise.
  std::string range_shown;
  std::vector<std::string_view> choices;  // choice rows, as enum_text spells them
  bool after_crouch = false;  // acts only after the crouch: a crouch checkpoint serves any value
  std::optional<Phase> tolerance_of;  // a tolerance scale: the (first) phase it scales
  bool config_key = true;             // false: checked by check_params, not configurable
  // A key of the biped with feet (biped.foot.*, control.ankle.*): configs and summaries show it
  // only where written_feet_keys (the paper's files keep their bytes).
  bool feet_only = false;
  // A key of the forward jump (control.forward.*, landing.friction): shown only where
  // written_forward_keys (the vertical jumps' files keep their bytes).
  bool forward_only = false;
  // Shown only where its value is not its default (control.ankle.strategy: the files of the runs
  // that keep the jump with feet's own laws keep their bytes).
  bool only_if_set = false;

  // Accessors, of the kind's: number rows get/set, integer rows get_int/set_int (and get, the
  // count as a number, for its range), choice rows get_text/set_text (false for a text that is
  // none of `choices`). copy: this field alone.
  double (*get)(const Params&) = nullptr;
  void (*set)(Params&, double) = nullptr;
  std::int64_t (*get_int)(const Params&) = nullptr;
  void (*set_int)(Params&, std::int64_t) = nullptr;
  std::string_view (*get_text)(const Params&) = nullptr;
  bool (*set_text)(Params&, std::string_view) = nullptr;
  void (*copy)(Params& to, const Params& from) = nullptr;
};

// Whether p's configs and summaries show the feet_only keys: the biped has feet, or one of those
// keys differs from its default.
bool written_feet_keys(const Params& p);
// Whether they show the forward_only keys: one of them is not its default (docs/forward.md).
bool written_forward_keys(const Params& p);
// Which keys a config or summary of p shows: written_feet_keys and written_forward_keys, once,
// and the only_if_set rows that p sets.
struct WrittenKeys {
  bool feet = false, forward = false;
  std::bitset<kParamCount> set;  // the only_if_set rows whose value is not the default
  bool shows(const ParamRow& r) const {
    return (feet || !r.feet_only) && (forward || !r.forward_only) &&
           (!r.only_if_set || set[static_cast<std::size_t>(r.id)]);
  }
};
WrittenKeys written_keys(const Params& p);

// Every row, indexed by ParamId.
std::span<const ParamRow> param_table();
const ParamRow& param_row(ParamId id);

// A message of the core that names a key: `text` with the key's path at its "{}" (text unchanged
// for ParamId::count), so that the table holds the one spelling of every path.
std::string naming_key(std::string_view text, ParamId key);

}  // namespace jumpsim
