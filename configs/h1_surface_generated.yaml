# configs/h1_surface.yaml on the generated set (scenes/generated/), single protocol:
#   pregrasp-bench sweep configs/h1_surface_generated.yaml --out DIR --jobs 2
scenes: ['../scenes/generated/gen_*.yaml']
config: book.yaml
protocol: single
grid:
  context.surface: [reachable]
