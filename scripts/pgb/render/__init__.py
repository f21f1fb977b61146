"""render.py's pictures of scenes and runs, one module per kind of picture.

Everything geometric comes from `pregrasp-bench geometry` (geometry.py runs it); the modules
only draw: draw.py holds the shared helpers (sizes, colours, shapes, the scene from above, the
cost map, saving), scene.py, costmap.py, push.py, grasps.py, arm.py and drill.py one kind of
picture each, runs.py the run records the pictures show, run.py every picture of a run
directory and commands.py the command line's kinds.
"""

import matplotlib

# Every picture is drawn off screen; selected before any module here imports pyplot.
matplotlib.use("Agg")
