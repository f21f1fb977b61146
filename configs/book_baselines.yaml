# The book experiment with the OMPL baselines beside the CHOMP variants (results/README.md,
# "OMPL baselines"). Everything but `algorithms` and `ompl` is configs/book.yaml's.
#
# Runner options of the book experiments (paper §VI-A), mapped one-to-one onto
# pgb::bench::RunnerOptions (lib/records/runner_options.h); unknown keys are errors.
# CHOMP's start_cost_weight is not set here: Reconfiguration CHOMP derives it from
# alpha and cost_scale_per_m (lib/experiment/algorithms.h).
chomp:
  n_points: 101
  smoothness: velocity
  lambda: 100.0
  epsilon_m: 0.10
  obstacle_weight: 200.0
  self_epsilon_m: 0.04
  self_weight: 200.0
  max_joint_step_rad: 0.1
  max_start_step_m: 0.01
  max_iterations: 200
  relative_tolerance: 1.0e-3
  convergence_window: 5
  time_limit_s: 60.0
# Weighting of reconfiguration (1) against transport (0) cost, eq. 2.
alpha: 0.5
# s, cost units per metre of pushing: total = alpha s u_R + (1 - alpha) U_T.
# Measured on book_01 (14 seeds, equal_iterations): u_R about 0.45-0.47 m, so
# s u_R about 46, against U_T about 97-110: the two parts are of the same order.
cost_scale_per_m: 100.0
# Weightings of --protocol alpha_sweep (paper Fig. 8).
alphas: [0.0, 0.25, 0.5, 0.75, 1.0]
# pregrasp_rrtstar is selectable too but not run here: on the book scenes it takes 10-20 s a
# run at 3000 iterations and still finds no path in about one case in five
# (results/README.md "OMPL baselines").
algorithms: [reconfiguration_chomp, pregrasp_chomp, startset_chomp, best_of,
             pregrasp_rrtconnect, startset_rrtconnect]
# The OMPL baselines (lib/records/README.md "OMPL baselines"): RRT-Connect stops at its first
# solution (at most max_iterations), RRT* runs rrtstar_iterations; time_limit_s is a
# wall-clock backstop only. startset_rrtconnect plans from start_states starts at once.
ompl:
  max_iterations: 20000
  rrtstar_iterations: 1500
  time_limit_s: 60.0
  start_states: 8
  start_draws: 20
  range_rad: 0.0
  simplify: true
master_seed: 1
max_seeds: 0
# Iteration budget of --protocol equal_iterations (early stop disabled).
equal_iterations: 100
grasp_attempts: 10
# The pushing lattice uses only the sides some push arm can reach (restrictToArmReach):
# u_R* and its reachable set then account for the arm, as the paper's re-planning around
# edges the arm cannot follow does once it has removed them all. planPushArm still
# follows the final push with IK and the exact checker, and re-plans where it fails.
arm_aware_push: true
