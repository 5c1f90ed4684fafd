// The runner of the jump with feet (docs/feet.md): its state, its phase machine's members and the
// constants of its laws; feet_jump.cpp integrates and locates the guards, feet_transitions.cpp
// acts on them (the phase changes, the impacts, the failures, the end). Private to those two.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "feet_compliant.hpp"
#include "feet_dynamics.hpp"
#include "feet_jump.hpp"
#include "feet_phases.hpp"
#include "feet_stepper.hpp"
#include "feet_summary.hpp"

namespace jumpsim::feet_detail {

using X = std::array<double, 15>;  // q (6), q̇ (6), ∫|P_a|, ∫|P_b|, ∫|P_c|
inline constexpr int kWa = 12, kWb = 13, kWc = 14;
// The hip's laws (docs/feet.md): in contact M ẍ_G = −M (2a ẋ_G + a² x_G), holding x_G at 0; in
// flight the ankle is led under the centre of mass, the sole's middle below G.
inline constexpr double kComRate = 10.0;  // a, 1/s
// In the push (thrust, heel rise) the hip keeps the ground force's line through G instead, so
// that the angular momentum about G stays 0 (Ḣ_G = −k H_G) and the flight is free of rotation, as
// the paper's; x_G then follows the centre of pressure forward (docs/feet.md).
inline constexpr double kMomentumRate = 10.0;                 // k, 1/s
inline constexpr double kFlightKp = 400.0, kFlightKv = 40.0;  // 1/s², 1/s
// After the heel strike (straighten) the flat foot's ankle holds x_G over the sole's middle at
// kAnkleComRate and the hip holds the trunk upright (trunk_pd; both in feet_phases.hpp).
// control.ankle.strategy = pivot (the paper's pivot on the foot): from the first contact the ankle
// is locked, its rate brought to 0 at this rate (φ̈a = −k φ̇a), the foot then a part of the shin.
inline constexpr double kAnkleLockRate = 10.0;  // k, 1/s

inline Vec6 q_of(const X& x) { return Eigen::Map<const Vec6>(x.data()); }
inline Vec6 qd_of(const X& x) { return Eigen::Map<const Vec6>(x.data() + 6); }

struct Eval {
  FeetAccel a;
  double Gb_act = 0, Gb_s = 0, Gc_act = 0, Gc_s = 0;
};

class FeetJump {
 public:
  FeetJump(const Params& p, const FeetSampleSink& sink)
      : p_(p),
        m_(make_feet_model(p.biped, p.biped.foot)),
        sink_(sink),
        compliant_(p.sim.contact == ContactModel::compliant),
        unilateral_(p.sim.contact == ContactModel::unilateral),
        ground_(sole_point_ground(p.sim.ground)),
        slip_rate_(slip_rate(p.sim.ground)) {}
  Result run();

 private:
  const FeetPhaseRow& row() const { return feet_phase_row(phase_); }
  FootContact contact() const;
  int guard_count() const;  // of the row, or more on the unilateral ground
  // On the compliant ground (feet_compliant.cpp): whether the phase is one of it, the guard of the
  // row as the first contact point makes it (the heel's for the toe's where the heel came first),
  // and what a step adds to the summary.
  bool on_compliant() const { return phase_ >= FeetPhase::compliant_roll; }
  FeetGuard mapped(FeetGuard g) const;
  void compliant_step(double t0, double t1);
  void compliant_mark(FeetGuard g, double t, const X& x, Phase from, const Sample& before);
  void compliant_touch_down(double t, const X& x, Phase from, const Sample& before);
  void compliant_strike(double t, const X& x, Phase from, const Sample& before);
  void compliant_finish(const X& x);
  double ground_power(const Vec6& q, const Vec6& qd, const FeetAccel& a) const;
  Eval eval(const X& x) const;
  void rhs(const X& x, X& dx) const;
  double guard(FeetGuard g, const X& x, const Eval& e) const;
  Sample sample(double t, const X& x, const Eval& e, FeetColumns* fc = nullptr) const;
  void emit_until(double t_hi, bool inclusive);
  void emit_row(double t, const X& x);
  void observe(double t, const X& x, const Eval& e);
  void enter(FeetPhase p, double t, const X& x);
  void act(FeetGuard g, double t, X& x);
  // act's transitions: into phase p with the event `name`, from the state `before` of `from`.
  void go(FeetPhase p, const std::string& name, double t, const X& x, Phase from,
          const Sample& before);
  void take_off(double t, const X& x, Phase from, const Sample& before);
  void touch_down(double t, X& x, Phase from, const Sample& before);
  void strike(double t, X& x, Phase from, const Sample& before);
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
  std::array<double, kMaxFeetGuards> g0_{};   // the watched guards' last values
  std::array<bool, kMaxFeetGuards> armed_{};  // whether each has been positive in this phase
  std::int64_t k_sample_ = 0;
  mutable std::int64_t evals_ = 0;
  double beta_takeoff_ = 0;  // the foot's angle at take-off, held through the ascent
  double x_ref_ = 0;  // the vertical x_G is held to: 0, after touchdown the flat foot's ankle
  double yG0_ = 0, W_phase_start_ = 0, Wa_phase_start_ = 0, max_power_ = 0, max_residual_ = 0;
  const bool pivot_ = p_.control.ankle.strategy == AnkleStrategy::pivot;
  bool done_ = false, touched_ = false, struck_ = false;
  const bool compliant_;          // landing.contact = compliant
  const bool unilateral_;         // landing.contact = unilateral: a reaction at 0 is foot_lift
  const CompliantGround ground_;  // one sole point's (sole_point_ground)
  const double slip_rate_;        // b of slip_target
  double x_contact_ = 0;          // the first contact point's x at touchdown (slip_target)
};

}  // namespace jumpsim::feet_detail
