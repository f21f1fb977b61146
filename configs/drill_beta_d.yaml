# Drill experiment (paper §VI-B, Fig. 9), sweep of beta_d: the weight of the reconfiguration
# distance u_d (m) grows while the weight of the joint-torque cost u_f (N^2 m^2) stays.
#   pregrasp-bench run scenes/drill_*.yaml --config configs/drill_beta_d.yaml --out DIR
# A runner config; see configs/drill_beta_f.yaml for the drill map.
master_seed: 1
# Every committed seed (8 per scene).
drill:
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
  sweep: beta_d
  beta_f: 0.3
  beta_d: [0.0, 5.0, 20.0, 50.0, 100.0, 300.0]
  torque_limit_fraction: 1.0
