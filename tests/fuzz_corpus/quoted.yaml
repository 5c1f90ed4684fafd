control:
  kp: "40000"
