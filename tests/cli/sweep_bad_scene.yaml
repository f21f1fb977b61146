# A sweep whose file is good but whose scene is not: it must fail before writing anything
# (the command-line tests run it).
scenes: [../scene/bad/bad_task.yaml]
grid:
  alpha: [0.25, 0.75]
