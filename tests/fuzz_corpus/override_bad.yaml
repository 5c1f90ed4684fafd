control.kp.x=5
simulation: {t_end: 1}
