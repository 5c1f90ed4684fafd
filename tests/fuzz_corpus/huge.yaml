control: {kp: 1e999}
