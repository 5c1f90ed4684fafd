base: &b {kp: 1}
control:
  <<: *b
