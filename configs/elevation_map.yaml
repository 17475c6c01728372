# Robot-centred elevation map with the CAS filter (Ye & Borenstein 2004).
# These are the built-in defaults of ElevationMapParams; every key is
# optional and unknown keys are an error. The cell size is the caller's
# (foothold scan uses the terrain's) and the sensor noise model comes from the
# sensor config, so neither appears here. See docs/mapping.md.

size: [1.0, 1.0]               # window side lengths along x and y [m], centred on the robot
filter: cas                    # cas, or none (plain running mean, no gate, no spatial pass)
max_certainty: 15              # certainty cap (1..255)

# Consistency gate: |z - h| <= gate_margin + gate_sigmas * sigma, where
# sigma^2 = sensor_sigma(range)^2 + pose_sigma_position^2 + (range * pose_sigma_angle)^2
pose_sigma_position: 0.001     # [m]
pose_sigma_angle: 0.0035       # [rad] (0.2 deg)
gate_sigmas: 3.0
gate_margin: 0.0025            # height spread inside one 5 mm cell on a 45 deg slope [m]

# Spatial pass over the cells touched by a scan
artifact_max_certainty: 2      # cells this uncertain are compared with their neighbours
artifact_threshold: 0.02       # |h - weighted median| above this is an artifact [m]
neighbourhood_radius: 1        # 1: 3x3 neighbourhood, 2: 5x5
median_min_neighbours: 4       # measured neighbours needed to judge an artifact
fill_min_neighbours: 5         # measured neighbours needed to fill an unknown cell
fill_max_spread: 0.02          # ...and only when they agree within this height range [m] (.inf: always)

# The heights the decision surfaces compute K1..K4 from while walking
coefficient_smoothing: binomial3  # binomial3: 3x3 binomial mean where all 8 neighbours are known; none
