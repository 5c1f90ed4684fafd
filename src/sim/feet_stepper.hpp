// The stepper of the jump with feet (feet_jump.cpp): one accepted step at a time with dense output,
// over the feet's state (q, q̇, the three joints' ∫|P|). The implicit ones (the default, rodas5p,
// and rosenbrock4_eigen) take the Jacobian by forward differences of the right-hand side; odeint's
// dopri5 and Bulirsch–Stoer are there too. odeint's rosenbrock4 (uBLAS, the paper's 12 entries)
// is not: check_params refuses it for a biped with feet (feet_integrator_supported).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <utility>

#include "sim_options.hpp"

namespace jumpsim {

// q (6), q̇ (6), ∫|P_a|, ∫|P_b|, ∫|P_c| (feet_runner.hpp).
using FeetState = std::array<double, 15>;
// f(x): the right-hand side of one phase (autonomous: it does not read t).
using FeetRhs = std::function<void(const FeetState& x, FeetState& dxdt)>;

class FeetStepper {
 public:
  virtual ~FeetStepper() = default;
  // Starts from x at t, trying dt first.
  virtual void initialize(const FeetState& x, double t, double dt) = 0;
  // One accepted step; returns (t_old, t_new). Throws when the step size cannot be adjusted.
  virtual std::pair<double, double> do_step() = 0;
  virtual const FeetState& current_state() const = 0;
  // The dense output between the last two step ends, t in [t_old, t_new].
  virtual void calc_state(double t, FeetState& x) const = 0;
};

// Whether the jump with feet runs with this integrator (inline: check_params, which the config
// loader's fuzzer compiles alone, asks it).
inline bool feet_integrator_supported(Integrator integrator) {
  return integrator != Integrator::rosenbrock4;
}

// The stepper of o.integrator (o.rtol, o.atol, o.max_step) on f, which it keeps (what f refers
// to must outlive it). Throws std::logic_error for an integrator feet_integrator_supported refuses.
std::unique_ptr<FeetStepper> make_feet_stepper(const SimOptions& o, FeetRhs f);

}  // namespace jumpsim
