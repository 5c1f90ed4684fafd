#include "controller.hpp"

#include <algorithm>

namespace jumpsim {

TorqueGains knee_actuator_gains(const ControlParams& c, Phase phase, bool floor_active,
                                double phi_b, double dphi_b) {
  const TorqueGains pd{-c.kp, -c.kv}, none{0.0, 0.0};
  if (phase == Phase::crouch) return floor_active ? none : pd;
  if (phase == Phase::thrust) return none;
  if (c.torque_limit > 0.0) {
    const double tau = knee_actuator_torque(c, phase, floor_active, phi_b, dphi_b);
    if (tau >= c.torque_limit || tau <= -c.torque_limit) return none;  // clamped
  }
  return pd;
}

double spring_energy(const SpringParams& s, double phi_b, double phi_c) {
  const double eb = 3.141592653589793 - phi_b, ec = 3.141592653589793 - phi_c;
  return 0.5 * (s.k_knee * eb * eb + s.k_hip * ec * ec);
}

double thrust_switch_margin(const ControlParams& c, double phi_b, double dphi_b) {
  const double e = phi_b - c.crouch_knee_angle;
  return c.switch_delta - (e * e + c.switch_gamma * dphi_b * dphi_b);
}

}  // namespace jumpsim
