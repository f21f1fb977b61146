"""Shared drawing helpers of the pictures: sizes, colours, shapes and objects from above, the
scene from above, the start-cost map, legends, grids of scenes, and saving a PNG."""

import math
import os
import tempfile
from collections import OrderedDict

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon, Rectangle

from ..style import ALGORITHM_COLORS
from .geometry import ToolError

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
# The pictures' own (shorter) labels of the algorithms, and their order.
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
ROBOT_COLOR = "#b8c4d6"
START_COLOR = "#2ca02c"
GOAL_COLOR = "#9467bd"
SURFACE_COLOR = "#d62728"
OCCUPIED_COLOR = "#5b0f0f"  # a reachable surface where an obstacle stands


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
    """World points whose convex hull is the shape's outline (box corners, cylinder rims, sphere
    rings, a mesh's vertices: a concave mesh is drawn as its convex hull)."""
    R = np.array(shape["rotation"])
    p = np.array(shape["position"])
    t = shape["type"]
    if t == "box":
        h = np.array(shape["size"]) / 2
        local = np.array([[sx * h[0], sy * h[1], sz * h[2]]
                          for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    elif t == "mesh":
        local = np.array(shape["vertices"], dtype=float)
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
        # A reachable surface's occupied stretches (the object overlaps an obstacle there):
        # solid and dark over the dashed surface.
        for k, o in enumerate(g.get("occupied", [])):
            seg = [(p[0], p[1]) for p in o["segment"]]
            if seg[0] == seg[1]:
                ax.plot(*zip(*seg), "s", color=OCCUPIED_COLOR, ms=3, zorder=6.5,
                        label="occupied (on the surface)" if k == 0 else None)
            else:
                ax.plot(*zip(*seg), color=OCCUPIED_COLOR, lw=4.0, solid_capstyle="butt", zorder=6.5,
                        label="occupied (on the surface)" if k == 0 else None)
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
