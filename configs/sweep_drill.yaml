# A sweep over the drill's start cost (`pregrasp-bench sweep configs/sweep_drill.yaml --out
# out/sweep-drill`): beta_f against beta_d on the six drill scenes, over the options of
# configs/drill_beta_f.yaml (its chomp map; the grid replaces its weightings).
# `drill.<key>` and `drill.chomp.<key>` reach into the config's drill map (lib/batch/sweep.h).
# Each of the 2 x 2 points is a batch of its own in out/sweep-drill/<point>/.
scenes: ['../scenes/drill_*.yaml']
config: drill_beta_f.yaml
protocol: single
grid:
  drill.beta_f: [0.0, 1.0]
  drill.beta_d: [5.0, 50.0]
