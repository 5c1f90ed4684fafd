// Knee control (19)–(20) and the passive springs (22).
#pragma once

#include <algorithm>
#include <numbers>

#include "foot.hpp"
#include "forward_control.hpp"

namespace jumpsim {

// The knee's control law: which target and form (19)–(20) takes. The phase table (sim/) says
// which law each phase of the jump uses.
enum class KneeLaw {
  crouch_pd,     // PD (19) to the crouch angle, limited from below by the torque floor
  thrust,        // constant torque Γbp (20)
  straight_pd,   // PD (19) to the straight knee
  touchdown_pd,  // PD (19) to the touchdown angle
  landing,       // from the first contact on: control.landing's law (the paper's PD by default)
};

// The knee's law from the first contact on (control.landing.*, docs/landing.md).
enum class LandingLaw {
  paper,  // PD (19) to the straight knee with kp, kv: the paper's post-touchdown control
  impedance,  // Γb = −K (φb − φb^d) − B φ̇b, |Γb| ≤ limit: the knee yields, then straightens
};

struct LandingControl {
  LandingLaw law = LandingLaw::paper;
  double knee_stiffness = 200.0;         // K, N·m/rad
  double knee_damping = 20.0;            // B, N·m·s/rad
  double knee_angle = std::numbers::pi;  // φb^d, rad
  double torque_limit = 300.0;           // |Γb| limit of the impedance, N·m (0 = off)
  bool operator==(const LandingControl&) const = default;
};

struct ControlParams {
  double kp = 40000.0;                            // k_p of (19), N·m/rad
  double kv = 4000.0;                             // k_v of (19), N·m·s/rad
  double crouch_knee_angle = 2.36;                // φb^d while crouching, rad
  double crouch_torque_floor = -12.0;             // lower limit of the crouch knee torque, N·m
  double switch_delta = 5.0e-4;                   // Δ of the crouch → thrust test, rad²
  double switch_gamma = 5.0;                      // γ of that test, s²
  double thrust_torque = 300.0;                   // Γbp of (20), N·m
  double touchdown_knee_angle = 2.53;             // φb^d from the apex to touchdown, rad
  double straight_knee_angle = std::numbers::pi;  // φb^d after take-off and touchdown, rad
  double torque_limit = 0.0;  // optional |Γb_act| limit outside the crouch, N·m (0 = off)
  LandingControl landing;     // the knee's law from the first contact on
  AnkleControl ankle;         // the ankle's laws, with feet only (biped.foot.mass > 0)
  ForwardControl forward;     // the forward jump, with feet only (docs/forward.md)
  bool operator==(const ControlParams&) const = default;
};

struct SpringParams {
  double k_knee = 0.0;  // k_b^s of (22), N·m/rad
  double k_hip = 0.0;   // k_c^s of (22), N·m/rad
  bool operator==(const SpringParams&) const = default;
};

// PD law (19): −k_p (φ − φ^d) − k_v φ̇, N·m.
inline double pd_torque(const ControlParams& c, double phi, double phi_d, double dphi) {
  return -c.kp * (phi - phi_d) - c.kv * dphi;
}

// Actuator knee torque Γb_act under a law. `floor_active` is the crouch limiter's discrete mode,
// switched only at located events so that the right-hand side is smooth within a step. (Inline:
// it is evaluated in every right-hand side.)
inline double knee_actuator_torque(const ControlParams& c, KneeLaw law, bool floor_active,
                                   double phi_b, double dphi_b) {
  double tau = 0.0;
  switch (law) {
    case KneeLaw::crouch_pd:
      // The limiter is a mode, not a max(): the floor holds exactly while it is active.
      return floor_active ? c.crouch_torque_floor
                          : pd_torque(c, phi_b, c.crouch_knee_angle, dphi_b);
    case KneeLaw::thrust:
      tau = c.thrust_torque;
      break;
    case KneeLaw::straight_pd:
      tau = pd_torque(c, phi_b, c.straight_knee_angle, dphi_b);
      break;
    case KneeLaw::touchdown_pd:
      tau = pd_torque(c, phi_b, c.touchdown_knee_angle, dphi_b);
      break;
    case KneeLaw::landing:
      if (c.landing.law == LandingLaw::paper) {
        tau = pd_torque(c, phi_b, c.straight_knee_angle, dphi_b);
      } else {
        const LandingControl& l = c.landing;
        tau = -l.knee_stiffness * (phi_b - l.knee_angle) - l.knee_damping * dphi_b;
        if (l.torque_limit > 0.0) tau = std::clamp(tau, -l.torque_limit, l.torque_limit);
      }
      break;
  }
  if (c.torque_limit > 0.0) tau = std::clamp(tau, -c.torque_limit, c.torque_limit);
  return tau;
}

// Partial derivatives (∂/∂φb, ∂/∂φ̇b) of knee_actuator_torque at the same arguments: the PD gains
// (−k_p, −k_v) where the PD acts unclamped (−K, −B for the landing impedance), 0 where the torque
// is constant (thrust, the crouch floor, a limit reached).
struct TorqueGains {
  double d_phi, d_dphi;
};
TorqueGains knee_actuator_gains(const ControlParams& c, KneeLaw law, bool floor_active,
                                double phi_b, double dphi_b);

// Spring torques (22): Γbs = k_b^s (π − φb), Γcs = k_c^s (π − φc), N·m.
inline double knee_spring_torque(const SpringParams& s, double phi_b) {
  return s.k_knee * (std::numbers::pi - phi_b);
}
inline double hip_spring_torque(const SpringParams& s, double phi_c) {
  return s.k_hip * (std::numbers::pi - phi_c);
}
// Energy stored in both springs, ½ k (π − φ)², J.
double spring_energy(const SpringParams& s, double phi_b, double phi_c);

// Crouch → thrust test of Section 2.4: Δ − [(φb − φb^d)² + γ φ̇b²]; the switch is where it turns
// positive.
double thrust_switch_margin(const ControlParams& c, double phi_b, double dphi_b);

}  // namespace jumpsim
