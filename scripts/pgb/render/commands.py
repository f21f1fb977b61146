"""The kinds of render.py's command line: each makes its picture(s) from the parsed arguments
and returns the files written; render() runs one and turns errors into exit codes."""

import os
import sys
from collections import OrderedDict

from ..records import InputError, load_drill_traces
from .arm import fig_arm
from .costmap import fig_costmap
from .drill import fig_drill
from .geometry import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_OK, ToolError, geometry
from .grasps import fig_grasps
from .push import fig_push
from .run import render_run
from .runs import find_record, read_records, scene_file
from .scene import fig_scene


def stem(scenes):
    names = [os.path.splitext(os.path.basename(s))[0] for s in scenes]
    return names[0] if len(names) == 1 else f"{names[0]}-{len(names)}"


def scene_name(path):
    return os.path.splitext(os.path.basename(path))[0]


def default_out(a, tag):
    return a.out or os.path.join("out", "render", f"{a.kind}_{tag}.png")


def scene_kind(a, binary, dpi):
    return [fig_scene(geometry(binary, a.scenes, plain_lattice=a.plain_lattice), default_out(a, stem(a.scenes)), dpi)]


def costmap_kind(a, binary, dpi):
    return [fig_costmap(geometry(binary, a.scenes, "--map", plain_lattice=a.plain_lattice),
                        default_out(a, stem(a.scenes)), dpi)]


def push_or_arm_kind(a, binary, dpi):
    """push and arm: the run given by --key, or the best of --seed and --algorithm (push: none,
    the push to o*)."""
    opts = ["--push"] if a.kind == "push" else ["--snapshots", a.snapshots]
    if a.run:
        recs = read_records(a.run)
        r = find_record(recs, a.run, key=a.key, seed=a.seed, algorithm=a.algorithm,
                        scene=None if a.key else scene_name(a.scene), need_trajectory=(a.kind == "arm"))
        if a.kind == "push" and not (r.get("push_path") and len(r["push_path"]) > 1):
            raise InputError(f"{a.run}: run {r['key']} ({r['algorithm']}, {r['status']}) has no push path")
        if a.kind == "arm" and not r.get("trajectory"):
            raise InputError(f"{a.run}: run {r['key']} has no trajectory")
        opts += ["--run", a.run, "--key", r["key"]]
    elif a.key or a.seed is not None or a.algorithm:
        raise InputError("--key, --seed and --algorithm need --run")
    g = geometry(binary, a.scene, *opts, plain_lattice=a.plain_lattice)[0]
    fn = fig_push if a.kind == "push" else fig_arm
    return [fn(g, default_out(a, stem([a.scene])), dpi)]


def grasps_kind(a, binary, dpi):
    name = scene_name(a.scene)
    recs = [r for r in read_records(a.run) if r["scene"] == name]
    if not recs:
        raise InputError(f"{a.run}: no runs of scene {name}")
    seed = min(r["seed"] for r in recs) if a.seed is None else a.seed
    case = [r for r in recs if r["seed"] == seed]
    if not case:
        raise InputError(f"{a.run}: no runs of scene {name} with seed {seed}")
    g = geometry(binary, a.scene, "--map", "--run", a.run, "--key", case[0]["key"],
                 plain_lattice=a.plain_lattice)[0]
    return [fig_grasps(g, case, default_out(a, stem([a.scene])), dpi)]


def drill_kind(a, binary, dpi):
    traces = load_drill_traces(a.dir)
    names = list(OrderedDict((t["scene"], None) for t in traces))
    found = [f for f in (scene_file(n, a.scenes_dir, a.dir) for n in names) if f]
    geos = geometry(binary, found) if found else []
    title = os.path.basename(os.path.normpath(a.dir))
    return [fig_drill(traces, geos, title, default_out(a, title), dpi, a.cases)]


def run_kind(a, binary, dpi):
    """Every picture of a run directory; the notes are printed."""
    if not os.path.isdir(a.dir):
        raise InputError(f"{a.dir}: no such run directory")
    files, notes = render_run(binary, a.dir, a.out or os.path.join(a.dir, "figures"), dpi, a.scenes_dir,
                              a.max_scenes, plain_lattice=True if a.plain_lattice else None)
    for n in notes:
        print(f"note: {n}")
    return files


KINDS = {
    "scene": scene_kind,
    "costmap": costmap_kind,
    "push": push_or_arm_kind,
    "arm": push_or_arm_kind,
    "grasps": grasps_kind,
    "drill": drill_kind,
    "run": run_kind,
}


def render(a, binary, dpi):
    """Makes the pictures of kind a.kind and prints the files written; returns the exit code:
    0, 2 for bad input, 1 when the binary is missing or fails or a file cannot be written."""
    try:
        files = KINDS[a.kind](a, binary, dpi)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except ToolError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_FAILED
    for f in files:
        print(f)
    return EXIT_OK
