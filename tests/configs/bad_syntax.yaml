control:
  kp: 40000
   kv: 4000
