# configs/h1_surface.yaml on the generated set (scenes/generated/), time-matched:
#   pregrasp-bench sweep configs/h1_surface_generated_tm.yaml --out DIR_TM --jobs 2
scenes: ['../scenes/generated/gen_*.yaml']
config: book.yaml
protocol: time_matched
grid:
  context.surface: [reachable]
