// The steppers of the jump with feet (feet_stepper.hpp): each integrates a stiff mechanical system
// to its tolerance, the implicit and the explicit ones agree on configs/feet.yaml's summary, and
// the integrator the feet do not run with is refused at the boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "config.hpp"
#include "enum_text.hpp"
#include "feet_jump.hpp"
#include "feet_stepper.hpp"
#include "params_check.hpp"
#include "test_helpers.hpp"

namespace jumpsim {
namespace {

constexpr Integrator kFeetIntegrators[] = {Integrator::rodas5p, Integrator::rosenbrock4_eigen,
                                           Integrator::dopri5, Integrator::bulirsch_stoer};

// A stiff mechanical system like the jump's: three damped oscillators q̈ = −k q − c q̇ (ζ = 1/2)
// and three PD loops that make stiff positions (k up to 1e8 1/s²: an explicit stepper is held to
// steps below 3e-4 s) track the slowest, q̈ = −k (q − q0) − c (q̇ − q̇0); three quadratures ẇ = q
// read the motion but feed nothing back. The state's layout: positions, velocities, quadratures.
constexpr double kStiff[6] = {1.0, 10.0, 1e2, 1e4, 1e6, 1e8};
void oscillators(const FeetState& x, FeetState& d) {
  for (std::size_t i = 0; i < 6; ++i) {
    const double k = kStiff[i], c = std::sqrt(k);  // ζ = c / (2 √k) = 1/2
    const double p0 = i < 3 ? 0.0 : x[0], v0 = i < 3 ? 0.0 : x[6];
    d[i] = x[6 + i];
    d[6 + i] = -k * (x[i] - p0) - c * (x[6 + i] - v0);
  }
  for (std::size_t j = 0; j < 3; ++j) d[12 + j] = x[j];
}
// From q(0) = 1, q̇(0) = 0: q = Re(e^{λt} (1 − i a/ω_d)), λ = −a + iω_d, a = √k/2, ω_d = √(3k)/2.
std::complex<double> lambda_of(double k) { return {-0.5 * std::sqrt(k), std::sqrt(0.75 * k)}; }
std::complex<double> amplitude(double k) {
  const std::complex<double> l = lambda_of(k);
  return {1.0, l.real() / l.imag()};
}
// q, q̇ of oscillator i at t; a loop's after its own transient (decayed by e^{−50} at t = 1 s):
// the slowest's motion through the loop's transfer function (k + cλ) / (λ² + cλ + k).
std::pair<double, double> exact(std::size_t i, double t) {
  const double k = i < 3 ? kStiff[i] : kStiff[0];
  const std::complex<double> l = lambda_of(k);
  std::complex<double> z = amplitude(k) * std::exp(l * t);
  if (i >= 3) {
    const double ks = kStiff[i], cs = std::sqrt(ks);
    z *= (ks + cs * l) / (l * l + cs * l + ks);
  }
  return {z.real(), (l * z).real()};
}

TEST(FeetStepper, EachIntegratesAStiffMechanicalSystemToItsTolerance) {
  std::map<Integrator, std::int64_t> evals;
  for (const Integrator integ : kFeetIntegrators) {
    SimOptions o;
    o.integrator = integ;
    o.rtol = 1e-9;
    o.atol = 1e-11;
    o.max_step = 0.02;
    std::int64_t& n = evals[integ];
    const auto f = [&n](const FeetState& x, FeetState& d) {
      ++n;
      oscillators(x, d);
    };
    auto st = make_feet_stepper(o, f);
    FeetState x{};
    for (std::size_t i = 0; i < 6; ++i) x[i] = 1.0;
    st->initialize(x, 0.0, 1e-6);
    // To t = 1 s, read from the dense output inside the last step.
    constexpr double t_end = 1.0;
    double t1 = 0.0;
    for (int steps = 0; t1 < t_end && steps < 1000000; ++steps) t1 = st->do_step().second;
    FeetState xe;
    st->calc_state(t_end, xe);
    const std::string name(enum_text(integ));
    for (std::size_t i = 0; i < 6; ++i) {
      const auto [q, qd] = exact(i, t_end);
      EXPECT_NEAR(xe[i], q, 1e-7) << name << " q" << i;
      EXPECT_NEAR(xe[6 + i], qd, 1e-7) << name << " qd" << i;
    }
    // k ∫q dt = −(q̇(t) − q̇(0)) − c (q(t) − q(0)), from the equation of motion.
    for (std::size_t j = 0; j < 3; ++j) {
      const double k = kStiff[j];
      const auto [q, qd] = exact(j, t_end);
      EXPECT_NEAR(xe[12 + j], (-qd - std::sqrt(k) * (q - 1.0)) / k, 1e-7) << name << " w" << j;
    }
  }
  // The implicit steppers are held by accuracy (a forward-difference Jacobian costs 12 right-hand
  // sides a step), the explicit one by the stiffest loop.
  EXPECT_LT(5 * evals[Integrator::rodas5p], evals[Integrator::dopri5]);
  EXPECT_LT(2 * evals[Integrator::rosenbrock4_eigen], evals[Integrator::dopri5]);
}

Params feet_params() {
  return load_config_file(jumpsim::testing::source_path("configs/feet.yaml"));
}

Result feet_run(Integrator integ, double rtol) {
  Params p = feet_params();
  p.sim.integrator = integ;
  p.sim.rtol = rtol;
  p.sim.atol = rtol * 1e-2;
  return simulate_feet(p);
}

// The summary's numbers that the integration decides (not the extrema sampled at the step ends),
// each with its scale: 1 s, 1 m, 1 m/s; the work of the jump for the works; its own size for an
// impulse.
std::vector<std::pair<double, double>> integrated(const Result& r) {
  const Summary& S = r.summary;
  const FeetSummary& F = *r.feet;
  const double W = S.W_total;
  return {{S.thrust_start, 1.0},
          {S.takeoff, 1.0},
          {S.apex, 1.0},
          {S.touchdown, 1.0},
          {F.heel_off, 1.0},
          {F.heel_strike, 1.0},
          {S.max_com_rise, 1.0},
          {S.takeoff_com_velocity, 1.0},
          {S.W_total, W},
          {S.W_by_phase[1], W},
          {F.W_ankle, W},
          {S.I_Ry, std::max(1.0, S.I_Ry)},
          {F.I_second, std::max(1.0, F.I_second)}};
}

TEST(FeetStepper, ImplicitAndExplicitAgreeOnTheSummaryToTheirTolerance) {
  // The difference is a small multiple of rtol (the global error of an integral of |P| over the
  // jump, 21 rtol of the work at most), and shrinks with it.
  std::vector<double> diff_loose;
  for (const double rtol : {1e-7, 1e-9}) {
    const Result a = feet_run(Integrator::rodas5p, rtol), b = feet_run(Integrator::dopri5, rtol);
    ASSERT_EQ(a.status, Status::ok) << a.message;
    ASSERT_EQ(b.status, Status::ok) << b.message;
    const auto va = integrated(a), vb = integrated(b);
    for (std::size_t i = 0; i < va.size(); ++i) {
      const double d = std::abs(va[i].first - vb[i].first);
      EXPECT_LT(d, 50 * rtol * vb[i].second) << "rtol " << rtol << ", entry " << i;
      if (rtol == 1e-7) {
        diff_loose.push_back(d);
      } else {
        EXPECT_LT(d, std::max(diff_loose[i], 1e-12)) << "entry " << i;
      }
    }
    if (rtol == 1e-7) {
      // The point of the implicit stepper: the PD gains make the problem stiff.
      EXPECT_LT(2 * a.summary.rhs_evals, b.summary.rhs_evals);
      EXPECT_LT(5 * a.summary.steps, b.summary.steps);
    }
  }
}

TEST(FeetStepper, EveryIntegratorTheFeetRunWithEndsTheJump) {
  for (const Integrator integ : kFeetIntegrators) {
    if (integ == Integrator::bulirsch_stoer) continue;  // slow; the stiff system above covers it
    const Result r = feet_run(integ, 1e-7);
    EXPECT_EQ(r.status, Status::ok) << enum_text(integ) << ": " << r.message;
  }
}

TEST(FeetStepper, TheUblasRosenbrockIsRefusedWithFeetNotWithout) {
  EXPECT_FALSE(feet_integrator_supported(Integrator::rosenbrock4));
  Params p = feet_params();
  p.sim.integrator = Integrator::rosenbrock4;
  try {
    check_params(p);
    ADD_FAILURE() << "rosenbrock4 with feet passed check_params";
  } catch (const InvalidParams& e) {
    EXPECT_EQ(e.param(), ParamId::integrator);
    EXPECT_EQ(e.value(), "rosenbrock4");
    EXPECT_NE(std::string(e.what()).find("simulation.integrator = rosenbrock4"), std::string::npos)
        << e.what();
  }
  p.biped.foot.mass = 0.0;  // the paper's legs: every integrator
  EXPECT_NO_THROW(check_params(p));
  // At the boundary: a configuration error naming the key and the value.
  try {
    load_config_file(jumpsim::testing::source_path("configs/feet.yaml"),
                     {"simulation.integrator=rosenbrock4"});
    ADD_FAILURE() << "the configuration loaded";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("simulation.integrator"), std::string::npos) << what;
    EXPECT_NE(what.find("rosenbrock4"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace jumpsim
