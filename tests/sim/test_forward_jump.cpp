// The forward jump (configs/forward.yaml, docs/forward.md): acceleration 0 is the jump with feet
// unchanged; the flight is ballistic and free of rotation; the distance agrees with the take-off
// velocity and the flight time; the touchdown keeps the angular momentum about the toe; the power
// balance holds and the ground forces do no work; the friction check trips just above the
// documented ratio and not below it; the distance converges as rtol tightens; a point-footed
// forward jump is a config error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "config.hpp"
#include "feet_jump.hpp"
#include "feet_model.hpp"
#include "params_check.hpp"
#include "simulation.hpp"
#include "summary_writer.hpp"
#include "test_helpers.hpp"

namespace jumpsim {
namespace {

Params config(const char* name) {
  return load_config_file(jumpsim::testing::source_path(std::string("configs/") + name));
}

struct Row {
  Sample s;
  FeetColumns f;
  std::string phase;  // FeetColumns::phase outlives no run: kept as text
};

struct JumpRun {
  Result r;
  std::vector<Row> rows;
};

JumpRun run_jump(const Params& p) {
  JumpRun out;
  out.r = simulate_feet(p, [&out](const Sample& s, const FeetColumns& f) {
    out.rows.push_back({s, f, std::string(f.phase)});
  });
  return out;
}

const JumpRun& forward_run() {
  static const JumpRun r = run_jump(config("forward.yaml"));
  return r;
}

double event_time(const Result& r, const std::string& name) {
  for (const Event& e : r.events)
    if (e.name == name) return e.t;
  return NAN;
}

// The full coordinates (β, α1, α2, α3, x, y) and rates of a row (β̇ = α̇1 − φ̇a).
Vec6 q_of(const Row& w) {
  Vec6 q;
  q << w.f.beta, w.s.q;
  return q;
}
Vec6 qd_of(const Row& w) {
  Vec6 qd;
  qd << w.s.qd[0] - w.f.dphi_a, w.s.qd;
  return qd;
}

bool in_flight(const Row& w) { return w.phase == "flight_ascent" || w.phase == "flight_descent"; }

TEST(ForwardJump, ZeroAccelerationIsTheJumpWithFeet) {
  const Params feet = config("feet.yaml");
  Params p = feet;
  p.control.forward.lean = 0.3;  // unused where the acceleration is 0
  ASSERT_EQ(p.control.forward.acceleration, 0.0);
  const Result a = simulate_feet(feet), b = simulate_feet(p);
  EXPECT_FALSE(a.feet->forward.has_value());
  EXPECT_FALSE(b.feet->forward.has_value());
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].name, b.events[i].name);
    EXPECT_EQ(a.events[i].t, b.events[i].t);
  }
  EXPECT_EQ(a.summary.max_com_rise, b.summary.max_com_rise);
  EXPECT_EQ(a.summary.W_total, b.summary.W_total);
  EXPECT_EQ(a.summary.rhs_evals, b.summary.rhs_evals);
  // Its summary shows neither the forward outputs nor the forward keys.
  const std::string text = summary_json_text(a, feet);
  EXPECT_EQ(text.find("distance_m"), std::string::npos);
  EXPECT_EQ(text.find("\"forward\""), std::string::npos);
  EXPECT_EQ(text.find("\"friction\""), std::string::npos);
  // A forward run's does.
  const std::string fw = summary_json_text(forward_run().r, config("forward.yaml"));
  EXPECT_NE(fw.find("\"distance_m\""), std::string::npos);
  EXPECT_NE(fw.find("\"friction\""), std::string::npos);
}

TEST(ForwardJump, LandsAheadOfWhereItStood) {
  const Result& r = forward_run().r;
  ASSERT_EQ(r.status, Status::ok) << r.message;
  ASSERT_TRUE(r.feet && r.feet->forward);
  const ForwardSummary& f = *r.feet->forward;
  double last = 0.0;
  for (const std::string name :
       {"thrust_start", "takeoff", "apex", "touchdown_toe", "heel_strike", "end"}) {
    const double t = event_time(r, name);
    ASSERT_TRUE(std::isfinite(t)) << name;
    EXPECT_GT(t, last) << name;
    last = t;
  }
  EXPECT_GT(f.distance, 0.0);
  EXPECT_GT(f.takeoff_com_velocity_x, 0.0);
  EXPECT_NEAR(f.takeoff_angle, std::atan2(r.summary.takeoff_com_velocity, f.takeoff_com_velocity_x),
              1e-15);
  EXPECT_GT(f.takeoff_angle, 0.0);
  EXPECT_LT(f.takeoff_angle, M_PI / 2);
  EXPECT_LE(f.peak_friction_ratio, config("forward.yaml").control.forward.friction);
}

TEST(ForwardJump, ThrustHoldsTheForceRatio) {
  const Params p = config("forward.yaml");
  const double ratio = p.control.forward.acceleration / p.biped.gravity;
  int n = 0;
  for (const Row& w : forward_run().rows) {
    if (w.phase != "thrust" || w.s.R_y < 1.0) continue;
    EXPECT_NEAR(w.s.R_x / w.s.R_y, ratio, 1e-9) << w.s.t;
    ++n;
  }
  EXPECT_GT(n, 10);
}

TEST(ForwardJump, FlightIsBallisticWithoutRotation) {
  const Params p = config("forward.yaml");
  const std::vector<Row>& rows = forward_run().rows;
  const auto first = std::find_if(rows.begin(), rows.end(), in_flight);
  ASSERT_NE(first, rows.end());
  const Sample& s0 = first->s;
  int n = 0;
  for (auto it = first; it != rows.end() && in_flight(*it); ++it, ++n) {
    const double tau = it->s.t - s0.t;
    EXPECT_NEAR(it->s.G.x, s0.G.x + s0.G.dx * tau, 1e-7) << it->s.t;
    EXPECT_NEAR(it->s.G.y, s0.G.y + s0.G.dy * tau - 0.5 * p.biped.gravity * tau * tau, 1e-7)
        << it->s.t;
    EXPECT_NEAR(it->s.H_G, s0.H_G, 1e-7) << it->s.t;
  }
  EXPECT_GT(n, 100);
  // What the push leaves of H_G (the hip's momentum law, Ḣ_G = −10 H_G) is small.
  EXPECT_LT(std::abs(s0.H_G), 0.01);
}

TEST(ForwardJump, DistanceAgreesWithTheFlight) {
  const JumpRun& fr = forward_run();
  const Params p = config("forward.yaml");
  const FeetModel m = make_feet_model(p.biped, p.biped.foot);
  const ForwardSummary& f = *fr.r.feet->forward;
  const double t0 = fr.r.summary.takeoff, t1 = fr.r.summary.touchdown;
  // The event rows: the state at take-off (the first row at t0) and just before touchdown.
  const auto at = [&](double t) {
    return std::find_if(fr.rows.begin(), fr.rows.end(), [t](const Row& w) { return w.s.t == t; });
  };
  const auto w0 = at(t0), w1 = at(t1);
  ASSERT_NE(w0, fr.rows.end());
  ASSERT_NE(w1, fr.rows.end());
  EXPECT_NEAR(w1->s.G.x - w0->s.G.x, f.takeoff_com_velocity_x * (t1 - t0), 1e-7);
  const double toe0 = sole_point(m, q_of(*w0), toe_s(m)).x();
  const double toe1 = sole_point(m, q_of(*w1), toe_s(m)).x();
  EXPECT_NEAR(f.takeoff_toe_x, toe0, 1e-12);
  EXPECT_NEAR(f.distance, toe1 - toe0, 1e-12);
  // The toes' displacement is G's flight plus the change of the toe's place relative to G.
  EXPECT_NEAR(f.distance,
              f.takeoff_com_velocity_x * (t1 - t0) + (toe1 - w1->s.G.x) - (toe0 - w0->s.G.x), 1e-7);
}

TEST(ForwardJump, TouchdownKeepsTheAngularMomentumAboutTheToe) {
  const JumpRun& fr = forward_run();
  const Params p = config("forward.yaml");
  const FeetModel m = make_feet_model(p.biped, p.biped.foot);
  const double t1 = fr.r.summary.touchdown;
  std::vector<const Row*> at;
  for (const Row& w : fr.rows)
    if (w.s.t == t1) at.push_back(&w);
  ASSERT_GE(at.size(), 2u);
  const Row& before = *at[0];
  const Row& after = *at[1];
  EXPECT_EQ(after.phase, "foot_roll");
  const Vec2 toe = sole_point(m, q_of(after), toe_s(m));
  const double H0 = angular_momentum_about(m, q_of(before), qd_of(before), toe);
  const double H1 = angular_momentum_about(m, q_of(after), qd_of(after), toe);
  EXPECT_GT(std::abs(H0), 1.0);  // the impact has something to keep
  EXPECT_NEAR(H1, H0, 1e-9 * std::abs(H0));
  // No net horizontal impulse (the hip keeps ẋ_G, as the paper's I_Rx = 0): its ratio is 0.
  EXPECT_NEAR(after.s.G.dx, before.s.G.dx, 1e-9);
}

TEST(ForwardJump, PowerBalanceAndTheGroundForcesDoNoWork) {
  const JumpRun& fr = forward_run();
  const Params p = config("forward.yaml");
  const FeetModel m = make_feet_model(p.biped, p.biped.foot);
  EXPECT_LT(fr.r.summary.power_balance_max_rel_residual, 1e-6);
  // Where the feet are on the ground their contact points are at rest: R_x v_x = 0 (no slip).
  double max_power = 0.0;
  int n = 0;
  for (const Row& w : fr.rows) {
    if (in_flight(w) || w.s.R_y == 0.0) continue;
    const Jac2x6 J = sole_jacobian(m, q_of(w), toe_s(m));
    const Vec2 v = J * qd_of(w);
    max_power = std::max(max_power, std::abs(w.s.R_x * v.x()));
    ++n;
  }
  EXPECT_GT(n, 100);
  EXPECT_LT(max_power, 1e-3);
}

TEST(ForwardJump, SlipsJustAboveTheRatioAndNotBelow) {
  const Params base = config("forward.yaml");
  const double peak = forward_run().r.feet->forward->peak_friction_ratio;
  Params p = base;
  p.control.forward.friction = peak * (1 + 1e-9);
  const Result ok = simulate_feet(p);
  EXPECT_EQ(ok.status, Status::ok) << ok.message;
  EXPECT_EQ(ok.feet->forward->distance, forward_run().r.feet->forward->distance);
  p.control.forward.friction = peak * (1 - 1e-9);
  const Result slip = simulate_feet(p);
  ASSERT_EQ(slip.status, Status::slip);
  EXPECT_NE(slip.message.find("landing.friction"), std::string::npos) << slip.message;
  EXPECT_NE(slip.message.find("control.forward.acceleration"), std::string::npos);
  EXPECT_NE(slip.message.find("t = "), std::string::npos);
  // It stops where the ratio first comes within 1e-9 of the peak: at its time or before (the
  // landing's ratio is limited to 0.2, which it may reach more than once).
  EXPECT_LE(slip.summary.end, forward_run().r.feet->forward->peak_friction_ratio_t);
  EXPECT_GT(slip.summary.end, event_time(slip, "thrust_start"));
  // The thrust's ratio is a/g: a friction just below it slips at the thrust's start, just above it
  // gets through the thrust (the heel rise's ratio, the posture's, is larger: it slips there).
  const double ratio = base.control.forward.acceleration / base.biped.gravity;
  p.control.forward.friction = ratio * (1 - 1e-6);
  const Result early = simulate_feet(p);
  ASSERT_EQ(early.status, Status::slip);
  EXPECT_NE(early.message.find("phase thrust"), std::string::npos) << early.message;
  p.control.forward.friction = ratio * (1 + 1e-6);
  const Result later = simulate_feet(p);
  EXPECT_EQ(later.message.find("phase thrust"), std::string::npos) << later.message;
  EXPECT_GT(later.summary.end, early.summary.end + 0.05) << later.message;
  EXPECT_NEAR(early.summary.end, early.summary.thrust_start, 1e-3);
}

TEST(ForwardJump, DistanceConvergesAsRtolTightens) {
  auto distance = [](double rtol) {
    Params p = config("forward.yaml");
    p.sim.rtol = rtol;
    p.sim.atol = rtol * 1e-2;
    const Result r = simulate_feet(p);
    EXPECT_EQ(r.status, Status::ok) << rtol << ": " << r.message;
    return r.feet->forward->distance;
  };
  const double d6 = distance(1e-6), d8 = distance(1e-8), d10 = distance(1e-10);
  EXPECT_LT(std::abs(d8 - d10), std::abs(d6 - d10));
  EXPECT_LT(std::abs(d8 - d10), 1e-6);
}

TEST(ForwardJump, PointFootedForwardJumpIsAConfigError) {
  Params p = config("paper.yaml");
  p.control.forward.acceleration = 1.0;
  try {
    check_params(p);
    FAIL() << "no error";
  } catch (const InvalidParams& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("control.forward.acceleration = 1"), std::string::npos) << what;
    EXPECT_NE(what.find("needs feet"), std::string::npos) << what;
  }
  p.control.forward.acceleration = 0.0;
  EXPECT_NO_THROW(check_params(p));
}

}  // namespace
}  // namespace jumpsim
