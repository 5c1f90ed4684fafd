// The feet jump's steppers (feet_stepper.hpp): the project's fixed-size Rosenbrock methods with a
// forward-difference Jacobian, and odeint's explicit dense-output steppers.
// odeint's stepper copy constructors trip g++ 12's uninitialised-use analysis (toolchain notes).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

#include "feet_stepper.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "steppers/stepper_rosenbrock.hpp"

namespace jumpsim {

namespace {

namespace odeint = boost::numeric::odeint;

constexpr int kN = std::tuple_size_v<FeetState>;
constexpr int kQ = 6;  // positions, then as many velocities, then the quadratures

// f and ∂f/∂x as RosenbrockFixed asks for them. The position rows are exact (ṗ = v: ∂ṗ/∂p = 0,
// ∂ṗ/∂v = I) and no entry of f reads the quadratures, so J has the mechanical structure that lets
// the stepper solve a 6×6 system instead of 15×15 (stepper_rosenbrock.hpp); the velocity and
// quadrature rows are forward differences, one right-hand side per position and velocity.
//
// A difference at the round-off of f is set to 0. The accelerations come out of one constrained
// solve, each with an error of some ulp of the terms that cancel in it — of gravity's size at
// least (the biped at rest) or of the largest acceleration: an entry that is only that error over
// h (≈ 1e-5 1/s²) would drive a coordinate the contact holds (β of the flat foot: its true row is
// 0) by 4e-12 rad over a jump (2e-15 without such entries, dopri5 4e-16). An entry below kNoise ·
// max(|q̈|, kAccFloor) / h ≈ 1.5e-4 1/s² is below 3e-9 of c² = 1/(γh)² at the largest step (max_step
// 0.02 s), and c² dominates cI − J.
struct DifferencedSystem {
  const FeetRhs* f;
  static constexpr double kNoise = 1024 * std::numeric_limits<double>::epsilon();
  static constexpr double kAccFloor = 10.0;  // m/s², rad/s²: gravity's size

  void rhs(const double* x, double* dxdt) const {
    FeetState xs, d;
    std::copy_n(x, kN, xs.begin());
    (*f)(xs, d);
    std::copy_n(d.begin(), kN, dxdt);
  }

  void jacobian(const double* x, const double* f0, double* J) const {
    std::fill_n(J, kN * kN, 0.0);
    for (int i = 0; i < kQ; ++i) J[i * kN + kQ + i] = 1.0;
    // The round-off scale of each differenced row: the largest acceleration for the acceleration
    // rows, each quadrature's own rate for its row.
    double acc = kAccFloor;
    for (int i = kQ; i < 2 * kQ; ++i) acc = std::max(acc, std::abs(f0[i]));
    double noise[kN] = {};
    for (int i = kQ; i < kN; ++i) noise[i] = kNoise * (i < 2 * kQ ? acc : std::abs(f0[i]));
    FeetState xs, d;
    std::copy_n(x, kN, xs.begin());
    const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
    for (int j = 0; j < 2 * kQ; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const double xj = xs[uj];
      // A step that is exact in binary: (x + h) − x = h.
      const double h = (xj + root_eps * std::max(std::abs(xj), 1.0)) - xj;
      xs[uj] = xj + h;
      (*f)(xs, d);
      xs[uj] = xj;
      for (int i = kQ; i < kN; ++i) {
        const double df = d[static_cast<std::size_t>(i)] - f0[i];
        J[i * kN + j] = std::abs(df) <= noise[i] ? 0.0 : df / h;
      }
    }
  }
};

template <class Inner>
class RosenbrockFeet final : public FeetStepper {
 public:
  RosenbrockFeet(const SimOptions& o, FeetRhs f)
      : f_(std::move(f)), sys_{&f_}, s_(o.atol, o.rtol, o.max_step) {}
  void initialize(const FeetState& x, double t, double dt) override { s_.initialize(x, t, dt); }
  std::pair<double, double> do_step() override { return s_.do_step(std::ref(sys_)); }
  const FeetState& current_state() const override { return s_.current_state(); }
  void calc_state(double t, FeetState& x) const override { s_.calc_state(t, x); }

 private:
  FeetRhs f_;
  DifferencedSystem sys_;
  Inner s_;
};

template <class Inner>
class OdeintFeet final : public FeetStepper {
 public:
  OdeintFeet(FeetRhs f, Inner s) : f_(std::move(f)), s_(std::move(s)) {}
  void initialize(const FeetState& x, double t, double dt) override { s_.initialize(x, t, dt); }
  std::pair<double, double> do_step() override {
    const FeetRhs& f = f_;
    return s_.do_step([&f](const FeetState& x, FeetState& d, double) { f(x, d); });
  }
  const FeetState& current_state() const override { return s_.current_state(); }
  void calc_state(double t, FeetState& x) const override { s_.calc_state(t, x); }

 private:
  FeetRhs f_;
  Inner s_;
};

template <class Inner>
std::unique_ptr<FeetStepper> odeint_feet(FeetRhs f, Inner s) {
  return std::make_unique<OdeintFeet<Inner>>(std::move(f), std::move(s));
}

}  // namespace

std::unique_ptr<FeetStepper> make_feet_stepper(const SimOptions& o, FeetRhs f) {
  switch (o.integrator) {
    case Integrator::rodas5p:
      return std::make_unique<RosenbrockFeet<Rodas5PFixed<kN, kQ>>>(o, std::move(f));
    case Integrator::rosenbrock4_eigen:
      return std::make_unique<RosenbrockFeet<Rosenbrock4Fixed<kN, kQ>>>(o, std::move(f));
    case Integrator::dopri5:
      return odeint_feet(std::move(f),
                         odeint::make_dense_output(o.atol, o.rtol, o.max_step,
                                                   odeint::runge_kutta_dopri5<FeetState>()));
    case Integrator::bulirsch_stoer:
      return odeint_feet(std::move(f), odeint::bulirsch_stoer_dense_out<FeetState>(
                                           o.atol, o.rtol, 1.0, 1.0, o.max_step));
    case Integrator::rosenbrock4:
      break;
  }
  throw std::logic_error("make_feet_stepper: the integrator does not run with feet");
}

}  // namespace jumpsim
