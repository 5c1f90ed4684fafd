control:
  kp: {a: 1}
