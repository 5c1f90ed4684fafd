// End-to-end: a sweep of forward jumps (configs/forward.yaml, docs/forward.md) has the forward
// columns, each row holds what the single run's summary.json reports (a slip row what it reached),
// its shards merge and an interrupted run resumes to the same bytes; a sweep of vertical jumps
// (the paper's, the jump with feet's) keeps the header without them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cmd_helpers.hpp"
#include "metrics.hpp"
#include "results_csv.hpp"

namespace {

using namespace jumpsim::testing::cmd;
using jumpsim::testing::slurp;

std::string forward_config() { return jumpsim::testing::source_path("configs/forward.yaml"); }

// The header's fields and each row as name -> field.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

Csv read_results(const fs::path& file) {
  std::istringstream in(slurp(file));
  Csv c;
  std::string rec;
  if (!jumpsim::read_csv_record(in, rec)) return c;
  c.header = jumpsim::parse_csv_record(rec);
  while (jumpsim::read_csv_record(in, rec)) {
    if (rec.empty()) continue;
    const auto f = jumpsim::parse_csv_record(rec);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < f.size() && i < c.header.size(); ++i) row[c.header[i]] = f[i];
    c.rows.push_back(row);
  }
  return c;
}

// The header a sweep over `axes` has: the axes, status, the metrics (the forward jump's too when
// `forward`), message.
std::vector<std::string> expected_header(const std::vector<std::string>& axes, bool forward) {
  std::vector<std::string> h = axes;
  h.push_back("status");
  for (const jumpsim::Metric& m : jumpsim::metrics()) h.push_back(m.name);
  if (forward)
    for (const jumpsim::Metric& m : jumpsim::forward_metrics()) h.push_back(m.name);
  h.push_back("message");
  return h;
}

// A CSV cell as a number (NaN when empty).
double cell(const std::map<std::string, std::string>& row, const std::string& name) {
  const auto it = row.find(name);
  EXPECT_NE(it, row.end()) << name;
  return it == row.end() || it->second.empty() ? NAN : std::stod(it->second);
}

// summary.json's jump.NAME (NaN when null or absent).
double jump_value(const nlohmann::json& summary, const std::string& name) {
  const auto& j = summary.at("jump");
  return j.contains(name) && j[name].is_number() ? j[name].get<double>() : NAN;
}

// The single run of `sets` (" --set KEY=VALUE ..."): its summary.json.
nlohmann::json single_run(const std::string& sets, const std::string& name) {
  const fs::path d = fresh_dir("fwd_run_" + name);
  const CmdResult r =
      run_cmd("run " + forward_config() + sets + " --quiet --no-timeseries --out " + d.string());
  EXPECT_TRUE(r.rc == 0 || r.rc == 3) << r.out;  // 3: a failed jump (slip), still summarised
  return nlohmann::json::parse(slurp(d / "summary.json"));
}

const std::vector<std::string> kForwardColumns = {"distance_m", "takeoff_com_velocity_x_mps",
                                                  "takeoff_angle_rad", "peak_friction_ratio"};

// Each forward cell and the CoM rise of `row` equal the summary's (NaN: both empty).
void expect_row_is_the_run(const std::map<std::string, std::string>& row,
                           const nlohmann::json& summary, const std::string& what) {
  for (const std::string& c : kForwardColumns) {
    const double a = cell(row, c), b = jump_value(summary, c);
    if (std::isnan(b))
      EXPECT_TRUE(std::isnan(a)) << what << ": " << c << " = " << a;
    else
      EXPECT_EQ(a, b) << what << ": " << c;
  }
  EXPECT_EQ(cell(row, "max_com_rise_m"), jump_value(summary, "max_com_rise_m")) << what;
  EXPECT_EQ(row.at("status"), summary.at("status").get<std::string>()) << what;
}

TEST(CmdSweepForward, EachRowHoldsTheSingleRunsForwardSummary) {
  const fs::path d = fresh_dir("fwd_sweep");
  const CmdResult r = run_cmd("sweep " + forward_config() +
                              " --grid control.forward.acceleration=0,1.5 --grid "
                              "control.thrust_torque=250,300 -q -j 2 --out " +
                              d.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  const Csv c = read_results(d / "results.csv");
  EXPECT_EQ(c.header,
            expected_header({"control.forward.acceleration", "control.thrust_torque"}, true));
  ASSERT_EQ(c.rows.size(), 4u);
  for (const auto& row : c.rows) {
    const std::string a = row.at("control.forward.acceleration"),
                      g = row.at("control.thrust_torque");
    const nlohmann::json s =
        single_run(" --set control.forward.acceleration=" + a + " --set control.thrust_torque=" + g,
                   a + "_" + g);
    expect_row_is_the_run(row, s, "a = " + a + ", Γbp = " + g);
    if (a == "0") {  // the jump with feet: no forward values
      EXPECT_TRUE(std::isnan(cell(row, "distance_m")));
    } else {
      EXPECT_EQ(row.at("status"), "ok");
      EXPECT_GT(cell(row, "distance_m"), 0);
    }
  }
}

TEST(CmdSweepForward, ASlipRowKeepsWhatTheRunReached) {
  // μ = 0.15: a = 1.5 slips in the thrust (a/g = 0.153: no take-off), a = 1 at the landing (its
  // ratio 0.158 there: after the touchdown, so with a distance).
  const fs::path d = fresh_dir("fwd_slip");
  const CmdResult r = run_cmd("sweep " + forward_config() +
                              " --grid control.forward.acceleration=1,1.5 --set "
                              "landing.friction=0.15 -q -j 2 --out " +
                              d.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  const Csv c = read_results(d / "results.csv");
  ASSERT_EQ(c.rows.size(), 2u);
  for (const auto& row : c.rows) {
    const std::string a = row.at("control.forward.acceleration");
    EXPECT_EQ(row.at("status"), "slip") << a;
    expect_row_is_the_run(
        row,
        single_run(" --set landing.friction=0.15 --set control.forward.acceleration=" + a,
                   "slip_" + a),
        "a = " + a);
    EXPECT_GT(cell(row, "peak_friction_ratio"), 0.15) << a;
    EXPECT_NE(row.at("message").find("landing.friction"), std::string::npos);
  }
  EXPECT_GT(cell(c.rows[0], "distance_m"), 0);             // a = 1: landed, then slipped
  EXPECT_TRUE(std::isnan(cell(c.rows[1], "distance_m")));  // a = 1.5: never took off
}

TEST(CmdSweepForward, ShardsMergeAndAResumedRunGiveTheSameBytes) {
  const std::string grid =
      " --grid control.thrust_torque=250:350:50 --grid control.forward.acceleration=0.5,1.5 -q";
  const fs::path full = fresh_dir("fwd_full"), shards = fresh_dir("fwd_shards"),
                 re = fresh_dir("fwd_resume");
  ASSERT_EQ(run_cmd("sweep " + forward_config() + grid + " -j 2 --out " + full.string()).rc, 0);
  for (int k = 0; k < 2; ++k)
    ASSERT_EQ(run_cmd("sweep " + forward_config() + grid + " -j 1 --shard " + std::to_string(k) +
                      "/2 --out " + shards.string())
                  .rc,
              0);
  const std::string shard0 = slurp(shards / "results.shard-0-of-2.csv"),
                    whole = slurp(full / "results.csv");
  EXPECT_EQ(shard0.substr(0, shard0.find('\n') + 1),
            "index," + whole.substr(0, whole.find('\n') + 1));
  const CmdResult m = run_cmd("merge --quiet " + shards.string());
  ASSERT_EQ(m.rc, 0) << m.out;
  EXPECT_EQ(slurp(shards / "results.csv"), slurp(full / "results.csv"));
  // Stopped after 2 of 6 rows, then --resume: the uninterrupted bytes.
  const std::string cmd = "sweep " + forward_config() + grid + " -j 1 --out " + re.string();
  const CmdResult stopped =
      sh(std::string("JUMPSIM_TEST_INTERRUPT=rows:2 ") + JUMPSIM_BIN + " " + cmd);
  ASSERT_EQ(stopped.rc, 130) << stopped.out;
  const CmdResult resumed = run_cmd(cmd + " --resume");
  ASSERT_EQ(resumed.rc, 0) << resumed.out;
  EXPECT_EQ(slurp(re / "results.csv"), slurp(full / "results.csv"));
}

TEST(CmdSweepForward, VerticalSweepsKeepTheirHeader) {
  // The paper's sweep, and the paper's biped over an acceleration of 0 only: no forward columns.
  for (const std::string& grid : {std::string("--grid control.thrust_torque=300"),
                                  std::string("--grid control.forward.acceleration=0")}) {
    const fs::path d = fresh_dir("paper_header");
    ASSERT_EQ(run_cmd("sweep " + config() + " " + grid + " --set simulation.t_end=1.2 -q --out " +
                      d.string())
                  .rc,
              0);
    const Csv c = read_results(d / "results.csv");
    const std::string axis = grid.substr(7, grid.find('=') - 7);
    EXPECT_EQ(c.header, expected_header({axis}, false)) << grid;
    EXPECT_EQ(c.header.back(), "message");
    EXPECT_EQ(c.header[c.header.size() - 2], "landing_max_penetration_m");
    const std::string text = slurp(d / "results.csv");
    EXPECT_EQ(text.substr(0, text.find('\n') + 1), jumpsim::results_header({axis}, false));
  }
  // The jump with feet (a = 0): the vertical header too.
  const fs::path f = fresh_dir("feet_header");
  ASSERT_EQ(run_cmd("sweep " + jumpsim::testing::source_path("configs/feet.yaml") +
                    " --grid control.ankle.thrust_torque=120 -q --out " + f.string())
                .rc,
            0);
  EXPECT_EQ(read_results(f / "results.csv").header,
            expected_header({"control.ankle.thrust_torque"}, false));
}

}  // namespace
