// Tests of run_point: a point's numbers reach the run through the axes' setters, a refused value
// or failed check is an invalid_config row, a run that throws an error row; the sweep's columns
// are the forward jump's too where its base or an axis is a forward jump, and such a row holds
// the run's forward summary (a slip row those values it reached).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "config.hpp"
#include "metrics.hpp"
#include "sweep_point.hpp"
#include "test_helpers.hpp"

namespace jumpsim {
namespace {

SweepSetup torque_sweep() {
  SweepSetup s;
  s.base.sim.t_end = 1.2;  // past the touchdown (1.08 s)
  s.grid.axes = {GridAxis{"control.thrust_torque", {250, 300, -5}}};
  s.axes = {{"control.thrust_torque", [](Params& p, double v) {
               if (v < 0) throw std::invalid_argument("control.thrust_torque: below 0");
               p.control.thrust_torque = v;
             }}};
  return s;
}

TEST(SweepPoint, TheValueReachesTheRunAndItsMetricsTheRow) {
  const SweepSetup s = torque_sweep();
  CrouchCache crouches;
  const PointOutcome a = run_point(s, 0, crouches), b = run_point(s, 1, crouches);
  ASSERT_EQ(a.status, "ok") << a.message;
  ASSERT_EQ(b.status, "ok") << b.message;
  ASSERT_EQ(a.metrics.size(), metrics().size());
  Params p = s.base;
  p.control.thrust_torque = 300;
  const std::vector<double> direct = outcome_of(simulate(p)).metrics;  // the same run
  for (std::size_t i = 0; i < direct.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(b.metrics[i]), std::bit_cast<std::uint64_t>(direct[i]))
        << metrics()[i].name;
  EXPECT_NE(a.metrics[0], b.metrics[0]);  // max_com_rise_m: the torque reached the run
}

TEST(SweepPoint, ARefusedValueOrAFailedCheckIsAnInvalidConfigRow) {
  SweepSetup s = torque_sweep();
  CrouchCache crouches;
  const PointOutcome refused = run_point(s, 2, crouches);
  EXPECT_EQ(refused.status, "invalid_config");
  EXPECT_EQ(refused.message, "control.thrust_torque: below 0");
  for (double m : refused.metrics) EXPECT_TRUE(std::isnan(m));
  s.check = [](const Params&, std::size_t index) {
    if (index == 1) throw std::invalid_argument("grid point 1: no");
  };
  EXPECT_EQ(run_point(s, 1, crouches).message, "grid point 1: no");
  EXPECT_EQ(run_point(s, 0, crouches).status, "ok");
}

// A sweep over control.forward.acceleration, its setter refusing negative values.
SweepSetup acceleration_sweep(const Params& base, std::vector<double> values) {
  SweepSetup s;
  s.base = base;
  s.grid.axes = {GridAxis{"control.forward.acceleration", std::move(values)}};
  s.axes = {{"control.forward.acceleration", [](Params& p, double v) {
               if (v < 0) throw std::invalid_argument("control.forward.acceleration: below 0");
               p.control.forward.acceleration = v;
             }}};
  return s;
}

Params forward_config() {
  return load_config_file(jumpsim::testing::source_path("configs/forward.yaml"));
}

TEST(SweepPoint, TheForwardColumnsWhereTheBaseOrAnAxisIsAForwardJump) {
  const Params paper;  // a = 0
  EXPECT_FALSE(sweeps_forward_jumps(torque_sweep()));
  EXPECT_EQ(&sweep_columns(torque_sweep()), &metric_columns(false));
  EXPECT_EQ(metric_columns(false).size(), metrics().size());
  EXPECT_FALSE(sweeps_forward_jumps(acceleration_sweep(paper, {0})));
  EXPECT_FALSE(sweeps_forward_jumps(acceleration_sweep(paper, {0, -1})));  // refused: no row runs
  EXPECT_TRUE(sweeps_forward_jumps(acceleration_sweep(paper, {0, 1.5})));
  SweepSetup base_forward = torque_sweep();
  base_forward.base.control.forward.acceleration = 1.5;
  EXPECT_TRUE(sweeps_forward_jumps(base_forward));
  // Every point of a sweep whose base is a forward jump is: even one that sets a = 0.
  EXPECT_TRUE(sweeps_forward_jumps(acceleration_sweep(forward_config(), {0})));
  const MetricColumns& fw = metric_columns(true);
  ASSERT_EQ(fw.size(), metrics().size() + forward_metrics().size());
  for (std::size_t i = 0; i < fw.size(); ++i)
    EXPECT_EQ(fw[i]->name, i < metrics().size() ? metrics()[i].name
                                                : forward_metrics()[i - metrics().size()].name);
}

// The value of metric `name` in a row of `columns`.
double column(const PointOutcome& o, const MetricColumns& columns, const std::string& name) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i]->name == name) return o.metrics.at(i);
  ADD_FAILURE() << "no column " << name;
  return NAN;
}

TEST(SweepPoint, AForwardRowHoldsTheRunsForwardSummaryAndASlipRowWhatItReached) {
  SweepSetup s = acceleration_sweep(forward_config(), {0, 1.5});
  s.base.control.forward.friction = 0.152;  // below a/g = 0.1529 of the second point's thrust
  s.columns = sweep_columns(s);
  ASSERT_EQ(s.columns.size(), metrics().size() + forward_metrics().size());
  CrouchCache crouches;
  const PointOutcome vertical = run_point(s, 0, crouches), slip = run_point(s, 1, crouches);
  ASSERT_EQ(vertical.metrics.size(), s.columns.size());
  // a = 0: the jump with feet, no forward values.
  EXPECT_EQ(vertical.status, "ok") << vertical.message;
  EXPECT_TRUE(std::isnan(column(vertical, s.columns, "distance_m")));
  EXPECT_TRUE(std::isnan(column(vertical, s.columns, "peak_friction_ratio")));
  EXPECT_GT(column(vertical, s.columns, "max_com_rise_m"), 0);
  // The thrust slips: no take-off, so no distance or take-off values, but the ratio it reached.
  ASSERT_EQ(slip.status, "slip") << slip.message;
  Params p = s.base;
  p.control.forward.acceleration = 1.5;
  const Result r = simulate(p);
  ASSERT_TRUE(r.feet && r.feet->forward);
  const ForwardSummary& f = *r.feet->forward;
  EXPECT_TRUE(std::isnan(column(slip, s.columns, "distance_m")));
  EXPECT_TRUE(std::isnan(column(slip, s.columns, "takeoff_angle_rad")));
  EXPECT_EQ(column(slip, s.columns, "peak_friction_ratio"), f.peak_friction_ratio);
  EXPECT_GT(f.peak_friction_ratio, p.control.forward.friction);
  EXPECT_TRUE(std::isfinite(column(slip, s.columns, "energy_total_J")));
}

TEST(SweepPoint, AForwardRowEqualsTheSingleRunsSummary) {
  SweepSetup s = acceleration_sweep(forward_config(), {1.5});
  s.columns = sweep_columns(s);
  CrouchCache crouches;
  const PointOutcome o = run_point(s, 0, crouches);
  ASSERT_EQ(o.status, "ok") << o.message;
  const Result r = simulate(s.base);
  ASSERT_TRUE(r.feet && r.feet->forward);
  const ForwardSummary& f = *r.feet->forward;
  EXPECT_EQ(column(o, s.columns, "distance_m"), f.distance);
  EXPECT_EQ(column(o, s.columns, "takeoff_com_velocity_x_mps"), f.takeoff_com_velocity_x);
  EXPECT_EQ(column(o, s.columns, "takeoff_angle_rad"), f.takeoff_angle);
  EXPECT_EQ(column(o, s.columns, "peak_friction_ratio"), f.peak_friction_ratio);
  EXPECT_GT(f.distance, 0);  // the toes land ahead
  const std::vector<double> direct = outcome_of(r, s.columns).metrics;
  ASSERT_EQ(direct.size(), o.metrics.size());
  for (std::size_t i = 0; i < direct.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(o.metrics[i]), std::bit_cast<std::uint64_t>(direct[i]))
        << s.columns[i]->name;
}

}  // namespace
}  // namespace jumpsim
