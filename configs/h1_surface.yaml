# H1 on the paper's definition of the constraint surface (results/README.md, "The constraint
# surface as the paper defines it"; scenes/README.md, constraint.surface): the reachable surface
# (§VI-A: the robot free of collision, the book's overlap with obstacles not asked about, so
# obstacles stand on it) in place of the scenes' graspable one (the robot and the held book free
# of collision), over the book options of configs/book.yaml, single protocol, on the bundled
# scenes. The graspable rows beside it are the main runs (results/book, book-tm, book-generated,
# book-generated-tm), which have the same options:
#   pregrasp-bench sweep configs/h1_surface.yaml --out DIR --jobs 2
# h1_surface_tm.yaml is the time-matched protocol; h1_surface_generated*.yaml the same on the
# generated set (scenes/generated/).
scenes: ['../scenes/book_*.yaml']
config: book.yaml
protocol: single
grid:
  context.surface: [reachable]
