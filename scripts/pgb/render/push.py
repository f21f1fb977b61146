"""`render.py push`: Fig. 5, a push path with the pushed side of each segment and the hand's
positions."""

import math

import matplotlib.pyplot as plt

from .draw import (ALGORITHM_LABELS, SIDE_COLORS, SIZES, START_COLOR, dedup_legend, draw_object,
                   draw_scene_top, save, table_zoom)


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
