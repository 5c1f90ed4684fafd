#include "controller.hpp"

#include <algorithm>

namespace jumpsim {

double knee_actuator_torque(const ControlParams& c, Phase phase, bool floor_active, double phi_b,
                            double dphi_b) {
  double tau = 0.0;
  switch (phase) {
    case Phase::crouch:
      // The limiter is a mode, not a max(): the floor holds exactly while it is active.
      return floor_active ? c.crouch_torque_floor
                          : pd_torque(c, phi_b, c.crouch_knee_angle, dphi_b);
    case Phase::thrust:
      tau = c.thrust_torque;
      break;
    case Phase::flight_ascent:
    case Phase::straighten:
      tau = pd_torque(c, phi_b, c.straight_knee_angle, dphi_b);
      break;
    case Phase::flight_descent:
      tau = pd_torque(c, phi_b, c.touchdown_knee_angle, dphi_b);
      break;
  }
  if (c.torque_limit > 0.0) tau = std::clamp(tau, -c.torque_limit, c.torque_limit);
  return tau;
}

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
