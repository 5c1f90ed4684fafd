control: {kp: [1
