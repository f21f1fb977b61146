"""`render.py run`: every picture a run directory supports, what cannot be drawn as a note."""

import os
from collections import OrderedDict

from ..records import InputError, load_drill_traces
from .arm import fig_arm
from .costmap import fig_costmap
from .drill import fig_drill
from .geometry import ToolError, geometry
from .grasps import fig_grasps
from .push import fig_push
from .runs import manifest_plain_lattice, pick_record, read_records, scene_file
from .scene import fig_scene


def read_run(run_dir, notes):
    """(drill traces or None, run records) of the directory; what cannot be read is a note."""
    drill_traces = None
    if os.path.isfile(os.path.join(run_dir, "drill.jsonl")):
        try:
            drill_traces = load_drill_traces(run_dir)
        except InputError as e:
            notes.append(f"drill sweep picture skipped: {e}")
    records = []
    if os.path.isfile(os.path.join(run_dir, "runs.jsonl")):
        try:
            records = read_records(run_dir)
        except InputError as e:
            notes.append(f"no run pictures: {e}")
    elif drill_traces is None:
        notes.append(f"{run_dir} holds no runs.jsonl: no pictures of runs")
    return drill_traces, records


def find_scene_files(records, drill_traces, scenes_dir, run_dir, notes):
    """Scene name -> file of every scene of the runs and the drill traces, in their order."""
    names = list(OrderedDict((r["scene"], None) for r in records))
    names += [n for n in OrderedDict((t["scene"], None) for t in drill_traces or []) if n not in names]
    scene_files = OrderedDict()
    for n in names:
        f = scene_file(n, scenes_dir, run_dir)
        if f is None:
            notes.append(f"{n}: scene file not found; its pictures are skipped")
        else:
            scene_files[n] = f
    return scene_files


def choose_runs(records, scene_names, notes):
    """Scene name -> the run its push, grasp and arm pictures show."""
    chosen = OrderedDict()
    for n in scene_names:
        r = pick_record([r for r in records if r["scene"] == n])
        if r is not None:
            chosen[n] = r
        elif records:
            notes.append(f"{n}: no run with a trajectory; its push, grasp and arm pictures are skipped")
    return chosen


def scene_geometries(binary, run_dir, scene_files, task, chosen, plain_lattice, notes):
    """Scene name -> geometry, one call of the binary per task (book: with maps and pushes)."""
    geos = OrderedDict()
    for kind in ("book", "drill"):
        ns = [n for n in scene_files if task[n] == kind]
        if not ns:
            continue
        opts = ["--map", "--push"] if kind == "book" else []
        keys = [chosen[n]["key"] for n in ns if n in chosen]
        if keys:
            opts += ["--run", run_dir] + [x for k in keys for x in ("--key", k)]
        try:
            for n, g in zip(ns, geometry(binary, [scene_files[n] for n in ns], *opts, plain_lattice=plain_lattice)):
                geos[n] = g
        except (InputError, ToolError) as e:
            notes.append(f"{kind} scenes: no pictures: {e}")
    return geos


def draw_run_pictures(attempt, run_dir, out_dir, dpi, records, drill_traces, geos, task, chosen, notes):
    """The scene, cost-map and drill pictures, then per chosen run its push, grasp and arm
    pictures; attempt(what, fn, *args) draws one."""
    attempt("scene picture", fig_scene, list(geos.values()), os.path.join(out_dir, "scenes.png"), dpi)
    book = [g for n, g in geos.items() if task[n] == "book"]
    if book:
        attempt("cost maps", fig_costmap, book[:9], os.path.join(out_dir, "cost_maps.png"), dpi)
    if drill_traces:
        attempt("drill sweep picture", fig_drill, drill_traces, [g for n, g in geos.items() if task[n] == "drill"],
                os.path.basename(os.path.normpath(run_dir)), os.path.join(out_dir, "drill_sweep.png"), dpi)
    for n, r in chosen.items():
        g = geos.get(n)
        if g is None:
            continue
        if task[n] == "book":
            if r.get("push_path") and len(r["push_path"]) > 1 and "push" in g:
                attempt(f"{n}: push picture", fig_push, g, os.path.join(out_dir, f"push_{n}.png"), dpi)
            else:
                notes.append(f"{n}: the run shown has no push path; push picture skipped")
            case = [x for x in records if x["scene"] == n and x["seed"] == r["seed"]
                    and x.get("protocol") == r.get("protocol") and x.get("alpha") == r.get("alpha")]
            attempt(f"{n}: grasp picture", fig_grasps, g, case, os.path.join(out_dir, f"grasps_{n}.png"), dpi)
        if "trajectory" in g:
            attempt(f"{n}: arm picture", fig_arm, g, os.path.join(out_dir, f"arm_{n}.png"), dpi)


def render_run(binary, run_dir, out_dir, dpi, scenes_dir=None, max_scenes=3, plain_lattice=None):
    """Every picture a run directory supports; returns (written files, notes)."""
    files, notes = [], []
    if plain_lattice is None:
        plain_lattice = manifest_plain_lattice(run_dir)
    drill_traces, records = read_run(run_dir, notes)
    scene_files = find_scene_files(records, drill_traces, scenes_dir, run_dir, notes)
    task = {}
    for n, f in scene_files.items():
        rs = [r for r in records if r["scene"] == n]
        task[n] = rs[0].get("task", "book") if rs else ("drill" if drill_traces else "book")
    chosen = choose_runs(records, list(scene_files)[:max_scenes], notes)
    geos = scene_geometries(binary, run_dir, scene_files, task, chosen, plain_lattice, notes)
    if not geos:
        return files, notes

    def attempt(what, fn, *args):
        try:
            files.append(fn(*args))
        except (InputError, ToolError, KeyError, ValueError) as e:
            notes.append(f"{what} skipped: {e}")

    draw_run_pictures(attempt, run_dir, out_dir, dpi, records, drill_traces, geos, task, chosen, notes)
    if len(scene_files) > max_scenes:
        notes.append(f"push, grasp and arm pictures of the first {max_scenes} of {len(scene_files)} scenes only "
                     "(--max-scenes)")
    return files, notes
