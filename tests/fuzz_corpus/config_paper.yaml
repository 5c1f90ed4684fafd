# The paper's jump (Aoustin & Formalskii, Section 3): Γbp = 300 N·m, no springs. SI units.
# Every key is listed with its default; a config may give only what it changes.
biped:
  gravity: 9.81                      # m/s^2
  shin:  {length: 0.5,  mass: 9.2,  inertia: 1.1,  com: 0.18}   # m, kg, kg·m^2 about the CoM, m from lower joint
  thigh: {length: 0.41, mass: 17.2, inertia: 0.51, com: 0.23}
  trunk: {length: 0.84, mass: 48.6, inertia: 3.91, com: 0.39}
control:
  kp: 40000                          # N·m/rad, PD (19) in every phase
  kv: 4000                           # N·m·s/rad
  crouch:
    knee_angle: 2.36                 # rad, φb^d while crouching
    torque_floor: -12                # N·m, lower limit of the crouch knee torque
    switch_delta: 5.0e-4             # Δ of the crouch → thrust test
    switch_gamma: 5.0                # s^2, γ of that test
  thrust_torque: 300                 # N·m, Γbp (20)
  touchdown_knee_angle: 2.53         # rad, φb^d from the apex to touchdown
  straight_knee_angle: 3.141592653589793   # rad, φb^d after take-off and after touchdown
  torque_limit: 0                    # N·m, |knee torque| limit outside the crouch; 0 = off
springs:
  k_knee: 0                          # N·m/rad, k_b^s (22)
  k_hip: 0                           # N·m/rad, k_c^s
landing:
  contact: bilateral                 # bilateral: feet stay down (R_y < 0 is reported); unilateral: may hop again
simulation:
  t_end: 1.8                         # s
  integrator: rodas5p                # rodas5p | rosenbrock4_eigen | rosenbrock4 | dopri5 | bulirsch_stoer
  rtol: 1.0e-7
  atol: 1.0e-9
  tol_scale: {crouch: 3, thrust: 1, flight: 3, straighten: 3}   # rtol and atol × this, per phase
  sample_rate: 1000                  # Hz, rows of timeseries.csv (events always get a row)
  max_step: 0.02                     # s, largest step
  max_steps: 2000000                 # step-count limit
