biped:
  shin: {com: 0.6}
