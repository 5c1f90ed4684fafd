control: {kp: .nan, kv: nan}
