# The iterative engine profile, an alternative to the default: ODE's
# QuickStep solver (20 iterations, over-relaxation 1.3) at 1 ms steps.
# `foothold walk --sim configs/simulation-quickstep.yaml`.
#
# With kinetic Coulomb friction (no sideways friction while a foot slides)
# QuickStep's 20 iterations do not converge: on rough ground its mean slip is
# 2.3x the direct solver's (docs/simulator.md "Engine profiles"). Kept for
# comparison and for the friction tests' box, whose four redundant corner
# contacts the direct solver cannot always solve.
# Keys not given keep the defaults of configs/simulation.yaml.

direct_solver: false         # QuickStep
time_step: 0.001             # [s]
solver_iterations: 20
solver_relaxation: 1.3
