control: {kp: !!float 5, kv: !!str 4}
