simulation:
  t_end: .nan
