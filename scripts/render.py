#!/usr/bin/env python3
"""Pictures of scenes and runs: top-down scenes, push paths, grasp poses, cost maps, arm motion.

    python3 scripts/render.py scene   SCENE...                      [--out FILE.png]
    python3 scripts/render.py push    SCENE [--run DIR (--key KEY | --seed K [--algorithm A])] [--out FILE.png]
    python3 scripts/render.py grasps  SCENE --run DIR [--seed K]     [--out FILE.png]
    python3 scripts/render.py costmap SCENE...                      [--out FILE.png]
    python3 scripts/render.py arm     SCENE --run DIR (--key KEY | --seed K [--algorithm A]) [--out FILE.png]
    python3 scripts/render.py drill   DIR                            [--out FILE.png]
    python3 scripts/render.py run     DIR [--out OUTDIR] [--scenes-dir scenes] [--max-scenes N]

Common options, before or after the kind: --bin, --dpi, --plain-lattice. Everything geometric
(world poses of the obstacles and of the robot's links along a trajectory, the object's pose per
waypoint, the start-cost map, the push path with its pushed sides and the hand's positions) comes from `pregrasp-bench geometry` (path: --bin, else $PGB_BIN, else
build/pregrasp-bench); this script only draws. Images are PNG of a fixed size (the figure size
in inches times --dpi, default 100), written to a temporary file and renamed. See scripts/README.md.

Exit codes: 0 success (`run`: also when pictures were skipped, with a note), 1 the binary failed
or an output file cannot be written, 2 bad input or usage.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon, Rectangle  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import records  # noqa: E402
from pgb.records import InputError  # noqa: E402

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Sizes in inches; the PNG is (width * dpi) x (height * dpi) pixels.
SIZES = {
    "scene": (6.0, 6.0),       # one scene; a grid of n scenes is cols * 4 x rows * 4
    "scene_cell": (4.0, 4.0),
    "push": (8.0, 6.0),
    "grasps": (12.0, 6.0),
    "costmap": (7.0, 5.6),     # one scene; a grid: cols * 3.6 x rows * 4
    "costmap_cell": (3.6, 4.0),
    "arm": (12.0, 6.0),
    "drill": (12.0, 4.5),
}
ALGORITHM_COLORS = {
    "reconfiguration_chomp": "#1b7837",
    "pregrasp_chomp": "#2166ac",
    "startset_chomp": "#b2182b",
    "best_of": "#762a83",
}
ALGORITHM_LABELS = {
    "reconfiguration_chomp": "Reconfiguration CHOMP",
    "pregrasp_chomp": "Pre-Grasp CHOMP",
    "startset_chomp": "Start-Set CHOMP",
    "best_of": "best of PG / SS",
}
ALGORITHM_ORDER = list(ALGORITHM_COLORS)
MARKERS = ["o", "s", "^", "D", "v", "P"]
SIDE_COLORS = {"+x": "#d95f02", "+y": "#7570b3", "-x": "#e7298a", "-y": "#1b9e77"}
TABLE_COLOR = "#e8d8b8"
OBSTACLE_COLOR = "#7f7f7f"
ROBOT_COLOR = "#b8c4d6"
START_COLOR = "#2ca02c"
GOAL_COLOR = "#9467bd"
SURFACE_COLOR = "#d62728"


class ToolError(Exception):
    pass


# --------------------------------------------------------------------------- geometry


def binary_path(arg=None):
    return arg or os.environ.get("PGB_BIN") or os.path.join(ROOT, "build", "pregrasp-bench")


def geometry(binary, scenes, *options, plain_lattice=False):
    """Runs `pregrasp-bench geometry SCENE... OPTIONS --out tmp`; returns one dict per scene."""
    scenes = [scenes] if isinstance(scenes, str) else list(scenes)
    for scene in scenes:
        if not os.path.isfile(scene):
            raise InputError(f"{scene}: no such scene file")
    if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
        raise ToolError(f"{binary}: no pregrasp-bench binary (build it, or give --bin / PGB_BIN)")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "geometry.json")
        cmd = [binary, "geometry", *scenes, *map(str, options), "--out", out]
        if plain_lattice:
            cmd.append("--plain-lattice")
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode == EXIT_BAD_INPUT:
            raise InputError(res.stderr.strip() or f"{' '.join(cmd)}: exit 2")
        if not os.path.isfile(out):
            raise ToolError(f"{' '.join(cmd)}: exit {res.returncode}: {res.stderr.strip()}")
        with open(out, encoding="utf-8") as f:
            g = json.load(f)
    return g["scenes"] if len(scenes) > 1 else [g]


def hull(points):
    """Convex hull (Andrew's monotone chain) of 2-D points, counter-clockwise."""
    pts = sorted(set((round(p[0], 9), round(p[1], 9)) for p in points))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def shape_points(shape):
    """World points whose convex hull is the shape (box corners, cylinder rims, sphere ring)."""
    R = np.array(shape["rotation"])
    p = np.array(shape["position"])
    t = shape["type"]
    if t == "box":
        h = np.array(shape["size"]) / 2
        local = np.array([[sx * h[0], sy * h[1], sz * h[2]]
                          for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    elif t == "cylinder":
        r, hh = shape["radius"], shape["height"] / 2
        a = np.linspace(0, 2 * math.pi, 24, endpoint=False)
        ring = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
        local = np.concatenate([np.column_stack([ring, np.full(len(a), z)]) for z in (-hh, hh)])
    else:  # sphere: a ring in every coordinate plane covers every projection's outline
        r = shape["radius"]
        a = np.linspace(0, 2 * math.pi, 24, endpoint=False)
        c, s, z = r * np.cos(a), r * np.sin(a), np.zeros(len(a))
        local = np.concatenate([np.stack([c, s, z], 1), np.stack([c, z, s], 1), np.stack([z, c, s], 1)])
        R = np.eye(3)
    return local @ R.T + p


def draw_shape(ax, shape, axes=(0, 1), **kw):
    pts = shape_points(shape)[:, list(axes)]
    ax.add_patch(Polygon(hull(pts), closed=True, **kw))
    return pts


def top_of(shape):
    return float(shape_points(shape)[:, 2].max())


def rect_points(pose, size):
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    lx, ly = size[0] / 2, size[1] / 2
    return [(x + c * px - s * py, y + s * px + c * py) for px, py in ((-lx, -ly), (lx, -ly), (lx, ly), (-lx, ly))]


def draw_object(ax, pose, size, color, fill_alpha=0.35, lw=1.5, ls="-", heading=True, label=None, zorder=5):
    pts = rect_points(pose, size)
    ax.add_patch(Polygon(pts, closed=True, facecolor=color, alpha=fill_alpha, edgecolor="none", zorder=zorder))
    ax.add_patch(Polygon(pts, closed=True, fill=False, edgecolor=color, lw=lw, ls=ls, zorder=zorder + 0.1, label=label))
    if heading:  # the object's +x axis, half its length
        x, y, th = pose
        ax.plot([x, x + 0.5 * size[0] * math.cos(th)], [y, y + 0.5 * size[0] * math.sin(th)],
                color=color, lw=lw, zorder=zorder + 0.1)


def draw_scene_top(ax, g, robot=True, goal=True, start=True, surface=True, zoom=None, legend=True):
    """Table, obstacles, static robot parts, constraint surface, start and goal, seen from above."""
    sup = g["support"]
    ax.add_patch(Rectangle(sup["min"], sup["max"][0] - sup["min"][0], sup["max"][1] - sup["min"][1],
                           facecolor=TABLE_COLOR, edgecolor="#a08860", lw=1.0, zorder=1, label="table"))
    pts = [sup["min"], sup["max"]]
    shapes = [(top_of(s), o["id"], s) for o in g["world"] if o["id"] != sup["id"] for s in o["shapes"]]
    first = True
    for top, _, s in sorted(shapes, key=lambda t: t[0]):
        shade = 0.35 + 0.45 * min(1.0, max(0.0, (top - sup["top_z"]) / 0.6))  # taller: darker
        p = draw_shape(ax, s, facecolor=str(1.0 - shade), edgecolor="#404040", lw=0.5, zorder=2,
                       label="obstacles" if first else None)
        first = False
        pts.extend(p.tolist())
    if robot:
        for s in g["robot"]["static"]:
            pts.extend(draw_shape(ax, s, facecolor=ROBOT_COLOR, edgecolor="#6c7a91", lw=0.4,
                                  zorder=1.5).tolist())
        b = g["robot"]["base"]
        ax.plot(b[0], b[1], "+", color="#34495e", ms=8, zorder=3)
    if surface:
        for c in g["constraint"]:
            poly = [(p[0], p[1]) for p in c["polygon"]]
            if len(poly) == 2:
                ax.plot(*zip(*poly), color=SURFACE_COLOR, lw=2.5, ls="--", zorder=6, label="constraint surface")
            else:
                ax.add_patch(Polygon(poly, closed=True, fill=False, edgecolor=SURFACE_COLOR, lw=1.5, ls="--",
                                     zorder=6, label="constraint surface"))
    size = g["object"]["size"]
    if goal:
        gp = {"type": "box", "size": size, **g["goal"]["object"]}
        pts.extend(draw_shape(ax, gp, facecolor=GOAL_COLOR, alpha=0.6, edgecolor=GOAL_COLOR, zorder=7,
                              label="goal").tolist())
    if start:
        draw_object(ax, g["object"]["start"], size, START_COLOR, label=f"{g['object']['name']} start", zorder=8)
    ax.set_aspect("equal")
    if zoom is not None:
        (x0, x1), (y0, y1) = zoom
    else:
        arr = np.array(pts)
        x0, y0 = arr.min(axis=0) - 0.05
        x1, y1 = arr.max(axis=0) + 0.05
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, lw=0.3, alpha=0.5)
    if legend:
        dedup_legend(ax, loc="best", fontsize=7)


def dedup_legend(ax, **kw):
    handles, labels = ax.get_legend_handles_labels()
    seen = OrderedDict()
    for h, lab in zip(handles, labels):
        if lab and not lab.startswith("_") and lab not in seen:
            seen[lab] = h
    if seen:
        ax.legend(list(seen.values()), list(seen.keys()), **kw)


def table_zoom(g, margin=0.08):
    sup = g["support"]
    return ((sup["min"][0] - margin, sup["max"][0] + margin), (sup["min"][1] - margin - 0.05, sup["max"][1] + margin))


# --------------------------------------------------------------------------- output


def save(fig, path, dpi):
    """Writes the figure to path atomically (temporary file in the same directory, then rename)."""
    d = os.path.dirname(os.path.abspath(path))
    try:
        os.makedirs(d, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".render-", suffix=".png", dir=d)
        os.close(fd)
        fig.savefig(tmp, dpi=dpi, format="png")
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's file is private
        os.replace(tmp, path)
    except OSError as e:
        raise ToolError(f"{path}: cannot write ({e})") from None
    finally:
        plt.close(fig)
        if "tmp" in locals() and os.path.exists(tmp):
            os.remove(tmp)
    return path


def grid_shape(n):
    cols = min(n, 3)
    return cols, (n + cols - 1) // cols


# --------------------------------------------------------------------------- run records


def read_records(run_dir):
    """Records of DIR/runs.jsonl (a torn last line is skipped; a repeated key keeps the last)."""
    path = run_dir if run_dir.endswith(".jsonl") else os.path.join(run_dir, "runs.jsonl")
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (the run directory must hold runs.jsonl)")
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    recs = OrderedDict()
    numbered = [(i + 1, s) for i, s in enumerate(lines) if s.strip()]
    for k, (n, s) in enumerate(numbered):
        try:
            r = json.loads(s)
        except json.JSONDecodeError as e:
            if k == len(numbered) - 1:
                print(f"warning: {path}:{n}: skipping a torn last line", file=sys.stderr)
                continue
            raise InputError(f"{path}:{n}: invalid JSON ({e})") from None
        for field in ("key", "scene", "seed", "algorithm", "status"):
            if field not in r:
                raise InputError(f"{path}:{n}: {field}: missing field")
        recs[r["key"]] = r
    return list(recs.values())


def find_record(records, run_dir, key=None, seed=None, algorithm=None, scene=None, need_trajectory=False):
    if key is not None:
        for r in records:
            if r["key"] == key:
                return r
        raise InputError(f"{run_dir}: no run with key {key}")
    cands = [r for r in records if (scene is None or r["scene"] == scene) and (seed is None or r["seed"] == seed)
             and (algorithm is None or r["algorithm"] == algorithm)
             and (not need_trajectory or r.get("trajectory"))]
    if not cands:
        what = ", ".join(f"{k} {v}" for k, v in (("scene", scene), ("seed", seed), ("algorithm", algorithm))
                         if v is not None)
        raise InputError(f"{run_dir}: no run with {what or 'a trajectory'}"
                         + (" and a trajectory" if need_trajectory and what else ""))
    # Prefer successes, then the canonical algorithm order.
    order = {a: i for i, a in enumerate(ALGORITHM_ORDER)}
    cands.sort(key=lambda r: (not r.get("success", False), order.get(r["algorithm"], 99), r["seed"]))
    return cands[0]


def scene_file(name, scenes_dir=None, run_dir=None):
    """The YAML file of a scene name: SCENES_DIR/<name>.yaml, or one named in the run's manifest."""
    cands = []
    if scenes_dir:
        cands.append(os.path.join(scenes_dir, name + ".yaml"))
    if run_dir:
        m = os.path.join(run_dir, "manifest.json")
        if os.path.isfile(m):
            try:
                with open(m, encoding="utf-8") as f:
                    man = json.load(f)
                files = list(man.get("argv", [])) + list((man.get("config") or {}).get("scenes", []))
                for a in files:
                    if isinstance(a, str) and os.path.basename(a) == name + ".yaml":
                        cands += [a, os.path.join(ROOT, a)]
            except (OSError, ValueError):
                pass
    cands.append(os.path.join(ROOT, "scenes", name + ".yaml"))
    for c in cands:
        if os.path.isfile(c):
            return c
    return None


# --------------------------------------------------------------------------- figures


def scene_axes(n, size):
    """A figure for n scenes: one axes of SIZES[size], or a grid of SIZES[size + "_cell"] cells
    (the unused ones hidden)."""
    if n == 1:
        fig, ax = plt.subplots(figsize=SIZES[size])
        return fig, [ax]
    cols, rows = grid_shape(n)
    w, h = SIZES[size + "_cell"]
    fig, axs = plt.subplots(rows, cols, figsize=(w * cols, h * rows), squeeze=False)
    axes = list(axs.flat)
    for ax in axes[n:]:
        ax.axis("off")
    return fig, axes


def small_labels(ax):
    """Tick and axis labels small enough for a grid cell."""
    ax.tick_params(labelsize=7)
    ax.xaxis.label.set_size(8)
    ax.yaxis.label.set_size(8)


def fig_scene(geos, out, dpi):
    """Fig. 4: every scene from above (a grid when more than one)."""
    fig, axes = scene_axes(len(geos), "scene")
    for i, (ax, g) in enumerate(zip(axes, geos)):
        draw_scene_top(ax, g, legend=(i == 0))
        ax.set_title(g["scene"], fontsize=10)
    if len(geos) > 1:
        # One frame for all, so that the scenes compare at a glance.
        lims = np.array([[*ax.get_xlim(), *ax.get_ylim()] for ax in axes[:len(geos)]])
        for ax in axes[:len(geos)]:
            ax.set_xlim(lims[:, 0].min(), lims[:, 1].max())
            ax.set_ylim(lims[:, 2].min(), lims[:, 3].max())
            small_labels(ax)
    fig.tight_layout()
    return save(fig, out, dpi)


def draw_push(ax, g, push):
    size = g["object"]["size"]
    samples = push["samples"]
    hd, hw = push["hand"]["depth_m"], push["hand"]["width_m"]
    xs = [s["object"][0] for s in samples]
    ys = [s["object"][1] for s in samples]
    ax.plot(xs, ys, color="black", lw=1.0, zorder=9, label="object centre")
    # Object outlines along the path, at most 15 and at least 4 cm apart, in the colour of the pushed side, with
    # the contact (the face opposite to the motion) as a thick line and the hand's box behind it.
    length = sum(math.hypot(b["object"][0] - a["object"][0], b["object"][1] - a["object"][1])
                 for a, b in zip(samples, samples[1:]))
    spacing = max(0.04, length / 14)
    last = None
    for s in samples:
        p = s["object"]
        if last is not None and math.hypot(p[0] - last[0], p[1] - last[1]) < spacing and s is not samples[-1]:
            continue
        last = p
        c = SIDE_COLORS.get(s["side"], "k")
        draw_object(ax, p, size, c, fill_alpha=0.05, lw=0.6, heading=False, zorder=4)
        seg = s["contact"]
        ax.plot([seg[0][0], seg[1][0]], [seg[0][1], seg[1][1]], color=c, lw=3.0, solid_capstyle="butt",
                zorder=10, label=f"side {s['side']}: pushed along its {s['side']} axis, contact")
        draw_object(ax, tuple(s["hand"]), (hd, hw), "#333333", fill_alpha=0.35, lw=0.6, heading=False, zorder=11,
                    label="hand box (push model)")
    hands = push.get("arm", {}).get("hands", [])
    colors = {"right_hand_grasp": "#ff7f0e", "left_hand_grasp": "#17becf"}
    for h in hands:
        ax.plot(h["position"][0], h["position"][1], "x", ms=4, mew=1.0, color=colors.get(h["arm"], "#ff7f0e"),
                zorder=12, label=f"{h['arm'].replace('_grasp', '')} tool (arm IK)")
    draw_object(ax, samples[0]["object"], size, START_COLOR, fill_alpha=0.12, lw=1.5, zorder=8, label="start o_s")
    draw_object(ax, samples[-1]["object"], size, "#000000", fill_alpha=0.15, lw=1.8, zorder=8, label="grasp pose o_τ")


def fig_push(g, out, dpi):
    """Fig. 5: the push path with the pushed side of each segment and the hand's positions."""
    push = g["push"]
    r = g.get("record")
    title_run = f", seed {r['seed']}, {ALGORITHM_LABELS.get(r['algorithm'], r['algorithm'])}" if r else ""
    fig, ax = plt.subplots(figsize=SIZES["push"])
    draw_scene_top(ax, g, goal=False, start=False, zoom=table_zoom(g), legend=False)
    if not push.get("reachable") or not push.get("samples"):
        ax.text(0.5, 0.5, "target not reachable by pushing", transform=ax.transAxes, ha="center")
    else:
        draw_push(ax, g, push)
    arm = push.get("arm", {})
    feas = "" if not arm else (", the arm follows" if arm.get("feasible") else ", the arm cannot follow")
    ax.set_title(f"{g['scene']}{title_run}: push of {push.get('length_m', 0):.2f} m{feas}", fontsize=10)
    dedup_legend(ax, loc="upper left", fontsize=7, bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    return save(fig, out, dpi)


def fig_grasps(g, case, out, dpi):
    """Fig. 7: the grasp pose each algorithm chose for one case: on the cost map with the push
    paths (left), and enlarged at the constraint surface (right)."""
    fig, (ax, zx) = plt.subplots(1, 2, figsize=SIZES["grasps"], gridspec_kw={"width_ratios": [1.0, 1.25]})
    size = g["object"]["size"]
    order = {a: i for i, a in enumerate(ALGORITHM_ORDER)}
    case = sorted(case, key=lambda r: order.get(r["algorithm"], 99))
    am = g["map"].get("argmin")
    zoom_pts = []
    for panel in (ax, zx):
        draw_scene_top(panel, g, goal=False, robot=False, start=False, zoom=table_zoom(g), legend=False)
        im = draw_map(panel, g["map"], alpha=0.75)
        draw_object(panel, g["object"]["start"], size, "#303030", fill_alpha=0.08, lw=1.2, ls="-.", zorder=8,
                    label=f"{g['object']['name']} start o_s")
        for i, r in enumerate(case):
            gp = r.get("grasp_pose") or {}
            if not all(isinstance(gp.get(k), (int, float)) for k in ("x", "y", "theta")):
                continue
            c = ALGORITHM_COLORS.get(r["algorithm"], f"C{i % 10}")
            pp = r.get("push_path") or []
            if len(pp) > 1 and r["algorithm"] != "best_of":
                panel.plot([p[0] for p in pp], [p[1] for p in pp], color=c, lw=1.2, alpha=0.9, zorder=9)
            cost = (r.get("cost") or {}).get("total")
            lab = f"{ALGORITHM_LABELS.get(r['algorithm'], r['algorithm'])}: {r['status']}"
            if isinstance(cost, (int, float)):
                lab += f", total cost {cost:.1f}"
            # Outlines a little larger per algorithm, so that equal poses stay visible side by side.
            grow = 1.0 + 0.05 * i
            draw_object(panel, (gp["x"], gp["y"], gp["theta"]), [v * grow for v in size], c, fill_alpha=0.0,
                        lw=1.6, ls="--" if r["algorithm"] == "best_of" else ("-" if r.get("success") else ":"),
                        heading=False, zorder=10 + 0.1 * i)
            # Smaller markers later: equal poses show as concentric markers.
            panel.plot(gp["x"], gp["y"], MARKERS[i % len(MARKERS)], color=c, mec="k", mew=0.5,
                       ms=max(4.0, 11.0 - 2.0 * i), zorder=11 + 0.1 * i, ls="none", label=lab)
            if panel is zx:
                zoom_pts += rect_points((gp["x"], gp["y"], gp["theta"]), [v * grow for v in size])
        if am:
            panel.plot(am["pose"][0], am["pose"][1], "*", color="gold", mec="k", ms=16, zorder=9.5, ls="none",
                       label=f"o* = argmin of u_R* on the surface ({am['cost_m']:.2f} m)")
    if zoom_pts:
        arr = np.array(zoom_pts)
        lo, hi = arr.min(axis=0) - 0.04, arr.max(axis=0) + 0.04
        half = max(0.5 * (hi[1] - lo[1]), 0.35 * (hi[0] - lo[0]))
        mid = 0.5 * (lo[1] + hi[1])
        zx.set_xlim(lo[0], hi[0])
        zx.set_ylim(mid - half, mid + half)
    zx.set_title("enlarged: the grasp poses at the edge", fontsize=9)
    fig.colorbar(im, ax=zx, shrink=0.8, label="u_R*, least over headings (m of pushing)")
    seed = case[0]["seed"] if case else "?"
    ax.set_title(f"{g['scene']}, seed {seed}: push paths and grasp poses o_τ", fontsize=9)
    handles, labels = zx.get_legend_handles_labels()
    keep = OrderedDict((lab, h) for h, lab in zip(handles, labels)
                       if lab and lab not in ("table", "obstacles"))
    fig.subplots_adjust(left=0.06, right=0.97, bottom=0.2, top=0.93, wspace=0.18)
    fig.legend(list(keep.values()), list(keep.keys()), loc="lower center", ncol=3, fontsize=8, frameon=False)
    return save(fig, out, dpi)


def draw_map(ax, m, alpha=1.0, cmap="viridis"):
    nx, ny, res = m["nx"], m["ny"], m["resolution_m"]
    v = np.array([np.nan if x is None else x for x in m["value_m"]], dtype=float).reshape(ny, nx)
    x0, y0 = m["origin"]
    ext = (x0 - res / 2, x0 + (nx - 0.5) * res, y0 - res / 2, y0 + (ny - 0.5) * res)
    ax.imshow(np.where(np.isnan(v), 1.0, np.nan), origin="lower", extent=ext, cmap="Greys", vmin=0, vmax=2.5,
              alpha=0.9, zorder=2.5, interpolation="nearest")
    im = ax.imshow(np.ma.masked_invalid(v), origin="lower", extent=ext, cmap=cmap, alpha=alpha, zorder=2.6,
                   interpolation="nearest")
    o = m.get("obstacles")
    if o:
        occ = np.array(o["occupied"], dtype=float).reshape(o["ny"], o["nx"])
        r = o["resolution_m"]
        oext = (o["origin"][0] - r / 2, o["origin"][0] + (o["nx"] - 0.5) * r,
                o["origin"][1] - r / 2, o["origin"][1] + (o["ny"] - 0.5) * r)
        ax.imshow(np.where(occ > 0, 1.0, np.nan), origin="lower", extent=oext, cmap="Greys", vmin=0, vmax=1,
                  zorder=2.7, interpolation="nearest")
    return im


def fig_costmap(geos, out, dpi):
    """u_R*, least over headings, as a heat map; grey: not reachable by pushing; black: obstacles."""
    fig, axes = scene_axes(len(geos), "costmap")
    vmax = max(g["map"]["max_cost_m"] for g in geos) or 1.0
    im = None
    for ax, g in zip(axes, geos):
        draw_scene_top(ax, g, robot=False, goal=False, zoom=table_zoom(g, 0.04), legend=False)
        im = draw_map(ax, g["map"])
        im.set_clim(0.0, vmax)
        am = g["map"].get("argmin")
        if am:
            ax.plot(am["pose"][0], am["pose"][1], "*", color="gold", mec="k", ms=11, zorder=12)
        reach = g["map"]["reachable_cells"] / max(1, g["map"]["nx"] * g["map"]["ny"])
        ax.set_title(f"{g['scene']}: {100 * reach:.0f} % of the cells reachable", fontsize=9)
        small_labels(ax)
    label = ("u_R*, least over headings (m of pushing); grey: not reachable; black: obstacle cells; "
             "star: o*; green: the start")
    if len(geos) > 1:
        fig.tight_layout(rect=(0, 0.075, 1, 1))
        cax = fig.add_axes([0.15, 0.045, 0.7, 0.012])
        cb = fig.colorbar(im, cax=cax, orientation="horizontal")
        cb.set_label(label, fontsize=8)
        cb.ax.tick_params(labelsize=7)
    else:
        fig.colorbar(im, ax=axes[0], shrink=0.8, label="u_R* (m of pushing)")
        axes[0].set_title(axes[0].get_title() + "\ngrey: not reachable; black: obstacle cells; star: o*", fontsize=9)
        fig.tight_layout()
    return save(fig, out, dpi)


def fig_arm(g, out, dpi):
    """The transport: the arm's links and the carried object at a few waypoints, from above and the side."""
    t = g["trajectory"]
    r = g.get("record") or {}
    obj_path = np.array([o["position"] for o in t["object"]])
    span = obj_path.max(axis=0) - obj_path.min(axis=0)
    side_axis = 1 if span[1] >= span[0] else 0  # the side view shows the larger horizontal motion
    views = [((0, 1), "from above", "x (m)", "y (m)"),
             ((side_axis, 2), "from the side (looking along " + ("-x" if side_axis == 1 else "+y") + ")",
              "xy"[side_axis] + " (m)", "z (m)")]
    fig, axes = plt.subplots(1, 2, figsize=SIZES["arm"])
    cmap = plt.get_cmap("Blues")
    n = len(t["snapshots"])
    size = g["object"]["size"]
    sup = g["support"]
    for ax, (axs, title, xl, yl) in zip(axes, views):
        pts = []
        for o in g["world"]:
            for s in o["shapes"]:
                face = TABLE_COLOR if o["id"] == sup["id"] else "#c8c8c8"
                draw_shape(ax, s, axs, facecolor=face, edgecolor="#808080", lw=0.4, zorder=1, alpha=0.8)
        for s in g["robot"]["static"]:
            pts.extend(draw_shape(ax, s, axs, facecolor=ROBOT_COLOR, edgecolor="#6c7a91", lw=0.3, zorder=2,
                                  alpha=0.7 if axs == (0, 1) else 0.35).tolist())
        for k, snap in enumerate(t["snapshots"]):
            c = cmap(0.3 + 0.65 * k / max(1, n - 1))
            for s in snap["links"]:
                pts.extend(draw_shape(ax, s, axs, facecolor=c, edgecolor="#1f3a5f", lw=0.3, alpha=0.6,
                                      zorder=3 + k).tolist())
            ob = {"type": "box", "size": size, **snap["object"]}
            pts.extend(draw_shape(ax, ob, axs, facecolor="#ff7f0e", edgecolor="#a0522d", lw=0.6, alpha=0.85,
                                  zorder=3.5 + k, label="carried object" if k == 0 else None).tolist())
        ax.plot(obj_path[:, axs[0]], obj_path[:, axs[1]], color="#d62728", lw=1.2, zorder=20,
                label="object centre, transport")
        if t.get("insertion"):
            ins = np.array([o["position"] for o in t["insertion"]])
            ax.plot(ins[:, axs[0]], ins[:, axs[1]], color="#d62728", lw=1.5, ls=":", zorder=20, label="insertion")
        gp = {"type": "box", "size": size, **g["goal"]["object"]}
        draw_shape(ax, gp, axs, fill=False, edgecolor=GOAL_COLOR, lw=1.2, ls="--", zorder=21, label="goal")
        pts.extend(obj_path[:, list(axs)].tolist())
        arr = np.array(pts)
        lo, hi = arr.min(axis=0) - 0.08, arr.max(axis=0) + 0.08
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(True, lw=0.3, alpha=0.5)
    idx = ", ".join(str(s["index"]) for s in t["snapshots"])
    who = f", seed {r['seed']}, {ALGORITHM_LABELS.get(r['algorithm'], r['algorithm'])} ({r['status']})" if r else ""
    fig.suptitle(f"{g['scene']}{who}: the arm at waypoints {idx} of {t['waypoints']} (light to dark)", fontsize=10)
    dedup_legend(axes[1], loc="best", fontsize=7)
    fig.tight_layout()
    return save(fig, out, dpi)


def load_drill_traces(run_dir):
    return records.load_drill_traces(run_dir)


def fig_drill(traces, geos, title, out, dpi, max_cases=6):
    """The drill sweep on the scenes: o_s and o_τ of every weighting, per scene, from above."""
    names = list(OrderedDict((t["scene"], None) for t in traces))
    by_name = {g["scene"]: g for g in geos}
    weights = list(OrderedDict(((t["beta_f"], t["beta_d"]), None) for t in traces))
    fig, axes = plt.subplots(1, len(names), figsize=SIZES["drill"], squeeze=False)
    cmap = plt.get_cmap("plasma")
    vary_f = len({w[0] for w in weights}) >= len({w[1] for w in weights})
    for ax, name in zip(axes[0], names):
        g = by_name.get(name)
        if g is None:
            ax.text(0.5, 0.5, f"{name}: scene file not found", ha="center", transform=ax.transAxes)
            continue
        (x0, x1), (y0, y1) = table_zoom(g, 0.05)
        ts = [t for t in traces if t["scene"] == name]
        bases = [t["arm_base"] for t in ts if "arm_base" in t]
        if bases:  # the arm's base in view too
            x0, x1 = min(x0, bases[0][0] - 0.05), max(x1, bases[0][0] + 0.05)
            y0, y1 = min(y0, bases[0][1] - 0.05), max(y1, bases[0][1] + 0.05)
        draw_scene_top(ax, g, goal=False, start=False, zoom=((x0, x1), (y0, y1)), legend=False, surface=False)
        size = g["object"]["size"]
        seeds = sorted({t["seed"] for t in ts})[:max_cases]
        for s in seeds:
            case = [t for t in ts if t["seed"] == s]
            draw_object(ax, case[0]["start"], size, START_COLOR, fill_alpha=0.25, lw=1.2, label="o_s (start)",
                        zorder=6)
            for t in case:
                i = weights.index((t["beta_f"], t["beta_d"]))
                c = cmap(0.05 + 0.85 * i / max(1, len(weights) - 1))
                lab = f"β_f = {t['beta_f']:g}" if vary_f else f"β_d = {t['beta_d']:g}"
                draw_object(ax, t["grasp"], size, c, fill_alpha=0.0, lw=1.0, ls="-" if t["success"] else ":",
                            label=lab, zorder=7)
                ax.plot([case[0]["start"][0], t["grasp"][0]], [case[0]["start"][1], t["grasp"][1]], color=c,
                        lw=0.5, zorder=6.5)
            if "arm_base" in case[0]:
                b = case[0]["arm_base"]
                ax.plot(b[0], b[1], "o", color="k", ms=5, zorder=9, label="right arm's first joint")
        ax.set_title(f"{name} ({len(seeds)} cases)", fontsize=10)
    fixed = f"β_d = {weights[0][1]:g}" if vary_f else f"β_f = {weights[0][0]:g}"
    fig.suptitle(f"{title}: the drill's o_s (green) and o_τ of every weighting ({fixed}); "
                 "the +x tick points to the chuck; dotted: a failed run", fontsize=10)
    dedup_legend(axes[0][-1], loc="upper left", fontsize=7, bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    return save(fig, out, dpi)


def manifest_plain_lattice(run_dir):
    """True when the run's configuration did not restrict the lattice to the arms' reach."""
    m = os.path.join(run_dir, "manifest.json")
    try:
        with open(m, encoding="utf-8") as f:
            cfg = json.load(f).get("config") or {}
        return cfg.get("arm_aware_push") is False
    except (OSError, ValueError, AttributeError):
        return False


def pick_record(rs):
    """The run a scene's push and arm pictures show: a success with a push path and a trajectory,
    Reconfiguration CHOMP first; else any run with a trajectory; else None."""
    order = {a: i for i, a in enumerate(ALGORITHM_ORDER)}

    def rank(r):
        return (not r.get("success", False), not (r.get("push_path") and len(r["push_path"]) > 1),
                order.get(r["algorithm"].split("/")[0], 99), r["seed"], r["algorithm"])

    cands = [r for r in rs if r.get("trajectory")]
    return sorted(cands, key=rank)[0] if cands else None


def render_run(binary, run_dir, out_dir, dpi, scenes_dir=None, max_scenes=3, plain_lattice=None):
    """Every picture a run directory supports; returns (written files, notes)."""
    files, notes = [], []
    if plain_lattice is None:
        plain_lattice = manifest_plain_lattice(run_dir)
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
    names = list(OrderedDict((r["scene"], None) for r in records))
    names += [n for n in OrderedDict((t["scene"], None) for t in drill_traces or []) if n not in names]
    scene_files = OrderedDict()
    for n in names:
        f = scene_file(n, scenes_dir, run_dir)
        if f is None:
            notes.append(f"{n}: scene file not found; its pictures are skipped")
        else:
            scene_files[n] = f
    task = {}
    for n, f in scene_files.items():
        rs = [r for r in records if r["scene"] == n]
        task[n] = rs[0].get("task", "book") if rs else ("drill" if drill_traces else "book")
    chosen = OrderedDict()
    for n in list(scene_files)[:max_scenes]:
        r = pick_record([r for r in records if r["scene"] == n])
        if r is not None:
            chosen[n] = r
        elif records:
            notes.append(f"{n}: no run with a trajectory; its push, grasp and arm pictures are skipped")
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
    if not geos:
        return files, notes

    def attempt(what, fn, *args):
        try:
            files.append(fn(*args))
        except (InputError, ToolError, KeyError, ValueError) as e:
            notes.append(f"{what} skipped: {e}")

    scene_geos = list(geos.values())
    attempt("scene picture", fig_scene, scene_geos, os.path.join(out_dir, "scenes.png"), dpi)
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
    if len(scene_files) > max_scenes:
        notes.append(f"push, grasp and arm pictures of the first {max_scenes} of {len(scene_files)} scenes only "
                     "(--max-scenes)")
    return files, notes


# --------------------------------------------------------------------------- command line


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    # The common options go before or after the kind; after it they override.
    common = argparse.ArgumentParser(add_help=False)
    for parser, default in ((ap, None), (common, argparse.SUPPRESS)):
        parser.add_argument("--bin", default=default,
                            help="pregrasp-bench binary (default $PGB_BIN, else build/pregrasp-bench)")
        parser.add_argument("--dpi", type=float, default=100.0 if default is None else default,
                            help="pixels per inch (default 100)")
        parser.add_argument("--plain-lattice", action="store_true", default=False if default is None else default,
                            help="cost maps and pushes on the lattice not restricted to the arms' reach "
                                 "(default: as the run was made, else restricted, as configs/book.yaml)")
    sub = ap.add_subparsers(dest="kind", required=True)

    def add(name, help_text):
        p = sub.add_parser(name, help=help_text, parents=[common])
        p.add_argument("--out", help="output PNG (default out/render/<kind>_<scene>.png)")
        return p

    add("scene", "Fig. 4: scenes from above").add_argument("scenes", nargs="+")
    add("costmap", "the start-cost map u_R* as a heat map").add_argument("scenes", nargs="+")
    for name, h in (("push", "Fig. 5: a push path, the pushed sides, the hand's positions"),
                    ("arm", "the arm's transport: snapshots from above and from the side")):
        p = add(name, h)
        p.add_argument("scene")
        p.add_argument("--run", help="run directory (runs.jsonl)", required=(name == "arm"))
        p.add_argument("--key", help="the run's key")
        p.add_argument("--seed", type=int, help="else a run of this seed ...")
        p.add_argument("--algorithm", help="... and algorithm (default: a success, Reconfiguration CHOMP first)")
        if name == "arm":
            p.add_argument("--snapshots", type=int, default=5, help="waypoints drawn (default 5)")
    p = add("grasps", "Fig. 7: the grasp pose of each algorithm for one case")
    p.add_argument("scene")
    p.add_argument("--run", required=True, help="run directory (runs.jsonl)")
    p.add_argument("--seed", type=int, help="the case's seed (default the smallest)")
    p = add("drill", "the drill sweep on the scenes: o_s and o_τ of every weighting")
    p.add_argument("dir", help="run directory of drill runs (drill.jsonl)")
    p.add_argument("--scenes-dir", help="where SCENE.yaml files are (default: the manifest's, then scenes/)")
    p.add_argument("--cases", type=int, default=6, help="cases per scene (default 6)")
    p = sub.add_parser("run", help="every picture of a run directory", parents=[common])
    p.add_argument("dir")
    p.add_argument("--out", help="output directory (default DIR/figures)")
    p.add_argument("--scenes-dir", help="where SCENE.yaml files are (default: the manifest's, then scenes/)")
    p.add_argument("--max-scenes", type=int, default=3, help="scenes with push, grasp and arm pictures (default 3)")
    a = ap.parse_args(argv)
    binary = binary_path(a.bin)
    dpi = a.dpi
    if not dpi > 0:
        ap.error("--dpi: expected a positive number")
    plain = a.plain_lattice

    def default_out(tag):
        return a.out or os.path.join("out", "render", f"{a.kind}_{tag}.png")

    def scene_name(path):
        return os.path.splitext(os.path.basename(path))[0]

    try:
        if a.kind == "scene":
            files = [fig_scene(geometry(binary, a.scenes, plain_lattice=plain), default_out(stem(a.scenes)), dpi)]
        elif a.kind == "costmap":
            files = [fig_costmap(geometry(binary, a.scenes, "--map", plain_lattice=plain),
                                 default_out(stem(a.scenes)), dpi)]
        elif a.kind in ("push", "arm"):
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
            g = geometry(binary, a.scene, *opts, plain_lattice=plain)[0]
            fn = fig_push if a.kind == "push" else fig_arm
            files = [fn(g, default_out(stem([a.scene])), dpi)]
        elif a.kind == "grasps":
            name = scene_name(a.scene)
            recs = [r for r in read_records(a.run) if r["scene"] == name]
            if not recs:
                raise InputError(f"{a.run}: no runs of scene {name}")
            seed = min(r["seed"] for r in recs) if a.seed is None else a.seed
            case = [r for r in recs if r["seed"] == seed]
            if not case:
                raise InputError(f"{a.run}: no runs of scene {name} with seed {seed}")
            g = geometry(binary, a.scene, "--map", "--run", a.run, "--key", case[0]["key"], plain_lattice=plain)[0]
            files = [fig_grasps(g, case, default_out(stem([a.scene])), dpi)]
        elif a.kind == "drill":
            traces = load_drill_traces(a.dir)
            names = list(OrderedDict((t["scene"], None) for t in traces))
            found = [f for f in (scene_file(n, a.scenes_dir, a.dir) for n in names) if f]
            geos = geometry(binary, found) if found else []
            title = os.path.basename(os.path.normpath(a.dir))
            files = [fig_drill(traces, geos, title, default_out(title), dpi, a.cases)]
        else:
            if not os.path.isdir(a.dir):
                raise InputError(f"{a.dir}: no such run directory")
            files, notes = render_run(binary, a.dir, a.out or os.path.join(a.dir, "figures"), dpi, a.scenes_dir,
                                      a.max_scenes, plain_lattice=True if plain else None)
            for n in notes:
                print(f"note: {n}")
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except ToolError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_FAILED
    for f in files:
        print(f)
    return EXIT_OK


def stem(scenes):
    names = [os.path.splitext(os.path.basename(s))[0] for s in scenes]
    return names[0] if len(names) == 1 else f"{names[0]}-{len(names)}"


if __name__ == "__main__":
    sys.exit(main())
