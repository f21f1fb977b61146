# The drill runs the committed arm pictures show (results/figures/, results/README.md
# "Pictures"): configs/drill_beta_f.yaml with one seed and one weighting.
# Read by `pregrasp-bench drill` (lib/bench/drill.h, DrillOptions); unknown keys are errors.
runner:
  # RunnerOptions as in configs/book.yaml; only chomp, master_seed, max_seeds,
  # check_step_rad and the tolerances are used.
  chomp:
    n_points: 101
    smoothness: velocity
    # 10x the book's: the drill's start costs are stiff (u_d's gradient has magnitude beta_d
    # right up to o_s); at 100 the start overshoots and o_tau wanders by up to 0.15 m between
    # iterations. The free start still reaches its optimum within about 60 iterations.
    lambda: 1000.0
    epsilon_m: 0.10
    obstacle_weight: 200.0
    self_epsilon_m: 0.04
    self_weight: 200.0
    max_joint_step_rad: 0.1
    max_iterations: 200
    relative_tolerance: 1.0e-5
    time_limit_s: 60.0
    collision_check_every: 10
  master_seed: 1
  max_seeds: 1   # the first seed of every scene
sweep: beta_f
# Share of the URDF effort limits a lift may use.
torque_limit_fraction: 1.0
weights:
  - {beta_f: 0.3, beta_d: 20.0}
