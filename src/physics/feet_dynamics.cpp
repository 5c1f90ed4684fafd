// The KKT system of the biped with feet: dynamics and impact from the same matrices.
#include "feet_dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

namespace jumpsim {

namespace {

constexpr int kMaxRows = 6 + 3 + 1 + 1;  // q̈, λ (flat: 3), Γc, Γa
using MatK = Eigen::Matrix<double, kMaxRows, kMaxRows>;
using VecK = Eigen::Matrix<double, kMaxRows, 1>;

// The contact rows: the constrained components of the contact points, Jc and J̇c q̇.
struct ContactRows {
  int n = 0;
  Eigen::Matrix<double, 3, 6> J = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Vector3d jdqd = Eigen::Vector3d::Zero();
  // Which force each λ is: point (0 toe, 1 heel) and component (0 x, 1 y).
  int point[3] = {0, 0, 0}, comp[3] = {0, 0, 0};
};

ContactRows contact_rows(const FeetModel& m, const Vec6& q, const Vec6& qd, FootContact c) {
  ContactRows r;
  auto add = [&](int point, int comp) {
    const double s = point == 0 ? toe_s(m) : heel_s(m);
    r.J.row(r.n) = sole_jacobian(m, q, s).row(comp);
    r.jdqd[r.n] = sole_jdot_qdot(m, q, qd, s)[comp];
    r.point[r.n] = point;
    r.comp[r.n] = comp;
    ++r.n;
  };
  switch (c) {
    case FootContact::none:
      break;
    case FootContact::toe:
      add(0, 0), add(0, 1);
      break;
    case FootContact::heel:
      add(1, 0), add(1, 1);
      break;
    case FootContact::flat:
      add(0, 0), add(0, 1), add(1, 1);
      break;
  }
  return r;
}

// The momentum row's coefficients of λ: the moment about G of each contact force component,
// (p − G)_x for a vertical one, −(p − G)_y for a horizontal one.
Eigen::Vector3d moment_row(const FeetModel& m, const Vec6& q, const ContactRows& c) {
  const CentreOfMass G = centre_of_mass(m, q, Vec6::Zero());
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int i = 0; i < c.n; ++i) {
    const Vec2 p = sole_point(m, q, c.point[i] == 0 ? toe_s(m) : heel_s(m));
    r[i] = c.comp[i] == 1 ? p.x() - G.x : -(p.y() - G.y);
  }
  return r;
}

// The hip's row J_hip and its J̇ q̇ (com_x: x_G; ankle_x: the ankle's x; momentum: none on q̈).
void hip_row(const FeetModel& m, const Vec6& q, const Vec6& qd, HipMode hip, Row6& J, double& jdqd,
             double r = 0.0) {
  if (hip == HipMode::momentum) {
    J = Row6::Zero();
    jdqd = 0.0;
    return;
  }
  if (hip == HipMode::com_x && r != 0.0) {  // ẍ_G − r ÿ_G (docs/forward.md)
    const auto JG = com_jacobian(m, q);
    const Vec2 jd = com_jdot_qdot(m, q, qd);
    J = JG.row(0) - r * JG.row(1);
    jdqd = jd.x() - r * jd.y();
  } else if (hip == HipMode::com_x) {
    J = com_jacobian(m, q).row(0);
    jdqd = com_jdot_qdot(m, q, qd).x();
  } else {
    J = Row6::Zero();
    J[kAnkleX] = 1.0;
    jdqd = 0.0;
  }
}

// The KKT matrix [D −Jcᵀ −B_c −B_a; Jc 0; J_hip 0; J_φa 0] for the unknowns (q̈ or Δq̇, λ, Γc, Γa),
// padded with identity rows to its fixed size. Returns the number of rows used.
// The ankle's row is φ̈a (locked) or J_ankle (the x_G row of AnkleMode::com_x).
int kkt_matrix(const Mat6& D, const ContactRows& c, bool hip_solved, const Row6& J_hip,
               const Eigen::Vector3d& moment, bool ankle_solved, const Row6& J_ankle, MatK& A) {
  const Eigen::Matrix<double, 6, 3> B = torque_matrix();
  A.setZero();
  A.topLeftCorner<6, 6>() = D;
  int k = 6;
  for (int i = 0; i < c.n; ++i, ++k) {
    A.block<6, 1>(0, k) = -c.J.row(i).transpose();
    A.block<1, 6>(k, 0) = c.J.row(i);
  }
  if (hip_solved) {
    A.block<6, 1>(0, k) = -B.col(2);
    A.block<1, 6>(k, 0) = J_hip;
    for (int i = 0; i < c.n; ++i) A(k, 6 + i) = moment[i];
    ++k;
  }
  if (ankle_solved) {
    A.block<6, 1>(0, k) = -B.col(0);
    A.block<1, 6>(k, 0) = J_ankle;
    ++k;
  }
  for (int i = k; i < kMaxRows; ++i) A(i, i) = 1.0;
  return k;
}

// The ankle's row: φ̈a = α̈1 − β̈ (locked), ẍ_G (com_x) or ẍ_G − r ÿ_G (force_ratio), and its
// J̇ q̇.
Row6 ankle_row(const FeetModel& m, const Vec6& q, const Vec6& qd, AnkleMode ankle, double& jdqd,
               double r = 0.0) {
  Row6 J = Row6::Zero();
  jdqd = 0.0;
  if (ankle == AnkleMode::com_x) {
    J = com_jacobian(m, q).row(0);
    jdqd = com_jdot_qdot(m, q, qd).x();
  } else if (ankle == AnkleMode::force_ratio) {
    const auto JG = com_jacobian(m, q);
    const Vec2 jd = com_jdot_qdot(m, q, qd);
    J = JG.row(0) - r * JG.row(1);
    jdqd = jd.x() - r * jd.y();
  } else {
    J[kAlpha1] = 1.0;
    J[kBeta] = -1.0;
  }
  return J;
}

void scatter_forces(const ContactRows& c, const VecK& z, Vec2& toe, Vec2& heel) {
  toe.setZero();
  heel.setZero();
  for (int i = 0; i < c.n; ++i) (c.point[i] == 0 ? toe : heel)[c.comp[i]] = z[6 + i];
}

}  // namespace

FeetAccel feet_dynamics(const FeetModel& m, const Vec6& q, const Vec6& qd, const FeetInput& in) {
  const Mat6 D = inertia_matrix(m, q);
  const Vec6 h = bias_vector(m, q, qd);
  const ContactRows c = contact_rows(m, q, qd, in.contact);
  const bool hip_solved = in.hip != HipMode::given;
  const bool ankle_solved = in.ankle != AnkleMode::given;
  Row6 J_hip = Row6::Zero();
  double hip_jdqd = 0.0, ankle_jdqd = 0.0;
  if (hip_solved) hip_row(m, q, qd, in.hip, J_hip, hip_jdqd, in.hip_ratio);
  const Row6 J_ankle = ankle_row(m, q, qd, in.ankle, ankle_jdqd, in.ankle_ratio);
  const Eigen::Vector3d moment =
      in.hip == HipMode::momentum ? moment_row(m, q, c) : Eigen::Vector3d::Zero();
  MatK A;
  kkt_matrix(D, c, hip_solved, J_hip, moment, ankle_solved, J_ankle, A);
  const Eigen::Matrix<double, 6, 3> B = torque_matrix();
  VecK b = VecK::Zero();
  b.head<6>() = B.col(1) * in.Gamma_b - h;
  if (!ankle_solved) b.head<6>() += B.col(0) * in.Gamma_a;
  if (!hip_solved) b.head<6>() += B.col(2) * in.Gamma_c;
  int k = 6;
  for (int i = 0; i < c.n; ++i) b[k++] = -c.jdqd[i];
  if (hip_solved) b[k++] = in.hip_target - hip_jdqd;
  if (ankle_solved) b[k++] = in.ankle_target - ankle_jdqd;
  const VecK z = A.partialPivLu().solve(b);
  FeetAccel out;
  out.qdd = z.head<6>();
  k = 6 + c.n;
  out.Gamma_b = in.Gamma_b;
  out.Gamma_c = hip_solved ? z[k++] : in.Gamma_c;
  out.Gamma_a = ankle_solved ? z[k++] : in.Gamma_a;
  scatter_forces(c, z, out.R_toe, out.R_heel);
  return out;
}

FeetImpact feet_impact(const FeetModel& m, const Vec6& q, const Vec6& qd_minus, FootContact after,
                       HipMode hip, AnkleMode ankle) {
  const Mat6 D = inertia_matrix(m, q);
  const ContactRows c = contact_rows(m, q, qd_minus, after);
  const bool hip_solved = hip != HipMode::given;
  const bool ankle_solved = ankle != AnkleMode::given;
  Row6 J_hip = Row6::Zero();
  double unused = 0.0;
  if (hip_solved) hip_row(m, q, qd_minus, hip, J_hip, unused);
  const Row6 J_ankle = ankle_row(m, q, qd_minus, ankle, unused);
  const Eigen::Vector3d moment =
      hip == HipMode::momentum ? moment_row(m, q, c) : Eigen::Vector3d::Zero();
  MatK A;
  kkt_matrix(D, c, hip_solved, J_hip, moment, ankle_solved, J_ankle, A);
  // The unknowns are (q̇⁺, Λ, I_Γc, I_Γa): D q̇⁺ − Jcᵀ Λ − ... = D q̇⁻; Jc q̇⁺ = 0; the hip's row
  // keeps its rate (J_hip q̇⁺ = J_hip q̇⁻); a locked ankle keeps φ̇a, the com_x one ẋ_G.
  VecK b = VecK::Zero();
  b.head<6>() = D * qd_minus;
  int k = 6 + c.n;
  if (hip_solved) b[k++] = hip == HipMode::momentum ? 0.0 : J_hip.dot(qd_minus);
  if (ankle_solved) b[k++] = J_ankle.dot(qd_minus);
  const VecK z = A.partialPivLu().solve(b);
  FeetImpact r;
  r.qd_plus = z.head<6>();
  k = 6 + c.n;
  if (hip_solved) r.I_Gamma_c = z[k++];
  if (ankle_solved) r.I_Gamma_a = z[k++];
  scatter_forces(c, z, r.I_toe, r.I_heel);
  return r;
}

double centre_of_pressure(const FeetModel& m, const Vec6& q, const FeetAccel& a) {
  const double Fy = a.R_toe.y() + a.R_heel.y();
  if (Fy == 0.0) return NAN;
  const double xt = sole_point(m, q, toe_s(m)).x(), xh = sole_point(m, q, heel_s(m)).x();
  return (xt * a.R_toe.y() + xh * a.R_heel.y()) / Fy;
}

}  // namespace jumpsim
