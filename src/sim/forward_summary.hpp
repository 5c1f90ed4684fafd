// What a forward jump reports beyond the jump with feet (docs/forward.md): the take-off's
// velocity and angle, the distance, and the largest friction ratio the ground had to hold.
#pragma once

#include <cmath>

namespace jumpsim {

struct ForwardSummary {
  double takeoff_com_velocity_x = NAN;  // ẋ_G at take-off, m/s
  double takeoff_angle = NAN;           // of G's velocity at take-off, from the ground, rad
  double takeoff_toe_x = NAN;           // the toes' x at take-off, m
  double distance = NAN;                // the toes' x at touchdown less at take-off, m
  double peak_friction_ratio = 0.0;     // max |R_x|/R_y on the ground (and |I_x|/I_y), 1
  double peak_friction_ratio_t = NAN;   // where, s
};

}  // namespace jumpsim
