// The compliant landing of the biped with feet (src/sim/feet_compliant.*, docs/feet.md):
// configs/feet.yaml with landing.contact = compliant — its two force peaks in order (toe, then
// heel), reactions that never pull, the ground's work against the energy balance, convergence to
// the rigid landing as the ground stiffens; the unilateral landing (a reaction at 0 ends the run)
// and the landings the forward jump refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "config.hpp"
#include "feet_compliant.hpp"
#include "feet_jump.hpp"
#include "params_check.hpp"
#include "simulation.hpp"
#include "test_helpers.hpp"

namespace jumpsim {
namespace {

Params compliant_params() {
  Params p = load_config_file(jumpsim::testing::source_path("configs/feet.yaml"));
  p.sim.contact = ContactModel::compliant;
  return p;
}

struct Row {
  Sample s;
  FeetColumns f;
};

struct CompliantRun {
  Result r;
  std::vector<Row> rows;
};

CompliantRun run_with_rows(const Params& p) {
  CompliantRun out;
  out.r = simulate_feet(p, [&out](const Sample& s, const FeetColumns& f) {
    out.rows.push_back({s, f});
  });
  return out;
}

const CompliantRun& default_run() {
  static const CompliantRun run = run_with_rows(compliant_params());
  return run;
}

double event_time(const Result& r, const std::string& name) {
  for (const Event& e : r.events)
    if (e.name == name) return e.t;
  return NAN;
}

TEST(FeetCompliant, LandsToeThenHeelWithTwoPeaksInOrder) {
  const Result& r = default_run().r;
  ASSERT_EQ(r.status, Status::ok) << r.message;
  ASSERT_TRUE(r.feet && r.feet->compliant);
  const FeetCompliantSummary& C = *r.feet->compliant;
  const double td = event_time(r, "touchdown_toe"), hs = event_time(r, "heel_strike");
  ASSERT_TRUE(std::isfinite(td) && std::isfinite(hs));
  EXPECT_GT(hs, td);
  EXPECT_DOUBLE_EQ(r.feet->heel_strike, hs);
  // No impact: W has no (26) term, the rigid impulses are not there.
  EXPECT_EQ(r.summary.W_impact, 0.0);
  EXPECT_TRUE(std::isnan(r.feet->I_first));
  EXPECT_TRUE(std::isnan(r.feet->I_second));
  // The forefoot's peak inside the roll (not at its end), the heel's after the heel strike.
  EXPECT_GT(C.peak_first_t, 0.0);
  EXPECT_LT(C.peak_first_t, 0.9 * (hs - td));
  EXPECT_GT(C.peak_second_t, hs - td);
  EXPECT_GT(C.peak_first, 0.0);
  EXPECT_GT(C.peak_second, C.peak_first);
  // The compliant ground's markers: the toe's first compression ends in the roll, the heel's after
  // the heel strike; the first is the landing section's transient end.
  const double mt = event_time(r, "max_penetration_toe"),
               mh = event_time(r, "max_penetration_heel");
  EXPECT_GT(mt, td);
  EXPECT_LT(mt, hs);
  EXPECT_GT(mh, hs);
  EXPECT_DOUBLE_EQ(r.summary.landing.transient_end, mt);
  // Each sole point sank, and its deepest is the landing section's.
  EXPECT_GT(C.max_penetration_toe, 0.0);
  EXPECT_GT(C.max_penetration_heel, 0.0);
  EXPECT_DOUBLE_EQ(r.summary.landing.max_penetration,
                   std::max(C.max_penetration_toe, C.max_penetration_heel));
  EXPECT_DOUBLE_EQ(r.summary.landing.peak_force, C.peak_second);
  // The peaks are maxima: no sample's total vertical force exceeds them (1e-9 relative).
  for (const Row& row : default_run().rows) {
    if (row.s.t < td) continue;
    const double F = row.f.R_y_heel + row.f.R_y_toe;
    EXPECT_LE(F, (row.s.t < hs ? C.peak_first : C.peak_second) * (1 + 1e-9)) << row.s.t;
  }
  // It ends standing: the trunk upright, the weight on the ground.
  const Sample& end = r.events.back().after;
  EXPECT_LT(std::abs(end.q[2]), 0.05);
  EXPECT_NEAR(end.R_y, r.summary.R_y_initial, 0.05 * r.summary.R_y_initial);
}

TEST(FeetCompliant, ReactionsNeverPull) {
  const CompliantRun& run = default_run();
  const double td = event_time(run.r, "touchdown_toe");
  int loaded_both = 0;
  for (const Row& row : run.rows) {
    if (row.s.t <= td) continue;
    EXPECT_GE(row.f.R_y_heel, 0.0) << row.s.t;
    EXPECT_GE(row.f.R_y_toe, 0.0) << row.s.t;
    // The force is the point's own penetration's: none out of the ground.
    if (row.f.R_y_heel > 0 && row.f.R_y_toe > 0) ++loaded_both;
    EXPECT_EQ(row.s.phase, Phase::landing);
  }
  EXPECT_GT(loaded_both, 0);
  EXPECT_EQ(run.r.summary.R_y_min_after_touchdown >= 0.0, true);
  EXPECT_TRUE(run.r.warnings.empty()) << run.r.warnings.front();
}

// d(T + V + V_s)/dt = the joints' power + the ground's (checked at every step by the summary's
// residual), and over the landing: Δ(T + V + V_s) = ∫ joints' power dt + the ground's work, whose
// sign is that of a damper (the ground takes energy: what it took is its dissipation).
TEST(FeetCompliant, KeepsTheEnergyBalance) {
  // The landing's transients (to 1.2 s: the heel strike at 1.089 s, the second peak at 1.104 s),
  // sampled at 100 kHz for the trapezoidal rule on the joints' power (at 20 kHz it is 1.1 % off
  // the ground's work, at 100 kHz 0.08 %: the stiff knee law's transients).
  Params p = compliant_params();
  p.sim.t_end = 1.2;
  p.sim.sample_rate = 1e5;
  const CompliantRun run = run_with_rows(p);
  ASSERT_EQ(run.r.status, Status::ok) << run.r.message;
  const FeetCompliantSummary& C = *run.r.feet->compliant;
  EXPECT_LT(run.r.summary.power_balance_max_rel_residual, 1e-6);
  EXPECT_LT(C.ground_work, 0.0);
  EXPECT_GT(C.ground_dissipation, 0.0);
  EXPECT_NEAR(C.ground_dissipation, -C.ground_work - C.ground_elastic_end, 1e-12);
  const double td = event_time(run.r, "touchdown_toe");
  const Row* first = nullptr;
  const Row* prev = nullptr;
  double joints = 0.0;
  for (const Row& row : run.rows) {
    if (row.s.t < td) continue;
    if (prev && row.s.t > prev->s.t) {
      const double P0 = prev->f.P_a + prev->s.P_b + prev->s.P_c;
      const double P1 = row.f.P_a + row.s.P_b + row.s.P_c;
      joints += 0.5 * (P0 + P1) * (row.s.t - prev->s.t);
    }
    if (!first) first = &row;
    prev = &row;
  }
  ASSERT_TRUE(first && prev);
  auto E = [](const Row& w) { return w.s.T + w.s.V + w.s.V_s; };
  // The rows start at the first sample after touchdown: the ground's work before it is its
  // share of that first interval, under 1e-3 of the whole.
  const double dE = E(*prev) - E(*first);
  EXPECT_NEAR(dE - joints, C.ground_work, 2e-3 * std::abs(C.ground_work));
}

// As the ground stiffens (k a decade apart, the damping scaled as k^(1/(2n)) to keep the
// contact's damping ratio, docs/landing.md), the landing tends to the rigid one: the touchdown's
// impulse to the rigid impact's, and the state in the roll (before the laws after the heel strike,
// which differ) to the rigid run's.
TEST(FeetCompliant, ConvergesToTheRigidLandingAsTheGroundStiffens) {
  Params rigid = load_config_file(jumpsim::testing::source_path("configs/feet.yaml"));
  rigid.sim.t_end = 1.075;  // the roll: touchdown at 1.047 s, heel strike at 1.089 s
  const CompliantRun R = run_with_rows(rigid);
  ASSERT_EQ(R.r.status, Status::no_touchdown);  // t_end in the roll
  const double I_rigid = R.r.feet->I_first;
  std::vector<double> dI, dq;
  for (const double k : {8.66e7, 8.66e8, 8.66e9}) {
    Params p = rigid;
    p.sim.contact = ContactModel::compliant;
    p.sim.ground.stiffness = k;
    p.sim.ground.damping = 2.0 * std::cbrt(k / 8.66e5);
    const CompliantRun c = run_with_rows(p);
    ASSERT_EQ(c.r.status, Status::no_touchdown) << k;
    ASSERT_FALSE(c.rows.empty());
    dI.push_back(std::abs(c.r.feet->compliant->impulse_first - I_rigid) / I_rigid);
    // The last common row (the same times: the runs are the same up to touchdown).
    const Row& a = c.rows.back();
    const Row* b = nullptr;
    for (const Row& row : R.rows)
      if (row.s.t == a.s.t) b = &row;
    ASSERT_NE(b, nullptr);
    double e = std::abs(a.f.beta - b->f.beta);
    for (int i = 0; i < 5; ++i) e = std::max(e, std::abs(a.s.q[i] - b->s.q[i]));
    dq.push_back(e);
  }
  for (std::size_t i = 1; i < dI.size(); ++i) {
    EXPECT_LT(dI[i], dI[i - 1]) << i;
    EXPECT_LT(dq[i], dq[i - 1]) << i;
  }
  EXPECT_LT(dI.back(), 0.1);
  EXPECT_LT(dq.back(), 1e-3);
}

TEST(FeetCompliant, TheRigidLandingsOutputsDoNotHaveItsFields) {
  const Result r =
      simulate_feet(load_config_file(jumpsim::testing::source_path("configs/feet.yaml")));
  ASSERT_TRUE(r.feet.has_value());
  EXPECT_FALSE(r.feet->compliant.has_value());
}

// landing.contact = unilateral with feet: the rigid landing whose reactions are watched after
// touchdown; the first to reach 0 ends the run (foot_lift). configs/feet.yaml's stiff knee law
// pulls the toe's below 0 at the touchdown's first instant (docs/feet.md), so the run ends there;
// the bilateral run goes on holding that foot down.
TEST(FeetCompliant, OnTheUnilateralGroundAReactionAtZeroIsAFootLift) {
  Params p = compliant_params();
  p.sim.contact = ContactModel::unilateral;
  const Result r = simulate_feet(p);
  EXPECT_EQ(r.status, Status::foot_lift);
  EXPECT_DOUBLE_EQ(r.summary.end, r.summary.touchdown);
  EXPECT_GT(r.feet->I_first, 0.0);
  p.sim.contact = ContactModel::bilateral;
  const Result b = simulate_feet(p);
  EXPECT_EQ(b.status, Status::ok);
  EXPECT_LT(b.summary.R_y_min_after_touchdown, 0.0);
  // With no ankle push the toe's reaction stays positive through the roll, to the heel strike;
  // there the knee law's answer to the impact (docs/feet.md) pulls the heel's below 0 at once.
  p.sim.contact = ContactModel::unilateral;
  p.control.ankle.thrust_torque = 0.0;
  const Result h = simulate_feet(p);
  EXPECT_EQ(h.status, Status::foot_lift);
  EXPECT_DOUBLE_EQ(h.summary.end, h.feet->heel_strike);
  EXPECT_NE(h.message.find("heel"), std::string::npos) << h.message;
}

TEST(FeetCompliant, TheForwardJumpTakesTheBilateralLandingOnly) {
  Params f = load_config_file(jumpsim::testing::source_path("configs/forward.yaml"));
  EXPECT_NO_THROW(check_params(f));
  for (const ContactModel c : {ContactModel::compliant, ContactModel::unilateral}) {
    f.sim.contact = c;
    EXPECT_THROW(check_params(f), InvalidParams);
  }
  EXPECT_NO_THROW(check_params(compliant_params()));
}

}  // namespace
}  // namespace jumpsim
