"""jumpsim_plot: the figures and animations of one jumpsim run (scripts/plot_run.py is its
command line and lists the figures it writes, FIGURES; scripts/plot_sweep.py draws the sweeps
with the same style), and the forward jump's sweep figure (scripts/plot_forward_sweep.py).

Modules, one per figure family:
  run_data     the run directory read and checked (Run)
  style        the look of every figure: matplotlib settings, sizes, line styles, titles
  time_axes    the time axis, phase lines, title and clip notes the time-series figures share
  stick        Fig. 4, the stick figures
  kinematics   Figs. 5, 6, 8: rises, velocity of the centre of mass, knee angle
  forces       Fig. 7, the ground reaction
  energy       Fig. 9 torques, Fig. 10 energy, joint power, energy balance
  animation    jump.gif / jump.mp4
  player       jump.html
  manifest     the fingerprint of the plotted data (docs/figures/MANIFEST)
  forward_sweep  the forward jump's Fig. 11: distance and CoM rise vs W from a sweep's results.csv
Input reading and the model's kinematics are in scripts/jumpsim_plotlib.py, shared with
plot_sweep.py.
"""
