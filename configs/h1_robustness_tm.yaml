# The grid of configs/h1_robustness.yaml in the time-matched protocol (H1's second protocol:
# every algorithm restarts from new starts on the surface until the slowest first run's time
# has passed, keeping its best), without the 2 cm reach map (the single protocol has it) and
# without the plain lattice (below).
#   pregrasp-bench sweep configs/h1_robustness_tm.yaml --out DIR_TM --jobs 2
scenes: ['../scenes/book_*.yaml']
config: book.yaml
protocol: time_matched
grid:
  # The paper's plain lattice (arm_aware_push: false) gives the arm-aware one's successes within
  # one case at every s in the single protocol (results/robustness.md), and its points take
  # about three times as long (the arm follows pushes over the whole lattice): left out here.
  arm_aware_push: [true]
  cost_scale_per_m: [50.0, 100.0, 200.0]
