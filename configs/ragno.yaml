# Ragno, the small hexapod of Belter et al. 2010 (§III), as foothold models it.
#
# This is the default robot file and the reference for the format: every key
# is explained on its line. Units: metres, kilograms, seconds, N·m; angles in
# degrees, in keys whose names end in _deg. Unknown keys are an error, and so
# is any missing key except in the optional sections servo_error and imu.
# docs/robot.md describes the conventions in full.
#
# Frames: the trunk frame has its origin at the centre of the trunk box,
# x forward, y left, z up. Legs are LF LM LR (left, y > 0) and RF RM RR.
# What the paper states and these numbers reproduce: 2.155 kg in all; the
# robot fits in a 33 × 30 cm box; it walks with the trunk 15–70 mm above the
# ground; 120 mm is the end of its workspace. Segment lengths, masses and
# servo figures are not published; they are chosen to satisfy those facts.

name: ragno                        # free text, shown in reports

trunk:                             # a box centred on the trunk frame origin
  size: [0.16, 0.08, 0.04]         # length along x, width along y, thickness along z [m]
  mass: 1.105                      # trunk with electronics [kg]; + 6 legs × 0.175 kg = 2.155 kg

leg:                               # one geometry shared by all six legs
  coxa:                            # yaw joint at the mount, axis parallel to the trunk z axis
    length: 0.040                  # coxa axis to femur axis, a horizontal segment [m]
    mass: 0.055                    # coxa segment with the femur servo it carries [kg]
    limits_deg: [-50, 50]          # 0 = leg along its mount yaw; + swings the foot forward [deg]
    servo_gain: 20.0               # P servo: commanded speed per radian of error [1/s]
    max_torque: 1.0                # servo torque limit [N·m] (≈ 10 kg·cm hobby servo)
    max_speed_deg_per_s: 300       # servo speed limit [deg/s] (0.2 s per 60°)
  femur:                           # pitch joint at the end of the coxa
    length: 0.070                  # femur axis to tibia axis (the knee) [m]
    mass: 0.075                    # femur segment with the tibia servo it carries [kg]
    limits_deg: [-20, 100]         # 0 = femur horizontal; + raises the knee [deg]; -20 sets the 12 cm edge
    servo_gain: 20.0               # [1/s]
    max_torque: 1.0                # [N·m]
    max_speed_deg_per_s: 300       # [deg/s]
  tibia:                           # pitch joint at the knee
    length: 0.110                  # knee axis to the centre of the foot sphere [m]
    mass: 0.045                    # tibia segment with the foot [kg]
    limits_deg: [-160, -30]        # 0 = straight on from the femur; + raises the foot; < 0 = knee up [deg]
    servo_gain: 20.0               # [1/s]
    max_torque: 1.0                # [N·m]
    max_speed_deg_per_s: 300       # [deg/s]
  foot:                            # spherical foot at the tip of the tibia
    radius: 0.008                  # [m]; the kinematic "foot" is the sphere's centre
    friction: 0.6                  # Coulomb friction coefficient against the terrain [-]

mounts:                            # coxa axis position in the trunk frame [m] and the leg's yaw at coxa 0 [deg]
  LF: {position: [0.065, 0.040, 0.0], yaw_deg: 45}      # left front: front-left corner, pointing 45° forward of +y
  LM: {position: [0.000, 0.040, 0.0], yaw_deg: 90}      # left middle: left side, pointing along +y
  LR: {position: [-0.065, 0.040, 0.0], yaw_deg: 135}    # left rear: rear-left corner, pointing 45° back of +y
  RF: {position: [0.065, -0.040, 0.0], yaw_deg: -45}    # right front: mirror of LF
  RM: {position: [0.000, -0.040, 0.0], yaw_deg: -90}    # right middle: mirror of LM
  RR: {position: [-0.065, -0.040, 0.0], yaw_deg: -135}  # right rear: mirror of LR

nominal_stance:                    # the posture the flat-ground gait is built around
  trunk_height: 0.040              # default clearance of the trunk underside above flat ground [m]
  min_trunk_height: 0.015          # lowest clearance the controller may use [m] (paper: 15 mm)
  max_trunk_height: 0.070          # highest clearance the controller may use [m] (paper: about 70 mm)
  feet:                            # foot centre (x, y) in the trunk frame [m]; z follows from the trunk height
    LF: [0.135, 0.110]             # about 0.10 m out from the mount along its yaw
    LM: [0.000, 0.140]             # 0.10 m out from the mount
    LR: [-0.135, 0.110]            # about 0.10 m out from the mount
    RF: [0.135, -0.110]            # mirror of LF
    RM: [0.000, -0.140]            # mirror of LM
    RR: [-0.135, -0.110]           # mirror of LR

servo_error:                       # optional: the real robot's foot-position error, for the simulator
  dead_band_deg: 0.3               # servo errors below this produce no motion [deg]
  reference_noise_deg: 0.5         # std of zero-mean noise added to every reference angle [deg]

imu:                               # optional: the MEMS inclinometer measuring trunk pitch and roll
  angle_noise_deg: 0.5             # std of the pitch and roll readings [deg]
