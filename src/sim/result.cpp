// The names of the statuses.
#include "result.hpp"

namespace jumpsim {

std::string_view status_name(Status s) {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::unplanned_takeoff:
      return "unplanned_takeoff";
    case Status::crouch_not_converged:
      return "crouch_not_converged";
    case Status::no_takeoff:
      return "no_takeoff";
    case Status::ground_penetration:
      return "ground_penetration";
    case Status::no_touchdown:
      return "no_touchdown";
    case Status::pulling_ground:
      return "pulling_ground";
    case Status::fall:
      return "fall";
    case Status::cop_outside_foot:
      return "cop_outside_foot";
    case Status::foot_lift:
      return "foot_lift";
    case Status::slip:
      return "slip";
    case Status::non_finite:
      return "non_finite";
    case Status::step_limit:
      return "step_limit";
  }
  return "unknown";
}

bool is_numerical_failure(Status s) { return s == Status::non_finite || s == Status::step_limit; }

}  // namespace jumpsim
