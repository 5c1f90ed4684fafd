// The compliant landing of the biped with feet (landing.contact = compliant, docs/feet.md): the
// Hunt–Crossley force of each sole point's own penetration, the first contact point's no-slip,
// the ankle's law after the heel strike and the compliant phases' guard values (what the summary
// keeps of it: FeetCompliantSummary, feet_summary.hpp).
#pragma once

#include <cmath>

#include "feet_model.hpp"
#include "ground_contact.hpp"

namespace jumpsim {

// The ground of one sole point: landing.compliant.* with half the stiffness. The key's k is the
// whole ground under the paper's point foot (both feet's spheres at once, docs/landing.md); a foot
// carries it on two points, heel and toe, so each gets k/2: flat under a load the two sink as the
// point foot does, and the sum of their forces is the paper's F. n and c are those of a point.
inline CompliantGround sole_point_ground(const CompliantGround& g) {
  CompliantGround p = g;
  p.stiffness = 0.5 * g.stiffness;
  return p;
}

// The vertical ground forces on the foot at the toe and the heel, N, and each point's height and
// vertical rate.
struct SoleContact {
  double y_toe = 0, dy_toe = 0, y_heel = 0, dy_heel = 0;
  GroundForce toe, heel;
};
SoleContact sole_contact(const FeetModel& m, const CompliantGround& point_ground, const Vec6& q,
                         const Vec6& qd);

// The no-slip of the first contact point on the compliant ground: its ẍ = −2b ẋ − b² (x − x_c),
// x_c its x at touchdown — a stiff, critically damped tangential spring that brings the point,
// which meets the ground sliding (no impact stops it), to rest within a few 1/b. b is 100 1/s on
// the default ground and scales as the contact's own rate, k^(1/(n+1)) (the Hunt–Crossley
// compression time of a mass m at speed v is ∝ (m / (k v^(n−1)))^(1/(n+1))), so that as the
// ground stiffens the point stops as fast as it sinks: the rigid impact's no-slip in the limit.
inline constexpr double kSlipRate = 100.0;        // b at kSlipStiffness, 1/s
inline constexpr double kSlipStiffness = 8.66e5;  // N/m^n, the default landing.compliant.stiffness
inline double slip_rate(const CompliantGround& g) {  // g: the key's ground (not a point's)
  return kSlipRate * std::pow(g.stiffness / kSlipStiffness, 1.0 / (g.exponent + 1.0));
}
inline double slip_target(double b, double x, double dx, double x_contact) {
  return -2.0 * b * dx - b * b * (x - x_contact);
}

// The ankle's law after the heel strike on the compliant ground (AnkleLaw::holds_com_law): the
// rigid ground's aim, ẍ_G = −2a ẋ_G − a² (x_G − x_ref), as the torque that gives it to the body
// above the ankle taken as an inverted pendulum of mass M and length L = y_G − y_A about the
// ankle: Γa = M g (x_G − x_A) + M L (2a ẋ_G + a² (x_G − x_ref)) (Γa > 0 turns the shin back).
inline double compliant_ankle_torque(double M, double g, double a, double xG, double dxG, double yG,
                                     double xA, double yA, double x_ref) {
  return M * g * (xG - xA) + M * (yG - yA) * (2.0 * a * dxG + a * a * (xG - x_ref));
}

// A sole point returns to the compliant ground (FeetGuard::*_height) at y = kReturnSlack, m: the
// point that has just touched it (placed at y = 0 to round-off) is not taken to return at once.
inline constexpr double kReturnSlack = 1e-9;

// The compression guard of a sole point (FeetGuard::*_compression): δ̇ = −ẏ where it is in the
// ground, +1 out of it, so that it fires at each maximum of δ only.
inline double compression_guard(double y, double dy) { return y < 0.0 ? -dy : 1.0; }

}  // namespace jumpsim
