// Sizes and durations in words, and the refusals of a job too large (cli_cost.hpp).
#include <gtest/gtest.h>

#include <string>

#include "cli_cost.hpp"
#include "config.hpp"
#include "metrics.hpp"
#include "sweep.hpp"

namespace jumpsim {
namespace {

TEST(CliCost, SizesAndDurationsReadAsWords) {
  EXPECT_EQ(bytes_text(12), "12 B");
  EXPECT_EQ(bytes_text(24253), "24.3 kB");
  EXPECT_EQ(bytes_text(7.99e9), "7.99 GB");
  EXPECT_EQ(bytes_text(6e13), "60 TB");
  EXPECT_EQ(duration_text(42.4), "42 s");
  EXPECT_EQ(duration_text(125), "2 min 5 s");
  EXPECT_EQ(duration_text(75600), "21 h 0 min");
  EXPECT_EQ(duration_text(3599.6), "1 h 0 min");
}

// The message of the ConfigError `f` throws ("" when it throws none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CliCost, AGridOverMemoryIsRefusedWithBothFiguresUnlessForced) {
  Grid g;
  g.axes = {GridAxis{"springs.k_hip", std::vector<double>(1000000)}};
  const double need = grid_memory_bytes(g);
  EXPECT_GT(need, 5e7);
  EXPECT_LT(need, 2e8);
  const std::string m = refusal([&] { refuse_grid_memory(need, 6e7, false); });
  EXPECT_NE(m.find("--grid"), std::string::npos) << m;
  EXPECT_NE(m.find(bytes_text(need)), std::string::npos) << m;
  EXPECT_NE(m.find("60 MB is available"), std::string::npos) << m;
  EXPECT_EQ(refusal([&] { refuse_grid_memory(need, 6e7, true); }), "");
  EXPECT_EQ(refusal([&] { refuse_grid_memory(need, 1e10, false); }), "");
  EXPECT_EQ(refusal([&] { refuse_grid_memory(need, std::nullopt, false); }), "");
}

TEST(CliCost, ResultsOverTheFreeDiskAreRefusedNamingTheSize) {
  Grid two_axes, one_axis;
  two_axes.axes = {GridAxis{"a", {250, 300}}, GridAxis{"b", {0, 61}}};
  one_axis.axes = {GridAxis{"a", {250, 300}}};
  const std::size_t paper = metric_columns(false).size(), forward = metric_columns(true).size();
  const double row = results_row_bytes(two_axes, false, 4, paper);
  EXPECT_GT(row, 200);  // 16 metrics, two axes, status, message
  EXPECT_LT(row, 400);
  // A sweep of forward jumps has four columns more (sweep_columns), about 17 characters each.
  EXPECT_EQ(results_row_bytes(two_axes, false, 4, forward), row + 17.0 * (forward - paper));
  EXPECT_GT(results_row_bytes(one_axis, true, 200000000, paper),
            results_row_bytes(one_axis, false, 200000000, paper) + 9);
  // Longer values, a longer row: their text is what the row holds.
  Grid long_values;
  long_values.axes = {GridAxis{"a", {250.125, 300.0625}}, GridAxis{"b", {0.015625, 61.5}}};
  EXPECT_EQ(results_row_bytes(long_values, false, 4, paper),
            row + 9);  // 4.5 more characters an axis
  const std::string m = refusal(
      [&] { refuse_results_disk("results.csv", 6e10, 200000000, 300, 1e9, "out/big", false); });
  EXPECT_NE(m.find("out/big"), std::string::npos) << m;
  EXPECT_NE(m.find("60 GB"), std::string::npos) << m;
  EXPECT_NE(m.find("200000000 points"), std::string::npos) << m;
  EXPECT_NE(m.find("1 GB is free"), std::string::npos) << m;
  EXPECT_EQ(refusal([&] { refuse_results_disk("r", 6e10, 1, 1, 1e9, "d", true); }), "");
  EXPECT_EQ(refusal([&] { refuse_results_disk("r", 6e10, 1, 1, 1e11, "d", false); }), "");
}

TEST(CliCost, ATimeseriesOverOneGigabyteIsRefusedUnlessForced) {
  // configs/paper.yaml, 1000 Hz, 1.8 s: 1801 rows of 37 numbers, ≈ 1 MB (1 009 970 bytes measured).
  EXPECT_NEAR(timeseries_bytes(1000, 1.8, 37), 1009970, 0.05 * 1009970);
  const double big = timeseries_bytes(1e7, 1.8, 37);
  const std::string m = refusal([&] {
    refuse_timeseries({"c.yaml", "simulation.sample_rate", "1e7"}, big, 1e7, 1.8, false);
  });
  EXPECT_NE(m.find("c.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("simulation.sample_rate"), std::string::npos) << m;
  EXPECT_NE(m.find(bytes_text(big)), std::string::npos) << m;
  EXPECT_NE(m.find("--force"), std::string::npos) << m;
  EXPECT_EQ(refusal([&] {
              refuse_timeseries({"c.yaml", "simulation.sample_rate", "1e7"}, big, 1e7, 1.8, true);
            }),
            "");
  EXPECT_EQ(
      refusal([&] {
        refuse_timeseries({"c.yaml", "simulation.sample_rate", "1e7"}, 9.9e8, 1e6, 1.8, false);
      }),
      "");
}

}  // namespace
}  // namespace jumpsim
