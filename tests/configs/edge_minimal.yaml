# Only what changes; everything else keeps its default.
control: {thrust_torque: 600}
springs:
