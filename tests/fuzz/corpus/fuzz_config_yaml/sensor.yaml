# Structured-light sensor (laser stripe projector + camera) of Ragno, the small
# hexapod of configs/ragno.yaml (16 x 8 x 4 cm trunk, 4 cm above the ground:
# trunk origin 6 cm up).
# These are the built-in defaults of StructuredLightSensorParams; every key is
# optional and unknown keys are an error. Units: metres, seconds, degrees
# where the key says _deg. Frames: trunk x forward, y left, z up.
# See docs/mapping.md.

projector:
  position: [0.10, 0.0, 0.07]  # in the trunk frame [m]: mast 2 cm ahead of the trunk's front, 5 cm above its top
  roll_deg: 0.0
  pitch_deg: 30.0              # down-tilt: the stripe falls 22.5 cm ahead of the projector
  yaw_deg: 0.0
  fan_angle_deg: 60.0          # angular width of the stripe (30 cm wide on flat ground)
  points_per_stripe: 200       # rays in the fan: one measured point each

camera:
  position: [0.10, 0.0, 0.03]  # in the trunk frame [m]: 4 cm below the projector

frame_rate: 25.0               # [Hz]
max_range: 1.0                 # points farther from the camera are lost [m]
occlusion_tolerance: 0.0001    # terrain this little above a sight line does not occlude [m]

noise:                         # range error along the laser ray, sigma = base + k * range^2
  sigma_base: 0.0005           # [m]
  sigma_per_range_squared: 0.015  # k [1/m]: 1.4 mm at the stripe centre (0.24 m)

artifacts:                     # light spots mistaken for the stripe
  probability_per_frame: 0.05  # chance of one spot in a frame
  magnitude: 0.1               # range offset along the ray: +-U(0.5, 1) * magnitude [m]
  max_points: 4                # neighbouring stripe points one spot replaces (1..max)
