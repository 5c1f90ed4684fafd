// Micro-benchmarks of the right-hand side and its pieces: state_derivative (support, flight), the
// 3×3 fast path against the 5×5 reference solve, and the touchdown impact map. The binary replaces
// the global operator new with a counting one, so each benchmark also reports heap allocations per
// call (`allocs_per_call`, expected 0 for everything here).
// g++ 12 flags free() on memory from the replaced operator new below; both ends are ours.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "dynamics.hpp"
#include "impact.hpp"
#include "model.hpp"
#include "simulation.hpp"

namespace {
std::atomic<long long> g_allocs{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace jumpsim;

// A mid-crouch state (bent knee, moving) so that no term of the dynamics vanishes.
State test_state() {
  State x = initial_state();
  const double v[11] = {0.31, -0.42, 0.12, 0.0, 0.02, 1.3, -1.9, 0.7, 0.0, 0.4, 12.0};
  for (int i = 0; i < 11; ++i) x[i] = v[i];
  return x;
}

// Runs `body` over the benchmark loop and reports allocations per call.
template <class F>
void run_counted(benchmark::State& st, F&& body) {
  const long long a0 = g_allocs.load();
  for (auto _ : st) body();
  const long long a1 = g_allocs.load();
  st.counters["allocs_per_call"] = static_cast<double>(a1 - a0) /
                                   static_cast<double>(std::max<std::int64_t>(st.iterations(), 1));
}

void BM_rhs(benchmark::State& st, Phase phase) {
  const Params p;
  const Model m = make_model(p.biped);
  const PhaseContext ctx{&m, &p, phase, false};
  State x = test_state(), dx{};
  run_counted(st, [&] {
    benchmark::DoNotOptimize(x);
    state_derivative(ctx, x, dx);
    benchmark::DoNotOptimize(dx);
  });
}
BENCHMARK_CAPTURE(BM_rhs, support, Phase::crouch);
BENCHMARK_CAPTURE(BM_rhs, flight, Phase::flight_ascent);

template <Accel (*Solve)(const Model&, Contact, const Vec5&, const Vec5&, double)>
void BM_constrained(benchmark::State& st, Contact contact) {
  const Model m = make_model(Biped{});
  const State x = test_state();
  Vec5 q, qd;
  for (int i = 0; i < 5; ++i) q[i] = x[i], qd[i] = x[5 + i];
  run_counted(st, [&] {
    benchmark::DoNotOptimize(q);
    Accel a = Solve(m, contact, q, qd, 150.0);
    benchmark::DoNotOptimize(a);
  });
}
void BM_fast_support(benchmark::State& st) {
  BM_constrained<constrained_dynamics>(st, Contact::support);
}
void BM_fast_flight(benchmark::State& st) {
  BM_constrained<constrained_dynamics>(st, Contact::flight);
}
void BM_5x5_support(benchmark::State& st) {
  BM_constrained<constrained_dynamics_5x5>(st, Contact::support);
}
void BM_5x5_flight(benchmark::State& st) {
  BM_constrained<constrained_dynamics_5x5>(st, Contact::flight);
}
BENCHMARK(BM_fast_support);
BENCHMARK(BM_fast_flight);
BENCHMARK(BM_5x5_support);
BENCHMARK(BM_5x5_flight);

void BM_impact(benchmark::State& st) {
  const Model m = make_model(Biped{});
  const Vec5 q(0.21, -0.35, 0.05, 0.0, 0.0);
  const Vec5 qd(-0.8, 2.1, -0.4, 0.0, -1.39);
  run_counted(st, [&] {
    benchmark::DoNotOptimize(q);
    ImpactResult r = touchdown_impact(m, q, qd);
    benchmark::DoNotOptimize(r);
  });
}
BENCHMARK(BM_impact);

// What one step end costs besides the stepper: the full Sample (used for observe and events).
void BM_evaluate(benchmark::State& st, Phase phase) {
  const Params p;
  const Model m = make_model(p.biped);
  const PhaseContext ctx{&m, &p, phase, false};
  const State x = test_state();
  run_counted(st, [&] {
    Sample s = evaluate(ctx, 0.5, x);
    benchmark::DoNotOptimize(s);
  });
}
BENCHMARK_CAPTURE(BM_evaluate, support, Phase::crouch);
BENCHMARK_CAPTURE(BM_evaluate, flight, Phase::flight_ascent);

}  // namespace
