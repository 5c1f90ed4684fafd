control: {kp: .inf}
