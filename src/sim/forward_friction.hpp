// The forward jump's friction check (docs/forward.md): the ground force (or an impact's impulse)
// against the cone |R_x| ≤ μ R_y, with the largest ratio kept for the summary.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "forward_summary.hpp"

namespace jumpsim {

// The ratio |R_x|/R_y of a force on the ground (0 for R_x = 0; +inf where R_y ≤ 0 with R_x ≠ 0).
double friction_ratio(double R_x, double R_y);

// Records |R_x|/R_y at t in s's peak; returns the slip's message (naming the ratio, μ, and the
// keys to change) where it exceeds mu, else nothing. `what` names the force ("the ground force",
// "the impact's impulse"). Where both |R_x| and R_y are ≤ floor the cone is not checked (at a
// take-off's zero both forces vanish, and what is left of H_G turns their ratio into noise), nor
// where R_y ≤ 0 (a pull, the bilateral landing's: the feet jump's warning, not friction's).
std::optional<std::string> friction_check(ForwardSummary& s, double mu, double t, double R_x,
                                          double R_y, double floor, std::string_view what);

}  // namespace jumpsim
