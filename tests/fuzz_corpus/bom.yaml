control: {kp: 1}
