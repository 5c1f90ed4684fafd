# Section 3–4: Γbp = 600 N·m, max CoM rise ≈ 0.22 m.
control:
  thrust_torque: 600
