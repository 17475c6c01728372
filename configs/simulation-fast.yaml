# A faster engine profile: `foothold walk --sim configs/simulation-fast.yaml`.
# ODE's direct solver (an exact LCP solution every step) at 150 steps per
# second, instead of the default's QuickStep (20 iterations) at 1000.
#
# A direct step costs about the same at any step length, and the direct
# solver's walking slip hardly changes from 0.5 ms to 8 ms steps, so this
# runs the robot about 2.3x faster than the default, and its mean slip is
# closer to the direct solver at 1 ms (the accuracy reference) than the
# default's. Not yet validated by the friction tests' box rig: see
# docs/simulator.md "A faster profile" for what was measured and what not.
# Keys not given keep the defaults of configs/simulation.yaml.

direct_solver: true                 # dWorldStep: exact LCP, no iterations
time_step: 0.0066666666666666671    # 1/150 s: the 20 ms servo frame is exactly 3 steps
