// Constrained dynamics and the impact map of the biped with feet (feet_model.hpp, docs/feet.md).
//
// One KKT system for every contact set and control mode:
//   D q̈ + h = B (Γa, Γb, Γc) + Jcᵀ λ           (Lagrange, 6 rows)
//   Jc q̈ + J̇c q̇ = 0                          (the contact: each contact point at rest)
//   J_hip q̈ + J̇_hip q̇ = hip_target            (where the hip torque Γc is solved)
//   φ̈a = ankle_target                          (where the ankle is locked and Γa solved)
//   ẍ_G = ankle_target                         (AnkleMode::com_x: Γa solved, the hip given)
// The unknowns: q̈, λ (the ground's forces on the foot at its contact points), and Γc, Γa where
// solved. The contact sets: none (flight), toe (the foot pivots on its toe: toe x and y fixed),
// heel (likewise on the heel), flat (toe x, y and heel y: the foot at rest on the ground).
// The paper's hip law is HipMode::com_x with hip_target the (stabilised) ẍ_G; in flight, where
// ẍ_G = 0 by momentum alone, the hip keeps the ankle's ẍ instead (HipMode::ankle_x), as the paper's
// keeps the tip's; HipMode::momentum (a contact set only) makes the ground forces' moment about G,
// the rate of the angular momentum about G, equal hip_target: the row (p − G) × λ summed over the
// contact points — the force line through G for 0, so that a push off the toe leaves H_G as it
// was; HipMode::given takes Γc as an input (a user's own controller, a passive biped).
// The system is solved by its Schur complement on D (symmetric positive definite: a Cholesky
// factor, then at most 5 unknowns for λ, Γc, Γa), the sines and cosines taken once per solve
// (FeetTrig). Fixed-size Eigen throughout: nothing is allocated.
#pragma once

#include "feet_model.hpp"

namespace jumpsim {

// toe_x, heel_x: that point's x alone (the compliant ground's no-slip, landing.contact =
// compliant; its vertical forces are FeetInput's known F_toe, F_heel).
enum class FootContact { none, toe, heel, flat, toe_x, heel_x };
enum class HipMode { com_x, ankle_x, momentum, given };
// The ankle: Γa given, locked (φ̈a = ankle_target), or com_x (ẍ_G = ankle_target: the flat foot's
// ankle strategy, the centre of pressure anywhere on the sole; then the hip is HipMode::given).
// force_ratio (the forward push, docs/forward.md): ẍ_G − r ÿ_G = ankle_target, with r =
// ankle_ratio: for ankle_target = r g the ground force's ratio R_x/R_y is r.
enum class AnkleMode { given, locked, com_x, force_ratio };

struct FeetInput {
  FootContact contact = FootContact::flat;
  double Gamma_a = 0.0;  // ankle torque, N·m (unless the ankle is locked)
  double Gamma_b = 0.0;  // knee torque, N·m (total: actuator and spring)
  double Gamma_c = 0.0;  // hip torque, N·m (only with HipMode::given)
  HipMode hip = HipMode::com_x;
  double hip_target = 0.0;  // ẍ_G (com_x, m/s²), the ankle's ẍ (ankle_x), or Ḣ_G (momentum, N·m)
  // com_x with hip_ratio r ≠ 0: the row ẍ_G − r ÿ_G = hip_target (r g: R_x/R_y = r, the forward
  // jump's landing, docs/forward.md).
  double hip_ratio = 0.0;
  AnkleMode ankle = AnkleMode::given;
  double ankle_target = 0.0;  // φ̈a of a locked ankle (rad/s²) or ẍ_G (com_x, m/s²)
  double ankle_ratio = 0.0;   // r of AnkleMode::force_ratio
  // Known ground forces on the foot at the toe and the heel, N (the compliant ground's):
  // generalized forces J_pᵀ F_p, added to FeetAccel's R_toe and R_heel.
  Vec2 F_toe = Vec2::Zero(), F_heel = Vec2::Zero();
  double slip_target = 0.0;  // toe_x, heel_x: that point's ẍ, m/s² (a stabilised no-slip)
};

struct FeetAccel {
  Vec6 qdd;                          // q̈, rad/s², m/s²
  double Gamma_a, Gamma_b, Gamma_c;  // the joint torques, given or solved, N·m
  Vec2 R_toe = Vec2::Zero();         // ground force on the foot at the toe (R_x, R_y), N
  Vec2 R_heel = Vec2::Zero();        // the same at the heel, N (flat: R_x all at the toe)
};

FeetAccel feet_dynamics(const FeetModel& m, const Vec6& q, const Vec6& qd, const FeetInput& in);

// The absolutely inelastic impact at which the contact set becomes `after` (toe or heel: that point
// meets the ground; flat: the rest of the sole meets it, or the whole sole at once), without slip:
//   D (q̇⁺ − q̇⁻) = Jcᵀ Λ + B_c I_Γc + B_a I_Γa,   Jc q̇⁺ = 0,
// with, as in the paper (16)–(17), the hip's impulse I_Γc keeping ẋ_G (com_x: no net horizontal
// impulse), the ankle's ẋ (ankle_x) or H_G (momentum: the impulses' moment about G is 0), and none
// for HipMode::given; a locked ankle keeps φ̇a by an impulse I_Γa, the com_x ankle ẋ_G (the flat
// foot's ankle in place of the hip: then HipMode::given), an ankle of given (finite) torque takes
// none. q does not change.
struct FeetImpact {
  Vec6 qd_plus;
  Vec2 I_toe = Vec2::Zero(), I_heel = Vec2::Zero();  // ground impulses on the foot, N·s
  double I_Gamma_c = 0.0, I_Gamma_a = 0.0;           // impulsive joint torques, N·m·s
};
FeetImpact feet_impact(const FeetModel& m, const Vec6& q, const Vec6& qd_minus, FootContact after,
                       HipMode hip = HipMode::com_x, AnkleMode ankle = AnkleMode::given);

// The centre of pressure on the ground, x of the vertical forces' resultant (NaN where their sum
// is 0): with the foot flat it must stay between heel and toe.
double centre_of_pressure(const FeetModel& m, const Vec6& q, const FeetAccel& a);

}  // namespace jumpsim
