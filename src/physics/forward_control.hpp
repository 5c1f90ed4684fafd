// The forward (standing long) jump's control keys (issue 24, docs/forward.md): the push's
// horizontal acceleration, the standing lean that prepares it, and the ground's friction limit.
#pragma once

namespace jumpsim {

struct ForwardControl {
  // a, m/s²: in the thrust the flat feet's ankle holds the ground force's ratio R_x/R_y = a/g
  // (ẍ_G = (a/g)(ÿ_G + g): ẍ_G = a where R_y = M g); 0 = the vertical jump.
  double acceleration = 0.0;
  // θ, rad: the shins' forward tilt about the ankle at the start (α1 = −θ, the knees bent by θ,
  // the thighs and the trunk upright), so that the centre of pressure the push asks for, behind
  // G by (a/g) y_G, lies on the sole.
  double lean = 0.0;
  // μ: |R_x| ≤ μ R_y wherever the feet are on the ground (landing.friction); a forward jump
  // beyond it ends with status slip. 0.5: the middle of a sports-floor vendor's "ideal" 0.4–0.6
  // for wooden floors, below the 0.82 traction optimum of a shoe study (docs/human_data.md).
  double friction = 0.5;
  bool operator==(const ForwardControl&) const = default;
};

// Whether a run is a forward jump (anything else keeps the vertical jump's code and bytes).
inline bool forward_jump(const ForwardControl& f) { return f.acceleration != 0.0; }

}  // namespace jumpsim
