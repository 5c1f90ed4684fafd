control:
  kp: 0x10
