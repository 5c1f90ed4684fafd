// The forward jump's leaning start and push law (forward_law.hpp, docs/forward.md).
#include "forward_law.hpp"

#include <algorithm>
#include <cmath>

namespace jumpsim {

namespace {
// The crouch's ankle holds x_G where the lean put it, as the flat foot's ankle after the heel
// strike does (ẍ_G = −2 a ẋ_G − a² x_G): at the same rate (docs/feet.md); its hip holds the trunk
// with the same gains (trunk_pd, feet_phases.hpp).
constexpr double kLeanRate = kAnkleComRate;
// After touchdown x_G is captured at that rate too, as a force ratio limited to 0.2 (the vertical
// jump's capture at 10 1/s over the ankle asked for R_x/R_y above 1 there).
constexpr double kLandingRatio = 0.2;
}  // namespace

Vec6 forward_start(const FeetModel& m, const ForwardControl& f) {
  Vec6 q = Vec6::Zero();
  q[kAlpha1] = -f.lean;
  q[kAnkleY] = m.foot.height;
  // x_G = 0: the ankle behind it by what the tilted links and the foot put ahead of it.
  q[kAnkleX] = -centre_of_mass(m, q, Vec6::Zero()).x;
  return q;
}

void forward_law(const FeetModel& m, const ForwardControl& f, FeetPhase p, const Vec6& q,
                 const Vec6& qd, double momentum_rate, double hip_spring, double x_ref,
                 FeetInput& in) {
  if (p == FeetPhase::foot_roll || p == FeetPhase::straighten) {
    // After touchdown x_G's capture is a force ratio: R_x/R_y = r with r the capture's ẍ_G / g,
    // limited to ±kLandingRatio, so that a vertical force falling towards 0 (the landing law's)
    // cannot take the ratio out of the cone. The foot roll's hip damps ẋ_G; the heel strike's
    // ankle then leads x_G to x_ref, over the new sole's middle (the feet jump's laws otherwise).
    const CentreOfMass G = centre_of_mass(m, q, qd);
    const double x_err = p == FeetPhase::foot_roll ? 0.0 : G.x - x_ref;
    const double target = -(2 * kLeanRate * G.dx + kLeanRate * kLeanRate * x_err);
    const double r = std::clamp(target / m.g, -kLandingRatio, kLandingRatio);
    if (p == FeetPhase::foot_roll) {
      in.hip_ratio = r;
      in.hip_target = r * m.g;
    } else {
      in.ankle = AnkleMode::force_ratio;
      in.ankle_ratio = r;
      in.ankle_target = r * m.g;
    }
    return;
  }
  if (p != FeetPhase::crouch && p != FeetPhase::thrust && p != FeetPhase::heel_rise) return;
  if (p == FeetPhase::heel_rise) {  // the ankle passive on the toe (the hip as the feet jump's)
    in.ankle = AnkleMode::given;
    in.Gamma_a = 0.0;
    return;
  }
  const CentreOfMass G = centre_of_mass(m, q, qd);
  if (p == FeetPhase::crouch) {  // the lean held: x_G at 0, ahead of the ankle; the trunk upright
    in.ankle = AnkleMode::com_x;
    in.ankle_target = -(2 * kLeanRate * G.dx + kLeanRate * kLeanRate * G.x);
    in.hip = HipMode::given;
    in.Gamma_c = trunk_pd(q[kAlpha3], qd[kAlpha3]) + hip_spring;
    return;
  }
  in.hip = HipMode::momentum;
  in.hip_target = -momentum_rate * angular_momentum_about(m, q, qd, Vec2(G.x, G.y));
  const double r = f.acceleration / m.g;
  in.ankle = AnkleMode::force_ratio;
  in.ankle_ratio = r;
  in.ankle_target = r * m.g;
}

bool flat_takeoff(const FeetModel& m, const FeetAccel& a) {
  return a.R_toe.y() + a.R_heel.y() <= 1e-6 * m.M * m.g;
}

}  // namespace jumpsim
