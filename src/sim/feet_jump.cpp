// The jump with feet: its laws in each phase (the right-hand side), the stepper of
// simulation.integrator (feet_stepper.hpp; Rodas5P by default) with dense output, the feet phase
// table's guards located on it by bisection; what a guard does is in feet_transitions.cpp.
#include "feet_jump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "energy.hpp"
#include "feet_runner.hpp"
#include "forward_law.hpp"

namespace jumpsim {

namespace feet_detail {

// On the unilateral ground (landing.contact = unilateral) the rigid landing's phases watch their
// reactions too: the row's second guard in the roll (the first point's), both in straighten.
int FeetJump::guard_count() const {
  if (unilateral_ && (phase_ == FeetPhase::foot_roll || phase_ == FeetPhase::straighten)) return 2;
  return row().guard_count;
}

FootContact FeetJump::contact() const {
  if (phase_ == FeetPhase::foot_roll) return roll_;
  if (on_compliant()) return roll_ == FootContact::toe ? FootContact::toe_x : FootContact::heel_x;
  return row().contact;
}

Eval FeetJump::eval(const X& x) const {
  ++evals_;
  const Vec6 q = q_of(x), qd = qd_of(x);
  const FeetPhaseRow& r = row();
  const ControlParams& c = p_.control;
  const double phb = feet_knee_angle(q), dphb = feet_knee_rate(qd);
  Eval e;
  if (r.knee == KneeLaw::crouch_pd) {
    // The paper's crouch floor, here a max() (dopri5 steps over the kink; docs/feet.md).
    const double pd = pd_torque(c, phb, c.crouch_knee_angle, dphb);
    e.Gb_act = std::max(pd, c.crouch_torque_floor);
  } else {
    e.Gb_act = knee_actuator_torque(c, r.knee, false, phb, dphb);
  }
  e.Gb_s = knee_spring_torque(p_.springs, phb);
  FeetInput in;
  in.contact = contact();
  in.Gamma_b = e.Gb_act + e.Gb_s;
  // The paper's pivot has no push: the flat foot's ankle stays passive in the thrust.
  const AnkleLaw law = pivot_ && r.ankle == AnkleLaw::push ? AnkleLaw::passive : r.ankle;
  in.Gamma_a = ankle_torque(c.ankle, law, q[kBeta], qd[kBeta], beta_takeoff_);
  if (on_compliant()) {  // the Hunt–Crossley force of each sole point (feet_compliant.hpp)
    const SoleContact sc = sole_contact(m_, ground_, q, qd);
    in.F_toe = Vec2(0.0, sc.toe.F);
    in.F_heel = Vec2(0.0, sc.heel.F);
    const double s = roll_ == FootContact::toe ? toe_s(m_) : heel_s(m_);
    in.slip_target = slip_target(slip_rate_, sole_point(m_, q, s).x(),
                                 (sole_jacobian(m_, q, s) * qd).x(), x_contact_);
  }
  if (pivot_ && phase_ == FeetPhase::foot_roll) {  // the ankle locked on the first contact
    in.ankle = AnkleMode::locked;
    in.ankle_target = -kAnkleLockRate * ankle_rate(qd);
  }
  const CentreOfMass G = centre_of_mass(m_, q, qd);
  in.hip = r.hip;
  if (r.hip == HipMode::ankle_x) {
    const double x_d = G.x - 0.5 * (m_.foot.toe - m_.foot.heel);
    in.hip_target = -kFlightKv * qd[kAnkleX] - kFlightKp * (q[kAnkleX] - x_d);
  } else if (r.hip == HipMode::momentum) {
    in.hip_target = -kMomentumRate * angular_momentum_about(m_, q, qd, Vec2(G.x, G.y));
  } else {
    in.hip_target = -(2 * kComRate * G.dx + kComRate * kComRate * (G.x - x_ref_));
  }
  e.Gc_s = hip_spring_torque(p_.springs, feet_hip_angle(q));
  if (r.ankle == AnkleLaw::holds_com_law) {
    in.Gamma_a = compliant_ankle_torque(m_.M, m_.g, kAnkleComRate, G.x, G.dx, G.y, q[kAnkleX],
                                        q[kAnkleY], x_ref_);
    in.Gamma_c = trunk_pd(q[kAlpha3], qd[kAlpha3]) + e.Gc_s;
  }
  if (r.ankle == AnkleLaw::holds_com) {
    in.ankle = AnkleMode::com_x;
    in.ankle_target = -(2 * kAnkleComRate * G.dx + kAnkleComRate * kAnkleComRate * (G.x - x_ref_));
    in.Gamma_c = trunk_pd(q[kAlpha3], qd[kAlpha3]) + e.Gc_s;
  }
  if (f_.forward)
    forward_law(m_, p_.control.forward, phase_, q, qd, kMomentumRate, e.Gc_s, x_ref_, in);
  e.a = feet_dynamics(m_, q, qd, in);
  e.Gc_act = e.a.Gamma_c - e.Gc_s;
  return e;
}

void FeetJump::rhs(const X& x, X& dx) const {
  const Eval e = eval(x);
  const Vec6 qd = qd_of(x);
  for (int i = 0; i < 6; ++i) dx[i] = qd[i], dx[6 + i] = e.a.qdd[i];
  dx[kWa] = std::abs(e.a.Gamma_a * ankle_rate(qd));
  dx[kWb] = std::abs(e.Gb_act * feet_knee_rate(qd));
  dx[kWc] = std::abs(e.Gc_act * feet_hip_rate(qd));
}

double FeetJump::guard(FeetGuard g, const X& x, const Eval& e) const {
  g = mapped(g);
  const Vec6 q = q_of(x);
  switch (g) {
    case FeetGuard::thrust_switch:
      return -thrust_switch_margin(p_.control, feet_knee_angle(q), feet_knee_rate(qd_of(x)));
    case FeetGuard::heel_unload:
      return e.a.R_heel.y();
    case FeetGuard::toe_unload:
      return e.a.R_toe.y();
    case FeetGuard::heel_height:
      return sole_point(m_, q, heel_s(m_)).y() - (on_compliant() ? kReturnSlack : 0.0);
    case FeetGuard::toe_height:
      return sole_point(m_, q, toe_s(m_)).y() - (on_compliant() ? kReturnSlack : 0.0);
    case FeetGuard::apex:
      return centre_of_mass(m_, q, qd_of(x)).dy;
    case FeetGuard::touchdown:
      return std::min(sole_point(m_, q, heel_s(m_)).y(), sole_point(m_, q, toe_s(m_)).y());
    case FeetGuard::toe_depth:
      return -sole_point(m_, q, toe_s(m_)).y();
    case FeetGuard::heel_depth:
      return -sole_point(m_, q, heel_s(m_)).y();
    case FeetGuard::toe_compression:
    case FeetGuard::heel_compression: {
      const SoleContact sc = sole_contact(m_, ground_, q, qd_of(x));
      return g == FeetGuard::toe_compression ? compression_guard(sc.y_toe, sc.dy_toe)
                                             : compression_guard(sc.y_heel, sc.dy_heel);
    }
  }
  return 1.0;
}

Sample FeetJump::sample(double t, const X& x, const Eval& e, FeetColumns* fc) const {
  const Vec6 q = q_of(x), qd = qd_of(x);
  Sample s;
  s.t = t;
  s.phase = row().paper;
  s.q = legs_part(q);
  s.qd = legs_part(qd);
  s.phi_b = feet_knee_angle(q), s.phi_c = feet_hip_angle(q);
  s.dphi_b = feet_knee_rate(qd), s.dphi_c = feet_hip_rate(qd);
  s.G = centre_of_mass(m_, q, qd);
  s.com_rise = s.G.y - yG0_;
  s.foot_rise = std::min(sole_point(m_, q, heel_s(m_)).y(), sole_point(m_, q, toe_s(m_)).y());
  if (on_compliant()) s.penetration = std::max(0.0, -s.foot_rise);
  s.Gamma_bs = e.Gb_s, s.Gamma_cs = e.Gc_s;
  s.Gamma_b_act = e.Gb_act, s.Gamma_c_act = e.Gc_act;
  s.Gamma_b = e.Gb_act + e.Gb_s, s.Gamma_c = e.a.Gamma_c;
  s.R_x = e.a.R_toe.x() + e.a.R_heel.x();
  s.R_y = e.a.R_toe.y() + e.a.R_heel.y();
  s.T = kinetic_energy(m_, q, qd);
  s.V = potential_energy(m_, q);
  s.V_s = spring_energy(p_.springs, s.phi_b, s.phi_c);
  s.W = x[kWa] + x[kWb] + x[kWc] + r_.summary.W_impact;
  s.P_b = e.Gb_act * s.dphi_b, s.P_c = e.Gc_act * s.dphi_c;
  s.H_G = angular_momentum_about(m_, q, qd, Vec2(s.G.x, s.G.y));
  if (fc) {
    fc->phase = row().name;
    fc->beta = q[kBeta];
    fc->phi_a = ankle_angle(q), fc->dphi_a = ankle_rate(qd);
    fc->Gamma_a = e.a.Gamma_a, fc->P_a = e.a.Gamma_a * fc->dphi_a;
    fc->R_y_heel = e.a.R_heel.y(), fc->R_y_toe = e.a.R_toe.y();
    fc->x_cop = centre_of_pressure(m_, q, e.a);
  }
  return s;
}

void FeetJump::emit_row(double t, const X& x) {
  if (!sink_) return;
  FeetColumns fc;
  const Sample s = sample(t, x, eval(x), &fc);
  sink_(s, fc);
}

void FeetJump::emit_until(double t_hi, bool inclusive) {
  if (!sink_) return;
  const double rate = p_.sim.sample_rate;
  for (;;) {
    const double t = static_cast<double>(k_sample_) / rate;
    if (t > t_hi || (!inclusive && t == t_hi) || t > p_.sim.t_end) return;
    X x;
    st_->calc_state(t, x);
    FeetColumns fc;
    const Sample s = sample(t, x, eval(x), &fc);
    sink_(s, fc);
    ++k_sample_;
  }
}

// The summary's running extrema and checks at an accepted step's end or an event.
void FeetJump::observe(double t, const X& x, const Eval& e) {
  Summary& S = r_.summary;
  const Sample s = sample(t, x, e);
  S.max_com_rise = std::isnan(S.max_com_rise) ? s.com_rise : std::max(S.max_com_rise, s.com_rise);
  S.min_com_rise = std::isnan(S.min_com_rise) ? s.com_rise : std::min(S.min_com_rise, s.com_rise);
  const bool before = !touched_ && phase_ <= FeetPhase::heel_rise;
  const bool support = contact() != FootContact::none;
  if (support && before) {
    S.R_y_peak = std::isnan(S.R_y_peak) ? s.R_y : std::max(S.R_y_peak, s.R_y);
    if (phase_ == FeetPhase::crouch)
      S.R_y_min_support =
          std::isnan(S.R_y_min_support) ? s.R_y : std::min(S.R_y_min_support, s.R_y);
    f_.heel_rise_max = std::max(f_.heel_rise_max, sole_point(m_, q_of(x), heel_s(m_)).y());
  }
  if (touched_ && support) {
    S.R_y_peak_after_touchdown = std::isnan(S.R_y_peak_after_touchdown)
                                     ? s.R_y
                                     : std::max(S.R_y_peak_after_touchdown, s.R_y);
    S.R_y_min_after_touchdown =
        std::isnan(S.R_y_min_after_touchdown) ? s.R_y : std::min(S.R_y_min_after_touchdown, s.R_y);
    double& peak = struck_ ? f_.peak_after_second : f_.peak_after_first;
    peak = std::isnan(peak) ? s.R_y : std::max(peak, s.R_y);
  }
  if (!touched_ && !support) S.max_foot_rise = std::max(S.max_foot_rise, s.foot_rise);
  if (contact() == FootContact::flat || phase_ == FeetPhase::compliant_straighten) {
    const double cop = centre_of_pressure(m_, q_of(x), e.a) - q_of(x)[kAnkleX];
    f_.cop_min = std::isnan(f_.cop_min) ? cop : std::min(f_.cop_min, cop);
    f_.cop_max = std::isnan(f_.cop_max) ? cop : std::max(f_.cop_max, cop);
  }
  // x_G is held on its vertical in the crouch; in the push it follows the centre of pressure,
  // after touchdown the hip leads it over the ankle (x_ref_) from where the flight left it.
  if (phase_ == FeetPhase::crouch) S.max_abs_x_G = std::max(S.max_abs_x_G, std::abs(s.G.x));
  if (!support) S.max_flight_H_G = std::max(S.max_flight_H_G, std::abs(s.H_G));
  // Power balance: d(T + V + V_s)/dt along (q̇, q̈) by central differences, against the joints'.
  const Vec6 q = q_of(x), qd = qd_of(x);
  auto E = [&](double h) {
    const Vec6 qh = q + h * qd, vh = qd + h * e.a.qdd;
    return kinetic_energy(m_, qh, vh) + potential_energy(m_, qh) +
           spring_energy(p_.springs, feet_knee_angle(qh), feet_hip_angle(qh));
  };
  const double h = 1e-6, dE = (E(h) - E(-h)) / (2 * h);
  double P = e.a.Gamma_a * ankle_rate(qd) + e.Gb_act * s.dphi_b + e.Gc_act * s.dphi_c;
  max_power_ = std::max(
      {max_power_, std::abs(e.a.Gamma_a * ankle_rate(qd)), std::abs(s.P_b), std::abs(s.P_c)});
  if (on_compliant()) {  // the ground's power, R · v at each sole point
    const double Pg = ground_power(q, qd, e.a);
    P += Pg;
    max_power_ = std::max(max_power_, std::abs(Pg));
  }
  max_residual_ = std::max(max_residual_, std::abs(dE - P));
}

void FeetJump::arm(const X& y) {
  const Eval e = eval(y);
  for (int i = 0; i < guard_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    g0_[k] = guard(row().guards[k], y, e);
    armed_[k] = g0_[k] > 0;
  }
}

// A reaction that a phase starts with below 0 (a torque that jumps at the switch) is acted on at
// once; one that starts at 0 (the event's own) is armed once it has become positive.
void FeetJump::enter_armed(double t, X& x) {
  for (;;) {
    arm(x);
    bool acted = false;
    for (int i = 0; i < guard_count() && !done_ && !acted; ++i) {
      const FeetGuard g = row().guards[static_cast<std::size_t>(i)];
      const bool reaction = g == FeetGuard::heel_unload || g == FeetGuard::toe_unload;
      if (reaction && g0_[static_cast<std::size_t>(i)] < -1e-9 * m_.M * m_.g) {
        act(g, t, x);
        acted = true;
      }
    }
    if (!acted || done_) return;
  }
}

// The earliest guard that fires in (t0, t1], located by bisection on the dense output; te its
// time (t1 or t_end if none).
std::optional<FeetGuard> FeetJump::locate(double t0, double t1, const X& x1, const Eval& e1,
                                          double& te) {
  std::optional<FeetGuard> fired;
  te = std::min(t1, p_.sim.t_end);
  for (int i = 0; i < guard_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const FeetGuard g = row().guards[k];
    const double v1 = guard(g, x1, e1);
    if (!armed_[k]) {
      armed_[k] = v1 > 0;
      g0_[k] = v1;
      continue;
    }
    if (v1 > 0) continue;
    double lo = t0, hi = t1;
    X y;
    while (hi - lo > p_.sim.event_tol) {
      const double mid = 0.5 * (lo + hi);
      st_->calc_state(mid, y);
      (guard(g, y, eval(y)) > 0 ? lo : hi) = mid;
    }
    if (hi < te || (hi == te && !fired)) te = hi, fired = g;
  }
  return fired;
}

// An accepted step without an event: its samples, the summary, the guards' values, the fall test.
void FeetJump::accept(double t1, const X& x1, const Eval& e1) {
  emit_until(t1, true);
  observe(t1, x1, e1);
  if (slipped(t1, x1, e1)) return;
  for (int i = 0; i < guard_count(); ++i)
    g0_[static_cast<std::size_t>(i)] = guard(row().guards[static_cast<std::size_t>(i)], x1, e1);
  const Vec6 q = q_of(x1);
  if (std::abs(q[kAlpha1]) > M_PI / 2 || std::abs(q[kAlpha2]) > M_PI / 2 ||
      std::abs(q[kAlpha3]) > M_PI / 2 || centre_of_mass(m_, q, qd_of(x1)).y < 0)
    fail(Status::fall, "a link passed the horizontal or the centre of mass the ground", t1, x1);
}

// The step's end at an event (fired) or at t_end.
void FeetJump::at_event(std::optional<FeetGuard> fired, double te) {
  X xe;
  st_->calc_state(te, xe);
  emit_until(te, !fired);
  observe(te, xe, eval(xe));
  if (f_.forward && slipped(te, xe, eval(xe))) return;
  if (!fired) {
    // The pivot strategy stands on its first contact point to t_end.
    if (phase_ == FeetPhase::straighten || phase_ == FeetPhase::compliant_straighten ||
        (pivot_ && phase_ == FeetPhase::foot_roll))
      return finish(te, xe);
    fail(phase_ <= FeetPhase::crouch      ? Status::crouch_not_converged
         : phase_ <= FeetPhase::heel_rise ? Status::no_takeoff
                                          : Status::no_touchdown,
         "t_end reached", te, xe);
    return;
  }
  emit_row(te, xe);  // the event's row: the state before it
  act(*fired, te, xe);
  if (done_) return;
  emit_row(te, xe);  // and after it, at the same t
  if (static_cast<double>(k_sample_) / p_.sim.sample_rate == te) ++k_sample_;
  enter_armed(te, xe);
  if (!done_) st_->initialize(xe, te, 1e-6);
}

Result FeetJump::run() {
  X x{};
  x[kAnkleX] = -m_.Kf / m_.M;  // x_G = 0: the foot's centre of mass is ahead of the ankle
  x[kAnkleY] = m_.foot.height;
  if (forward_jump(p_.control.forward)) {  // the forward jump's leaning start (docs/forward.md)
    f_.forward.emplace();
    const Vec6 q0 = forward_start(m_, p_.control.forward);
    for (int i = 0; i < 6; ++i) x[static_cast<std::size_t>(i)] = q0[i];
  }
  if (compliant_) {  // landing.contact = compliant (feet_compliant.cpp)
    f_.compliant.emplace();
    f_.compliant->body_weight = m_.M * m_.g;
  }
  yG0_ = centre_of_mass(m_, q_of(x), qd_of(x)).y;
  const SimOptions& o = p_.sim;
  const Eval e0 = eval(x);
  const Sample s0 = sample(0.0, x, e0);
  r_.summary.R_y_initial = s0.R_y;
  r_.summary.max_foot_rise = 0.0;
  event("start", 0.0, Phase::crouch, s0, s0);
  observe(0.0, x, e0);
  st_ = make_feet_stepper(o, [this](const X& y, X& dy) { rhs(y, dy); });
  double t = 0.0;
  enter_armed(t, x);
  if (!done_) st_->initialize(x, t, 1e-5);
  while (!done_) {
    if (r_.summary.steps >= o.max_steps) {
      fail(Status::step_limit, "max_steps exceeded", t, st_->current_state());
      break;
    }
    std::pair<double, double> span;
    try {
      span = st_->do_step();
    } catch (const std::exception& ex) {
      fail(Status::step_limit, ex.what(), t, st_->current_state());
      break;
    }
    ++r_.summary.steps;
    const auto [t0, t1] = span;
    const X& x1 = st_->current_state();
    if (!std::all_of(x1.begin(), x1.end(), [](double v) { return std::isfinite(v); })) {
      fail(Status::non_finite, "NaN or Inf in the state", t0, st_->current_state());
      break;
    }
    const Eval e1 = eval(x1);
    double te = t1;
    const std::optional<FeetGuard> fired = locate(t0, t1, x1, e1, te);
    if (on_compliant()) compliant_step(t0, te);
    if (!fired && t1 < o.t_end) {
      accept(t1, x1, e1);
      t = t1;
      continue;
    }
    at_event(fired, te);
    t = te;
  }
  if (r_.summary.R_y_min_after_touchdown < 0)
    r_.warnings.push_back(fmt::format(
        "the vertical ground force turned negative after touchdown (min {} N): the feet are held "
        "on the ground (bilateral)",
        r_.summary.R_y_min_after_touchdown));
  return r_;
}

}  // namespace feet_detail

Result simulate_feet(const Params& params, const FeetSampleSink& sink) {
  feet_detail::FeetJump j(params, sink);
  return j.run();
}

}  // namespace jumpsim
