# misspelt key: did you mean control.thrust_torque?
control:
  thrust_torqe: 600
