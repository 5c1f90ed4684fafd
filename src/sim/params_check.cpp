// The physical checks of Params (params_check.hpp): each row's range, then the checks across
// parameters. Parameters are named by ParamId; their paths and units are the table's.
#include "params_check.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "enum_text.hpp"
#include "feet_stepper.hpp"
#include "number_text.hpp"

namespace jumpsim {

namespace {

// Shortest round-trip text of a number, as the check messages have always spelt it.
std::string num(double v) { return number_text(v, NumberSpelling::to_chars); }

const std::string& path(ParamId id) { return param_row(id).path; }

}  // namespace

InvalidParams::InvalidParams(ParamId param, std::string value, std::string expected,
                             std::vector<ParamId> related)
    : std::invalid_argument(path(param) + " = " + value + ": " + expected),
      param_(param),
      value_(std::move(value)),
      expected_(std::move(expected)),
      related_(std::move(related)) {}

namespace {

[[noreturn]] void fail(ParamId id, double v, const std::string& expected,
                       std::vector<ParamId> related = {}) {
  throw InvalidParams(id, num(v), expected, std::move(related));
}

// 0 < s_i < l_i: the centre of mass lies inside the link (the ranges hold s_i > 0).
void check_link(const Link& l, ParamId com, ParamId length) {
  if (!(l.com < l.length))
    fail(com, l.com,
         "must lie in (0, " + path(length) + " = " + num(l.length) + ") " + param_row(com).unit,
         {length});
}

}  // namespace

namespace {

// What check_params reads of the table, gathered once: the rows with a range, and the tolerance
// scales.
struct CheckedRows {
  std::vector<const ParamRow*> ranged, scales;
};
const CheckedRows& checked_rows() {
  static const CheckedRows c = [] {
    CheckedRows out;
    for (const ParamRow& r : param_table()) {
      if (r.kind != ParamKind::choice) out.ranged.push_back(&r);
      if (r.tolerance_of) out.scales.push_back(&r);
    }
    return out;
  }();
  return c;
}

}  // namespace

void check_params(const Params& p) {
  const CheckedRows& rows = checked_rows();
  for (const ParamRow* r : rows.ranged)
    if (const double v = r->get(p); !in_range(r->range, v))
      fail(r->id, v, "out of range: expected " + range_text(r->range));
  check_link(p.biped.shin, ParamId::shin_com, ParamId::shin_length);
  check_link(p.biped.thigh, ParamId::thigh_com, ParamId::thigh_length);
  check_link(p.biped.trunk, ParamId::trunk_com, ParamId::trunk_length);
  if (const Foot& f = p.biped.foot; has_feet(f)) {
    if (!(f.inertia > 0))
      fail(ParamId::foot_inertia, f.inertia, "must be > 0 where the biped has feet",
           {ParamId::foot_mass});
    if (!(f.toe > 0))
      fail(ParamId::foot_toe, f.toe, "must be > 0 where the biped has feet (the push pivots on it)",
           {ParamId::foot_mass});
    if (!feet_integrator_supported(p.sim.integrator))
      throw InvalidParams(ParamId::integrator, std::string(enum_text(p.sim.integrator)),
                          "not available where the biped has feet: rodas5p, rosenbrock4_eigen, "
                          "dopri5 or bulirsch_stoer",
                          {ParamId::foot_mass});
    // The forward jump's own landing law (docs/forward.md) is built on the bilateral landing.
    if (p.sim.contact != ContactModel::bilateral && forward_jump(p.control.forward))
      throw InvalidParams(ParamId::contact, std::string(enum_text(p.sim.contact)),
                          "not available for the forward jump: bilateral", {ParamId::foot_mass});
    // The pivot strategy (the limit of a vanishing foot) stands on its first contact point on the
    // rigid ground, with the paper's laws: neither the compliant landing nor the forward push.
    if (p.control.ankle.strategy == AnkleStrategy::pivot &&
        (p.sim.contact != ContactModel::bilateral || forward_jump(p.control.forward)))
      throw InvalidParams(ParamId::ankle_strategy, "pivot",
                          "only for the vertical jump on the bilateral landing (" +
                              path(ParamId::contact) + ": bilateral, " +
                              path(ParamId::forward_acceleration) + ": 0)",
                          {ParamId::contact, ParamId::forward_acceleration});
  }
  // The forward jump is built on the feet (docs/forward.md): a point-footed biped has no ankle
  // to place the centre of pressure, so its lean is a fall and its push leaves the friction cone.
  if (const ForwardControl& f = p.control.forward; forward_jump(f) && !has_feet(p.biped.foot))
    fail(ParamId::forward_acceleration, f.acceleration,
         "needs feet (" + path(ParamId::foot_mass) +
             " > 0, e.g. configs/forward.yaml): the point-footed biped has no ankle torque to "
             "hold a lean or a forward push within the friction cone (docs/forward.md)",
         {ParamId::foot_mass});
  // Each phase's tolerances (rtol, atol times its scale) must stay in rtol's and atol's range.
  for (const ParamRow* r : rows.scales)
    if (const double k = r->get(p); !(k * p.sim.rtol < 1.0 && k * p.sim.atol < 1.0))
      fail(r->id, k,
           "too large: the phase's tolerances (" + path(ParamId::rtol) + " = " + num(p.sim.rtol) +
               ", " + path(ParamId::atol) + " = " + num(p.sim.atol) +
               ", times the scale) must stay below 1",
           {ParamId::rtol, ParamId::atol});
  if (!(p.control.crouch_knee_angle < p.control.straight_knee_angle))
    fail(ParamId::crouch_knee_angle, p.control.crouch_knee_angle,
         "must be below " + path(ParamId::straight_knee_angle) + " = " +
             num(p.control.straight_knee_angle) + " " +
             param_row(ParamId::straight_knee_angle).unit + " (the knee bends to crouch)",
         {ParamId::straight_knee_angle});
}

}  // namespace jumpsim
