# The drill runs the committed arm picture shows (results/figures/, results/README.md
# "Pictures"): configs/drill_beta_f.yaml with one seed and one weighting.
#   pregrasp-bench run scenes/drill_*.yaml --config configs/drill_pictures.yaml --out DIR
# A runner config (keys as in configs/book.yaml; unknown keys are errors).
master_seed: 1
max_seeds: 1   # the first seed of every scene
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
  # One run per weighting beta_f x beta_d and case.
  beta_f: [0.3]
  beta_d: 20.0
  # Share of the URDF effort limits a lift may use.
  torque_limit_fraction: 1.0
