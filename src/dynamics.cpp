#include "dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

namespace jumpsim {

Accel constrained_dynamics(const Model& m, Contact contact, const Vec5& q, const Vec5& qd,
                           double Gamma_b) {
  return constrained_dynamics(m, posture_of(m, contact, trig_of(q)), qd, Gamma_b);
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
