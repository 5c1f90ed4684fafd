#include "dynamics.hpp"

#include <Eigen/LU>

namespace jumpsim {

Accel constrained_dynamics(const Model& m, Contact contact, const Vec5& q, const Vec5& qd,
                           double Gamma_b) {
  const Mat5 D = inertia_matrix(m, q);
  const Vec5 h = bias_vector(m, q, qd);
  // Rows 1..4 of D restricted to the α columns, with rhs; ẍ = 0 removes column 4.
  Eigen::Matrix<double, 4, 3> Da = D.block<4, 3>(0, 0);
  Eigen::Matrix<double, 4, 1> r;
  r << Gamma_b - h[0], -Gamma_b - h[1], -h[2], -h[3];
  if (contact == Contact::flight) {
    // Row 5: D_5α α̈ + M ÿ + h5 = 0  ⇒  ÿ = −(D_5α α̈ + h5)/M; substitute into rows 1..4.
    for (int i = 0; i < 4; ++i) {
      const double f = D(i, 4) / m.M;
      Da.row(i) -= f * D.block<1, 3>(4, 0);
      r[i] += f * h[4];
    }
  }
  // Γc enters rows 2 and 3 as +Γc and −Γc: their sum is free of it.
  Mat3 A;
  A.row(0) = Da.row(0);
  A.row(1) = Da.row(1) + Da.row(2);
  A.row(2) = Da.row(3);
  const Vec3 b(r[0], r[1] + r[2], r[3]);
  const Vec3 alpha_dd = A.partialPivLu().solve(b);

  Accel out;
  out.qdd.head<3>() = alpha_dd;
  out.qdd[3] = 0.0;
  // Row 3: Da_3 α̈ = r_3 − Γc.
  out.Gamma_c = r[2] - Da.row(2).dot(alpha_dd);
  const double row5 = D.block<1, 3>(4, 0).dot(alpha_dd) + h[4];
  if (contact == Contact::support) {
    out.qdd[4] = 0.0;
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
