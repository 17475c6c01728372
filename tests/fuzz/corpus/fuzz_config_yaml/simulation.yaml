# The physics engine's settings and the rules that end a run
# (foothold::SimulationParams), for `foothold walk --sim FILE`.
#
# Every key is optional; a missing key keeps the default shown here, an
# unknown key is an error. Units: metres, seconds; angles in degrees in keys
# ending in _deg. docs/simulator.md explains each setting and measures what
# the solver settings cost in speed and in slip ("Speed").

time_step: 0.0066666666666666671  # fixed physics step [s], (0, 0.01]; 1/150 s = 3 steps per servo frame
direct_solver: true            # ODE's direct solver (dWorldStep, exact LCP); false: QuickStep (configs/simulation-quickstep.yaml)
solver_iterations: 20          # QuickStep only: iterations per step, 1..1000
solver_relaxation: 1.3         # QuickStep only: successive over-relaxation factor, (0, 2)
erp: 0.2                       # global error reduction of the joints [-], (0, 1]
cfm: 1.0e-5                    # global constraint force mixing (joint softness), >= 0
contact_erp: 0.2               # error reduction of the foot contacts [-], (0, 1]
contact_cfm: 1.0e-5            # constraint force mixing of the foot contacts, >= 0
max_contacts_per_foot: 3       # contact points per foot and step, 1..8
servo_frame_period: 0.02       # a servo takes a new noisy reference this often [s] (50 Hz PWM), >= time_step

fall_angle_deg: 45             # |roll| or |pitch| beyond this ends the run as a fall [deg], (0, 90]
trunk_contact_tolerance: 0.0   # the trunk touches the terrain when its underside is closer than this [m], >= 0
trunk_sample_spacing: 0.01     # spacing of the points tested on the trunk's underside [m], > 0
edge_margin: 0.02              # a foot or the trunk this close to the field's edge ends the run [m], >= 0
max_linear_speed: 20.0         # a body faster than this means the simulation diverged [m/s], > 0
max_angular_speed: 500.0       # a body spinning faster than this means it diverged [rad/s], > 0
