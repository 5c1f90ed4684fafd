// The compliant landing of the biped with feet (feet_compliant.hpp): the ground at the sole
// points, and the runner's compliant phases (their events, the steps' summary, the end).
#include "feet_compliant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "contact_compliant.hpp"
#include "feet_runner.hpp"
#include "param_table.hpp"

namespace jumpsim {

SoleContact sole_contact(const FeetModel& m, const CompliantGround& point_ground, const Vec6& q,
                         const Vec6& qd) {
  const FeetTrig tr = feet_trig_of(q);
  SoleContact c;
  const double st = toe_s(m), sh = heel_s(m);
  c.y_toe = sole_point(m, tr, q, st).y();
  c.y_heel = sole_point(m, tr, q, sh).y();
  c.dy_toe = sole_jacobian(m, tr, st).row(1).dot(qd);
  c.dy_heel = sole_jacobian(m, tr, sh).row(1).dot(qd);
  c.toe = hunt_crossley(point_ground, c.y_toe, c.dy_toe);
  c.heel = hunt_crossley(point_ground, c.y_heel, c.dy_heel);
  return c;
}

}  // namespace jumpsim

namespace jumpsim::feet_detail {

FeetGuard FeetJump::mapped(FeetGuard g) const {
  const bool heel_first = roll_ == FootContact::heel &&
                          (phase_ == FeetPhase::foot_roll || phase_ == FeetPhase::compliant_roll);
  if (!heel_first) return g;
  switch (g) {
    case FeetGuard::heel_height:
      return FeetGuard::toe_height;
    case FeetGuard::toe_height:
      return FeetGuard::heel_height;
    case FeetGuard::heel_unload:
      return FeetGuard::toe_unload;
    case FeetGuard::toe_unload:
      return FeetGuard::heel_unload;
    case FeetGuard::heel_depth:
      return FeetGuard::toe_depth;
    case FeetGuard::toe_depth:
      return FeetGuard::heel_depth;
    case FeetGuard::heel_compression:
      return FeetGuard::toe_compression;
    case FeetGuard::toe_compression:
      return FeetGuard::heel_compression;
    default:
      return g;
  }
}

// The first contact: no impact; the compliant roll begins (the foot free in y and β).
void FeetJump::compliant_touch_down(double t, const X& x, Phase from, const Sample& before) {
  LandingSummary& L = r_.summary.landing;
  L.t_contact = t;
  L.dy_contact = r_.summary.impact_dy_minus;
  L.body_weight = m_.M * m_.g;
  x_contact_ = sole_point(m_, q_of(x), roll_ == FootContact::toe ? toe_s(m_) : heel_s(m_)).x();
  go(FeetPhase::compliant_roll, "touchdown_" + f_.first_contact, t, x, from, before);
}

// The other end of the sole reached the ground: straighten's laws from here, no impact.
void FeetJump::compliant_strike(double t, const X& x, Phase from, const Sample& before) {
  struck_ = true;
  f_.heel_strike = t;
  x_ref_ = x[kAnkleX] + 0.5 * (m_.foot.toe - m_.foot.heel);  // as strike(): the sole's middle
  go(FeetPhase::compliant_straighten, roll_ == FootContact::heel ? "toe_strike" : "heel_strike", t,
     x, from, before);
}

// A marker of the compliant ground (a sole point leaving, returning, a penetration's maximum):
// an event, the phase unchanged (the stepper restarts there, at the force's kink).
void FeetJump::compliant_mark(FeetGuard g, double t, const X& x, Phase from, const Sample& before) {
  const FeetGuard a = mapped(g);
  const char* name = a == FeetGuard::toe_depth         ? "toe_leave"
                     : a == FeetGuard::heel_depth      ? "heel_leave"
                     : a == FeetGuard::toe_height      ? "toe_return"
                     : a == FeetGuard::heel_height     ? "heel_return"
                     : a == FeetGuard::toe_compression ? "max_penetration_toe"
                                                       : "max_penetration_heel";
  const bool compression = a == FeetGuard::toe_compression || a == FeetGuard::heel_compression;
  LandingSummary& L = r_.summary.landing;
  if (compression && std::isnan(L.transient_end)) L.transient_end = t;  // the first δ̇ = 0
  go(phase_, name, t, x, from, before);
}

// A step (t0, t1] on the compliant ground: the ground's work by Simpson's rule on the dense
// output, the deepest penetrations, and the phase's force peak (the largest of the samples,
// refined by golden section between its neighbours where it lies inside the step).
void FeetJump::compliant_step(double t0, double t1) {
  if (!(t1 > t0)) return;
  FeetCompliantSummary& C = *f_.compliant;
  auto at = [&](double t) {
    X y;
    st_->calc_state(t, y);
    return sole_contact(m_, ground_, q_of(y), qd_of(y));
  };
  constexpr int n = 4;
  std::array<double, n + 1> ts{}, F{};
  double work = 0.0;
  for (int i = 0; i <= n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ts[k] = t0 + (t1 - t0) * i / n;
    X y;
    st_->calc_state(ts[k], y);
    const SoleContact sc = sole_contact(m_, ground_, q_of(y), qd_of(y));
    F[k] = sc.toe.F + sc.heel.F;
    const double w = i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0;
    work += w * ground_power(q_of(y), qd_of(y), eval(y).a);
    C.max_penetration_toe = std::max(C.max_penetration_toe, -sc.y_toe);
    C.max_penetration_heel = std::max(C.max_penetration_heel, -sc.y_heel);
  }
  C.ground_work += work * (t1 - t0) / (3.0 * n);
  if (std::isnan(r_.summary.landing.transient_end)) {  // the first compression's impulse
    double I = 0.0;
    for (int i = 0; i <= n; ++i)
      I += (i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0) * F[static_cast<std::size_t>(i)];
    C.impulse_first =
        (std::isnan(C.impulse_first) ? 0.0 : C.impulse_first) + I * (t1 - t0) / (3.0 * n);
  }
  const auto k = static_cast<std::size_t>(std::max_element(F.begin(), F.end()) - F.begin());
  double tp = ts[k], Fp = F[k];
  if (k > 0 && k < n) {  // golden section on (t_{k−1}, t_{k+1})
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = ts[k - 1], b = ts[k + 1];
    while (b - a > p_.sim.event_tol && b - a > 1e-12 * b) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      const SoleContact sc = at(c), sd = at(d);
      if (sc.toe.F + sc.heel.F >= sd.toe.F + sd.heel.F)
        b = d;
      else
        a = c;
    }
    const SoleContact sm = at(0.5 * (a + b));
    if (sm.toe.F + sm.heel.F > Fp) tp = 0.5 * (a + b), Fp = sm.toe.F + sm.heel.F;
  }
  double& peak = phase_ == FeetPhase::compliant_roll ? C.peak_first : C.peak_second;
  double& peak_t = phase_ == FeetPhase::compliant_roll ? C.peak_first_t : C.peak_second_t;
  if (std::isnan(peak) || Fp > peak) peak = Fp, peak_t = tp - r_.summary.touchdown;
}

// The ground's power on the biped, W: R · v at each sole point (the vertical Hunt–Crossley forces
// and the no-slip's horizontal one at the first contact point).
double FeetJump::ground_power(const Vec6& q, const Vec6& qd, const FeetAccel& a) const {
  return a.R_toe.dot(sole_jacobian(m_, q, toe_s(m_)) * qd) +
         a.R_heel.dot(sole_jacobian(m_, q, heel_s(m_)) * qd);
}

// At the run's end: what the ground still stores and took, the landing section's compliant
// fields (docs/landing.md) from the two peaks, and the paper's warnings beyond the model.
void FeetJump::compliant_finish(const X& x) {
  FeetCompliantSummary& C = *f_.compliant;
  const Vec6 q = q_of(x);
  C.ground_elastic_end = ground_elastic_energy(ground_, sole_point(m_, q, toe_s(m_)).y()) +
                         ground_elastic_energy(ground_, sole_point(m_, q, heel_s(m_)).y());
  C.ground_dissipation = -C.ground_work - C.ground_elastic_end;
  LandingSummary& L = r_.summary.landing;
  const bool second = !std::isnan(C.peak_second) && !(C.peak_second <= C.peak_first);
  L.peak_force = second ? C.peak_second : C.peak_first;
  L.time_to_peak = second ? C.peak_second_t : C.peak_first_t;
  L.max_penetration = std::max(C.max_penetration_toe, C.max_penetration_heel);
  L.ground_dissipation = C.ground_dissipation;
  L.impulse = C.impulse_first;
  if (L.max_penetration > kWarnPenetration)
    r_.warnings.push_back(fmt::format(
        "the feet sink {:.1f} mm into the compliant ground (more than {:.0f} mm: beyond a "
        "foot's soft tissue); {} = {:g} N/m^n is too soft",
        1e3 * L.max_penetration, 1e3 * kWarnPenetration, param_row(ParamId::ground_stiffness).path,
        p_.sim.ground.stiffness));
  if (L.peak_force > kWarnPeakBW * L.body_weight)
    r_.warnings.push_back(fmt::format(
        "the landing force peaks at {:.1f} body weights (more than {:.0f}: beyond human "
        "landings); {} = impedance lets the knee yield",
        L.peak_force / L.body_weight, kWarnPeakBW, param_row(ParamId::landing_law).path));
}

}  // namespace jumpsim::feet_detail
