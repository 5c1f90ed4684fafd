biped:
  shin: &l {length: 0.5, mass: 9.2, inertia: 1.1, com: 0.18}
  thigh: *l
