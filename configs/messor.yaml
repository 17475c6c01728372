# A larger hexapod, loosely modelled on the Messor class of walking robots
# (≈ 4.5 kg, 0.3 m trunk). The numbers are illustrative, not measurements of
# a real machine: this file exists to show (and test) that a robot of other
# dimensions loads without code changes. Format and conventions: see
# configs/ragno.yaml, where every key is explained, and docs/robot.md.

name: messor-like                  # free text, shown in reports

trunk:
  size: [0.30, 0.16, 0.06]         # length x, width y, thickness z [m]
  mass: 2.34                       # [kg]; + 6 legs × 0.36 kg = 4.5 kg

leg:
  coxa:
    length: 0.055                  # [m]
    mass: 0.12                     # [kg]
    limits_deg: [-60, 60]          # [deg]
    servo_gain: 20.0               # [1/s]
    max_torque: 3.7                # [N·m] (a Dynamixel RX-28 class servo)
    max_speed_deg_per_s: 360       # [deg/s]
  femur:
    length: 0.160                  # [m]
    mass: 0.14                     # [kg]
    limits_deg: [-30, 100]         # [deg]
    servo_gain: 20.0               # [1/s]
    max_torque: 3.7                # [N·m]
    max_speed_deg_per_s: 360       # [deg/s]
  tibia:
    length: 0.230                  # [m]
    mass: 0.10                     # [kg]
    limits_deg: [-160, -30]        # [deg]
    servo_gain: 20.0               # [1/s]
    max_torque: 3.7                # [N·m]
    max_speed_deg_per_s: 360       # [deg/s]
  foot:
    radius: 0.015                  # [m]
    friction: 0.6                  # [-]

mounts:                            # [m], [deg]
  LF: {position: [0.13, 0.07, 0.0], yaw_deg: 45}
  LM: {position: [0.00, 0.08, 0.0], yaw_deg: 90}
  LR: {position: [-0.13, 0.07, 0.0], yaw_deg: 135}
  RF: {position: [0.13, -0.07, 0.0], yaw_deg: -45}
  RM: {position: [0.00, -0.08, 0.0], yaw_deg: -90}
  RR: {position: [-0.13, -0.07, 0.0], yaw_deg: -135}

nominal_stance:
  trunk_height: 0.10               # [m]
  min_trunk_height: 0.05           # [m]
  max_trunk_height: 0.16           # [m]
  feet:                            # [m], about 0.20 m out from each mount
    LF: [0.27, 0.21]
    LM: [0.00, 0.28]
    LR: [-0.27, 0.21]
    RF: [0.27, -0.21]
    RM: [0.00, -0.28]
    RR: [-0.27, -0.21]

servo_error:
  dead_band_deg: 0.2               # [deg]
  reference_noise_deg: 0.3         # [deg]

imu:
  angle_noise_deg: 0.3             # [deg]
