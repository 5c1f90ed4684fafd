// Constrained equations of motion: support (3) and flight (1), each with the constraint that keeps
// the centre of mass on the vertical x_G = 0 and with the hip torque Γc solved, never prescribed.
//
// Both phases satisfy  D(α) q̈ + h(q, q̇) = B_b Γb + B_c Γc + (0, 0, 0, R_x, R_y)
// with h = C[q̇²] + gE[sin q], B_b = (1, −1, 0, 0, 0), B_c = (0, 1, −1, 0, 0) and x ≡ 0 (ẍ = 0):
//  - support: y ≡ 0 (ÿ = 0), R_x = 0; unknowns (α̈1, α̈2, α̈3, R_y, Γc);
//  - flight:  R = 0;                 unknowns (α̈1, α̈2, α̈3, ÿ, Γc).
// Γb is the total knee torque (actuator plus spring, (22)); Γc comes back as the total hip torque.
#pragma once

#include "model.hpp"

namespace jumpsim {

enum class Contact { support, flight };

// Solution of one right-hand-side evaluation.
struct Accel {
  Vec5 qdd;        // q̈ = (α̈1, α̈2, α̈3, ẍ, ÿ), rad/s², m/s²
  double R_y;      // vertical ground reaction, N (0 in flight)
  double Gamma_c;  // total hip torque Γc that keeps x_G = 0, N·m
};

// sin and cos of α1..α3, the only transcendental part of the fast path: a caller that evaluates
// the dynamics at several q̇ (or several α differing in one entry) computes them once.
struct Trig {
  double s[3], c[3];
};
Trig trig_of(const Vec5& q);

// Fast path: eliminates Γc (sum of rows 2 and 3) and, in flight, ÿ (row 5), leaving a 3×3 solve.
Accel constrained_dynamics(const Model& m, Contact contact, const Vec5& q, const Vec5& qd,
                           double Gamma_b);
// The same with tr = trig_of(q) given (q itself enters only through tr).
Accel constrained_dynamics(const Model& m, Contact contact, const Trig& tr, const Vec5& qd,
                           double Gamma_b);
// Reference path: the full 5×5 system solved as written (used to cross-check the fast path).
Accel constrained_dynamics_5x5(const Model& m, Contact contact, const Vec5& q, const Vec5& qd,
                               double Gamma_b);

}  // namespace jumpsim
