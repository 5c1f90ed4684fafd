# Section 4: springs in knee (75 N·m/rad) and hip (61 N·m/rad) with a weaker thrust, Γbp = 260 N·m,
# give the paper's 0.0913 m rise for less energy.
control:
  thrust_torque: 260
springs:
  k_knee: 75
  k_hip: 61
