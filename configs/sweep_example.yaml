# An example sweep (`pregrasp-bench sweep configs/sweep_example.yaml --out out/sweep`): the
# cost weighting alpha against CHOMP's step size lambda on three book scenes, over the
# options of configs/book.yaml. Paths are relative to this file; `grid` keys are the keys of
# a runner config, `chomp.<key>` for CHOMP's (lib/batch/sweep.h). Each of the 3 x 2 points
# is a batch of its own in out/sweep/<point>/.
scenes: ['../scenes/book_0[1-3].yaml']
config: book.yaml
protocol: single
grid:
  alpha: [0.25, 0.5, 0.75]
  chomp.lambda: [100.0, 200.0]
