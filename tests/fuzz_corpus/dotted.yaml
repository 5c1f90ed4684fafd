control.kp: 1
