// End-to-end: `jumpsim solve` reaches its target and writes solve.json; bad targets are usage
// errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cmd_helpers.hpp"

namespace {

using namespace jumpsim::testing::cmd;
using jumpsim::testing::slurp;

TEST(CmdSolve, BadTargetsAreUsageErrors) {
  CmdResult r = run_cmd("solve " + config() + " --target nosuch=1 --vary control.thrust_torque");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("unknown metric"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max_com_rise_m"), std::string::npos) << r.out;
  r = run_cmd("solve " + config() + " --target max_com_rise_m=high --vary control.thrust_torque");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("'high'"), std::string::npos) << r.out;
  r = run_cmd("solve " + config() + " --target max_com_rise_m --vary control.thrust_torque");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("METRIC=VALUE"), std::string::npos) << r.out;
  r = run_cmd("solve " + config() + " --target max_com_rise_m=0.1 --vary landing.contact");
  EXPECT_EQ(r.rc, 2);
  r = run_cmd("solve " + config() +
              " --target max_com_rise_m=0.1 --vary control.thrust_torque "
              "--bracket 400:300");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("lo < hi"), std::string::npos) << r.out;
}

TEST(CmdSolve, SolveReachesItsTargetAndWritesSolveJson) {
  const fs::path d = fresh_dir("solve");
  const CmdResult r = run_cmd("solve " + config() +
                              " --target max_com_rise_m=0.1 --vary "
                              "control.thrust_torque --tol 1e-6 --set simulation.t_end=1.2 --out " +
                              d.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("control.thrust_torque = "), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(d / "solve.json"));
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_NEAR(j["metric_value"].get<double>(), 0.1, 1e-6);
  EXPECT_NEAR(j["metrics_at_solution"]["max_com_rise_m"].get<double>(), 0.1, 1e-6);
  // An unreachable target: exit 3 with the reason.
  const CmdResult no =
      run_cmd("solve " + config() +
              " --target max_com_rise_m=0.1 --vary "
              "control.thrust_torque --bracket 200:250 --set simulation.t_end=1.2");
  EXPECT_EQ(no.rc, 3) << no.out;
  EXPECT_NE(no.out.find("no sign change"), std::string::npos) << no.out;
}

TEST(CmdSolve, TheForwardJumpsMetricsAreTargetsButNoPaperRunHasThem) {
  // The lean that lands the toes 0.06 m ahead (configs/forward.yaml: 0.054 m at 0.4 rad).
  const fs::path d = fresh_dir("solve_forward");
  const CmdResult r =
      run_cmd("solve " + jumpsim::testing::source_path("configs/forward.yaml") +
              " --target distance_m=0.06 --vary control.forward.lean --bracket 0.3:0.5 --out " +
              d.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(d / "solve.json"));
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_NEAR(j["metric_value"].get<double>(), 0.06, 1e-9);
  const double lean = j["value"].get<double>();
  EXPECT_GT(lean, 0.4);
  EXPECT_LT(lean, 0.5);
  // The paper's biped has no distance: the metric is undefined at both ends of any bracket.
  const CmdResult no = run_cmd("solve " + config() +
                               " --target distance_m=0.1 --vary control.thrust_torque "
                               "--bracket 300:400 --set simulation.t_end=1.2");
  EXPECT_EQ(no.rc, 3) << no.out;
  EXPECT_NE(no.out.find("undefined"), std::string::npos) << no.out;
}

}  // namespace
