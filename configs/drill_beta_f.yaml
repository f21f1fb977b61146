# Drill experiment (paper §VI-B, Fig. 9), sweep of beta_f: the weight of the joint-torque
# cost u_f (N^2 m^2) grows while the weight of the reconfiguration distance u_d (m) stays.
#   pregrasp-bench run scenes/drill_*.yaml --config configs/drill_beta_f.yaml --out DIR
# A runner config (keys as in configs/book.yaml; unknown keys are errors). Drill scenes read
# the `drill` map; book scenes given with this config would run with the book defaults.
master_seed: 1
# Every committed seed (8 per scene).
drill:
  # The CHOMP options of the drill runs (default: those of configs/book.yaml without the
  # start cap).
  chomp:
    n_points: 101
    smoothness: velocity
    lambda: 100.0
    epsilon_m: 0.10
    obstacle_weight: 200.0
    self_epsilon_m: 0.04
    self_weight: 200.0
    max_joint_step_rad: 0.1
    # No start cap: it keeps the start within one cell of the book's interpolated start-cost
    # map; the drill's start cost is analytic (lib/records/runner_options.h).
    max_start_step_m: 0.0
    max_iterations: 200
    relative_tolerance: 1.0e-3
    convergence_window: 5
    time_limit_s: 60.0
  # A label of the weightings, echoed in the records.
  sweep: beta_f
  # One run per weighting beta_f x beta_d and case; beta_f = 0 is Reconfiguration CHOMP with the
  # distance cost alone (the start anchored at o_s by beta_d).
  beta_f: [0.0, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0]
  beta_d: 20.0
  # And Start-Set CHOMP on every case: the free start on the table with no start cost.
  start_set: true
  # Share of the URDF effort limits a lift may use.
  torque_limit_fraction: 1.0
