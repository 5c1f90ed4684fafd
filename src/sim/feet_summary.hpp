// What a jump with feet reports beyond the paper's Summary (docs/feet.md): the foot's events, the
// ankle's work and the two impacts of a landing toe (or heel) first, or on the compliant ground
// its two force peaks.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "forward_summary.hpp"

namespace jumpsim {

// The compliant landing's part of the summary (FeetSummary::compliant).
struct FeetCompliantSummary {
  // The two force peaks of the total vertical force: the first over the roll (the first contact
  // point alone: the forefoot on a toe-first landing), the second after the heel strike; N, and
  // s after touchdown.
  double peak_first = NAN, peak_first_t = NAN;
  double peak_second = NAN, peak_second_t = NAN;
  double max_penetration_toe = 0.0, max_penetration_heel = 0.0;  // m
  // ∫ (F_toe ẏ_toe + F_heel ẏ_heel) dt from touchdown, J: the ground's work on the biped (its
  // horizontal force does none: the point it holds does not move in x).
  double ground_work = 0.0;
  // ∫ F dt over the first compression of the first contact point (touchdown to its first
  // max_penetration), N·s: the touchdown's impulse, beside the rigid ground's.
  double impulse_first = NAN;
  double ground_elastic_end = NAN;  // the elastic energy still stored at the end, J
  // The energy the ground took: −ground_work less what it still stores, J.
  double ground_dissipation = NAN;
  double body_weight = NAN;  // M g, N
};

struct FeetSummary {
  double heel_off = NAN;      // s: the heel's reaction reaches 0 in the thrust
  double heel_strike = NAN;   // s: the rest of the sole meets the ground after the first contact
  std::string first_contact;  // "toe" or "heel": the sole point that met the ground first
  // W's ankle part, J: ∫|Γa φ̇a| dt, in all and by the paper's energy groups (crouch, thrust,
  // flight, straighten, landing); its share of W (the ankle's share of the push: thrust_share).
  double W_ankle = 0.0;
  std::array<double, 5> W_ankle_by_phase{0, 0, 0, 0, 0};
  double ankle_share = NAN;         // W_ankle / W_total
  double ankle_thrust_share = NAN;  // the same in the thrust (push-off) alone
  // The two impacts of the landing, N·s (the rigid ground's Dirac forces), and the largest finite
  // vertical force after each, N.
  double I_first = NAN, I_second = NAN;
  double peak_after_first = NAN, peak_after_second = NAN;
  // The centre of pressure while the foot is flat, m, relative to the ankle's projection.
  double cop_min = NAN, cop_max = NAN;
  double heel_rise_max = 0.0;                     // largest height of the heel before take-off, m
  std::optional<ForwardSummary> forward;          // forward jumps only (docs/forward.md)
  std::optional<FeetCompliantSummary> compliant;  // landing.contact = compliant only
};

}  // namespace jumpsim
