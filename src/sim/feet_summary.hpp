// What a jump with feet reports beyond the paper's Summary (docs/feet.md): the foot's events, the
// ankle's work and the two impacts of a landing toe (or heel) first.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "forward_summary.hpp"

namespace jumpsim {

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
  double heel_rise_max = 0.0;             // largest height of the heel before take-off, m
  std::optional<ForwardSummary> forward;  // forward jumps only (docs/forward.md)
};

}  // namespace jumpsim
