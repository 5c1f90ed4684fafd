biped:
  shin:
    mass: [9.2, 17.2]
