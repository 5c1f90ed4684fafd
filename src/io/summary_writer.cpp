// summary.json and the human summary of `jumpsim run` (what was not reached: null, "—").
#include "summary_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "enum_text.hpp"
#include "json_text.hpp"
#include "metrics.hpp"
#include "param_table.hpp"

namespace jumpsim {

namespace {

using json = nlohmann::ordered_json;

// NaN (a quantity never reached) is written as null.
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

json config_json(const Params& p) {
  json root = json::object();
  const WrittenKeys shown = written_keys(p);
  for (const ParamRow& r : param_table()) {
    if (!r.config_key || !shown.shows(r)) continue;
    json* node = &root;
    std::size_t start = 0;
    for (;;) {
      const auto dot = r.path.find('.', start);
      const std::string part =
          r.path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (dot == std::string::npos) {
        switch (r.kind) {
          case ParamKind::choice:
            (*node)[part] = std::string(r.get_text(p));
            break;
          case ParamKind::integer:
            (*node)[part] = r.get_int(p);
            break;
          case ParamKind::number:
            (*node)[part] = r.get(p);
            break;
        }
        break;
      }
      node = &(*node)[part];
      start = dot + 1;
    }
  }
  return root;
}

// The feet section of a run with feet (docs/feet.md): the foot's events, the ankle's work and the
// two impacts of the landing.
json feet_json(const FeetSummary& f) {
  const auto& a = f.W_ankle_by_phase;
  return {{"heel_off_s", num(f.heel_off)},
          {"heel_strike_s", num(f.heel_strike)},
          {"first_contact", f.first_contact.empty() ? json(nullptr) : json(f.first_contact)},
          {"heel_rise_max_m", num(f.heel_rise_max)},
          {"ankle_work_J", num(f.W_ankle)},
          {"ankle_work_by_phase_J",
           {{"crouch", num(a[0])},
            {"thrust", num(a[1])},
            {"flight", num(a[2])},
            {"straighten", num(a[3])},
            {"landing", num(a[4])}}},
          {"ankle_share", num(f.ankle_share)},
          {"ankle_thrust_share", num(f.ankle_thrust_share)},
          {"landing_first_impulse_Ns", num(f.I_first)},
          {"landing_second_impulse_Ns", num(f.I_second)},
          {"landing_peak_after_first_N", num(f.peak_after_first)},
          {"landing_peak_after_second_N", num(f.peak_after_second)},
          {"cop_min_m", num(f.cop_min)},
          {"cop_max_m", num(f.cop_max)}};
}

// The compliant landing's fields of the feet section (landing.contact = compliant only: a rigid
// landing's section keeps its bytes): the two force peaks, in N, body weights and s after
// touchdown, the penetrations and the ground's energy.
void feet_compliant_json(const FeetCompliantSummary& c, json& j) {
  j["landing_first_peak_N"] = num(c.peak_first);
  j["landing_first_peak_bw"] = num(c.peak_first / c.body_weight);
  j["landing_first_peak_after_touchdown_s"] = num(c.peak_first_t);
  j["landing_second_peak_N"] = num(c.peak_second);
  j["landing_second_peak_bw"] = num(c.peak_second / c.body_weight);
  j["landing_second_peak_after_touchdown_s"] = num(c.peak_second_t);
  j["max_penetration_toe_m"] = num(c.max_penetration_toe);
  j["max_penetration_heel_m"] = num(c.max_penetration_heel);
  j["landing_first_compression_impulse_Ns"] = num(c.impulse_first);
  j["ground_work_J"] = num(c.ground_work);
  j["ground_dissipation_J"] = num(c.ground_dissipation);
}

// The landing section (docs/landing.md): the ground's energy and the kinetic-energy change in
// every model, the compliant ground's force (null for a rigid Dirac), the finite force's pulse
// after contact, the CoM drop, and the rigid map (16) and its energy (26) at the contact state.
json landing_json(const Summary& s, const Params& p) {
  const LandingSummary& L = s.landing;
  const Model m = make_model(p.biped);
  const double bw = m.M * m.g;
  return {{"model", std::string(enum_text(p.sim.contact))},
          {"peak_force_N", num(L.peak_force)},
          {"peak_force_bw", num(L.peak_force / bw)},
          {"time_to_peak_s", num(L.time_to_peak)},
          {"impulse_Ns", num(L.impulse)},
          {"ground_dissipation_J", num(L.ground_dissipation)},
          {"ground_dissipation_first_compression_J", num(L.ground_dissipation_first)},
          {"kinetic_energy_loss_J", num(L.kinetic_energy_loss)},
          {"pulse_window_s", kPulseWindow},
          {"pulse_peak_N", num(L.pulse_peak)},
          {"pulse_peak_bw", num(L.pulse_peak / bw)},
          {"pulse_impulse_Ns", num(L.pulse_impulse)},
          {"com_drop_m", num(L.com_drop)},
          {"max_penetration_m", num(L.max_penetration)},
          {"transient_end_s", num(L.transient_end)},
          {"W_transient_J", num(L.W_transient)},
          {"rigid_I_Ry_Ns", num(L.rigid_I_Ry)},
          {"rigid_W_impact_J", num(L.rigid_W_impact)},
          {"rigid_ground_dissipation_J", num(L.rigid_ground_dissipation)},
          {"rigid_kinetic_energy_loss_J", num(L.rigid_kinetic_energy_loss)}};
}

json summary_json(const Result& r, const Params& p) {
  const Summary s = reported_summary(r);  // NaN where not reached
  json j;
  j["status"] = std::string(status_name(r.status));
  j["message"] = r.message;
  j["warnings"] = r.warnings;
  j["events"] = {{"thrust_start_s", num(s.thrust_start)},
                 {"takeoff_s", num(s.takeoff)},
                 {"apex_s", num(s.apex)},
                 {"touchdown_s", num(s.touchdown)},
                 {"end_s", num(s.end)}};
  j["jump"] = {{"max_com_rise_m", num(s.max_com_rise)},
               {"min_com_rise_m", num(s.min_com_rise)},
               {"max_foot_rise_m", num(s.max_foot_rise)},
               {"takeoff_com_velocity_mps", num(s.takeoff_com_velocity)},
               {"thrust_duration_s", num(s.thrust_duration)},
               {"flight_duration_s", num(s.flight_duration)},
               {"touchdowns", s.touchdowns}};
  if (r.feet && r.feet->forward) {  // forward jumps only (docs/forward.md)
    const ForwardSummary& f = *r.feet->forward;
    j["jump"]["distance_m"] = num(f.distance);
    j["jump"]["takeoff_com_velocity_x_mps"] = num(f.takeoff_com_velocity_x);
    j["jump"]["takeoff_angle_rad"] = num(f.takeoff_angle);
    j["jump"]["peak_friction_ratio"] = num(f.peak_friction_ratio);
    j["jump"]["peak_friction_ratio_s"] = num(f.peak_friction_ratio_t);
  }
  j["ground_reaction"] = {{"initial_N", num(s.R_y_initial)},
                          {"peak_N", num(s.R_y_peak)},
                          {"min_support_N", num(s.R_y_min_support)},
                          {"peak_after_touchdown_N", num(s.R_y_peak_after_touchdown)},
                          {"min_after_touchdown_N", num(s.R_y_min_after_touchdown)}};
  j["energy"] = {{"total_J", num(s.W_total)},
                 {"impact_J", num(s.W_impact)},
                 {"by_phase_J",
                  {{"crouch", num(s.W_by_phase[0])},
                   {"thrust", num(s.W_by_phase[1])},
                   {"flight", num(s.W_by_phase[2])},
                   {"straighten", num(s.W_by_phase[3])},
                   {"landing", num(s.W_by_phase[4])}}}};
  j["impact"] = {{"I_Ry_Ns", num(s.I_Ry)},
                 {"I_Gamma_c_Nms", num(s.I_Gamma_c)},
                 {"dy_before_mps", num(s.impact_dy_minus)}};
  j["landing"] = landing_json(s, p);
  j["checks"] = {{"max_abs_x_G_m", num(s.max_abs_x_G)},
                 {"max_flight_angular_momentum_kgm2ps", num(s.max_flight_H_G)},
                 {"power_balance_max_rel_residual", num(s.power_balance_max_rel_residual)}};
  j["cost"] = {{"steps", s.steps}, {"rhs_evals", s.rhs_evals}};
  if (r.feet) j["feet"] = feet_json(*r.feet);  // runs with feet only (docs/feet.md)
  if (r.feet && r.feet->compliant) feet_compliant_json(*r.feet->compliant, j["feet"]);
  j["config"] = config_json(p);
  return j;
}

std::string summary_json_text(const Result& r, const Params& p) {
  return json_text(summary_json(r, p));
}

namespace {

// A quantity of the human summary: "—" where the run never reached it (NaN); else `decimals`
// after the point, or 6 significant digits where that would be long (|v| >= 1e7, or a nonzero
// |v| < 1e-3 that fixed notation would show as zeros) or is not finite.
std::string quantity(double v, int decimals, const char* unit) {
  if (std::isnan(v)) return "—";
  const double a = std::abs(v);
  if (!std::isfinite(v) || a >= 1e7 || (a != 0 && a < 1e-3))
    return fmt::format("{:.6g} {}", v, unit);
  return fmt::format("{:.{}f} {}", v, decimals, unit);
}

}  // namespace

// The reason of a failure is not repeated here: the CLI prints it once, on stderr.
std::string human_summary(const Result& r) {
  const Summary s = reported_summary(r);  // NaN where not reached
  const bool took_off = std::isfinite(s.takeoff);
  std::string out;
  out += fmt::format("status            {}\n", status_name(r.status));
  out += fmt::format("thrust start      {}\n", quantity(s.thrust_start, 4, "s"));
  out += fmt::format("take-off          {}\n", quantity(s.takeoff, 4, "s"));
  out += fmt::format("apex              {}\n", quantity(s.apex, 4, "s"));
  out += fmt::format("touchdown         {}\n", quantity(s.touchdown, 4, "s"));
  out += fmt::format("max CoM rise      {}\n", quantity(s.max_com_rise, 4, "m"));
  out += fmt::format("take-off velocity {}\n", quantity(s.takeoff_com_velocity, 3, "m/s"));
  out += fmt::format("peak R_y          {}{}\n", quantity(s.R_y_peak, 1, "N"),
                     took_off && std::isfinite(s.R_y_peak) ? " (before take-off)" : "");
  out += fmt::format("energy W          {}", quantity(s.W_total, 2, "J"));
  // The impact's share only where there was a touchdown.
  out += std::isfinite(s.touchdown) ? fmt::format(" (impact {})\n", quantity(s.W_impact, 2, "J"))
                                    : std::string("\n");
  for (const std::string& w : r.warnings) out += fmt::format("warning: {}\n", w);
  return out;
}

}  // namespace jumpsim
