control.thrust_torque=600
control:
  kp: 1000
