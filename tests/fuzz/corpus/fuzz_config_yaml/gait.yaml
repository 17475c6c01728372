# Tripod gait and body control of the walking controller (foothold::GaitParams).
#
# Every key is optional; a missing key keeps the default shown here, an
# unknown key is an error. Units: metres, seconds, metres per second; angles
# in degrees in keys ending in _deg. docs/control.md explains each parameter.

step_length: 0.04            # trunk advance per half-cycle walking forward/back [m], (0, 0.1]
lateral_step_length: 0.03    # trunk sideways shift per half-cycle walking left/right [m], (0, 0.1]
turn_step_deg: 8             # trunk rotation per half-cycle when turning [deg], (0, 30]
step_height: 0.025           # swing apex above the higher of lift-off and touch-down [m], (0, 0.1]
cycle_time: 1.0              # two transfer phases (one per tripod) [s], (0.1, 10]
# trunk_height: 0.04         # trunk clearance [m]; default: the robot's nominal stance height

touchdown_angle_deg: 75      # final approach of the foot, below the horizontal [deg], [30, 90]
approach_distance: 0.01      # the approach starts this far before the expected foothold [m], (0, 0.05]
touchdown_speed: 0.08        # foot speed while coming down and searching for ground [m/s], (0, 1]
max_reach_depth: 0.05        # deepest search below the expected foothold [m], (0, 0.15]
press_depth: 0.002           # after contact the target is pressed this much further [m], [0, 0.01]
adjust_speed: 0.2            # move over a foothold chosen after the swing [m/s], (0, 2]
adjust_clearance: 0.01       # lift over the terrain during that move [m], [0, 0.05]
swing_margin: 0.01           # swing clearance over the mapped terrain [m], [0, 0.1]
swing_over_mapped_terrain: true  # end-of-swing: raise the swing over mapped terrain on its path (true/false)
swing_end_radius: 0.01       # with it: the swing ends above the mapped terrain within the foot's radius plus this of its end [m], [0, 0.05]; 0 = at the nominal foothold's height
swing_reflex_lift: 0.0      # > 0: a swing foot that strikes the terrain is lifted by at most this much [m], [0, 0.05]; 0 = off
swing_reflex_speed: 0.2     # the speed of that lift [m/s], (0, 1]
select_at: end-of-swing      # end-of-swing (the paper's timing) or before-swing

trunk_terrain_clearance: 0.03  # > 0: keep the trunk underside this far above the mapped terrain under it [m], [0, 0.1]; 0 = off
trunk_support_clearance: 0.015  # > 0: no foothold so low that the six footholds' mean leaves the trunk, at its largest clearance, less than this over the mapped terrain under it [m], [0, 0.1]; 0 = off
foot_support_radius: 0.022   # a foothold needs no mapped cell within this radius higher or lower by more than foot_support_drop [m], [0, 0.1]; 0 = off
foot_support_drop: 0.015     # [m], (0, 1]
unachievable_fallback: nominal  # no foothold passes at any clearance: nominal (the foothold of the flat-ground gait) or relaxed (the planner's choice without the support tests)
height_rate: 0.05            # largest speed of the commanded trunk height [m/s], (0, 1]
height_search_step: 0.01     # trunk-height step when no foothold is acceptable [m], (0, 0.05]
levelling_gain: 2.0          # integral gain of roll/pitch levelling [1/s], [0, 50]; 0 = off
max_levelling_deg: 20        # limit of the levelling correction [deg], [0, 45]
pitch_follows_footholds: 0    # fraction of the footholds' pitch the trunk is levelled to, [0, 1]; 0 = level (the paper), 1 = follow (stairs)
pitch_steps_only: false      # follow only the footholds' pitch less the ground's slope under the feet (steps, not inclines)
pitch_dead_band_deg: 0       # pitch the levelling ignores before following [deg], [0, 45]
stand_time: 0.3              # standing before the first and after the last step [s], [0, 10]
