"""plot_drill.py's work: the drill experiment (paper §VI-B, Fig. 9) from DIR/drill.jsonl.

The β sweep tables (drill_sweep.md, drill_sweep.csv: per weighting, over all cases) and one
Fig. 9 per scene (top-down, one panel per case: the drill at o_s, the optimiser's steps of o_τ
and the final o_τ of every weighting). The scene files named in DIR/manifest.json give the
table and the drill's footprint.
"""

import csv
import json
import math
import os
import sys
from collections import OrderedDict

import numpy as np

from . import SCRIPTS_DIR, records
from .records import InputError

EXIT_OK = 0
EXIT_BAD_INPUT = 2


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def load_traces(directory):
    return records.load_drill_traces(
        directory,
        fields=records.DRILL_TRACE_FIELDS + ("steps", "seed_parts", "parts", "torque", "arm_base", "status"),
        hint=f"run `pregrasp-bench run scenes/drill_*.yaml --config configs/drill_beta_f.yaml --out {directory}`")


def load_scenes(directory):
    """Table boxes and drill sizes of the scenes in the manifest (None when unreadable)."""
    out = {}
    try:
        import yaml
    except ImportError:
        return out
    manifest = os.path.join(directory, "manifest.json")
    if not os.path.isfile(manifest):
        return out
    with open(manifest, encoding="utf-8") as f:
        m = json.load(f)
    for scene_file in m.get("config", {}).get("scenes", []):
        candidates = [scene_file, os.path.join(os.path.dirname(directory), scene_file)]
        candidates.append(os.path.join(SCRIPTS_DIR, "..", scene_file))
        path = next((c for c in candidates if os.path.isfile(c)), None)
        if path is None:
            continue
        with open(path, encoding="utf-8") as f:
            s = yaml.safe_load(f)
        name = s.get("name", os.path.splitext(os.path.basename(path))[0])
        table = None
        for o in s["world"]["collision_objects"]:
            if o["id"] == s["support"]:
                dims = o["primitives"][0]["dimensions"]
                pos = o["primitive_poses"][0].get("position", [0, 0, 0])
                off = o.get("pose", {}).get("position", [0, 0, 0])
                table = (pos[0] + off[0], pos[1] + off[1], dims[0], dims[1])
        out[name] = {"table": table, "size": s["object"]["size"]}
    return out


def weights_of(traces):
    seen = OrderedDict()
    for t in traces:
        seen[(t["beta_f"], t["beta_d"])] = None
    return list(seen)


def footprint(ax, pose, size, **kw):
    x, y, th = pose
    lx, ly = size[0] / 2, size[1] / 2
    c, s = math.cos(th), math.sin(th)
    pts = [(-lx, -ly), (lx, -ly), (lx, ly), (-lx, ly), (-lx, -ly)]
    xs = [x + c * px - s * py for px, py in pts]
    ys = [y + s * px + c * py for px, py in pts]
    ax.plot(xs, ys, **kw)
    # The chuck side (+x) as a short tick.
    ax.plot([x, x + c * lx], [y, y + s * lx], **kw)


def base_distance(t, pose):
    b = t["arm_base"]
    return math.hypot(pose[0] - b[0], pose[1] - b[1])


def platforms(traces):
    """The traces by robot (the trace's ``robot``; one group "" for traces without it)."""
    out = OrderedDict()
    for t in traces:
        out.setdefault(t.get("robot", ""), []).append(t)
    return out


def sweep_rows(traces, derate=None):
    """Per platform (robot), then per weighting: the sweep's row over that platform's cases."""
    rows = []
    for robot, ts in platforms(traces).items():
        for r in _weighting_rows(ts, derate):
            rows.append(OrderedDict([("robot", robot)] + list(r.items())))
    return rows


def _weighting_rows(traces, derate):
    rows = []
    for w in weights_of(traces):
        ts = [t for t in traces if (t["beta_f"], t["beta_d"]) == w]
        ok = [t for t in ts if t["success"]]
        d0 = [base_distance(t, t["start"]) for t in ts]
        d1 = [base_distance(t, t["grasp"]) for t in ts]
        moved = [math.hypot(t["grasp"][0] - t["start"][0], t["grasp"][1] - t["start"][1])
                 for t in ts]
        rot = [abs(wrap(t["grasp"][2] - t["start"][2])) for t in ts]
        closer = sum(1 for a, b in zip(d0, d1) if b < a - 1e-3)
        # Lifts the arm cannot hold at o_s (the seed's grasp above a URDF effort limit), and of
        # those the runs whose whole lift is within the limits, and the successful ones.
        infeasible = [t for t in ts if t.get("seed_lift_ratio", 0.0) > 1.0]
        rows.append(OrderedDict([
            ("beta_f", w[0]), ("beta_d", w[1]), ("runs", len(ts)), ("success", len(ok)),
            ("base_dist_start_m", float(np.mean(d0))), ("base_dist_tau_m", float(np.mean(d1))),
            ("base_dist_change_m", float(np.mean(np.subtract(d1, d0)))),
            ("closer_runs", closer),
            ("translation_m", float(np.mean(moved))),
            ("translation_median_m", float(np.median(moved))),
            ("rotation_rad", float(np.mean(rot))),
            ("rotation_per_translation_rad_per_m",
             float(np.mean(rot)) / max(float(np.mean(moved)), 1e-9)),
            ("u_f_start", float(np.mean([t["seed_parts"]["u_f"] for t in ts]))),
            ("u_f_tau", float(np.mean([t["parts"]["u_f"] for t in ts]))),
            ("lift_ratio_start", float(np.mean([t.get("seed_lift_ratio", math.nan) for t in ts]))),
            ("lift_ratio_tau", float(np.mean([t.get("lift_ratio", math.nan) for t in ts]))),
            ("max_torque_ratio", float(max(t["torque"]["max_ratio"] for t in ts))),
            ("infeasible_at_start", len(infeasible)),
            ("infeasible_made_feasible", sum(1 for t in infeasible if t["torque"]["feasible"])),
            ("infeasible_succeeded", sum(1 for t in infeasible if t["success"])),
            ("statuses", ", ".join(sorted({t["status"] for t in ts}))),
        ]))
        if derate is not None:
            rows[-1]["derated_ok_start"] = sum(1 for t in ts
                                               if t.get("seed_lift_ratio", math.inf) <= derate)
            rows[-1]["derated_ok_tau"] = sum(1 for t in ts if t.get("lift_ratio", math.inf) <= derate)
    return rows


TABLE_HEAD = ("| algorithm | β_f | β_d | success | dist. to arm base at o_s (m) | at o_τ (m) | change (m) "
              "| closer | \\|o_τ − o_s\\| mean (median) (m) | rotation (rad) "
              "| u_f at o_s → o_τ (N²m²) | lift torque ratio at o_s → o_τ "
              "| max torque ratio, whole lift | torque-infeasible at o_s "
              "| of those, whole lift within the limits | of those, successful |")


def row_algorithm(beta_f, beta_d):
    """What a weighting runs: Start-Set CHOMP without a start cost (beta_f = beta_d = 0), else
    Reconfiguration CHOMP with the drill's start cost (beta_f = 0: u_d alone)."""
    return "Start-Set (no start cost)" if beta_f == 0 and beta_d == 0 else "Reconfiguration"


def _table_line(r, derate):
    k = r["infeasible_at_start"]
    return (f"| {row_algorithm(r['beta_f'], r['beta_d'])} | {r['beta_f']:g} | {r['beta_d']:g} | {r['success']}/{r['runs']} "
            f"| {r['base_dist_start_m']:.3f} | {r['base_dist_tau_m']:.3f} "
            f"| {r['base_dist_change_m']:+.3f} | {r['closer_runs']}/{r['runs']} "
            f"| {r['translation_m']:.3f} ({r['translation_median_m']:.3f}) "
            f"| {r['rotation_rad']:.3f} | {r['u_f_start']:.1f} → {r['u_f_tau']:.1f} "
            f"| {r['lift_ratio_start']:.3f} → {r['lift_ratio_tau']:.3f} "
            f"| {r['max_torque_ratio']:.3f} | {k}/{r['runs']} "
            f"| {r['infeasible_made_feasible']}/{k} | {r['infeasible_succeeded']}/{k} |"
            + (f" {r['derated_ok_start']} → {r['derated_ok_tau']} of {r['runs']} |"
               if derate is not None else ""))


def write_tables(rows, out, derate=None, scenes_of=None):
    """drill_sweep.csv and drill_sweep.md (one table per platform); returns the markdown.
    ``scenes_of`` maps a robot to its scenes' names, for the tables' headings."""
    scenes_of = scenes_of or {}
    with open(os.path.join(out, "drill_sweep.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(rows[0].keys())
        for r in rows:
            w.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in r.values()])
    head, ncol = TABLE_HEAD, 16
    if derate is not None:
        head += f" lifts within {derate:g} × limits, o_s → o_τ |"
        ncol += 1
    lines = []
    for robot in OrderedDict((r["robot"], None) for r in rows):
        if robot:
            scenes = ", ".join(sorted(scenes_of.get(robot, ())))
            lines += ["", f"{robot} ({scenes}):" if scenes else f"{robot}:", ""]
        lines += [head, "|" + "---|" * ncol]
        lines += [_table_line(r, derate) for r in rows if r["robot"] == robot]
    while lines and not lines[0]:
        lines.pop(0)
    with open(os.path.join(out, "drill_sweep.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return "\n".join(lines)


def _draw_case(ax, ts, title, info, size, colours):
    """One panel of Fig. 9: the runs ``ts`` of one case, every weighting in its colour."""
    from matplotlib.patches import Rectangle

    if info.get("table"):
        cx, cy, sx, sy = info["table"]
        ax.add_patch(Rectangle((cx - sx / 2, cy - sy / 2), sx, sy, fill=False,
                               edgecolor="0.5", zorder=0))
    b = ts[0]["arm_base"]
    ax.plot(b[0], b[1], "k^", ms=8)
    footprint(ax, ts[0]["start"], size, color="tab:green", lw=2.5)
    for t in ts:
        w = (t["beta_f"], t["beta_d"])
        steps = np.array(t["steps"])
        ax.plot(steps[:, 0], steps[:, 1], ".", color=colours[w], ms=2)
        footprint(ax, t["grasp"], size, color=colours[w], lw=1.2,
                  ls="-" if t["success"] else ":")
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    # The robot's footprint, the table and every pose drawn, with a margin.
    xs, ys = [-0.35, 1.15], [-0.85, 0.45]
    if info.get("table"):
        cx, cy, sx, sy = info["table"]
        xs += [cx - sx / 2 - 0.1, cx + sx / 2 + 0.1]
        ys += [cy - sy / 2 - 0.1, cy + sy / 2 + 0.1]
    ax.set_xlim(min(xs), max(xs))
    ax.set_ylim(min(ys), max(ys))
    ax.grid(alpha=0.3)


def plot(traces, scenes, out, max_cases):
    """Fig. 9 of every scene (at most ``max_cases`` cases each) into ``out``; returns the files."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    weights = weights_of(traces)
    cmap = plt.get_cmap("viridis")
    colours = {w: cmap(i / max(1, len(weights) - 1)) for i, w in enumerate(weights)}
    files = []
    for scene in OrderedDict((t["scene"], None) for t in traces):
        st = [t for t in traces if t["scene"] == scene]
        seeds = sorted({t["seed"] for t in st})[:max_cases]
        info = scenes.get(scene, {})
        size = info.get("size", [0.25, 0.08, 0.25])
        cols = min(3, len(seeds))
        rows = int(math.ceil(len(seeds) / cols))
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.5 * rows), squeeze=False)
        for ax, seed in zip(axes.flat, seeds):
            _draw_case(ax, [t for t in st if t["seed"] == seed], f"{scene} seed {seed}", info, size, colours)
        for ax in list(axes.flat)[len(seeds):]:
            ax.axis("off")
        handles = [plt.Line2D([], [], color="tab:green", lw=2.5, label="o_s")]
        handles += [plt.Line2D([], [], color=colours[w], lw=1.5,
                               label=f"β_f={w[0]:g}, β_d={w[1]:g}") for w in weights]
        handles.append(plt.Line2D([], [], color="k", marker="^", ls="", label="arm base"))
        fig.legend(handles=handles, loc="lower center", ncol=min(5, len(handles)), fontsize=8)
        fig.suptitle("Drill: o_τ along the optimisation, top-down (x forward, y left; m)")
        fig.tight_layout(rect=(0, 0.08, 1, 0.96))
        path = os.path.join(out, f"fig9_{scene}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        files.append(path)
    return files


def plot_drill(directory, out, max_cases, derate):
    """The sweep tables (printed too) and Fig. 9 of ``directory`` into ``out`` (default the
    directory); returns the exit code."""
    try:
        traces = load_traces(directory)
        out = out or directory
        os.makedirs(out, exist_ok=True)
        scenes_of = OrderedDict()
        for t in traces:
            scenes_of.setdefault(t.get("robot", ""), set()).add(t["scene"])
        print(write_tables(sweep_rows(traces, derate), out, derate, scenes_of))
        for f in plot(traces, load_scenes(directory), out, max_cases):
            print(f)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return EXIT_OK
