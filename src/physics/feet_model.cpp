// The biped with feet: its kinematics and the matrices of Lagrange's equations (docs/feet.md).
#include "feet_model.hpp"

#include <cmath>
#include <cstring>

namespace jumpsim {

FeetModel make_feet_model(const Biped& legs, const Foot& foot) {
  FeetModel m;
  m.legs = make_model(legs);
  m.foot = foot;
  m.Kf = foot.mass * foot.com;
  m.Jf = foot.inertia + foot.mass * foot.com * foot.com;
  m.M = m.legs.M + foot.mass;
  m.g = legs.gravity;
  return m;
}

FeetTrig feet_trig_of(const Vec6& q) {
  // The last angles' sines and cosines, one per thread: a right-hand side asks for them at one q
  // several times (the controller's centre of mass, the dynamics, the angular momentum), and a
  // forward-difference Jacobian's velocity columns at the same q again. The angles are compared
  // bit for bit (−0 and NaN too), so the result is what computing it again would give.
  struct Memo {
    std::array<double, 4> angles;
    FeetTrig tr;
    bool valid = false;
  };
  thread_local Memo memo;
  const std::array<double, 4> angles = {q[kBeta], q[kAlpha1], q[kAlpha2], q[kAlpha3]};
  if (memo.valid && std::memcmp(angles.data(), memo.angles.data(), sizeof angles) == 0)
    return memo.tr;
  FeetTrig tr;
  tr.legs = trig_of(legs_part(q));
  tr.sb = std::sin(q[kBeta]);
  tr.cb = std::cos(q[kBeta]);
  memo = {angles, tr, true};
  return tr;
}

Mat6 inertia_matrix(const FeetModel& m, const Vec6& q) {
  return inertia_matrix(m, feet_trig_of(q));
}

Mat6 inertia_matrix(const FeetModel& m, const FeetTrig& tr) {
  // T = T_paper(α, ẋ, ẏ) + ½ m_f |v_A + c_f β̇ u'|² + ½ I_f β̇², u' = (−sin β, cos β).
  Mat6 D = Mat6::Zero();
  D.bottomRightCorner<5, 5>() = inertia_matrix(m.legs, tr.legs);
  D(kBeta, kBeta) = m.Jf;
  D(kBeta, kAnkleX) = D(kAnkleX, kBeta) = -m.Kf * tr.sb;
  D(kBeta, kAnkleY) = D(kAnkleY, kBeta) = m.Kf * tr.cb;
  D(kAnkleX, kAnkleX) += m.foot.mass;
  D(kAnkleY, kAnkleY) += m.foot.mass;
  return D;
}

namespace {

// C(q, q̇) q̇ from the sines and cosines: the paper's C(α)[q̇²] (model.hpp's coriolis_matrix, with
// sin(αi − αj) by the angle-difference identity) and the foot's terms.
Vec6 coriolis_from(const FeetModel& m, const FeetTrig& tr, const Vec6& qd) {
  const Model& l = m.legs;
  const double* s = tr.legs.s;
  const double* c = tr.legs.c;
  const double w[3] = {qd[kAlpha1] * qd[kAlpha1], qd[kAlpha2] * qd[kAlpha2],
                       qd[kAlpha3] * qd[kAlpha3]};
  const double c12 = l.K2 * l.l1 * (s[0] * c[1] - c[0] * s[1]);
  const double c13 = l.K3 * l.l1 * (s[0] * c[2] - c[0] * s[2]);
  const double c23 = l.K3 * l.l2 * (s[1] * c[2] - c[1] * s[2]);
  Vec6 v;
  v[kBeta] = 0.0;
  v[kAlpha1] = c12 * w[1] + c13 * w[2];
  v[kAlpha2] = -c12 * w[0] + c23 * w[2];
  v[kAlpha3] = -c13 * w[0] - c23 * w[1];
  v[kAnkleX] = l.K1 * s[0] * w[0] + l.K2 * s[1] * w[1] + l.K3 * s[2] * w[2];
  v[kAnkleY] = -(l.K1 * c[0] * w[0] + l.K2 * c[1] * w[1] + l.K3 * c[2] * w[2]);
  // The foot's: d/dt ∂T_f/∂ẋ = m_f ẍ − K_f (sin β β̈ + cos β β̇²), likewise for y; its β row has
  // none (the β̇ ẋ, β̇ ẏ terms of d/dt ∂T_f/∂β̇ and ∂T_f/∂β cancel).
  const double wb = qd[kBeta] * qd[kBeta];
  v[kAnkleX] += -m.Kf * tr.cb * wb;
  v[kAnkleY] += -m.Kf * tr.sb * wb;
  return v;
}

Vec6 gravity_from(const FeetModel& m, const FeetTrig& tr) {
  const Model& l = m.legs;
  Vec6 G;
  // The paper's g E [sin q]; V_f = m_f g (y + c_f sin β).
  G[kBeta] = m.Kf * m.g * tr.cb;
  G[kAlpha1] = -l.K1 * l.g * tr.legs.s[0];
  G[kAlpha2] = -l.K2 * l.g * tr.legs.s[1];
  G[kAlpha3] = -l.K3 * l.g * tr.legs.s[2];
  G[kAnkleX] = 0.0;
  G[kAnkleY] = l.M * l.g + m.foot.mass * m.g;
  return G;
}

}  // namespace

Vec6 coriolis_vector(const FeetModel& m, const Vec6& q, const Vec6& qd) {
  return coriolis_from(m, feet_trig_of(q), qd);
}

Vec6 gravity_vector(const FeetModel& m, const Vec6& q) { return gravity_from(m, feet_trig_of(q)); }

Vec6 bias_vector(const FeetModel& m, const Vec6& q, const Vec6& qd) {
  return bias_vector(m, feet_trig_of(q), qd);
}

Vec6 bias_vector(const FeetModel& m, const FeetTrig& tr, const Vec6& qd) {
  return coriolis_from(m, tr, qd) + gravity_from(m, tr);
}

Eigen::Matrix<double, 6, 3> torque_matrix() {
  Eigen::Matrix<double, 6, 3> B;
  // clang-format off
  B << -1,  0,  0,   // β:  φa = π/2 + α1 − β
        1,  1,  0,   // α1: φa, φb = π + α1 − α2
        0, -1,  1,   // α2: φb, φc = π + α2 − α3
        0,  0, -1,   // α3: φc
        0,  0,  0,
        0,  0,  0;
  // clang-format on
  return B;
}

Vec2 sole_point(const FeetModel& m, const Vec6& q, double s) {
  return sole_point(m, feet_trig_of(q), q, s);
}

Vec2 sole_point(const FeetModel& m, const FeetTrig& tr, const Vec6& q, double s) {
  const double sb = tr.sb, cb = tr.cb, h = m.foot.height;
  // A − h n + s u, n = (−sin β, cos β), u = (cos β, sin β).
  return {q[kAnkleX] + h * sb + s * cb, q[kAnkleY] - h * cb + s * sb};
}

Jac2x6 sole_jacobian(const FeetModel& m, const Vec6& q, double s) {
  return sole_jacobian(m, feet_trig_of(q), s);
}

Jac2x6 sole_jacobian(const FeetModel& m, const FeetTrig& tr, double s) {
  const double sb = tr.sb, cb = tr.cb, h = m.foot.height;
  Jac2x6 J = Jac2x6::Zero();
  J(0, kBeta) = h * cb - s * sb;
  J(1, kBeta) = h * sb + s * cb;
  J(0, kAnkleX) = 1.0;
  J(1, kAnkleY) = 1.0;
  return J;
}

Vec2 sole_jdot_qdot(const FeetModel& m, const Vec6& q, const Vec6& qd, double s) {
  return sole_jdot_qdot(m, feet_trig_of(q), qd, s);
}

Vec2 sole_jdot_qdot(const FeetModel& m, const FeetTrig& tr, const Vec6& qd, double s) {
  const double sb = tr.sb, cb = tr.cb, h = m.foot.height;
  const double w2 = qd[kBeta] * qd[kBeta];
  return {(-h * sb - s * cb) * w2, (h * cb - s * sb) * w2};
}

CentreOfMass centre_of_mass(const FeetModel& m, const Vec6& q, const Vec6& qd) {
  return centre_of_mass(m, feet_trig_of(q), q, qd);
}

CentreOfMass centre_of_mass(const FeetModel& m, const FeetTrig& tr, const Vec6& q, const Vec6& qd) {
  const CentreOfMass L = centre_of_mass(m.legs, tr.legs, legs_part(q), legs_part(qd));
  const double sb = tr.sb, cb = tr.cb, mf = m.foot.mass;
  const double c = m.foot.com, w = qd[kBeta];
  CentreOfMass G;
  G.x = (m.legs.M * L.x + mf * (q[kAnkleX] + c * cb)) / m.M;
  G.y = (m.legs.M * L.y + mf * (q[kAnkleY] + c * sb)) / m.M;
  G.dx = (m.legs.M * L.dx + mf * (qd[kAnkleX] - c * sb * w)) / m.M;
  G.dy = (m.legs.M * L.dy + mf * (qd[kAnkleY] + c * cb * w)) / m.M;
  return G;
}

Jac2x6 com_jacobian(const FeetModel& m, const Vec6& q) { return com_jacobian(m, feet_trig_of(q)); }

Jac2x6 com_jacobian(const FeetModel& m, const FeetTrig& tr) {
  const Model& l = m.legs;
  const double K[3] = {l.K1, l.K2, l.K3};
  Jac2x6 J = Jac2x6::Zero();
  // M x_G = M x − Σ Ki sin αi + K_f cos β, M y_G = M y + Σ Ki cos αi + K_f sin β.
  J(0, kBeta) = -m.Kf * tr.sb / m.M;
  J(1, kBeta) = m.Kf * tr.cb / m.M;
  for (int i = 0; i < 3; ++i) {
    J(0, kAlpha1 + i) = -K[i] * tr.legs.c[i] / m.M;
    J(1, kAlpha1 + i) = -K[i] * tr.legs.s[i] / m.M;
  }
  J(0, kAnkleX) = 1.0;
  J(1, kAnkleY) = 1.0;
  return J;
}

Vec2 com_jdot_qdot(const FeetModel& m, const Vec6& q, const Vec6& qd) {
  return com_jdot_qdot(m, feet_trig_of(q), qd);
}

Vec2 com_jdot_qdot(const FeetModel& m, const FeetTrig& tr, const Vec6& qd) {
  const Model& l = m.legs;
  const double K[3] = {l.K1, l.K2, l.K3};
  const double wb = qd[kBeta] * qd[kBeta];
  Vec2 a(-m.Kf * tr.cb * wb, -m.Kf * tr.sb * wb);
  for (int i = 0; i < 3; ++i) {
    const double w = qd[kAlpha1 + i] * qd[kAlpha1 + i];
    a.x() += K[i] * tr.legs.s[i] * w;
    a.y() += -K[i] * tr.legs.c[i] * w;
  }
  return a / m.M;
}

FeetPose forward_kinematics(const FeetModel& m, const Vec6& q) {
  const Pose p = forward_kinematics(m.legs, legs_part(q));
  FeetPose f;
  f.heel = sole_point(m, q, heel_s(m));
  f.toe = sole_point(m, q, toe_s(m));
  f.ankle = p.a, f.knee = p.b, f.hip = p.c, f.head = p.d;
  f.Gf = p.a + m.foot.com * Vec2(std::cos(q[kBeta]), std::sin(q[kBeta]));
  f.G1 = p.G1, f.G2 = p.G2, f.G3 = p.G3;
  f.G = (m.legs.M * p.G + m.foot.mass * f.Gf) / m.M;
  return f;
}

std::array<LinkMotion, 4> link_motions(const FeetModel& m, const Vec6& q, const Vec6& qd) {
  const Biped& b = m.legs.biped;
  const FeetTrig tr = feet_trig_of(q);
  const Vec2 A(q[kAnkleX], q[kAnkleY]), vA(qd[kAnkleX], qd[kAnkleY]);
  const double wb = qd[kBeta];
  std::array<LinkMotion, 4> L;
  L[0] = {A + m.foot.com * Vec2(tr.cb, tr.sb), vA + m.foot.com * Vec2(-tr.sb * wb, tr.cb * wb),
          m.foot.mass, m.foot.inertia, wb};
  const Link* links[3] = {&b.shin, &b.thigh, &b.trunk};
  Vec2 base = A, vbase = vA;  // the link's lower joint
  for (int i = 0; i < 3; ++i) {
    const double s = tr.legs.s[i], c = tr.legs.c[i], w = qd[kAlpha1 + i];
    // The link's unit vector at angle α from the vertical, (−sin α, cos α), and its rate.
    const Vec2 e(-s, c), de(-c * w, -s * w);
    const Link& k = *links[i];
    L[1 + i] = {base + k.com * e, vbase + k.com * de, k.mass, k.inertia, w};
    base += k.length * e;
    vbase += k.length * de;
  }
  return L;
}

double kinetic_energy(const FeetModel& m, const Vec6& q, const Vec6& qd) {
  return 0.5 * qd.dot(inertia_matrix(m, q) * qd);
}

double kinetic_energy_of_links(const FeetModel& m, const Vec6& q, const Vec6& qd) {
  double T = 0.0;
  for (const LinkMotion& l : link_motions(m, q, qd))
    T += 0.5 * (l.mass * l.v.squaredNorm() + l.inertia * l.omega * l.omega);
  return T;
}

double potential_energy(const FeetModel& m, const Vec6& q) {
  return m.M * m.g * centre_of_mass(m, q, Vec6::Zero()).y;
}

double angular_momentum_about(const FeetModel& m, const Vec6& q, const Vec6& qd, const Vec2& P) {
  double H = 0.0;
  for (const LinkMotion& l : link_motions(m, q, qd)) {
    const Vec2 r = l.r - P;
    H += l.inertia * l.omega + l.mass * (r.x() * l.v.y() - r.y() * l.v.x());
  }
  return H;
}

}  // namespace jumpsim
