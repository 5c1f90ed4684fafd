// The phase table of the jump with feet (docs/feet.md): per phase its contact set, the knee's and
// the ankle's laws, the guards it watches and its energy group. Its own table, beside the paper's
// (phase_table.hpp), which it does not touch.
#pragma once

#include <algorithm>
#include <array>
#include <string_view>

#include "controller.hpp"
#include "feet_dynamics.hpp"
#include "phase.hpp"
#include "result.hpp"

namespace jumpsim {

enum class FeetPhase {
  crouch,          // flat feet, knee PD to the crouch angle (the paper's, with its floor)
  thrust,          // flat feet, knee Γbp, ankle push Γap, until the heel's reaction reaches 0
  heel_rise,       // on the toes (a passive pivot), the same torques, until the toe's reaches 0
  flight_ascent,   // knee PD to straight, ankle PD to the flight foot angle, until the apex
  flight_descent,  // knee PD to the touchdown angle, until a sole point meets the ground
  foot_roll,       // on the first sole point (held: bilateral, as the paper's landing), the
                   // landing law, foot PD to flat, until the other end meets the ground
  straighten,      // flat feet after the heel strike, the landing law; the ankle holds x_G over
                   // the foot, the hip the trunk upright, to t_end
  // landing.contact = compliant (feet_compliant.hpp): from the first contact on, the Hunt–Crossley
  // force at each sole point, the foot free in y and β, the first point's x held (no slip).
  compliant_roll,        // foot_roll's laws until the other end meets the ground (no impact)
  compliant_straighten,  // straighten's laws on the compliant ground, to t_end
};
inline constexpr int kFeetPhaseCount = 9;

enum class AnkleLaw {
  passive,     // Γa = 0: the paper's pivot (the foot is at rest on the ground)
  push,        // Γa = kp (β − β_push) + kv β̇ in [0, control.ankle.thrust_torque]
  hold_pd,     // the same PD to the foot angle of the take-off (the ascent: the toe leaves clean)
  flight_pd,   // Γa = kp (β − β^d) + kv β̇ to control.ankle.flight_foot_angle
  landing_pd,  // the same to β^d = 0 with the landing gains
  holds_com,   // solved (AnkleMode::com_x): x_G held over the flat foot, the hip given (a PD)
  // The same aim as a law of the state (feet_compliant.hpp: compliant_ankle_torque), for the
  // compliant ground, where the foot is free in y and β and a solved Γa would only spin it.
  holds_com_law
};

// The guards, each firing where its value goes from > 0 to ≤ 0.
enum class FeetGuard {
  thrust_switch,  // the paper's crouch → thrust test holds
  heel_unload,    // R_y at the heel = 0
  toe_unload,     // R_y at the toe = 0
  heel_height,    // the heel's y = 0
  toe_height,     // the toe's y = 0
  apex,           // ẏ_G = 0
  touchdown,      // the lower sole point's y = 0
  // The compliant ground's (feet_compliant.hpp), each a sole point's penetration δ = −y:
  toe_depth,         // δ_toe = 0 rising: the toe leaves the ground
  heel_depth,        // δ_heel = 0 rising
  toe_compression,   // δ̇_toe = 0 with δ_toe > 0 (+1 out of the ground): a penetration's maximum
  heel_compression,  // the same at the heel
};
inline constexpr int kMaxFeetGuards = 6;

struct FeetPhaseRow {
  FeetPhase phase;
  std::string_view name;
  Phase paper;          // the paper's phase it belongs to (the CSV's `phase` column, W's groups)
  FootContact contact;  // foot_roll: toe here, the heel where the heel met the ground first
  KneeLaw knee;
  AnkleLaw ankle;
  HipMode hip;  // what Γc is solved from (feet_jump.cpp sets the targets)
  std::array<FeetGuard, kMaxFeetGuards> guards;
  int guard_count;
  int energy_group;  // index of Summary::W_by_phase
};

namespace feet_phases_detail {
using G = FeetGuard;
// clang-format off
inline constexpr std::array<FeetPhaseRow, kFeetPhaseCount> kRows = {{
  {FeetPhase::crouch, "crouch", Phase::crouch, FootContact::flat, KneeLaw::crouch_pd,
   AnkleLaw::passive, HipMode::com_x, {G::thrust_switch, G::heel_unload, G::toe_unload}, 3, 0},
  {FeetPhase::thrust, "thrust", Phase::thrust, FootContact::flat, KneeLaw::thrust,
   AnkleLaw::push, HipMode::momentum, {G::heel_unload, G::toe_unload, G::heel_unload}, 2, 1},
  {FeetPhase::heel_rise, "heel_rise", Phase::thrust, FootContact::toe, KneeLaw::thrust,
   AnkleLaw::push, HipMode::momentum, {G::toe_unload, G::heel_height, G::toe_unload}, 2, 1},
  {FeetPhase::flight_ascent, "flight_ascent", Phase::flight_ascent, FootContact::none,
   KneeLaw::straight_pd, AnkleLaw::hold_pd, HipMode::ankle_x, {G::apex, G::touchdown, G::apex}, 2, 2},
  {FeetPhase::flight_descent, "flight_descent", Phase::flight_descent, FootContact::none,
   KneeLaw::touchdown_pd, AnkleLaw::flight_pd, HipMode::ankle_x,
   {G::touchdown, G::touchdown, G::touchdown}, 1, 2},
  {FeetPhase::foot_roll, "foot_roll", Phase::straighten, FootContact::toe, KneeLaw::landing,
   AnkleLaw::landing_pd, HipMode::com_x, {G::heel_height, G::toe_unload, G::heel_height}, 1, 3},
  {FeetPhase::straighten, "straighten", Phase::straighten, FootContact::flat, KneeLaw::landing,
   AnkleLaw::holds_com, HipMode::given, {G::heel_unload, G::toe_unload, G::heel_unload}, 0, 3},
  // On the heel first, the compliant roll's guards are the toe's (as foot_roll's).
  {FeetPhase::compliant_roll, "compliant_roll", Phase::landing, FootContact::toe_x,
   KneeLaw::landing, AnkleLaw::landing_pd, HipMode::com_x,
   {G::heel_height, G::toe_depth, G::toe_height, G::toe_compression}, 4, 4},
  {FeetPhase::compliant_straighten, "compliant_straighten", Phase::landing, FootContact::toe_x,
   KneeLaw::landing, AnkleLaw::holds_com_law, HipMode::given,
   {G::toe_depth, G::toe_height, G::heel_depth, G::heel_height, G::toe_compression,
    G::heel_compression}, 6, 4},
}};
// clang-format on
constexpr bool rows_in_order() {
  for (int i = 0; i < kFeetPhaseCount; ++i)
    if (static_cast<int>(kRows[i].phase) != i) return false;
  return true;
}
static_assert(rows_in_order(), "the table is indexed by its enum");
}  // namespace feet_phases_detail

inline const FeetPhaseRow& feet_phase_row(FeetPhase p) {
  return feet_phases_detail::kRows[static_cast<int>(p)];
}

// The laws that the jump with feet and the forward jump (forward_law.cpp) share. After the heel
// strike the flat foot's ankle holds x_G over the sole's middle (the hip's law of the contact, at a
// slower rate a_A: with a = 10 1/s the centre of pressure it asks for lies far behind the heel);
// the ankle is the paper's passive pivot no more: the centre of pressure may lie anywhere on the
// sole (docs/feet.md).
inline constexpr double kAnkleComRate = 3.0;  // a_A, 1/s
// The hip holding the trunk upright: Γc_act = kp α3 + kv α̇3 (Γc > 0 turns the trunk back).
inline constexpr double kTrunkKp = 1000.0, kTrunkKv = 200.0;  // N·m/rad, N·m·s/rad
inline double trunk_pd(double alpha3, double dalpha3) {
  return kTrunkKp * alpha3 + kTrunkKv * dalpha3;
}

// The ankle torque of a law at (β, β̇), N·m; beta_hold is the take-off's foot angle (hold_pd).
inline double ankle_torque(const AnkleControl& a, AnkleLaw law, double beta, double dbeta,
                           double beta_hold) {
  switch (law) {
    case AnkleLaw::passive:
    case AnkleLaw::holds_com:      // solved by feet_dynamics, not a law of (β, β̇)
    case AnkleLaw::holds_com_law:  // a law of the whole state (feet_jump.cpp)
      return 0.0;
    case AnkleLaw::push:
      return std::clamp(a.flight_kp * (beta - a.push_foot_angle) + a.flight_kv * dbeta, 0.0,
                        a.thrust_torque);
    case AnkleLaw::hold_pd:
      return a.flight_kp * (beta - beta_hold) + a.flight_kv * dbeta;
    case AnkleLaw::flight_pd:
      return a.flight_kp * (beta - a.flight_foot_angle) + a.flight_kv * dbeta;
    case AnkleLaw::landing_pd:
      return a.landing_kp * beta + a.landing_kv * dbeta;
  }
  return 0.0;
}

}  // namespace jumpsim
