// What a run returns: its status, its events and the summary of the jump.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "feet_summary.hpp"
#include "sample.hpp"

namespace jumpsim {

enum class Status {
  ok,
  unplanned_takeoff,     // R_y reached 0 during the crouch
  crouch_not_converged,  // the crouch → thrust test never held before t_end
  no_takeoff,            // R_y never reached 0 during the thrust before t_end
  ground_penetration,    // after take-off the leg tips went below the ground at once
  no_touchdown,          // still in flight at t_end
  pulling_ground,        // the touchdown impulse I_Ry would have to pull
  fall,                  // a link passed the horizontal or the CoM went below the ground
  cop_outside_foot,      // with feet: a flat foot's heel or toe reaction would turn negative
  foot_lift,             // with feet: a pivoting foot would lift or its other end touch down
  non_finite,            // numerical: NaN or Inf in the state
  step_limit,            // numerical: max_steps exceeded or the step size collapsed
  slip,                  // forward jump: |R_x| > μ R_y on the ground (or the impulses' ratio)
};
std::string_view status_name(Status s);
bool is_numerical_failure(Status s);

// The landing (docs/landing.md): from the first contact on, what the ground took and gave in
// every contact model, the force of the compliant ground, the finite force just after the contact
// (the controller's pulse), how far the centre of mass sank, and the rigid impulse map (16) with
// its energy (26) evaluated at the same contact state for comparison. The rigid models' ground
// force is a Dirac impulse I_Ry: it has no peak and no time to peak (NaN).
struct LandingSummary {
  double peak_force = NAN;    // largest F of the compliant ground, N (NaN: rigid, a Dirac)
  double time_to_peak = NAN;  // from the first contact, s (NaN for the rigid models)
  double impulse = NAN;       // ∫F dt over the first compression (to δ̇ = 0), N·s; rigid: I_Ry
  // The energy the ground took, J: compliant, −∫F ẏ dt less the elastic energy k δ^(n+1)/(n+1)
  // still stored, contact to t_end; rigid, ½ I_Ry |ẏ⁻| summed over the impacts (the work of the
  // impulse on the tips, whose velocity falls linearly from ẏ⁻ to 0 through it).
  double ground_dissipation = NAN;
  double ground_dissipation_first = NAN;  // the same over the first compression only, J
  // T at the first contact less T at the end of the first compression (rigid: T⁻ − T⁺ of the
  // impact, which includes the hip's impulsive work (26)), J.
  double kinetic_energy_loss = NAN;
  // The finite ground force over the window (t_c, t_c + kPulseWindow] after the first contact
  // (the rigid Dirac excluded): its peak and its impulse ∫R_y dt, from the momentum.
  double pulse_peak = NAN, pulse_impulse = NAN;
  double com_drop = NAN;         // y_G at the first contact less its first minimum after, m
  double max_penetration = 0.0;  // m
  double transient_end = NAN;    // the first δ̇ = 0 (compliant), s
  double W_transient = NAN;      // drive energy W from contact to transient_end, J
  double rigid_I_Ry = NAN;       // (16) at the contact state, N·s
  double rigid_W_impact = NAN;   // (26) at the contact state, J
  double rigid_kinetic_energy_loss = NAN;  // T⁻ − T⁺ of (16) at the contact state, J
  double rigid_ground_dissipation = NAN;   // ½ I_Ry |ẏ⁻| of (16) at the contact state, J
  // At the first contact: t, ẏ of the tips, T + V + V_s − E_b − E_c (the ground's work is its
  // change) and T; at the end of the first compression, that energy and y.
  double t_contact = NAN, dy_contact = NAN, mech_energy_contact = NAN, T_contact = NAN;
  double body_weight = NAN;  // M g, N
  double mech_energy_transient_end = NAN, y_transient_end = NAN;
  // Running state of the pulse and CoM-drop tracking (contact.hpp).
  double pulse_dy_G0 = NAN, y_G_contact = NAN, y_G_min = NAN;
  bool com_drop_done = false;
};
inline constexpr double kPulseWindow = 0.02;  // s, the window of LandingSummary's pulse

struct Summary {
  // Event times, s (NaN when not reached).
  double thrust_start = NAN, takeoff = NAN, apex = NAN, touchdown = NAN, end = NAN;
  // Jump.
  double max_com_rise = NAN;                            // max_t y_G(t) − y_G(0), m (Fig. 5)
  double min_com_rise = NAN;                            // deepest crouch, m
  double max_foot_rise = NAN;                           // m
  double takeoff_com_velocity = NAN;                    // ẏ_G at take-off, m/s
  double thrust_duration = NAN, flight_duration = NAN;  // s
  // Ground reaction, N.
  double R_y_initial = NAN;
  double R_y_peak = NAN;         // before take-off (the paper's 2445 N)
  double R_y_min_support = NAN;  // over every support phase
  double R_y_peak_after_touchdown = NAN;
  double R_y_min_after_touchdown = NAN;
  // Energy, J.
  double W_total = NAN, W_impact = 0;
  std::array<double, 5> W_by_phase{0, 0, 0, 0, 0};  // crouch, thrust, flight, straighten, landing
  // Impact.
  double I_Ry = NAN, I_Gamma_c = NAN;  // N·s, N·m·s
  double impact_dy_minus = NAN;        // ẏ just before touchdown, m/s
  int touchdowns = 0;
  LandingSummary landing;
  // Checks of invariants the integration does not impose directly.
  double max_abs_x_G = 0;     // m
  double max_flight_H_G = 0;  // kg·m²/s
  double power_balance_max_rel_residual = 0;
  // Cost.
  std::int64_t steps = 0, rhs_evals = 0;
};

struct Result {
  Status status = Status::ok;
  std::string message;  // human-readable reason, with time and state on failure
  std::vector<std::string> warnings;
  std::vector<Event> events;
  Summary summary;
  std::optional<FeetSummary> feet;  // runs with feet only (biped.foot.mass > 0)
};

}  // namespace jumpsim
