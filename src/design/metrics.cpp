// The named metrics of a run.
#include "metrics.hpp"

#include <cmath>
#include <initializer_list>

namespace jumpsim {

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> m = {
      {"max_com_rise_m", "max over the run of y_G(t) - y_G(0)",
       [](const Result& r) { return reported_summary(r).max_com_rise; }},
      {"max_foot_rise_m", "max height of the leg tips",
       [](const Result& r) { return reported_summary(r).max_foot_rise; }},
      {"energy_total_J", "W at the end, (24) + (26)",
       [](const Result& r) { return reported_summary(r).W_total; }},
      {"energy_impact_J", "impulsive hip term (26)",
       [](const Result& r) { return reported_summary(r).W_impact; }},
      {"thrust_start_s", "time of the crouch -> thrust switch",
       [](const Result& r) { return reported_summary(r).thrust_start; }},
      {"takeoff_s", "time of take-off",
       [](const Result& r) { return reported_summary(r).takeoff; }},
      {"apex_s", "time of the CoM apex", [](const Result& r) { return reported_summary(r).apex; }},
      {"touchdown_s", "time of touchdown",
       [](const Result& r) { return reported_summary(r).touchdown; }},
      {"thrust_duration_s", "take-off minus thrust start",
       [](const Result& r) { return reported_summary(r).thrust_duration; }},
      {"flight_duration_s", "touchdown minus take-off",
       [](const Result& r) { return reported_summary(r).flight_duration; }},
      {"takeoff_com_velocity_mps", "dy_G at take-off",
       [](const Result& r) { return reported_summary(r).takeoff_com_velocity; }},
      {"peak_R_y_N", "peak vertical ground reaction before take-off",
       [](const Result& r) { return reported_summary(r).R_y_peak; }},
      {"min_R_y_after_touchdown_N", "minimum R_y after touchdown (< 0: would hop again)",
       [](const Result& r) { return reported_summary(r).R_y_min_after_touchdown; }},
      {"I_Ry_Ns", "vertical impulse at touchdown",
       [](const Result& r) { return reported_summary(r).I_Ry; }},
      {"I_Gamma_c_Nms", "impulsive hip torque at touchdown",
       [](const Result& r) { return reported_summary(r).I_Gamma_c; }},
      {"rhs_evals", "right-hand-side evaluations",
       [](const Result& r) { return static_cast<double>(reported_summary(r).rhs_evals); }},
      {"landing_peak_force_bw",
       "peak landing force in body weights (compliant F; none for the rigid Dirac)",
       [](const Result& r) {
         const Summary s = reported_summary(r);
         return s.landing.peak_force / s.R_y_initial;
       }},
      {"landing_time_to_peak_s", "time from first contact to the peak force (compliant)",
       [](const Result& r) { return reported_summary(r).landing.time_to_peak; }},
      {"landing_max_penetration_m", "deepest penetration of the compliant ground",
       [](const Result& r) { return reported_summary(r).landing.max_penetration; }},
  };
  return m;
}

namespace {

// The forward jump's summary, or none.
const ForwardSummary* forward_of(const Result& r) {
  return r.feet && r.feet->forward ? &*r.feet->forward : nullptr;
}

}  // namespace

const std::vector<Metric>& forward_metrics() {
  static const std::vector<Metric> m = {
      {"distance_m", "the toes' x at touchdown less at take-off (forward jump)",
       [](const Result& r) { return forward_of(r) ? forward_of(r)->distance : NAN; }},
      {"takeoff_com_velocity_x_mps", "dx_G at take-off (forward jump)",
       [](const Result& r) { return forward_of(r) ? forward_of(r)->takeoff_com_velocity_x : NAN; }},
      {"takeoff_angle_rad", "of G's velocity at take-off, from the ground (forward jump)",
       [](const Result& r) { return forward_of(r) ? forward_of(r)->takeoff_angle : NAN; }},
      {"peak_friction_ratio", "max |R_x|/R_y on the ground and of the impulses (forward jump)",
       [](const Result& r) { return forward_of(r) ? forward_of(r)->peak_friction_ratio : NAN; }},
  };
  return m;
}

const MetricColumns& metric_columns(bool forward) {
  static const auto columns = [](bool with_forward) {
    MetricColumns c;
    for (const Metric& m : metrics()) c.push_back(&m);
    if (with_forward)
      for (const Metric& m : forward_metrics()) c.push_back(&m);
    return c;
  };
  static const MetricColumns vertical = columns(false), forward_jumps = columns(true);
  return forward ? forward_jumps : vertical;
}

const Metric* find_metric(std::string_view name) {
  for (const auto* list : {&metrics(), &forward_metrics()})
    for (const Metric& m : *list)
      if (m.name == name) return &m;
  return nullptr;
}

}  // namespace jumpsim
