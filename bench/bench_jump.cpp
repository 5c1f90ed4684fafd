// One whole jump (configs/paper.yaml) per iteration, for each integrator at its default tolerance
// and at rtol 1e-10, with and without a time-series sink. Counters: steps, RHS evaluations, and the
// share of the time spent outside the right-hand side (guards, observe, invariant checks, dense
// output), estimated by subtracting rhs_evals × the cost of one state_derivative call measured
// here.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <string>

#include "config.hpp"
#include "simulation.hpp"

namespace {

using namespace jumpsim;

Params paper() { return load_config_file(std::string(JUMPSIM_SOURCE_DIR) + "/configs/paper.yaml"); }

// Mean CPU cost of one support-phase state_derivative, ns (measured once per process).
double rhs_ns() {
  static const double ns = [] {
    const Params p = paper();
    const Model m = make_model(p.biped);
    const PhaseContext ctx{&m, &p, Phase::crouch, false};
    State x = initial_state(), dx{};
    x[0] = 0.3, x[1] = -0.4, x[5] = 1.0;
    const int n = 2000000;
    timespec a{}, b{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    for (int i = 0; i < n; ++i) {
      benchmark::DoNotOptimize(x);
      state_derivative(ctx, x, dx);
      benchmark::DoNotOptimize(dx);
    }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    return (1e9 * static_cast<double>(b.tv_sec - a.tv_sec) +
            static_cast<double>(b.tv_nsec - a.tv_nsec)) /
           n;
  }();
  return ns;
}

// rtol 0: the config's tolerance (configs/paper.yaml: rtol 1e-7, atol 1e-9); otherwise atol = rtol
// / 100.
void BM_jump(benchmark::State& st, Integrator integ, double rtol, bool with_sink) {
  Params p = paper();
  p.sim.integrator = integ;
  if (rtol > 0) {
    p.sim.rtol = rtol;
    p.sim.atol = rtol / 100.0;
  }
  Summary s;
  long long rows = 0;
  const SampleSink sink = [&rows](const Sample& smp) {
    benchmark::DoNotOptimize(smp);
    ++rows;
  };
  timespec c0{}, c1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
  for (auto _ : st) {
    Result r = simulate(p, with_sink ? sink : SampleSink{});
    if (r.status != Status::ok) {
      st.SkipWithError(r.message.c_str());
      break;
    }
    s = r.summary;
    benchmark::DoNotOptimize(r);
  }
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
  const double jump_ns = (1e9 * static_cast<double>(c1.tv_sec - c0.tv_sec) +
                          static_cast<double>(c1.tv_nsec - c0.tv_nsec)) /
                         static_cast<double>(std::max<std::int64_t>(st.iterations(), 1));
  st.counters["steps"] = static_cast<double>(s.steps);
  st.counters["rhs_evals"] = static_cast<double>(s.rhs_evals);
  st.counters["rhs_per_step"] = static_cast<double>(s.rhs_evals) / static_cast<double>(s.steps);
  st.counters["rhs_ns_est"] = rhs_ns();
  st.counters["rhs_time_per_jump_us"] = rhs_ns() * static_cast<double>(s.rhs_evals) * 1e-3;
  // Per-step cost outside the right-hand side: stepper linear algebra, guards, observe, checks.
  st.counters["non_rhs_ns_per_step"] =
      (jump_ns - rhs_ns() * static_cast<double>(s.rhs_evals)) / static_cast<double>(s.steps);
}

#define JUMP(name, integ, rtol, sink) \
  BENCHMARK_CAPTURE(BM_jump, name, integ, rtol, sink)->Unit(benchmark::kMicrosecond)

JUMP(dopri5_default, Integrator::dopri5, 0.0, false);
JUMP(dopri5_default_sink, Integrator::dopri5, 0.0, true);
JUMP(dopri5_rtol1e_10, Integrator::dopri5, 1e-10, false);
JUMP(bulirsch_stoer_default, Integrator::bulirsch_stoer, 0.0, false);
JUMP(bulirsch_stoer_rtol1e_10, Integrator::bulirsch_stoer, 1e-10, false);
// rosenbrock4's recommended tolerance is 1e-7 (data/work_precision.csv): "default" means that.
JUMP(rosenbrock4_default, Integrator::rosenbrock4, 1e-7, false);
JUMP(rosenbrock4_eigen_default, Integrator::rosenbrock4_eigen, 1e-7, false);
JUMP(rosenbrock4_eigen_default_sink, Integrator::rosenbrock4_eigen, 1e-7, true);
JUMP(rosenbrock4_eigen_rtol1e_10, Integrator::rosenbrock4_eigen, 1e-10, false);
JUMP(rodas5p_default, Integrator::rodas5p, 0.0, false);
JUMP(rodas5p_default_sink, Integrator::rodas5p, 0.0, true);
JUMP(rodas5p_rtol1e_10, Integrator::rodas5p, 1e-10, false);

}  // namespace
