// The foot's parameters (biped.foot.*, docs/feet.md): both feet together, like the other links.
// mass 0, the default, is the paper's biped without feet.
#pragma once

namespace jumpsim {

// The foot link, joined to the shin at the ankle. Lengths along the sole from the ankle's
// projection on it: the heel behind (−X when the foot is flat), the toe ahead (+X, the front).
struct Foot {
  double mass = 0.0;     // m_f, kg (0: no feet, the paper's legs)
  double inertia = 0.0;  // I_f about the foot's centre of mass, kg·m²
  double com = 0.0;      // c_f, centre of mass ahead of the ankle, parallel to the sole, m
  double heel = 0.0;     // l_h, heel behind the ankle along the sole, m
  double toe = 0.0;      // l_t, toe ahead of the ankle along the sole, m
  double height = 0.0;   // h, ankle above the sole, m
  bool operator==(const Foot&) const = default;
};

// control.ankle.strategy: the jump with feet's own laws, or the paper's pivot on the foot (the
// limit of a vanishing foot, docs/feet.md "The whole jump as the foot vanishes"): no push (Γa = 0
// in the thrust), a take-off from flat feet where the heel's reaction reaches 0, and from the
// first contact on the ankle locked, the foot a pivot on that sole point with x_G held over it.
enum class AnkleStrategy { feet, pivot };

// The ankle's laws (control.ankle.*, docs/feet.md), one per phase of the jump with feet: passive
// (Γa = 0, the paper's pivot) in the crouch and after the heel strike, a plantar-flexion push in
// the thrust, a PD on the foot's angle β in flight and while the foot rolls down to flat.
struct AnkleControl {
  // The push, thrust start to take-off: Γa = kp (β − β_push) + kv β̇ (the flight gains), limited
  // to [0, Γap] — the constant Γap while the foot is flat, fading as the heel rises to β_push.
  double thrust_torque = 120.0;     // Γap, N·m
  double push_foot_angle = -0.35;   // β_push, rad (< 0: the heel up)
  double flight_foot_angle = -0.3;  // β^d in flight, rad (< 0: toes down, to land toe first)
  double flight_kp = 400.0;         // Γa = kp (β − β^d) + kv β̇ in flight, N·m/rad
  double flight_kv = 20.0;          // N·m·s/rad
  double landing_kp = 50.0;         // the same to β^d = 0 (flat) from touchdown to heel strike
  double landing_kv = 10.0;
  AnkleStrategy strategy = AnkleStrategy::feet;
  bool operator==(const AnkleControl&) const = default;
};

// Whether a run has feet (anything else takes the paper's path unchanged).
inline bool has_feet(const Foot& f) { return f.mass > 0.0; }

}  // namespace jumpsim
