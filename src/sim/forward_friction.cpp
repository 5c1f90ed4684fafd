// The forward jump's friction check (forward_friction.hpp).
#include "forward_friction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace jumpsim {

double friction_ratio(double R_x, double R_y) {
  if (R_x == 0.0) return 0.0;
  if (!(R_y > 0.0)) return std::numeric_limits<double>::infinity();
  return std::abs(R_x) / R_y;
}

std::optional<std::string> friction_check(ForwardSummary& s, double mu, double t, double R_x,
                                          double R_y, double floor, std::string_view what) {
  if (!(R_y > 0.0) || std::max(std::abs(R_x), R_y) <= floor) return std::nullopt;
  const double ratio = friction_ratio(R_x, R_y);
  if (ratio > s.peak_friction_ratio) s.peak_friction_ratio = ratio, s.peak_friction_ratio_t = t;
  if (!(ratio > mu)) return std::nullopt;
  return fmt::format(
      "slip: {} leaves the friction cone, |R_x|/R_y = {:.6g} (R_x = {:.6g}, R_y = {:.6g}) > "
      "landing.friction = {:.6g}; raise landing.friction or lower control.forward.acceleration",
      what, ratio, R_x, R_y, mu);
}

}  // namespace jumpsim
