control:
  thrust_torque: 0x12c
