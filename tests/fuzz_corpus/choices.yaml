landing: {contact: unilateral}
simulation: {integrator: bulirsch_stoer, max_steps: 1e6}
