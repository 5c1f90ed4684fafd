// Cost of writing timeseries.csv, piece by piece, on the 1809 samples of the paper's jump
// (configs/paper.yaml):
//   BM_format_rows            append_timeseries_row, shortest round trip (--round-trip): the rows
//                             as written (ns/row, bytes/s)
//   BM_format_rows_g12        append_timeseries_row, 12 significant digits (the default): 8
//                             numbers at a time where the CPU has AVX-512
//   BM_format_rows_g12_scalar the same rows one number at a time (the writer without AVX-512)
//   BM_format_rows_fmt_compile the former writer (fmt::format_to(FMT_COMPILE(",{}")) per column
//                             through a table of getters), kept here as the reference
//   BM_format_numbers_fmt     fmt::format_to_n("{}") per number, no row logic
//   BM_dragonbox_only         fmt's dragonbox::to_decimal alone per nonzero number: the floor of
//                             any shortest round-trip writer
//   BM_write_number           write_number per nonzero number (dragonbox + digits + layout)
//   BM_write_number_g12       write_number_g12 per nonzero number (scaling + digits + layout)
//   BM_write_file/{0,1}       a 1 MB file through AtomicFile: write + rename with (1) or without
//                             (0) the fsync (kernel CPU: page cache copy, writeback, metadata)
//   BM_jump_sink/{0,1,2,3}    one whole jump with no sink (0), a sink that only counts (1), and
//                             the formatting sink of `jumpsim run` minus the file (2: default,
//                             12 digits; 3: --round-trip)
// CPU time is process CPU (user + system), which is what `perf stat -e task-clock` counts.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <fmt/compile.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "atomic_file.hpp"
#include "config.hpp"
#include "csv_writer.hpp"
#include "simulation.hpp"

namespace {

using namespace jumpsim;

Params paper() { return load_config_file(std::string(JUMPSIM_SOURCE_DIR) + "/configs/paper.yaml"); }

const std::vector<Sample>& paper_samples() {
  static const std::vector<Sample> samples = [] {
    std::vector<Sample> v;
    simulate(paper(), [&v](const Sample& s) { v.push_back(s); });
    return v;
  }();
  return samples;
}

// The writer before this benchmark existed (one compiled fmt call per column through a table of
// function pointers), kept as the reference the new one is measured against.
struct Column {
  double (*get)(const Sample&);
};
const Column kRefColumns[] = {
    {[](const Sample& s) { return s.q[0]; }},
    {[](const Sample& s) { return s.q[1]; }},
    {[](const Sample& s) { return s.q[2]; }},
    {[](const Sample& s) { return s.q[3]; }},
    {[](const Sample& s) { return s.q[4]; }},
    {[](const Sample& s) { return s.qd[0]; }},
    {[](const Sample& s) { return s.qd[1]; }},
    {[](const Sample& s) { return s.qd[2]; }},
    {[](const Sample& s) { return s.qd[3]; }},
    {[](const Sample& s) { return s.qd[4]; }},
    {[](const Sample& s) { return s.phi_b; }},
    {[](const Sample& s) { return s.phi_c; }},
    {[](const Sample& s) { return s.dphi_b; }},
    {[](const Sample& s) { return s.dphi_c; }},
    {[](const Sample& s) { return s.G.x; }},
    {[](const Sample& s) { return s.G.y; }},
    {[](const Sample& s) { return s.G.dx; }},
    {[](const Sample& s) { return s.G.dy; }},
    {[](const Sample& s) { return s.com_rise; }},
    {[](const Sample& s) { return s.foot_rise; }},
    {[](const Sample& s) { return s.Gamma_b; }},
    {[](const Sample& s) { return s.Gamma_c; }},
    {[](const Sample& s) { return s.Gamma_bs; }},
    {[](const Sample& s) { return s.Gamma_cs; }},
    {[](const Sample& s) { return s.Gamma_b_act; }},
    {[](const Sample& s) { return s.Gamma_c_act; }},
    {[](const Sample& s) { return s.R_x; }},
    {[](const Sample& s) { return s.R_y; }},
    {[](const Sample& s) { return s.T; }},
    {[](const Sample& s) { return s.V; }},
    {[](const Sample& s) { return s.V_s; }},
    {[](const Sample& s) { return s.W; }},
    {[](const Sample& s) { return s.P_b; }},
    {[](const Sample& s) { return s.P_c; }},
    {[](const Sample& s) { return s.H_G; }},
};
double tidy(double v) { return v == 0.0 ? 0.0 : v; }
void append_row_fmt_compile(fmt::memory_buffer& out, const Sample& s) {
  auto it = fmt::appender(out);
  it = fmt::format_to(it, FMT_COMPILE("{},{}"), tidy(s.t), phase_name(s.phase));
  for (const Column& c : kRefColumns) it = fmt::format_to(it, FMT_COMPILE(",{}"), tidy(c.get(s)));
  *it++ = '\n';
}

template <void (*Append)(fmt::memory_buffer&, const Sample&)>
void run_rows(benchmark::State& st) {
  const std::vector<Sample>& samples = paper_samples();
  fmt::memory_buffer buf;
  std::size_t bytes = 0;
  for (auto _ : st) {
    buf.clear();
    for (const Sample& s : samples) Append(buf, s);
    bytes = buf.size();
    benchmark::DoNotOptimize(buf.data());
  }
  const auto rows = static_cast<double>(samples.size());
  st.counters["rows"] = rows;
  st.counters["file_bytes"] = static_cast<double>(bytes);
  st.counters["ns_per_row"] = benchmark::Counter(
      rows * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) *
                       static_cast<std::int64_t>(bytes));
}

void append_round_trip(fmt::memory_buffer& out, const Sample& s) {
  append_timeseries_row(out, s, NumberFormat::round_trip);
}
void append_g12(fmt::memory_buffer& out, const Sample& s) {
  append_timeseries_row(out, s, NumberFormat::digits12);
}

void BM_format_rows(benchmark::State& st) { run_rows<append_round_trip>(st); }
void append_g12_scalar(fmt::memory_buffer& out, const Sample& s) {
  detail::append_row_digits12(out, s, detail::RowWriter::scalar);
}

void BM_format_rows_g12(benchmark::State& st) { run_rows<append_g12>(st); }
void BM_format_rows_g12_scalar(benchmark::State& st) { run_rows<append_g12_scalar>(st); }
void BM_format_rows_fmt_compile(benchmark::State& st) { run_rows<append_row_fmt_compile>(st); }

void BM_format_numbers_fmt(benchmark::State& st) {
  std::vector<double> v;
  for (const Sample& s : paper_samples())
    for (const Column& c : kRefColumns) v.push_back(tidy(c.get(s)));
  char tmp[32];
  for (auto _ : st)
    for (double x : v) {
      auto r = fmt::format_to_n(tmp, sizeof tmp, FMT_COMPILE("{}"), x);
      benchmark::DoNotOptimize(r.size);
      benchmark::DoNotOptimize(tmp);
    }
  st.counters["ns_per_number"] = benchmark::Counter(
      static_cast<double>(v.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The floor of any shortest round-trip writer: dragonbox alone (fmt's to_decimal) per number, and
// write_number per number (nonzero numbers of the paper's jump, in row order).
std::vector<double> paper_numbers(bool nonzero_only) {
  std::vector<double> v;
  for (const Sample& s : paper_samples())
    for (const Column& c : kRefColumns)
      if (!nonzero_only || c.get(s) != 0.0) v.push_back(tidy(c.get(s)));
  return v;
}

void BM_dragonbox_only(benchmark::State& st) {
  const std::vector<double> v = paper_numbers(true);
  for (auto _ : st)
    for (double x : v) {
      auto d = fmt::detail::dragonbox::to_decimal(std::fabs(x));
      benchmark::DoNotOptimize(d);
    }
  st.counters["numbers"] = static_cast<double>(v.size());
  st.counters["ns_per_number"] = benchmark::Counter(
      static_cast<double>(v.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <char* (*Write)(char*, double) noexcept>
void run_numbers(benchmark::State& st) {
  const std::vector<double> v = paper_numbers(true);
  char tmp[kNumberScratchChars];
  for (auto _ : st)
    for (double x : v) {
      char* e = Write(tmp, x);
      benchmark::DoNotOptimize(e);
      benchmark::ClobberMemory();
    }
  st.counters["numbers"] = static_cast<double>(v.size());
  st.counters["ns_per_number"] = benchmark::Counter(
      static_cast<double>(v.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_write_number(benchmark::State& st) { run_numbers<write_number>(st); }
void BM_write_number_g12(benchmark::State& st) { run_numbers<write_number_g12>(st); }

void BM_write_file(benchmark::State& st) {
  const bool fsync_it = st.range(0) != 0;
  fmt::memory_buffer buf;
  for (const Sample& s : paper_samples()) append_timeseries_row(buf, s);
  const std::string_view bytes(buf.data(), buf.size());
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("jumpsim-bench-csv-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::filesystem::path target = dir / "timeseries.csv", temp = dir / ".timeseries.tmp";
  for (auto _ : st) {
    if (fsync_it) {
      AtomicFile f(target);
      for (std::size_t i = 0; i < bytes.size(); i += 1u << 16) f.write(bytes.substr(i, 1u << 16));
      f.commit();
    } else {
      const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      for (std::size_t i = 0; i < bytes.size(); i += 1u << 16) {
        const auto piece = bytes.substr(i, 1u << 16);
        if (::write(fd, piece.data(), piece.size()) != static_cast<ssize_t>(piece.size()))
          st.SkipWithError("write failed");
      }
      ::close(fd);
      std::filesystem::rename(temp, target);
    }
  }
  std::filesystem::remove_all(dir);
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) *
                       static_cast<std::int64_t>(bytes.size()));
}

void BM_jump_sink(benchmark::State& st) {
  const Params p = paper();
  const int mode = static_cast<int>(st.range(0));
  fmt::memory_buffer buf;
  long long rows = 0;
  SampleSink sink;
  if (mode == 1)
    sink = [&rows](const Sample& s) {
      benchmark::DoNotOptimize(s);
      ++rows;
    };
  if (mode >= 2)
    sink = [&buf, mode](const Sample& s) {
      append_timeseries_row(buf, s, mode == 2 ? NumberFormat::digits12 : NumberFormat::round_trip);
      if (buf.size() > (1u << 16)) buf.clear();
    };
  for (auto _ : st) {
    Result r = simulate(p, sink);
    benchmark::DoNotOptimize(r);
    buf.clear();
  }
}

BENCHMARK(BM_format_rows)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_format_rows_g12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_format_rows_g12_scalar)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_format_rows_fmt_compile)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_format_numbers_fmt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dragonbox_only)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_write_number)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_write_number_g12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_write_file)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_jump_sink)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
