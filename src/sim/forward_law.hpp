// The forward jump's laws on the biped with feet (docs/forward.md): the leaning start and the
// push's force ratio. The rest of the jump (flight, touchdown at the new place, the landing) is
// the jump with feet's own, whose laws are relative to the feet already.
#pragma once

#include "feet_dynamics.hpp"
#include "feet_phases.hpp"
#include "forward_control.hpp"

namespace jumpsim {

// The rest state of a forward jump: the shins tilted forward by θ = f.lean about the ankle
// (α1 = −θ: the knees bent by θ, thighs and trunk upright), the feet flat on the ground, x_G = 0.
Vec6 forward_start(const FeetModel& m, const ForwardControl& f);

// The forward jump's law in phase p, in place of the feet jump's. The crouch's ankle holds x_G at
// 0, where the lean put it ahead of the ankle (AnkleMode::com_x, the flat foot's ankle strategy),
// its hip the trunk upright (a PD; hip_spring, the hip spring's torque, added). The
// thrust's ankle holds the ground force's ratio R_x/R_y = r = a/g (AnkleMode::force_ratio,
// ẍ_G − r ÿ_G = r g), its hip the force's line through G (HipMode::momentum, Ḣ_G = −k H_G, k =
// momentum_rate), so that the flight has no rotation. If the heel comes off before the take-off
// the ankle is passive on the toe (there the force's line through G and the toe sets the ratio:
// an ankle row for it would be singular where the line's slope is a/g), the hip as the feet
// jump's (momentum). After touchdown x_G's capture is a force ratio, R_x/R_y = r = the capture's
// ẍ_G / g limited to ±0.2: in the foot roll the hip's (com_x with hip_ratio, damping ẋ_G at
// 3 1/s), after the heel strike the ankle's (force_ratio, leading x_G to x_ref, over the new sole's
// middle, at 3 1/s). Elsewhere `in` stays the feet jump's.
void forward_law(const FeetModel& m, const ForwardControl& f, FeetPhase p, const Vec6& q,
                 const Vec6& qd, double momentum_rate, double hip_spring, double x_ref,
                 FeetInput& in);

// Whether a flat foot's vertical force has vanished as a whole (below 1e-6 M g): the forward
// push, whose centre of pressure stays on the sole as R_y falls, takes off from flat feet, both
// reactions reaching 0 together, where the vertical one rolls onto the toe first.
bool flat_takeoff(const FeetModel& m, const FeetAccel& a);

}  // namespace jumpsim
