"""`render.py arm`: the transport, the arm's links and the carried object at a few waypoints,
from above and from the side."""

import matplotlib.pyplot as plt
import numpy as np

from .draw import (ALGORITHM_LABELS, GOAL_COLOR, ROBOT_COLOR, SIZES, TABLE_COLOR, dedup_legend,
                   draw_shape, save)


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
