control:
  kp: [1, 2]
