# A small book run for the picture tests (tests/scripts/test_render.py): one seed per
# scene, 30 iterations, the lattice not restricted to the arms' reach (its reach map takes
# seconds to build); otherwise configs/book.yaml (lib/records/runner_options.h).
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
algorithms: [reconfiguration_chomp, pregrasp_chomp, startset_chomp, best_of]
master_seed: 1
max_seeds: 1
# Iteration budget of --protocol equal_iterations (early stop disabled).
equal_iterations: 30
grasp_attempts: 10
# The pushing lattice uses only the sides some push arm can reach (restrictToArmReach):
# u_R* and its reachable set then account for the arm, as the paper's re-planning around
# edges the arm cannot follow does once it has removed them all. planPushArm still
# follows the final push with IK and the exact checker, and re-plans where it fails.
arm_aware_push: false
