control: {crouch: {knee_angle: 2, torque_floor: -5, switch_delta: 1e-4, switch_gamma: 0}}
