#include "dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

namespace jumpsim {

namespace {

// The entries of D(α) and h(q, q̇) that the constrained solve needs, from one sin/cos of each αi
// (the differences αi − αj by the angle-sum identities). Same formulas as inertia_matrix and
// bias_vector in model.cpp, which the 5×5 reference path uses and the tests compare against.
struct Terms {
  double D[5][3];  // columns α1..α3 of D, rows 1..5
  double h[5];     // C[q̇²] + gE[sin q]
};

inline Terms terms(const Model& m, const Trig& tr, const Vec5& qd) {
  const double s1 = tr.s[0], c1 = tr.c[0];
  const double s2 = tr.s[1], c2 = tr.c[1];
  const double s3 = tr.s[2], c3 = tr.c[2];
  const double cos12 = c1 * c2 + s1 * s2, sin12 = s1 * c2 - c1 * s2;  // of α1 − α2
  const double cos13 = c1 * c3 + s1 * s3, sin13 = s1 * c3 - c1 * s3;  // of α1 − α3
  const double cos23 = c2 * c3 + s2 * s3, sin23 = s2 * c3 - c2 * s3;  // of α2 − α3
  const double d12 = m.K2 * m.l1 * cos12, d13 = m.K3 * m.l1 * cos13, d23 = m.K3 * m.l2 * cos23;
  const double k1c = m.K1 * c1, k2c = m.K2 * c2, k3c = m.K3 * c3;
  const double k1s = m.K1 * s1, k2s = m.K2 * s2, k3s = m.K3 * s3;
  Terms t;
  // clang-format off
  t.D[0][0] = m.J1; t.D[0][1] = d12;  t.D[0][2] = d13;
  t.D[1][0] = d12;  t.D[1][1] = m.J2; t.D[1][2] = d23;
  t.D[2][0] = d13;  t.D[2][1] = d23;  t.D[2][2] = m.J3;
  t.D[3][0] = -k1c; t.D[3][1] = -k2c; t.D[3][2] = -k3c;
  t.D[4][0] = -k1s; t.D[4][1] = -k2s; t.D[4][2] = -k3s;
  // clang-format on
  const double w1 = qd[0] * qd[0], w2 = qd[1] * qd[1], w3 = qd[2] * qd[2];
  const double c12 = m.K2 * m.l1 * sin12, c13 = m.K3 * m.l1 * sin13, c23 = m.K3 * m.l2 * sin23;
  t.h[0] = c12 * w2 + c13 * w3 - m.g * k1s;
  t.h[1] = -c12 * w1 + c23 * w3 - m.g * k2s;
  t.h[2] = -c13 * w1 - c23 * w2 - m.g * k3s;
  t.h[3] = k1s * w1 + k2s * w2 + k3s * w3;
  t.h[4] = -k1c * w1 - k2c * w2 - k3c * w3 + m.M * m.g;
  return t;
}

// Solves A z = b for a 3×3 A by cofactors (A is a combination of rows of the positive definite D,
// well conditioned for every admissible posture; no pivoting needed).
inline void solve3(const double A[3][3], const double b[3], double z[3]) {
  const double c00 = A[1][1] * A[2][2] - A[1][2] * A[2][1];
  const double c01 = A[1][2] * A[2][0] - A[1][0] * A[2][2];
  const double c02 = A[1][0] * A[2][1] - A[1][1] * A[2][0];
  const double inv_det = 1.0 / (A[0][0] * c00 + A[0][1] * c01 + A[0][2] * c02);
  const double c10 = A[0][2] * A[2][1] - A[0][1] * A[2][2];
  const double c11 = A[0][0] * A[2][2] - A[0][2] * A[2][0];
  const double c12 = A[0][1] * A[2][0] - A[0][0] * A[2][1];
  const double c20 = A[0][1] * A[1][2] - A[0][2] * A[1][1];
  const double c21 = A[0][2] * A[1][0] - A[0][0] * A[1][2];
  const double c22 = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  z[0] = (c00 * b[0] + c10 * b[1] + c20 * b[2]) * inv_det;
  z[1] = (c01 * b[0] + c11 * b[1] + c21 * b[2]) * inv_det;
  z[2] = (c02 * b[0] + c12 * b[1] + c22 * b[2]) * inv_det;
}

}  // namespace

Trig trig_of(const Vec5& q) {
  Trig tr;
  for (int i = 0; i < 3; ++i) {
    tr.s[i] = std::sin(q[i]);
    tr.c[i] = std::cos(q[i]);
  }
  return tr;
}

Accel constrained_dynamics(const Model& m, Contact contact, const Vec5& q, const Vec5& qd,
                           double Gamma_b) {
  return constrained_dynamics(m, contact, trig_of(q), qd, Gamma_b);
}

Accel constrained_dynamics(const Model& m, Contact contact, const Trig& tr, const Vec5& qd,
                           double Gamma_b) {
  const Terms t = terms(m, tr, qd);
  // Rows 1..4 of D restricted to the α columns, with rhs; ẍ = 0 removes column 4.
  double Da[4][3];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) Da[i][j] = t.D[i][j];
  double r[4] = {Gamma_b - t.h[0], -Gamma_b - t.h[1], -t.h[2], -t.h[3]};
  if (contact == Contact::flight) {
    // Row 5: D_5α α̈ + M ÿ + h5 = 0  ⇒  ÿ = −(D_5α α̈ + h5)/M; substitute into rows 1..4.
    // D(i, 5) = D(5, i) for the α rows (symmetry) and D(4, 5) = 0.
    for (int i = 0; i < 3; ++i) {
      const double f = t.D[4][i] / m.M;
      for (int j = 0; j < 3; ++j) Da[i][j] -= f * t.D[4][j];
      r[i] += f * t.h[4];
    }
  }
  // Γc enters rows 2 and 3 as +Γc and −Γc: their sum is free of it.
  const double A[3][3] = {{Da[0][0], Da[0][1], Da[0][2]},
                          {Da[1][0] + Da[2][0], Da[1][1] + Da[2][1], Da[1][2] + Da[2][2]},
                          {Da[3][0], Da[3][1], Da[3][2]}};
  const double b[3] = {r[0], r[1] + r[2], r[3]};
  double a_dd[3];
  solve3(A, b, a_dd);

  Accel out;
  out.qdd << a_dd[0], a_dd[1], a_dd[2], 0.0, 0.0;
  // Row 3: Da_3 α̈ = r_3 − Γc.
  out.Gamma_c = r[2] - (Da[2][0] * a_dd[0] + Da[2][1] * a_dd[1] + Da[2][2] * a_dd[2]);
  const double row5 = t.D[4][0] * a_dd[0] + t.D[4][1] * a_dd[1] + t.D[4][2] * a_dd[2] + t.h[4];
  if (contact == Contact::support) {
    out.R_y = row5;  // row 5: D_5α α̈ + h5 = R_y
  } else {
    out.qdd[4] = -row5 / m.M;
    out.R_y = 0.0;
  }
  return out;
}

Accel constrained_dynamics_5x5(const Model& m, Contact contact, const Vec5& q, const Vec5& qd,
                               double Gamma_b) {
  const Mat5 D = inertia_matrix(m, q);
  const Vec5 h = bias_vector(m, q, qd);
  const Vec5 Bb = (Vec5() << 1, -1, 0, 0, 0).finished();
  const Vec5 Bc = (Vec5() << 0, 1, -1, 0, 0).finished();
  const Vec5 e5 = (Vec5() << 0, 0, 0, 0, 1).finished();
  // Unknowns z = (α̈1, α̈2, α̈3, R_y or ÿ, Γc).
  Mat5 A;
  A.leftCols<3>() = D.leftCols<3>();
  A.col(3) = contact == Contact::support ? Vec5(-e5) : Vec5(D.col(4));
  A.col(4) = -Bc;
  const Vec5 z = A.partialPivLu().solve(Bb * Gamma_b - h);
  Accel out;
  out.qdd << z[0], z[1], z[2], 0.0, contact == Contact::support ? 0.0 : z[3];
  out.R_y = contact == Contact::support ? z[3] : 0.0;
  out.Gamma_c = z[4];
  return out;
}

}  // namespace jumpsim
