# The forward (standing long) jump (issue 24, docs/forward.md): configs/feet.yaml's biped with
# feet, leaning forward at the start, its flat feet's ankle holding the ground force's ratio
# R_x/R_y = a/g from the start to the heel's rise, the hip the force's line through G (no flight
# rotation). SI units; a key not given keeps its default. The feet are configs/feet.yaml's
# (anthropometric, docs/feet.md); landing.friction is the default 0.5 (docs/human_data.md).
biped:
  shin: {length: 0.43175, mass: 7.025, inertia: 1.0159, com: 0.14635}
  foot:
    mass: 2.175                      # kg, m_f (both feet)
    inertia: 0.0347                  # kg·m^2 about the feet's centre of mass
    com: 0.0798                      # m, ahead of the ankle along the sole
    heel: 0.0532                     # m, behind the ankle
    toe: 0.2128                      # m, ahead of the ankle
    height: 0.06825                  # m, ankle above the sole
control:
  ankle:
    thrust_torque: 120               # N·m, the push's limit, thrust start to take-off
    push_foot_angle: -0.35           # rad, the push fades as the heel rises to this foot angle
    flight_foot_angle: -0.3          # rad, toes down in flight: the landing is toe first
    flight_kp: 400                   # N·m/rad
    flight_kv: 20                    # N·m·s/rad
    landing_kp: 50                   # N·m/rad, the foot lowered to flat after touchdown
    landing_kv: 10                   # N·m·s/rad
  forward:
    acceleration: 1.5                # m/s^2, a: R_x/R_y = a/g on the flat feet in the thrust
    lean: 0.4                        # rad, the shins' forward tilt at the start
landing:
  friction: 0.5                      # mu, |R_x| <= mu R_y on the ground, else status slip
