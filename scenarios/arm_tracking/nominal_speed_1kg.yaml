# The RX60 follows random joint trajectories at nominal speed holding 1 kg.
experiment: arm_tracking
description: TCP tracking error on random joint trajectories at the RX60's nominal joint speeds with a 1 kg payload.
scene:
  floor: hard
  storage_box: false
params:
  payload_kg: 1.0
  speed_fraction: 1.0
trials: 6
quick_trials: 2
seed: 5
expect:
  max_tcp_error_mm: {max: 1.0, stat: max}
  peak_speed_fraction: {min: 0.95, stat: max}
