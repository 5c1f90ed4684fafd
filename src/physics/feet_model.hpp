// The biped with feet (issue 23, docs/feet.md): four links — the feet, the shins, the thighs and
// the trunk, both legs together — with the ankle as the base point. Kinematics, D(q), C(q, q̇)q̇ and
// G(q), the sole points (heel, toe) with their Jacobians, and the centre of mass. Entered only when
// biped.foot.mass > 0: the paper's model (model.hpp) is untouched.
//
// Coordinates q = (β, α1, α2, α3, x, y):
//  - β, the foot's absolute angle, rad, counter-clockwise positive: the sole's direction (heel →
//    toe) is u = (cos β, sin β), 0 when the foot is flat with the toe at +X (the front); β < 0
//    lifts the heel (a rotation about the toe), β > 0 the toe;
//  - α1, α2, α3, the paper's link angles (model.hpp), of the shin (ankle → knee), thigh and trunk;
//  - (x, y), the ankle A. With n = (−sin β, cos β) the sole's normal (up when flat), a sole point
//    at signed distance s ahead of the ankle is A − h n + s u (toe s = l_t, heel s = −l_h); the
//    foot's centre of mass is A + c_f u.
// The ankle angle φa = π/2 + α1 − β (π/2: shin upright on a flat foot; it grows in plantar flexion,
// the heel rising); the ankle torque Γa > 0 drives φa up (pushes the toe down). Knee and hip as in
// the paper: φb = π + α1 − α2, φc = π + α2 − α3, Γb, Γc > 0 drive them up.
#pragma once

#include <Eigen/Core>
#include <array>
#include <numbers>

#include "foot.hpp"
#include "model.hpp"

namespace jumpsim {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Jac2x6 = Eigen::Matrix<double, 2, 6>;
using Row6 = Eigen::Matrix<double, 1, 6>;

// Index of each coordinate in q.
enum FeetCoord : int { kBeta = 0, kAlpha1 = 1, kAlpha2 = 2, kAlpha3 = 3, kAnkleX = 4, kAnkleY = 5 };

struct FeetModel {
  Model legs;  // shin, thigh and trunk: the paper's constants with the tip a at the ankle
  Foot foot;
  double Kf;  // m_f c_f, kg·m
  double Jf;  // I_f + m_f c_f², the foot's inertia about the ankle, kg·m²
  double M;   // total mass, legs and feet, kg
  double g;   // m/s²
};
FeetModel make_feet_model(const Biped& legs, const Foot& foot);

// The paper's coordinates (α1, α2, α3, x, y) of q, (x, y) the ankle.
inline Vec5 legs_part(const Vec6& q) { return q.tail<5>(); }

// sin and cos of β, α1, α2, α3, the model's only transcendental part: feet_dynamics computes them
// once per evaluation and takes every matrix below from them (the q overloads call feet_trig_of).
struct FeetTrig {
  Trig legs;  // α1, α2, α3
  double sb, cb;
};
FeetTrig feet_trig_of(const Vec6& q);

// Inertia matrix D(q), symmetric positive definite (docs/feet.md: the paper's D on the last five
// coordinates, with m_f added to the ankle's, and the foot's row J_f, −K_f sin β, K_f cos β).
Mat6 inertia_matrix(const FeetModel& m, const Vec6& q);
Mat6 inertia_matrix(const FeetModel& m, const FeetTrig& tr);
// C(q, q̇) q̇: the velocity terms of Lagrange's equations.
Vec6 coriolis_vector(const FeetModel& m, const Vec6& q, const Vec6& qd);
// G(q) = ∂V/∂q.
Vec6 gravity_vector(const FeetModel& m, const Vec6& q);
// h = C(q, q̇) q̇ + G(q): everything of D q̈ + h = B Γ + Jcᵀ R that is not D q̈ or a force.
Vec6 bias_vector(const FeetModel& m, const Vec6& q, const Vec6& qd);
Vec6 bias_vector(const FeetModel& m, const FeetTrig& tr, const Vec6& qd);
// B: the generalized force of the joint torques, columns (Γa, Γb, Γc) — each the gradient of its
// joint angle (φa, φb, φc) in q.
Eigen::Matrix<double, 6, 3> torque_matrix();

inline double ankle_angle(const Vec6& q) { return std::numbers::pi / 2 + q[kAlpha1] - q[kBeta]; }
inline double ankle_rate(const Vec6& qd) { return qd[kAlpha1] - qd[kBeta]; }
inline double feet_knee_angle(const Vec6& q) { return knee_angle(legs_part(q)); }
inline double feet_hip_angle(const Vec6& q) { return hip_angle(legs_part(q)); }
inline double feet_knee_rate(const Vec6& qd) { return knee_rate(legs_part(qd)); }
inline double feet_hip_rate(const Vec6& qd) { return hip_rate(legs_part(qd)); }

// The sole point at signed distance s ahead of the ankle (toe_s / heel_s), its Jacobian ∂p/∂q and
// J̇ q̇ (its acceleration is J q̈ + J̇ q̇).
inline double toe_s(const FeetModel& m) { return m.foot.toe; }
inline double heel_s(const FeetModel& m) { return -m.foot.heel; }
Vec2 sole_point(const FeetModel& m, const Vec6& q, double s);
Vec2 sole_point(const FeetModel& m, const FeetTrig& tr, const Vec6& q, double s);
Jac2x6 sole_jacobian(const FeetModel& m, const Vec6& q, double s);
Jac2x6 sole_jacobian(const FeetModel& m, const FeetTrig& tr, double s);
Vec2 sole_jdot_qdot(const FeetModel& m, const Vec6& q, const Vec6& qd, double s);
Vec2 sole_jdot_qdot(const FeetModel& m, const FeetTrig& tr, const Vec6& qd, double s);

// Centre of mass of the whole biped (feet included), its velocity; Jacobian and J̇ q̇.
CentreOfMass centre_of_mass(const FeetModel& m, const Vec6& q, const Vec6& qd);
CentreOfMass centre_of_mass(const FeetModel& m, const FeetTrig& tr, const Vec6& q, const Vec6& qd);
Jac2x6 com_jacobian(const FeetModel& m, const Vec6& q);
Jac2x6 com_jacobian(const FeetModel& m, const FeetTrig& tr);
Vec2 com_jdot_qdot(const FeetModel& m, const Vec6& q, const Vec6& qd);
Vec2 com_jdot_qdot(const FeetModel& m, const FeetTrig& tr, const Vec6& qd);

// Every joint and sole point (for outputs and drawings).
struct FeetPose {
  Vec2 heel, toe, ankle, knee, hip, head;
  Vec2 Gf, G1, G2, G3, G;  // centres of mass: foot, shin, thigh, trunk, whole
};
FeetPose forward_kinematics(const FeetModel& m, const Vec6& q);

// Each link's centre of mass, its velocity, mass, inertia and angular velocity, computed link by
// link from the kinematics (independent of D): foot, shin, thigh, trunk.
struct LinkMotion {
  Vec2 r, v;
  double mass, inertia, omega;
};
std::array<LinkMotion, 4> link_motions(const FeetModel& m, const Vec6& q, const Vec6& qd);

// Kinetic energy ½ q̇ᵀ D q̇; the same summed link by link (independent of D); V = M g y_G. J.
double kinetic_energy(const FeetModel& m, const Vec6& q, const Vec6& qd);
double kinetic_energy_of_links(const FeetModel& m, const Vec6& q, const Vec6& qd);
double potential_energy(const FeetModel& m, const Vec6& q);
// Angular momentum about the fixed point P, link by link, counter-clockwise positive, kg·m²/s.
double angular_momentum_about(const FeetModel& m, const Vec6& q, const Vec6& qd, const Vec2& P);

}  // namespace jumpsim
