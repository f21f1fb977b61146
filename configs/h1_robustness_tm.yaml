# The grid of configs/h1_robustness.yaml in the time-matched protocol (H1's second protocol:
# every algorithm restarts from new starts on the surface until the slowest first run's time
# has passed, keeping its best):
#   pregrasp-bench sweep configs/h1_robustness_tm.yaml --out DIR_TM --jobs 1
scenes: ['../scenes/book_*.yaml']
config: book.yaml
protocol: time_matched
grid:
  arm_aware_push: [true, false]
  push_arm.reach_map_resolution_m: [0.05, 0.02]
  cost_scale_per_m: [50.0, 100.0, 200.0]
