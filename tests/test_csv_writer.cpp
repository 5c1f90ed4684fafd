// The CSV number writer (write_number) and the time-series / event rows built on it: byte for byte
// fmt's "{}" (shortest round trip), every number reads back as the same double.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "csv_writer.hpp"

namespace jumpsim {
namespace {

std::string written(double v) {
  char buf[kNumberScratchChars];
  char* end = write_number(buf, v);
  EXPECT_LE(static_cast<std::size_t>(end - buf), kMaxNumberChars) << fmt::format("{}", v);
  return std::string(buf, end);
}

// What the writer must print: fmt's shortest round trip, with 0 for −0 and "nan" for every NaN.
std::string reference(double v) {
  if (v == 0.0) return "0";
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

::testing::AssertionResult exact(double v) {
  const std::string s = written(v);
  if (s != reference(v))
    return ::testing::AssertionFailure()
           << std::bit_cast<std::uint64_t>(v) << ": wrote " << s << ", fmt " << reference(v);
  if (std::isfinite(v)) {
    char* end = nullptr;
    const double back = std::strtod(s.c_str(), &end);
    if (*end != '\0' ||
        std::bit_cast<std::uint64_t>(back) != std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v))
      return ::testing::AssertionFailure() << s << " does not read back as " << v;
  }
  return ::testing::AssertionSuccess();
}

TEST(CsvNumber, ZerosAreWrittenAsPlainZero) {
  EXPECT_EQ(written(0.0), "0");
  EXPECT_EQ(written(-0.0), "0");
}

TEST(CsvNumber, NonFiniteValues) {
  EXPECT_EQ(written(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(written(-std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(written(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(written(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(CsvNumber, TypicalValuesLookAsBefore) {
  EXPECT_EQ(written(0.001), "0.001");
  EXPECT_EQ(written(-12), "-12");
  EXPECT_EQ(written(735.75), "735.75");
  EXPECT_EQ(written(3.141592653589793), "3.141592653589793");
  EXPECT_EQ(written(1e-5), "1e-05");
  EXPECT_EQ(written(0.0001), "0.0001");
  EXPECT_EQ(written(-8.574647791572317e-17), "-8.574647791572317e-17");
  EXPECT_EQ(written(1e16), "1e+16");
  EXPECT_EQ(written(1234567890123456.0), "1234567890123456");
  EXPECT_EQ(written(1e100), "1e+100");
  EXPECT_EQ(written(2.5e-300), "2.5e-300");
}

TEST(CsvNumber, ExtremesAndSubnormals) {
  for (double v : {DBL_MAX, DBL_MIN, std::numeric_limits<double>::denorm_min(), DBL_EPSILON,
                   std::nextafter(DBL_MIN, 0.0), std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0),
                   -1.2345678901234567e-308, 5e-324, 9007199254740993.0, 9007199254740992.0}) {
    EXPECT_TRUE(exact(v));
    EXPECT_TRUE(exact(-v));
  }
  EXPECT_EQ(written(-DBL_MAX).size(), std::string("-1.7976931348623157e+308").size());
}

TEST(CsvNumber, IntegersAndPowersOfTenAroundEveryLayoutSwitch) {
  for (int e = -330; e <= 310; ++e)
    for (double m : {1.0, 9.0, 9.5, 1.5, 1.25, 9.999999999999998, 1.0000000000000002}) {
      const double v = m * std::pow(10.0, e);
      if (!std::isfinite(v) || v == 0.0) continue;
      ASSERT_TRUE(exact(v));
      ASSERT_TRUE(exact(std::nextafter(v, 0.0)));
      ASSERT_TRUE(exact(std::nextafter(v, HUGE_VAL)));
      ASSERT_TRUE(exact(-v));
    }
  for (std::int64_t i = -100000; i <= 100000; ++i) ASSERT_TRUE(exact(static_cast<double>(i)));
  for (std::uint64_t p = 1; p < (1ull << 63) / 10; p *= 10)
    for (std::uint64_t d : {p - 1, p, p + 1, 2 * p, 10 * p - 1})
      ASSERT_TRUE(exact(static_cast<double>(d)));
}

TEST(CsvNumber, RandomBitPatternsMatchFmtAndReadBackExactly) {
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 1000000; ++i) {
    const double v = std::bit_cast<double>(rng());
    ASSERT_TRUE(exact(v));
  }
}

TEST(CsvNumber, RandomShortDecimalsMatchFmt) {
  // Values with few significant digits (trailing zeros removed by the shortest form) at every
  // scale: the fixed and exponent layouts with every position of the decimal point.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> digits(1, 17), exponent(-25, 25);
  for (int i = 0; i < 300000; ++i) {
    const int n = digits(rng);
    const std::uint64_t m = rng() % static_cast<std::uint64_t>(std::pow(10.0, n));
    const double v = std::strtod(fmt::format("{}e{}", m, exponent(rng)).c_str(), nullptr);
    ASSERT_TRUE(exact(v));
    ASSERT_TRUE(exact(-v));
  }
}

// A sample whose every field is a different, awkward number.
Sample awkward_sample(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-20, 20);
  auto next = [&]() {
    switch (rng() % 6) {
      case 0:
        return 0.0;
      case 1:
        return -0.0;
      case 2:
        return static_cast<double>(static_cast<int>(rng() % 2000) - 1000);
      default:
        return u(rng) * std::pow(10.0, e(rng));
    }
  };
  Sample s;
  s.t = static_cast<double>(rng() % 1800) / 1000.0;
  s.phase = static_cast<Phase>(rng() % 5);
  for (int i = 0; i < 5; ++i) s.q[i] = next(), s.qd[i] = next();
  for (double* f : {&s.phi_b,       &s.phi_c,   &s.dphi_b,   &s.dphi_c,   &s.G.x,
                    &s.G.y,         &s.G.dx,    &s.G.dy,     &s.com_rise, &s.foot_rise,
                    &s.Gamma_b,     &s.Gamma_c, &s.Gamma_bs, &s.Gamma_cs, &s.Gamma_b_act,
                    &s.Gamma_c_act, &s.R_x,     &s.R_y,      &s.T,        &s.V,
                    &s.V_s,         &s.W,       &s.P_b,      &s.P_c,      &s.H_G})
    *f = next();
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

TEST(CsvTimeseries, EveryFieldUnderItsHeaderReadsBackExactly) {
  std::string h = timeseries_header();
  ASSERT_EQ(h.back(), '\n');
  h.pop_back();
  const std::vector<std::string> names = split(h);
  ASSERT_EQ(names.size(), 37u);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 2000; ++k) {
    const Sample s = awkward_sample(rng);
    fmt::memory_buffer buf;
    append_timeseries_row(buf, s);
    const std::string row(buf.data(), buf.size());
    ASSERT_EQ(row.back(), '\n');
    const std::vector<std::string> cells = split(row.substr(0, row.size() - 1));
    ASSERT_EQ(cells.size(), names.size()) << row;
    // The same row through fmt, column by column, in the header's order.
    const double values[] = {
        s.t,         0,         s.q[0],    s.q[1],     s.q[2],     s.q[3],        s.q[4],
        s.qd[0],     s.qd[1],   s.qd[2],   s.qd[3],    s.qd[4],    s.phi_b,       s.phi_c,
        s.dphi_b,    s.dphi_c,  s.G.x,     s.G.y,      s.G.dx,     s.G.dy,        s.com_rise,
        s.foot_rise, s.Gamma_b, s.Gamma_c, s.Gamma_bs, s.Gamma_cs, s.Gamma_b_act, s.Gamma_c_act,
        s.R_x,       s.R_y,     s.T,       s.V,        s.V_s,      s.W,           s.P_b,
        s.P_c,       s.H_G};
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i == 1) {
        EXPECT_EQ(cells[i], phase_name(s.phase));
        continue;
      }
      EXPECT_EQ(cells[i], reference(values[i])) << names[i];
      EXPECT_EQ(std::strtod(cells[i].c_str(), nullptr), values[i]) << names[i];
    }
  }
}

TEST(CsvTimeseries, RowsAppendWithoutDisturbingWhatIsThere) {
  // The writer formats into reserved room at the end of the buffer and trims it: many rows into
  // one buffer (through every regrowth) equal the rows written one by one.
  std::mt19937_64 rng(11);
  fmt::memory_buffer all;
  std::string expected = "prefix,";
  all.append(expected.data(), expected.data() + expected.size());
  for (int k = 0; k < 3000; ++k) {
    const Sample s = awkward_sample(rng);
    fmt::memory_buffer one;
    append_timeseries_row(one, s);
    EXPECT_LE(one.size(), kMaxTimeseriesRowChars);
    expected.append(one.data(), one.size());
    append_timeseries_row(all, s);
  }
  EXPECT_EQ(std::string(all.data(), all.size()), expected);
}

TEST(CsvTimeseries, TheLongestPossibleRowFits) {
  Sample s;
  s.t = -DBL_MAX;
  s.phase = Phase::flight_descent;
  s.q.setConstant(-1.2345678901234567e-308);
  s.qd.setConstant(-DBL_MAX);
  for (double* f : {&s.phi_b,       &s.phi_c,   &s.dphi_b,   &s.dphi_c,   &s.G.x,
                    &s.G.y,         &s.G.dx,    &s.G.dy,     &s.com_rise, &s.foot_rise,
                    &s.Gamma_b,     &s.Gamma_c, &s.Gamma_bs, &s.Gamma_cs, &s.Gamma_b_act,
                    &s.Gamma_c_act, &s.R_x,     &s.R_y,      &s.T,        &s.V,
                    &s.V_s,         &s.W,       &s.P_b,      &s.P_c,      &s.H_G})
    *f = -1.2345678901234567e-300;
  fmt::memory_buffer buf;
  append_timeseries_row(buf, s);
  EXPECT_LE(buf.size(), kMaxTimeseriesRowChars);
  EXPECT_EQ(split(std::string(buf.data(), buf.size() - 1)).size(), 37u);
}

TEST(CsvEvents, RowsMatchTheFmtLayout) {
  std::mt19937_64 rng(5);
  std::vector<Event> events;
  for (const char* name : {"start", "takeoff", "touchdown", "end"}) {
    Event e;
    e.name = name;
    e.after = awkward_sample(rng);
    e.t = e.after.t;
    e.from = Phase::thrust;
    e.to = Phase::flight_ascent;
    events.push_back(e);
  }
  std::string expected = events_header();
  for (const Event& e : events) {
    const Sample& s = e.after;
    expected +=
        fmt::format("{},{},{},{}", e.name, reference(e.t), phase_name(e.from), phase_name(e.to));
    for (double v : {s.q[0], s.q[1], s.q[2], s.q[4], s.qd[4], s.phi_b, s.phi_c, s.G.y, s.G.dy,
                     s.com_rise, s.R_y, s.Gamma_b, s.Gamma_c, s.W})
      expected += fmt::format(",{}", reference(v));
    expected += "\n";
  }
  EXPECT_EQ(events_csv(events), expected);
}

}  // namespace
}  // namespace jumpsim
