# H1 under the settings a reader might doubt (results/README.md, "H1 robustness"): the arms'
# reach map at 5 and 2 cm (push_arm.reach_map_resolution_m), the arm-aware lattice and the
# paper's plain one (arm_aware_push; with it false the reach map is not used, so its two points
# there are a check that nothing else changed), and the cost scale s at 50, 100 and 200, over
# the book options of configs/book.yaml, single protocol:
#   pregrasp-bench sweep configs/h1_robustness.yaml --out DIR
#   python3 scripts/robustness.py DIR DIR_TM --out results/robustness.md
# configs/h1_robustness_tm.yaml is its arm-aware part in the time-matched protocol.
scenes: ['../scenes/book_*.yaml']
config: book.yaml
protocol: single
grid:
  arm_aware_push: [true, false]
  push_arm.reach_map_resolution_m: [0.05, 0.02]
  cost_scale_per_m: [50.0, 100.0, 200.0]
