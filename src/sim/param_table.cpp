// The parameter table (param_table.hpp): one row per parameter, in the order of
// configs/paper.yaml; each row's accessors are made from the path of members to its field.
#include "param_table.hpp"

#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "enum_text.hpp"

namespace jumpsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

constexpr ParamRange above(double lo) { return {lo, kInf, true, true}; }      // > lo
constexpr ParamRange at_least(double lo) { return {lo, kInf, false, true}; }  // >= lo
constexpr ParamRange at_most(double hi) { return {-kInf, hi, true, false}; }  // <= hi
constexpr ParamRange open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr ParamRange open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr ParamRange closed(double lo, double hi) { return {lo, hi, false, false}; }

// What a row says besides its path, unit, meaning and range.
struct Traits {
  bool after_crouch = false;
  std::optional<Phase> tolerance_of;
  bool config_key = true;
  bool feet_only = false;
  bool forward_only = false;
  bool only_if_set = false;
};
constexpr Traits kAfterCrouch{true, std::nullopt, true};
constexpr Traits kFeet{false, std::nullopt, true, true};
constexpr Traits kForward{false, std::nullopt, true, false, true};
constexpr Traits kFeetIfSet{false, std::nullopt, true, true, false, true};

// The field that the members M... lead to from a Params: (p.*M1).*M2 ...
template <auto... M>
decltype(auto) field(Params& p) {
  return (p.*....*M);
}
template <auto... M>
decltype(auto) field(const Params& p) {
  return (p.*....*M);
}

template <auto... M>
ParamRow row(ParamId id, ParamKind kind, std::string path, std::string unit, std::string meaning,
             Traits traits) {
  ParamRow r;
  r.id = id;
  r.kind = kind;
  r.path = std::move(path);
  r.unit = std::move(unit);
  r.meaning = std::move(meaning);
  r.after_crouch = traits.after_crouch;
  r.tolerance_of = traits.tolerance_of;
  r.config_key = traits.config_key;
  r.feet_only = traits.feet_only;
  r.forward_only = traits.forward_only;
  r.only_if_set = traits.only_if_set;
  r.copy = [](Params& to, const Params& from) { field<M...>(to) = field<M...>(from); };
  return r;
}

template <auto... M>
ParamRow number(ParamId id, std::string path, std::string unit, std::string meaning,
                ParamRange range, Traits traits = {}) {
  ParamRow r = row<M...>(id, ParamKind::number, std::move(path), std::move(unit),
                         std::move(meaning), traits);
  r.range = range;
  r.get = [](const Params& p) -> double { return field<M...>(p); };
  r.set = [](Params& p, double v) { field<M...>(p) = v; };
  return r;
}

template <auto... M>
ParamRow integer(ParamId id, std::string path, std::string meaning, ParamRange range,
                 std::string range_shown) {
  ParamRow r = row<M...>(id, ParamKind::integer, std::move(path), "", std::move(meaning), {});
  r.range = range;
  r.range_shown = std::move(range_shown);
  r.get = [](const Params& p) { return static_cast<double>(field<M...>(p)); };
  r.get_int = [](const Params& p) -> std::int64_t { return field<M...>(p); };
  r.set_int = [](Params& p, std::int64_t v) { field<M...>(p) = v; };
  return r;
}

template <auto... M>
ParamRow choice(ParamId id, std::string path, std::string meaning, Traits traits = {}) {
  using E = std::remove_cvref_t<decltype(field<M...>(std::declval<Params&>()))>;
  ParamRow r = row<M...>(id, ParamKind::choice, std::move(path), "", std::move(meaning), traits);
  for (const EnumName<E>& n : enum_names<E>()) r.choices.push_back(n.name);
  r.get_text = [](const Params& p) { return enum_text(field<M...>(p)); };
  r.set_text = [](Params& p, std::string_view text) {
    const std::optional<E> v = enum_from_text<E>(text);
    if (v) field<M...>(p) = *v;
    return v.has_value();
  };
  return r;
}

template <Link Biped::*L>
void add_link(std::vector<ParamRow>& t, ParamId first, const std::string& name) {
  const std::string p = "biped." + name + ".";
  auto id = [first](int k) { return static_cast<ParamId>(static_cast<int>(first) + k); };
  t.push_back(number<&Params::biped, L, &Link::length>(id(0), p + "length", "m",
                                                       "length l_i of the " + name, above(0)));
  t.push_back(number<&Params::biped, L, &Link::mass>(id(1), p + "mass", "kg",
                                                     "mass m_i of the " + name, above(0)));
  t.push_back(number<&Params::biped, L, &Link::inertia>(
      id(2), p + "inertia", "kg·m^2", "moment of inertia I_i about its centre of mass", above(0)));
  t.push_back(number<&Params::biped, L, &Link::com>(
      id(3), p + "com", "m",
      "distance s_i of its centre of mass from the lower joint, in (0, length)", above(0)));
}

// biped.foot.*: the feet (docs/feet.md); mass 0 is the paper's biped without them.
void add_foot(std::vector<ParamRow>& t) {
  using F = Foot;
  constexpr auto b = &Params::biped;
  constexpr auto f = &Biped::foot;
  const std::string p = "biped.foot.";
  t.push_back(number<b, f, &F::mass>(
      ParamId::foot_mass, p + "mass", "kg",
      "mass m_f of the feet (both together); 0 = no feet, the paper's biped", at_least(0), kFeet));
  t.push_back(number<b, f, &F::inertia>(ParamId::foot_inertia, p + "inertia", "kg·m^2",
                                        "moment of inertia I_f of the feet about their centre",
                                        at_least(0), kFeet));
  t.push_back(number<b, f, &F::com>(ParamId::foot_com, p + "com", "m",
                                    "c_f, the feet's centre of mass ahead of the ankle along the "
                                    "sole",
                                    closed(-10, 10), kFeet));
  t.push_back(number<b, f, &F::heel>(ParamId::foot_heel, p + "heel", "m",
                                     "l_h, the heel behind the ankle along the sole", at_least(0),
                                     kFeet));
  t.push_back(number<b, f, &F::toe>(ParamId::foot_toe, p + "toe", "m",
                                    "l_t, the toe ahead of the ankle along the sole", at_least(0),
                                    kFeet));
  t.push_back(number<b, f, &F::height>(ParamId::foot_height, p + "height", "m",
                                       "h, the ankle above the sole", at_least(0), kFeet));
}

// control.forward.*: the forward jump (docs/forward.md), with feet only.
void add_forward(std::vector<ParamRow>& t) {
  using F = ForwardControl;
  constexpr auto c = &Params::control;
  constexpr auto f = &ControlParams::forward;
  t.push_back(number<c, f, &F::acceleration>(
      ParamId::forward_acceleration, "control.forward.acceleration", "m/s^2",
      "a of the forward jump: in the thrust the flat feet's ankle holds R_x/R_y = a/g (x_G "
      "accelerates at a where R_y = M g); 0 = the vertical jump; needs feet",
      closed(-20, 20), kForward));
  t.push_back(number<c, f, &F::lean>(
      ParamId::forward_lean, "control.forward.lean", "rad",
      "theta, the shins' forward tilt about the ankle at the start (alpha1 = -theta; the forward "
      "jump)",
      closed(-1, 1), kForward));
}

// control.ankle.*: the ankle's laws of the jump with feet (docs/feet.md).
void add_ankle(std::vector<ParamRow>& t) {
  using A = AnkleControl;
  constexpr auto c = &Params::control;
  constexpr auto a = &ControlParams::ankle;
  const std::string p = "control.ankle.";
  t.push_back(number<c, a, &A::thrust_torque>(
      ParamId::ankle_thrust_torque, p + "thrust_torque", "N·m",
      "Gamma_ap, the plantar-flexion push's limit from the thrust's start to take-off",
      closed(0, 1e5), kFeet));
  t.push_back(number<c, a, &A::push_foot_angle>(
      ParamId::ankle_push_foot_angle, p + "push_foot_angle", "rad",
      "beta_push, the foot angle the push fades at (< 0: heel up)", closed(-1.5, 0), kFeet));
  t.push_back(number<c, a, &A::flight_foot_angle>(
      ParamId::ankle_flight_foot_angle, p + "flight_foot_angle", "rad",
      "beta^d of the flight's foot PD (< 0: toes down, a toe-first landing)", closed(-1.5, 1.5),
      kFeet));
  t.push_back(number<c, a, &A::flight_kp>(
      ParamId::ankle_flight_kp, p + "flight_kp", "N·m/rad",
      "kp of Gamma_a = kp (beta - beta^d) + kv dbeta, in the push and the flight", at_least(0),
      kFeet));
  t.push_back(number<c, a, &A::flight_kv>(ParamId::ankle_flight_kv, p + "flight_kv", "N·m·s/rad",
                                          "kv of that law", at_least(0), kFeet));
  t.push_back(number<c, a, &A::landing_kp>(
      ParamId::ankle_landing_kp, p + "landing_kp", "N·m/rad",
      "kp of the same law to beta^d = 0 (flat), touchdown to heel strike", at_least(0), kFeet));
  t.push_back(number<c, a, &A::landing_kv>(ParamId::ankle_landing_kv, p + "landing_kv", "N·m·s/rad",
                                           "kv of that law", at_least(0), kFeet));
  t.push_back(choice<c, a, &A::strategy>(
      ParamId::ankle_strategy, p + "strategy",
      "feet (the push, the heel rise, the landing's roll to flat and the ankle strategy) or pivot "
      "(the paper's pivot on the foot, the limit of a vanishing foot: no push, a take-off from "
      "flat "
      "feet, from touchdown the ankle locked and the foot a pivot on its first contact point)",
      kFeetIfSet));
  add_forward(t);
}

void add_control(std::vector<ParamRow>& t) {
  using C = ControlParams;
  constexpr auto c = &Params::control;
  t.push_back(number<c, &C::kp>(ParamId::kp, "control.kp", "N·m/rad",
                                "proportional gain k_p of the PD knee law (19), every phase",
                                above(0)));
  t.push_back(number<c, &C::kv>(ParamId::kv, "control.kv", "N·m·s/rad",
                                "derivative gain k_v of (19)", above(0)));
  t.push_back(number<c, &C::crouch_knee_angle>(
      ParamId::crouch_knee_angle, "control.crouch.knee_angle", "rad",
      "knee angle phi_b^d the crouch PD drives to", open_closed(0, kPi)));
  t.push_back(number<c, &C::crouch_torque_floor>(
      ParamId::crouch_torque_floor, "control.crouch.torque_floor", "N·m",
      "lower limit of the crouch knee torque (keeps R_y > 0)", at_most(0)));
  t.push_back(number<c, &C::switch_delta>(
      ParamId::switch_delta, "control.crouch.switch_delta", "rad^2",
      "Delta of the crouch -> thrust test (phi_b - phi_b^d)^2 + gamma dphi_b^2 < Delta", above(0)));
  t.push_back(number<c, &C::switch_gamma>(ParamId::switch_gamma, "control.crouch.switch_gamma",
                                          "s^2", "gamma of that test", at_least(0)));
  t.push_back(number<c, &C::thrust_torque>(ParamId::thrust_torque, "control.thrust_torque", "N·m",
                                           "constant knee torque Gamma_bp of the thrust (20)",
                                           closed(-1e7, 1e7), kAfterCrouch));
  t.push_back(number<c, &C::touchdown_knee_angle>(
      ParamId::touchdown_knee_angle, "control.touchdown_knee_angle", "rad",
      "knee angle phi_b^d from the apex to touchdown", open_closed(0, kPi), kAfterCrouch));
  t.push_back(number<c, &C::straight_knee_angle>(
      ParamId::straight_knee_angle, "control.straight_knee_angle", "rad",
      "knee angle phi_b^d after take-off and after touchdown", open_closed(0, kPi), kAfterCrouch));
  t.push_back(number<c, &C::torque_limit>(
      ParamId::torque_limit, "control.torque_limit", "N·m",
      "optional |knee actuator torque| limit outside the crouch; 0 = off", at_least(0),
      kAfterCrouch));
  // control.landing.*: the knee's law from the first contact on (docs/landing.md).
  using L = LandingControl;
  constexpr auto l = &C::landing;
  t.push_back(choice<c, l, &L::law>(
      ParamId::landing_law, "control.landing.law",
      "knee law from the first contact on: paper (PD (19) to the straight knee with kp, kv), "
      "impedance (control.landing.*: the knee yields, then straightens)",
      kAfterCrouch));
  t.push_back(number<c, l, &L::knee_stiffness>(
      ParamId::landing_knee_stiffness, "control.landing.knee_stiffness", "N·m/rad",
      "K of the landing impedance Gamma_b = -K (phi_b - phi_b^d) - B dphi_b", at_least(0),
      kAfterCrouch));
  t.push_back(number<c, l, &L::knee_damping>(
      ParamId::landing_knee_damping, "control.landing.knee_damping", "N·m·s/rad",
      "B of the landing impedance", at_least(0), kAfterCrouch));
  t.push_back(number<c, l, &L::knee_angle>(
      ParamId::landing_knee_angle, "control.landing.knee_angle", "rad",
      "phi_b^d of the landing impedance", open_closed(0, kPi), kAfterCrouch));
  t.push_back(number<c, l, &L::torque_limit>(
      ParamId::landing_torque_limit, "control.landing.torque_limit", "N·m",
      "|Gamma_b| limit of the landing impedance; 0 = off", at_least(0), kAfterCrouch));
  add_ankle(t);
}

void add_springs(std::vector<ParamRow>& t) {
  t.push_back(number<&Params::springs, &SpringParams::k_knee>(
      ParamId::k_knee, "springs.k_knee", "N·m/rad", "knee spring stiffness k_b^s (22)",
      at_least(0)));
  t.push_back(number<&Params::springs, &SpringParams::k_hip>(
      ParamId::k_hip, "springs.k_hip", "N·m/rad", "hip spring stiffness k_c^s (22)", at_least(0)));
}

// landing.*: the contact model and the Hunt-Crossley ground (docs/landing.md).
void add_landing(std::vector<ParamRow>& t) {
  constexpr auto s = &Params::sim;
  t.push_back(choice<s, &SimOptions::contact>(
      ParamId::contact, "landing.contact",
      "bilateral: feet stay down after touchdown (R_y < 0 is reported); unilateral: the biped "
      "may leave the ground again; compliant: a Hunt-Crossley ground force from the first "
      "contact on, no impact (landing.compliant.*)",
      kAfterCrouch));
  using G = CompliantGround;
  constexpr auto g = &SimOptions::ground;
  t.push_back(number<s, g, &G::stiffness>(
      ParamId::ground_stiffness, "landing.compliant.stiffness", "N/m^n",
      "k of the ground force F = k delta^n (1 + 3/2 c ddelta)", above(0), kAfterCrouch));
  t.push_back(number<s, g, &G::exponent>(ParamId::ground_exponent, "landing.compliant.exponent", "",
                                         "n of that force (1 linear, 1.5 Hertz)", closed(1, 3),
                                         kAfterCrouch));
  t.push_back(number<s, g, &G::damping>(ParamId::ground_damping, "landing.compliant.damping", "s/m",
                                        "Hunt-Crossley damping c of that force", at_least(0),
                                        kAfterCrouch));
  t.push_back(number<&Params::control, &ControlParams::forward, &ForwardControl::friction>(
      ParamId::friction, "landing.friction", "",
      "mu: a forward jump whose |R_x| / R_y on the ground (or impulse ratio) exceeds it ends "
      "with status slip (docs/forward.md)",
      open_closed(0, 10), kForward));
}

// simulation.tol_scale.<phase>: the factor of rtol and atol in each phase.
void add_tolerance_scales(std::vector<ParamRow>& t) {
  constexpr auto s = &Params::sim;
  constexpr auto ts = &SimOptions::tol_scale;
  using T = ToleranceScale;
  const std::string p = "simulation.tol_scale.";
  const std::string f = "factor of rtol and atol ";
  const ParamRange r = open_closed(0, 1e6);
  t.push_back(number<s, ts, &T::crouch>(ParamId::tol_scale_crouch, p + "crouch", "",
                                        f + "in the crouch", r, {false, Phase::crouch, true}));
  t.push_back(number<s, ts, &T::thrust>(
      ParamId::tol_scale_thrust, p + "thrust", "",
      f + "in the thrust (it sets the take-off state the summary depends on most)", r,
      {true, Phase::thrust, true}));
  t.push_back(number<s, ts, &T::flight>(ParamId::tol_scale_flight, p + "flight", "",
                                        f + "in the flight (ascent and descent)", r,
                                        {true, Phase::flight_ascent, true}));
  t.push_back(number<s, ts, &T::straighten>(ParamId::tol_scale_straighten, p + "straighten", "",
                                            f + "from touchdown to t_end", r,
                                            {true, Phase::straighten, true}));
}

void add_simulation(std::vector<ParamRow>& t) {
  using S = SimOptions;
  constexpr auto s = &Params::sim;
  t.push_back(number<s, &S::t_end>(ParamId::t_end, "simulation.t_end", "s", "end time of the run",
                                   open_closed(0, 1e4)));
  t.push_back(choice<s, &S::integrator>(
      ParamId::integrator, "simulation.integrator",
      "stepper: rodas5p (Rodas5P 5(4), linearly implicit, on fixed-size Eigen; fastest on this "
      "stiff problem), rosenbrock4_eigen (Kaps-Rentrop 4(3), the same implementation), "
      "rosenbrock4 (Kaps-Rentrop 4(3), odeint/uBLAS), dopri5 (odeint Dormand-Prince 5(4)), "
      "bulirsch_stoer (odeint; needs rtol <= 1e-10 for 1e-6 accuracy)"));
  t.push_back(number<s, &S::rtol>(
      ParamId::rtol, "simulation.rtol", "",
      "relative error tolerance of the stepper (times the phase's tol_scale)", open(0, 1)));
  t.push_back(number<s, &S::atol>(
      ParamId::atol, "simulation.atol", "",
      "absolute error tolerance of the stepper (state units; times tol_scale)", open(0, 1)));
  add_tolerance_scales(t);
  t.push_back(number<s, &S::sample_rate>(
      ParamId::sample_rate, "simulation.sample_rate", "Hz",
      "rows of timeseries.csv per second (events always get a row)", open_closed(0, 1e7)));
  t.push_back(number<s, &S::max_step>(ParamId::max_step, "simulation.max_step", "s",
                                      "largest integration step", above(0)));
  t.push_back(number<s, &S::constraint_rate>(
      ParamId::constraint_rate, "simulation.constraint_rate", "1/s",
      "rate a of the Baumgarte terms holding x_G on its vertical after touchdown (0 = off)",
      closed(0, 1e4), kAfterCrouch));
  t.push_back(integer<s, &S::max_steps>(ParamId::max_steps, "simulation.max_steps",
                                        "step-count limit; more is a numerical failure",
                                        closed(1, 1e12), "[1, 1e12]"));
  // Not a config key: the width of an event's bracket.
  t.push_back(number<s, &S::event_tol>(ParamId::event_tol, "simulation.event_tol", "s",
                                       "width of the bracket that locates an event", open(0, 1),
                                       {false, std::nullopt, false}));
}

std::vector<ParamRow> build_table() {
  std::vector<ParamRow> t;
  t.push_back(number<&Params::biped, &Biped::gravity>(ParamId::gravity, "biped.gravity", "m/s^2",
                                                      "gravitational acceleration g", above(0)));
  add_link<&Biped::shin>(t, ParamId::shin_length, "shin");
  add_link<&Biped::thigh>(t, ParamId::thigh_length, "thigh");
  add_link<&Biped::trunk>(t, ParamId::trunk_length, "trunk");
  add_foot(t);
  add_control(t);
  add_springs(t);
  add_landing(t);
  add_simulation(t);
  // ParamId indexes the table: a row out of place would be read as another parameter.
  if (t.size() != kParamCount) throw std::logic_error("param_table: a ParamId without its row");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i].id != static_cast<ParamId>(i))
      throw std::logic_error("param_table: " + t[i].path + " is out of ParamId order");
  return t;
}

}  // namespace

std::span<const ParamRow> param_table() {
  static const std::vector<ParamRow> t = build_table();
  return t;
}

std::string range_text(const ParamRange& r, NumberSpelling spelling) {
  auto n = [spelling](double v) { return number_text(v, spelling); };
  if (r.lo == -kInf && r.hi == kInf) return "any finite number";
  if (r.hi == kInf) return std::string(r.lo_open ? "> " : ">= ") + n(r.lo);
  if (r.lo == -kInf) return std::string(r.hi_open ? "< " : "<= ") + n(r.hi);
  return std::string(r.lo_open ? "(" : "[") + n(r.lo) + ", " + n(r.hi) + (r.hi_open ? ")" : "]");
}

std::string naming_key(std::string_view text, ParamId key) {
  std::string s(text);
  if (key == ParamId::count) return s;
  const std::size_t at = s.find("{}");
  if (at != std::string::npos) s.replace(at, 2, param_row(key).path);
  return s;
}

bool written_feet_keys(const Params& p) {
  return has_feet(p.biped.foot) || p.biped.foot != Foot{} || p.control.ankle != AnkleControl{};
}

bool written_forward_keys(const Params& p) { return p.control.forward != ForwardControl{}; }

WrittenKeys written_keys(const Params& p) {
  WrittenKeys w{written_feet_keys(p), written_forward_keys(p), {}};
  static const Params defaults{};
  for (const ParamRow& r : param_table()) {
    if (!r.only_if_set) continue;
    const bool differs = r.kind == ParamKind::choice ? r.get_text(p) != r.get_text(defaults)
                                                     : r.get(p) != r.get(defaults);
    w.set[static_cast<std::size_t>(r.id)] = differs;
  }
  return w;
}

const ParamRow& param_row(ParamId id) { return param_table()[static_cast<std::size_t>(id)]; }

}  // namespace jumpsim
