# Gait for ground that may hold flights of steps: the default gait
# (configs/gait.yaml) with the trunk pitched to the steps under the feet and
# kept level on inclines and rough ground (docs/control.md, "Body control").
# Use it with --gait configs/gait-follow-steps.yaml.
pitch_follows_footholds: 1   # follow the pitch in full...
pitch_steps_only: true       # ...less the ground's own slope under each foot
pitch_dead_band_deg: 4       # and none of the first 4 degrees
