# yaml-cpp 0.7 would keep the first kp silently
control:
  kp: 40000
  kv: 4000
  kp: 400
