control:
  kp: 1
  kp: 2
