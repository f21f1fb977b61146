# configs/h1_surface.yaml in the time-matched protocol:
#   pregrasp-bench sweep configs/h1_surface_tm.yaml --out DIR_TM --jobs 2
scenes: ['../scenes/book_*.yaml']
config: book.yaml
protocol: time_matched
grid:
  context.surface: [reachable]
