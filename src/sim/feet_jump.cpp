// The jump with feet: the stepper of simulation.integrator (feet_stepper.hpp; Rodas5P by default)
// with dense output, the feet phase table's guards located on it by bisection, the impacts at the
// first sole point and at the heel strike.
#include "feet_jump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "energy.hpp"
#include "feet_dynamics.hpp"
#include "feet_phases.hpp"
#include "feet_stepper.hpp"
#include "forward_friction.hpp"
#include "forward_law.hpp"

namespace jumpsim {

namespace {

using X = std::array<double, 15>;  // q (6), q̇ (6), ∫|P_a|, ∫|P_b|, ∫|P_c|
constexpr int kWa = 12, kWb = 13, kWc = 14;
// The hip's laws (docs/feet.md): in contact M ẍ_G = −M (2a ẋ_G + a² x_G), holding x_G at 0; in
// flight the ankle is led under the centre of mass, the sole's middle below G.
constexpr double kComRate = 10.0;  // a, 1/s
// In the push (thrust, heel rise) the hip keeps the ground force's line through G instead, so
// that the angular momentum about G stays 0 (Ḣ_G = −k H_G) and the flight is free of rotation, as
// the paper's; x_G then follows the centre of pressure forward (docs/feet.md).
constexpr double kMomentumRate = 10.0;                 // k, 1/s
constexpr double kFlightKp = 400.0, kFlightKv = 40.0;  // 1/s², 1/s
// After the heel strike (straighten) the flat foot's ankle holds x_G over the sole's middle (the
// hip's law of the contact, at a slower rate a_A: with a = 10 1/s the centre of pressure it asks
// for lies far behind the heel) and the hip holds the trunk upright: Γc_act = kp α3 + kv α̇3
// (Γc > 0 turns the trunk back). The ankle is the paper's passive pivot no more: the centre of
// pressure may lie anywhere on the sole (docs/feet.md).
constexpr double kAnkleComRate = 3.0;                  // a_A, 1/s
constexpr double kTrunkKp = 1000.0, kTrunkKv = 200.0;  // N·m/rad, N·m·s/rad

Vec6 q_of(const X& x) { return Eigen::Map<const Vec6>(x.data()); }
Vec6 qd_of(const X& x) { return Eigen::Map<const Vec6>(x.data() + 6); }

struct Eval {
  FeetAccel a;
  double Gb_act = 0, Gb_s = 0, Gc_act = 0, Gc_s = 0;
};

class FeetJump {
 public:
  FeetJump(const Params& p, const FeetSampleSink& sink)
      : p_(p), m_(make_feet_model(p.biped, p.biped.foot)), sink_(sink) {}
  Result run();

 private:
  const FeetPhaseRow& row() const { return feet_phase_row(phase_); }
  FootContact contact() const { return phase_ == FeetPhase::foot_roll ? roll_ : row().contact; }
  Eval eval(const X& x) const;
  void rhs(const X& x, X& dx) const;
  double guard(FeetGuard g, const X& x, const Eval& e) const;
  Sample sample(double t, const X& x, const Eval& e, FeetColumns* fc = nullptr) const;
  void emit_until(double t_hi, bool inclusive);
  void emit_row(double t, const X& x);
  void observe(double t, const X& x, const Eval& e);
  void enter(FeetPhase p, double t, const X& x);
  void act(FeetGuard g, double t, X& x);
  void impact(FootContact after, double t, X& x, bool first);
  void fail(Status s, const std::string& why, double t, const X& x);
  void event(const std::string& name, double t, Phase from, const Sample& before,
             const Sample& after);
  void finish(double t, const X& x);
  void arm(const X& y);
  void enter_armed(double t, X& x);
  std::optional<FeetGuard> locate(double t0, double t1, const X& x1, const Eval& e1, double& te);
  void accept(double t1, const X& x1, const Eval& e1);
  void at_event(std::optional<FeetGuard> fired, double te);
  bool slipped(double t, const X& x, const Eval& e);
  bool slipped_impulse(double t, const X& x, const Vec2& I);

  const Params& p_;
  FeetModel m_;
  const FeetSampleSink& sink_;
  FeetPhase phase_ = FeetPhase::crouch;
  FootContact roll_ = FootContact::toe;
  Result r_;
  FeetSummary f_;
  std::unique_ptr<FeetStepper> st_;
  std::array<double, 3> g0_{};   // the watched guards' last values
  std::array<bool, 3> armed_{};  // whether each has been positive in this phase
  std::int64_t k_sample_ = 0;
  mutable std::int64_t evals_ = 0;
  double beta_takeoff_ = 0;  // the foot's angle at take-off, held through the ascent
  double x_ref_ = 0;  // the vertical x_G is held to: 0, after touchdown the flat foot's ankle
  double yG0_ = 0, W_phase_start_ = 0, Wa_phase_start_ = 0, max_power_ = 0, max_residual_ = 0;
  bool done_ = false, touched_ = false, struck_ = false;
};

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
  in.Gamma_a = ankle_torque(c.ankle, r.ankle, q[kBeta], qd[kBeta], beta_takeoff_);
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
  if (r.ankle == AnkleLaw::holds_com) {
    in.ankle = AnkleMode::com_x;
    in.ankle_target = -(2 * kAnkleComRate * G.dx + kAnkleComRate * kAnkleComRate * (G.x - x_ref_));
    in.Gamma_c = kTrunkKp * q[kAlpha3] + kTrunkKv * qd[kAlpha3] + e.Gc_s;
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
  // On the heel, the roll's guards are the toe's.
  if (phase_ == FeetPhase::foot_roll && roll_ == FootContact::heel) {
    if (g == FeetGuard::heel_height)
      g = FeetGuard::toe_height;
    else if (g == FeetGuard::toe_unload)
      g = FeetGuard::heel_unload;
  }
  const Vec6 q = q_of(x);
  switch (g) {
    case FeetGuard::thrust_switch:
      return -thrust_switch_margin(p_.control, feet_knee_angle(q), feet_knee_rate(qd_of(x)));
    case FeetGuard::heel_unload:
      return e.a.R_heel.y();
    case FeetGuard::toe_unload:
      return e.a.R_toe.y();
    case FeetGuard::heel_height:
      return sole_point(m_, q, heel_s(m_)).y();
    case FeetGuard::toe_height:
      return sole_point(m_, q, toe_s(m_)).y();
    case FeetGuard::apex:
      return centre_of_mass(m_, q, qd_of(x)).dy;
    case FeetGuard::touchdown:
      return std::min(sole_point(m_, q, heel_s(m_)).y(), sole_point(m_, q, toe_s(m_)).y());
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
  if (contact() == FootContact::flat) {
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
  const double P = e.a.Gamma_a * ankle_rate(qd) + e.Gb_act * s.dphi_b + e.Gc_act * s.dphi_c;
  max_power_ = std::max(
      {max_power_, std::abs(e.a.Gamma_a * ankle_rate(qd)), std::abs(s.P_b), std::abs(s.P_c)});
  max_residual_ = std::max(max_residual_, std::abs(dE - P));
}

void FeetJump::event(const std::string& name, double t, Phase from, const Sample& before,
                     const Sample& after) {
  r_.events.push_back(Event{name, t, from, after.phase, before, after});
}

void FeetJump::enter(FeetPhase p, double t, const X& x) {
  // The works of the phase left go to its energy group.
  const double W = x[kWa] + x[kWb] + x[kWc];
  r_.summary.W_by_phase[static_cast<std::size_t>(row().energy_group)] += W - W_phase_start_;
  f_.W_ankle_by_phase[static_cast<std::size_t>(row().energy_group)] += x[kWa] - Wa_phase_start_;
  W_phase_start_ = W;
  Wa_phase_start_ = x[kWa];
  (void)t;
  phase_ = p;
}

void FeetJump::fail(Status s, const std::string& why, double t, const X& x) {
  r_.status = s;
  r_.message = fmt::format("{} at t = {:.6f} s (phase {})", why, t, row().name);
  const Sample at = sample(t, x, eval(x));
  event(std::string(status_name(s)), t, row().paper, at, at);
  finish(t, x);
}

void FeetJump::impact(FootContact after, double t, X& x, bool first) {
  const Vec6 q = q_of(x), qdm = qd_of(x);
  // At the heel strike the ankle takes the hip's part (it holds x_G in straighten): its impulse
  // keeps ẋ_G, the hip (a PD, finite) takes none.
  const FeetImpact imp = first ? feet_impact(m_, q, qdm, after, HipMode::com_x, AnkleMode::given)
                               : feet_impact(m_, q, qdm, after, HipMode::given, AnkleMode::com_x);
  const double I = imp.I_toe.y() + imp.I_heel.y();
  if (slipped_impulse(t, x, imp.I_toe + imp.I_heel)) return;
  if (!(I > 0.0)) {
    fail(Status::pulling_ground, fmt::format("the impact impulse {} N·s would pull", I), t, x);
    return;
  }
  const double Wt = impact_energy(imp.I_Gamma_c, feet_hip_rate(qdm), feet_hip_rate(imp.qd_plus)) +
                    impact_energy(imp.I_Gamma_a, ankle_rate(qdm), ankle_rate(imp.qd_plus));
  r_.summary.W_impact += Wt;
  if (first) {
    r_.summary.I_Ry = I;
    r_.summary.I_Gamma_c = imp.I_Gamma_c;
    f_.I_first = I;
  } else {
    f_.I_second = I;
    if (imp.I_toe.y() < 0.0)
      r_.warnings.push_back(fmt::format(
          "at the heel strike the toe's impulse is {} N·s: a real foot would lift its toe",
          imp.I_toe.y()));
  }
  for (int i = 0; i < 6; ++i) x[6 + i] = imp.qd_plus[i];
}

void FeetJump::act(FeetGuard g, double t, X& x) {
  const Sample before = sample(t, x, eval(x));
  const Phase from = row().paper;
  auto go = [&](FeetPhase p, const std::string& name) {
    enter(p, t, x);
    event(name, t, from, before, sample(t, x, eval(x)));
  };
  const bool heel_first = phase_ == FeetPhase::foot_roll && roll_ == FootContact::heel;
  switch (phase_) {
    case FeetPhase::crouch:
      if (g == FeetGuard::thrust_switch) {
        r_.summary.thrust_start = t;
        go(FeetPhase::thrust, "thrust_start");
      } else {
        fail(Status::cop_outside_foot,
             g == FeetGuard::heel_unload ? "the centre of pressure reached the toe in the crouch"
                                         : "the centre of pressure reached the heel in the crouch",
             t, x);
      }
      return;
    case FeetPhase::thrust:
      if (f_.forward && flat_takeoff(m_, eval(x).a)) {
        // The forward push leaves from flat feet (forward_law.hpp): the take-off as from the toe
        // (the same energy group), with no heel_off.
        phase_ = FeetPhase::heel_rise;
        act(FeetGuard::toe_unload, t, x);
        return;
      }
      if (g == FeetGuard::heel_unload) {
        f_.heel_off = t;
        go(FeetPhase::heel_rise, "heel_off");
      } else {
        fail(Status::cop_outside_foot, "the centre of pressure reached the heel in the thrust", t,
             x);
      }
      return;
    case FeetPhase::heel_rise:
      if (g == FeetGuard::toe_unload) {
        Summary& S = r_.summary;
        S.takeoff = t;
        S.thrust_duration = t - S.thrust_start;
        S.takeoff_com_velocity = before.G.dy;
        if (f_.forward) {
          f_.forward->takeoff_com_velocity_x = before.G.dx;
          f_.forward->takeoff_angle = std::atan2(before.G.dy, before.G.dx);
          f_.forward->takeoff_toe_x = sole_point(m_, q_of(x), toe_s(m_)).x();
        }
        beta_takeoff_ = x[kBeta];
        go(FeetPhase::flight_ascent, "takeoff");
      } else {
        fail(Status::foot_lift, "the heel came back down during the push", t, x);
      }
      return;
    case FeetPhase::flight_ascent:
    case FeetPhase::flight_descent:
      if (g == FeetGuard::apex) {
        r_.summary.apex = t;
        go(FeetPhase::flight_descent, "apex");
        return;
      } else if (phase_ == FeetPhase::flight_ascent) {
        fail(Status::ground_penetration, "a sole point went below the ground before the apex", t,
             x);
        return;
      } else {
        const Vec6 q = q_of(x);
        const double yt = sole_point(m_, q, toe_s(m_)).y(), yh = sole_point(m_, q, heel_s(m_)).y();
        roll_ = yt <= yh ? FootContact::toe : FootContact::heel;
        // x_G is then held over the ankle of the flat foot to come: the ankle is passive once the
        // foot is down, and the paper's pivot (a point under G) is what keeps the posture.
        x_ref_ = roll_ == FootContact::toe ? sole_point(m_, q, toe_s(m_)).x() - m_.foot.toe
                                           : sole_point(m_, q, heel_s(m_)).x() + m_.foot.heel;
        x[kAnkleY] -= std::min(yt, yh);  // the point exactly on the ground
        const double s = roll_ == FootContact::toe ? toe_s(m_) : heel_s(m_);
        r_.summary.impact_dy_minus = (sole_jacobian(m_, q, s) * qd_of(x)).y();
        r_.summary.touchdown = t;
        r_.summary.flight_duration = t - r_.summary.takeoff;
        r_.summary.touchdowns = 1;
        f_.first_contact = roll_ == FootContact::toe ? "toe" : "heel";
        if (f_.forward)
          f_.forward->distance = sole_point(m_, q, toe_s(m_)).x() - f_.forward->takeoff_toe_x;
        touched_ = true;
        impact(roll_, t, x, true);
        if (!done_) go(FeetPhase::foot_roll, "touchdown_" + f_.first_contact);
      }
      return;
    case FeetPhase::foot_roll:
      if (g == FeetGuard::heel_height) {
        const Vec6 q = q_of(x);
        x[kAnkleY] -= sole_point(m_, q, heel_first ? toe_s(m_) : heel_s(m_)).y();
        impact(FootContact::flat, t, x, false);
        if (done_) return;
        struck_ = true;
        f_.heel_strike = t;
        // The ankle holds x_G over the sole's middle from here: the centre of pressure it needs
        // has the most room on both sides (docs/feet.md).
        x_ref_ = x[kAnkleX] + 0.5 * (m_.foot.toe - m_.foot.heel);
        go(FeetPhase::straighten, heel_first ? "toe_strike" : "heel_strike");
      } else {
        fail(Status::foot_lift, "the foot would lift off its first contact point", t, x);
      }
      return;
    case FeetPhase::straighten:
      return;
  }
}

void FeetJump::finish(double t, const X& x) {
  if (done_) return;
  done_ = true;
  enter(phase_, t, x);
  Summary& S = r_.summary;
  S.end = t;
  S.W_total = x[kWa] + x[kWb] + x[kWc] + S.W_impact;
  S.power_balance_max_rel_residual = max_power_ > 0 ? max_residual_ / max_power_ : 0.0;
  S.rhs_evals = evals_;
  f_.W_ankle = x[kWa];
  f_.ankle_share = S.W_total > 0 ? f_.W_ankle / S.W_total : NAN;
  const double Wt = S.W_by_phase[1];
  f_.ankle_thrust_share = Wt > 0 ? f_.W_ankle_by_phase[1] / Wt : NAN;
  const Sample end = sample(t, x, eval(x));
  event("end", t, row().paper, end, end);
  r_.feet = f_;
}

void FeetJump::arm(const X& y) {
  const Eval e = eval(y);
  for (int i = 0; i < row().guard_count; ++i) {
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
    for (int i = 0; i < row().guard_count && !done_ && !acted; ++i) {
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
  for (int i = 0; i < row().guard_count; ++i) {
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
  for (int i = 0; i < row().guard_count; ++i)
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
    if (phase_ == FeetPhase::straighten) return finish(te, xe);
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

// The forward jump's friction check on the ground force of a contact phase (docs/forward.md):
// true where it slipped (the run ends).
bool FeetJump::slipped(double t, const X& x, const Eval& e) {
  if (!f_.forward || contact() == FootContact::none || done_) return false;
  const Vec2 R = e.a.R_toe + e.a.R_heel;
  const auto why = friction_check(*f_.forward, p_.control.forward.friction, t, R.x(), R.y(),
                                  1e-3 * m_.M * m_.g, "the ground force");
  if (why) fail(Status::slip, *why, t, x);
  return why.has_value();
}

// The same on an impact's impulse on the foot.
bool FeetJump::slipped_impulse(double t, const X& x, const Vec2& I) {
  if (!f_.forward) return false;
  const auto why = friction_check(*f_.forward, p_.control.forward.friction, t, I.x(), I.y(), 0.0,
                                  "the impact's impulse");
  if (why) fail(Status::slip, *why, t, x);
  return why.has_value();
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

}  // namespace

Result simulate_feet(const Params& params, const FeetSampleSink& sink) {
  FeetJump j(params, sink);
  return j.run();
}

}  // namespace jumpsim
