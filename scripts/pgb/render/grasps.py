"""`render.py grasps`: Fig. 7, the grasp pose each algorithm chose for one case."""

from collections import OrderedDict

import matplotlib.pyplot as plt
import numpy as np

from .draw import (ALGORITHM_COLORS, ALGORITHM_LABELS, ALGORITHM_ORDER, MARKERS, SIZES, draw_map,
                   draw_object, draw_scene_top, rect_points, save, table_zoom)


def draw_grasp(panel, r, i, size):
    """Run r's grasp pose (the i-th algorithm of the case) and its push path; returns the corners
    of the drawn outline, or None when the record has no grasp pose."""
    gp = r.get("grasp_pose") or {}
    if not all(isinstance(gp.get(k), (int, float)) for k in ("x", "y", "theta")):
        return None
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
    return rect_points((gp["x"], gp["y"], gp["theta"]), [v * grow for v in size])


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
            pts = draw_grasp(panel, r, i, size)
            if pts and panel is zx:
                zoom_pts += pts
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
