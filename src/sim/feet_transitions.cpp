// The jump with feet's transitions (feet_runner.hpp): what each fired guard does — the phase
// changes and their events, the impacts at the first sole point and at the heel strike, the
// failures, the forward jump's friction checks and the run's end.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "energy.hpp"
#include "feet_runner.hpp"
#include "forward_friction.hpp"
#include "forward_law.hpp"

namespace jumpsim::feet_detail {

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
  // The pivot strategy's ankle is locked at the first contact: its impulse keeps φ̇a.
  const AnkleMode first_ankle = pivot_ ? AnkleMode::locked : AnkleMode::given;
  const FeetImpact imp = first ? feet_impact(m_, q, qdm, after, HipMode::com_x, first_ankle)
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

void FeetJump::go(FeetPhase p, const std::string& name, double t, const X& x, Phase from,
                  const Sample& before) {
  enter(p, t, x);
  event(name, t, from, before, sample(t, x, eval(x)));
}

void FeetJump::act(FeetGuard g, double t, X& x) {
  const Sample before = sample(t, x, eval(x));
  const Phase from = row().paper;
  switch (phase_) {
    case FeetPhase::crouch:
      if (g == FeetGuard::thrust_switch) {
        r_.summary.thrust_start = t;
        go(FeetPhase::thrust, "thrust_start", t, x, from, before);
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
      if (g == FeetGuard::heel_unload && pivot_) {
        // The paper's pivot leaves the ground flat: on a passive ankle the foot cannot carry the
        // body on its toe (the centre of pressure stays under the ankle), so the heel's unloading
        // is the feet's leaving (the toe's reaction, of the order of the foot's weight, with it).
        phase_ = FeetPhase::heel_rise;  // the same energy group
        take_off(t, x, from, before);
        return;
      }
      if (g == FeetGuard::heel_unload) {
        f_.heel_off = t;
        go(FeetPhase::heel_rise, "heel_off", t, x, from, before);
      } else {
        fail(Status::cop_outside_foot, "the centre of pressure reached the heel in the thrust", t,
             x);
      }
      return;
    case FeetPhase::heel_rise:
      if (g == FeetGuard::toe_unload)
        take_off(t, x, from, before);
      else
        fail(Status::foot_lift, "the heel came back down during the push", t, x);
      return;
    case FeetPhase::flight_ascent:
    case FeetPhase::flight_descent:
      if (g == FeetGuard::apex) {
        r_.summary.apex = t;
        go(FeetPhase::flight_descent, "apex", t, x, from, before);
      } else if (phase_ == FeetPhase::flight_ascent) {
        fail(Status::ground_penetration, "a sole point went below the ground before the apex", t,
             x);
      } else {
        touch_down(t, x, from, before);
      }
      return;
    case FeetPhase::foot_roll:
      if (g == FeetGuard::heel_height)
        strike(t, x, from, before);
      else
        fail(Status::foot_lift, "the foot would lift off its first contact point", t, x);
      return;
    case FeetPhase::straighten:  // its guards watched on the unilateral ground only
      fail(Status::foot_lift,
           mapped(g) == FeetGuard::heel_unload
               ? "the heel would lift off the ground (landing.contact: unilateral)"
               : "the toe would lift off the ground (landing.contact: unilateral)",
           t, x);
      return;
    case FeetPhase::compliant_roll:
      if (g == FeetGuard::heel_height)  // the other end (mapped): on the ground, no impact
        compliant_strike(t, x, from, before);
      else
        compliant_mark(g, t, x, from, before);
      return;
    case FeetPhase::compliant_straighten:
      compliant_mark(g, t, x, from, before);
      return;
  }
}

// The toe's reaction reached 0: the flight begins.
void FeetJump::take_off(double t, const X& x, Phase from, const Sample& before) {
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
  go(FeetPhase::flight_ascent, "takeoff", t, x, from, before);
}

// A sole point met the ground in the descent: the first impact, there, and the foot's roll.
void FeetJump::touch_down(double t, X& x, Phase from, const Sample& before) {
  const Vec6 q = q_of(x);
  const double yt = sole_point(m_, q, toe_s(m_)).y(), yh = sole_point(m_, q, heel_s(m_)).y();
  roll_ = yt <= yh ? FootContact::toe : FootContact::heel;
  // x_G is then held over the ankle of the flat foot to come: the ankle is passive once the
  // foot is down, and the paper's pivot (a point under G) is what keeps the posture.
  // The pivot strategy holds it over the contact point itself, the paper's pivot.
  const double x_toe = sole_point(m_, q, toe_s(m_)).x(), x_heel = sole_point(m_, q, heel_s(m_)).x();
  if (pivot_)
    x_ref_ = roll_ == FootContact::toe ? x_toe : x_heel;
  else
    x_ref_ = roll_ == FootContact::toe ? x_toe - m_.foot.toe : x_heel + m_.foot.heel;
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
  if (compliant_) return compliant_touch_down(t, x, from, before);  // no impact (feet_compliant)
  impact(roll_, t, x, true);
  if (!done_) go(FeetPhase::foot_roll, "touchdown_" + f_.first_contact, t, x, from, before);
}

// The other end of the sole met the ground: the second impact (flat) and the straightening.
void FeetJump::strike(double t, X& x, Phase from, const Sample& before) {
  const bool heel_first = roll_ == FootContact::heel;
  const Vec6 q = q_of(x);
  x[kAnkleY] -= sole_point(m_, q, heel_first ? toe_s(m_) : heel_s(m_)).y();
  impact(FootContact::flat, t, x, false);
  if (done_) return;
  struck_ = true;
  f_.heel_strike = t;
  // The ankle holds x_G over the sole's middle from here: the centre of pressure it needs
  // has the most room on both sides (docs/feet.md).
  x_ref_ = x[kAnkleX] + 0.5 * (m_.foot.toe - m_.foot.heel);
  go(FeetPhase::straighten, heel_first ? "toe_strike" : "heel_strike", t, x, from, before);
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
  if (f_.compliant && touched_) compliant_finish(x);
  const Sample end = sample(t, x, eval(x));
  event("end", t, row().paper, end, end);
  r_.feet = f_;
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

}  // namespace jumpsim::feet_detail
