// The KKT system of the biped with feet: dynamics and impact from the same matrices.
#include "feet_dynamics.hpp"

#include <cmath>
#include <utility>

namespace jumpsim {

namespace {

constexpr int kMaxMult = 3 + 1 + 1;  // multipliers: λ (flat: 3), Γc, Γa
using MatP = Eigen::Matrix<double, 6, kMaxMult>;
using MatQ = Eigen::Matrix<double, kMaxMult, 6>;
using MatS = Eigen::Matrix<double, kMaxMult, kMaxMult>;
using VecM = Eigen::Matrix<double, kMaxMult, 1>;

// The contact rows: the constrained components of the contact points, Jc and J̇c q̇.
struct ContactRows {
  int n = 0;
  Eigen::Matrix<double, 3, 6> J = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Vector3d jdqd = Eigen::Vector3d::Zero();
  // Which force each λ is: point (0 toe, 1 heel) and component (0 x, 1 y).
  int point[3] = {0, 0, 0}, comp[3] = {0, 0, 0};
};

ContactRows contact_rows(const FeetModel& m, const FeetTrig& tr, const Vec6& qd, FootContact c) {
  ContactRows r;
  auto add = [&](int point, int comp) {
    const double s = point == 0 ? toe_s(m) : heel_s(m);
    r.J.row(r.n) = sole_jacobian(m, tr, s).row(comp);
    r.jdqd[r.n] = sole_jdot_qdot(m, tr, qd, s)[comp];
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
    case FootContact::toe_x:
      add(0, 0);
      break;
    case FootContact::heel_x:
      add(1, 0);
      break;
  }
  return r;
}

// The momentum row's coefficients of λ: the moment about G of each contact force component,
// (p − G)_x for a vertical one, −(p − G)_y for a horizontal one.
Eigen::Vector3d moment_row(const FeetModel& m, const FeetTrig& tr, const Vec6& q,
                           const ContactRows& c) {
  const CentreOfMass G = centre_of_mass(m, tr, q, Vec6::Zero());
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int i = 0; i < c.n; ++i) {
    const Vec2 p = sole_point(m, tr, q, c.point[i] == 0 ? toe_s(m) : heel_s(m));
    r[i] = c.comp[i] == 1 ? p.x() - G.x : -(p.y() - G.y);
  }
  return r;
}

// The hip's row J_hip and its J̇ q̇ (com_x: x_G; ankle_x: the ankle's x; momentum: none on q̈).
void hip_row(const FeetModel& m, const FeetTrig& tr, const Vec6& qd, HipMode hip, Row6& J,
             double& jdqd, double r = 0.0) {
  if (hip == HipMode::momentum) {
    J = Row6::Zero();
    jdqd = 0.0;
    return;
  }
  if (hip == HipMode::com_x && r != 0.0) {  // ẍ_G − r ÿ_G (docs/forward.md)
    const auto JG = com_jacobian(m, tr);
    const Vec2 jd = com_jdot_qdot(m, tr, qd);
    J = JG.row(0) - r * JG.row(1);
    jdqd = jd.x() - r * jd.y();
  } else if (hip == HipMode::com_x) {
    J = com_jacobian(m, tr).row(0);
    jdqd = com_jdot_qdot(m, tr, qd).x();
  } else {
    J = Row6::Zero();
    J[kAnkleX] = 1.0;
    jdqd = 0.0;
  }
}

// The ankle's row: φ̈a = α̈1 − β̈ (locked), ẍ_G (com_x) or ẍ_G − r ÿ_G (force_ratio), and its
// J̇ q̇.
Row6 ankle_row(const FeetModel& m, const FeetTrig& tr, const Vec6& qd, AnkleMode ankle,
               double& jdqd, double r = 0.0) {
  Row6 J = Row6::Zero();
  jdqd = 0.0;
  if (ankle == AnkleMode::com_x) {
    J = com_jacobian(m, tr).row(0);
    jdqd = com_jdot_qdot(m, tr, qd).x();
  } else if (ankle == AnkleMode::force_ratio) {
    const auto JG = com_jacobian(m, tr);
    const Vec2 jd = com_jdot_qdot(m, tr, qd);
    J = JG.row(0) - r * JG.row(1);
    jdqd = jd.x() - r * jd.y();
  } else {
    J[kAlpha1] = 1.0;
    J[kBeta] = -1.0;
  }
  return J;
}

// The KKT system of the header, with the multipliers μ = (λ, Γc, Γa where solved):
//   D u = b + P μ,   Q u + R μ = c,
// P = (Jcᵀ, B_c, B_a), Q = (Jc; J_hip; J_ankle), R the momentum row's λ coefficients.
struct Kkt {
  int k = 0;  // multipliers used
  MatP P = MatP::Zero();
  MatQ Q = MatQ::Zero();
  MatS R = MatS::Zero();
};

Kkt kkt_of(const ContactRows& c, bool hip_solved, const Row6& J_hip, const Eigen::Vector3d& moment,
           bool ankle_solved, const Row6& J_ankle) {
  const Eigen::Matrix<double, 6, 3> B = torque_matrix();
  Kkt s;
  for (int i = 0; i < c.n; ++i, ++s.k) {
    s.P.col(s.k) = c.J.row(i).transpose();
    s.Q.row(s.k) = c.J.row(i);
  }
  if (hip_solved) {
    s.P.col(s.k) = B.col(2);
    s.Q.row(s.k) = J_hip;
    for (int i = 0; i < c.n; ++i) s.R(s.k, i) = moment[i];
    ++s.k;
  }
  if (ankle_solved) {
    s.P.col(s.k) = B.col(0);
    s.Q.row(s.k) = J_ankle;
    ++s.k;
  }
  return s;
}

// D = L Lᵀ and solves with it, by hand: at 6×6 Eigen's LLT and its triangular solves go through
// generic kernels several times slower. D is the inertia matrix: symmetric positive definite.
struct Cholesky6 {
  Mat6 L = Mat6::Zero();
  Vec6 inv_diag;

  explicit Cholesky6(const Mat6& D) {
    for (int j = 0; j < 6; ++j) {
      double d = D(j, j);
      for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
      const double ljj = std::sqrt(d);
      L(j, j) = ljj;
      inv_diag[j] = 1.0 / ljj;
      for (int i = j + 1; i < 6; ++i) {
        double v = D(i, j);
        for (int k = 0; k < j; ++k) v -= L(i, k) * L(j, k);
        L(i, j) = v * inv_diag[j];
      }
    }
  }

  // D x = b in place.
  template <class V>
  void solve(V&& x) const {
    for (int i = 0; i < 6; ++i) {
      double v = x[i];
      for (int k = 0; k < i; ++k) v -= L(i, k) * x[k];
      x[i] = v * inv_diag[i];
    }
    for (int i = 5; i >= 0; --i) {
      double v = x[i];
      for (int k = i + 1; k < 6; ++k) v -= L(k, i) * x[k];
      x[i] = v * inv_diag[i];
    }
  }
};

// S μ = r for the K×K top-left block of S, by Gaussian elimination with partial pivoting (S is
// not symmetric: the momentum row, the hip's and ankle's torque columns). K a constant: the loops
// unroll.
template <int K>
VecM solve_small(MatS S, VecM r) {
  for (int j = 0; j < K; ++j) {
    int piv = j;
    for (int i = j + 1; i < K; ++i)
      if (std::abs(S(i, j)) > std::abs(S(piv, j))) piv = i;
    if (piv != j) {
      S.row(j).swap(S.row(piv));
      std::swap(r[j], r[piv]);
    }
    const double inv = 1.0 / S(j, j);
    for (int i = j + 1; i < K; ++i) {
      const double l = S(i, j) * inv;
      for (int c = j + 1; c < K; ++c) S(i, c) -= l * S(j, c);
      r[i] -= l * r[j];
    }
  }
  VecM mu = VecM::Zero();
  for (int i = K - 1; i >= 0; --i) {
    double v = r[i];
    for (int c = i + 1; c < K; ++c) v -= S(i, c) * mu[c];
    mu[i] = v / S(i, i);
  }
  return mu;
}

// The KKT system by its Schur complement on D: u = D⁻¹ (b + P μ), with
// (Q D⁻¹ P + R) μ = c − Q D⁻¹ b, a system of K ≤ 5 unknowns.
template <int K>
void solve_kkt_k(const Cholesky6& chol, const Kkt& s, const VecM& c, Vec6& u, VecM& mu) {
  Eigen::Matrix<double, 6, K> X = s.P.template leftCols<K>();  // D⁻¹ P
  for (int j = 0; j < K; ++j) chol.solve(X.col(j));
  MatS S = MatS::Zero();
  S.template topLeftCorner<K, K>() =
      s.Q.template topRows<K>() * X + s.R.template topLeftCorner<K, K>();
  VecM r = VecM::Zero();
  r.template head<K>() = c.template head<K>() - s.Q.template topRows<K>() * u;
  mu = solve_small<K>(S, r);
  u += X * mu.template head<K>();
}

void solve_kkt(const Mat6& D, const Kkt& s, const Vec6& b, const VecM& c, Vec6& u, VecM& mu) {
  const Cholesky6 chol(D);
  u = b;
  chol.solve(u);
  mu = VecM::Zero();
  switch (s.k) {
    case 0:
      return;
    case 1:
      return solve_kkt_k<1>(chol, s, c, u, mu);
    case 2:
      return solve_kkt_k<2>(chol, s, c, u, mu);
    case 3:
      return solve_kkt_k<3>(chol, s, c, u, mu);
    case 4:
      return solve_kkt_k<4>(chol, s, c, u, mu);
    default:
      return solve_kkt_k<5>(chol, s, c, u, mu);
  }
}

void scatter_forces(const ContactRows& c, const VecM& mu, Vec2& toe, Vec2& heel) {
  toe.setZero();
  heel.setZero();
  for (int i = 0; i < c.n; ++i) (c.point[i] == 0 ? toe : heel)[c.comp[i]] = mu[i];
}

}  // namespace

FeetAccel feet_dynamics(const FeetModel& m, const Vec6& q, const Vec6& qd, const FeetInput& in) {
  const FeetTrig tr = feet_trig_of(q);
  const Mat6 D = inertia_matrix(m, tr);
  const Vec6 h = bias_vector(m, tr, qd);
  const ContactRows c = contact_rows(m, tr, qd, in.contact);
  const bool hip_solved = in.hip != HipMode::given;
  const bool ankle_solved = in.ankle != AnkleMode::given;
  Row6 J_hip = Row6::Zero();
  double hip_jdqd = 0.0, ankle_jdqd = 0.0;
  if (hip_solved) hip_row(m, tr, qd, in.hip, J_hip, hip_jdqd, in.hip_ratio);
  const Row6 J_ankle = ankle_row(m, tr, qd, in.ankle, ankle_jdqd, in.ankle_ratio);
  const Eigen::Vector3d moment =
      in.hip == HipMode::momentum ? moment_row(m, tr, q, c) : Eigen::Vector3d::Zero();
  const Kkt s = kkt_of(c, hip_solved, J_hip, moment, ankle_solved, J_ankle);
  const Eigen::Matrix<double, 6, 3> B = torque_matrix();
  Vec6 b = B.col(1) * in.Gamma_b - h;
  if (!ankle_solved) b += B.col(0) * in.Gamma_a;
  if (!hip_solved) b += B.col(2) * in.Gamma_c;
  const bool forced = in.F_toe != Vec2::Zero() || in.F_heel != Vec2::Zero();
  if (forced)
    b += sole_jacobian(m, tr, toe_s(m)).transpose() * in.F_toe +
         sole_jacobian(m, tr, heel_s(m)).transpose() * in.F_heel;
  VecM rhs = VecM::Zero();
  int k = 0;
  for (int i = 0; i < c.n; ++i) rhs[k++] = -c.jdqd[i];
  if (in.contact == FootContact::toe_x || in.contact == FootContact::heel_x)
    rhs[0] += in.slip_target;
  if (hip_solved) rhs[k++] = in.hip_target - hip_jdqd;
  if (ankle_solved) rhs[k++] = in.ankle_target - ankle_jdqd;
  FeetAccel out;
  VecM mu;
  solve_kkt(D, s, b, rhs, out.qdd, mu);
  k = c.n;
  out.Gamma_b = in.Gamma_b;
  out.Gamma_c = hip_solved ? mu[k++] : in.Gamma_c;
  out.Gamma_a = ankle_solved ? mu[k++] : in.Gamma_a;
  scatter_forces(c, mu, out.R_toe, out.R_heel);
  if (forced) out.R_toe += in.F_toe, out.R_heel += in.F_heel;
  return out;
}

FeetImpact feet_impact(const FeetModel& m, const Vec6& q, const Vec6& qd_minus, FootContact after,
                       HipMode hip, AnkleMode ankle) {
  const FeetTrig tr = feet_trig_of(q);
  const Mat6 D = inertia_matrix(m, tr);
  const ContactRows c = contact_rows(m, tr, qd_minus, after);
  const bool hip_solved = hip != HipMode::given;
  const bool ankle_solved = ankle != AnkleMode::given;
  Row6 J_hip = Row6::Zero();
  double unused = 0.0;
  if (hip_solved) hip_row(m, tr, qd_minus, hip, J_hip, unused);
  const Row6 J_ankle = ankle_row(m, tr, qd_minus, ankle, unused);
  const Eigen::Vector3d moment =
      hip == HipMode::momentum ? moment_row(m, tr, q, c) : Eigen::Vector3d::Zero();
  const Kkt s = kkt_of(c, hip_solved, J_hip, moment, ankle_solved, J_ankle);
  // The unknowns are (q̇⁺, Λ, I_Γc, I_Γa): D q̇⁺ − Jcᵀ Λ − ... = D q̇⁻; Jc q̇⁺ = 0; the hip's row
  // keeps its rate (J_hip q̇⁺ = J_hip q̇⁻); a locked ankle keeps φ̇a, the com_x one ẋ_G.
  VecM rhs = VecM::Zero();
  int k = c.n;
  if (hip_solved) rhs[k++] = hip == HipMode::momentum ? 0.0 : J_hip.dot(qd_minus);
  if (ankle_solved) rhs[k++] = J_ankle.dot(qd_minus);
  FeetImpact r;
  VecM mu;
  solve_kkt(D, s, D * qd_minus, rhs, r.qd_plus, mu);
  k = c.n;
  if (hip_solved) r.I_Gamma_c = mu[k++];
  if (ankle_solved) r.I_Gamma_a = mu[k++];
  scatter_forces(c, mu, r.I_toe, r.I_heel);
  return r;
}

double centre_of_pressure(const FeetModel& m, const Vec6& q, const FeetAccel& a) {
  const double Fy = a.R_toe.y() + a.R_heel.y();
  if (Fy == 0.0) return NAN;
  const double xt = sole_point(m, q, toe_s(m)).x(), xh = sole_point(m, q, heel_s(m)).x();
  return (xt * a.R_toe.y() + xh * a.R_heel.y()) / Fy;
}

}  // namespace jumpsim
