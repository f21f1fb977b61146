"""`render.py drill`: the drill sweep on the scenes, o_s and o_τ of every weighting."""

from collections import OrderedDict

import matplotlib.pyplot as plt

from .draw import SIZES, START_COLOR, dedup_legend, draw_object, draw_scene_top, save, table_zoom


def is_start_set(beta_f, beta_d):
    """The weighting β_f = β_d = 0 is Start-Set CHOMP (no start cost; lib/experiment/drill.cpp)."""
    return beta_f == 0 and beta_d == 0


def weight_label(beta_f, beta_d, vary_f):
    if is_start_set(beta_f, beta_d):
        return "Start-Set (no start cost)"
    return f"β_f = {beta_f:g}" if vary_f else f"β_d = {beta_d:g}"


def sweep_axis(weights):
    """(vary_f, the fixed weight's text) of a sweep's (β_f, β_d) weightings, judged on the
    Reconfiguration CHOMP rows (Start-Set's has neither weight)."""
    swept = [w for w in weights if not is_start_set(*w)] or list(weights)
    vary_f = len({w[0] for w in swept}) >= len({w[1] for w in swept})
    fixed = f"β_d = {swept[0][1]:g}" if vary_f else f"β_f = {swept[0][0]:g}"
    return vary_f, fixed


def fig_drill(traces, geos, title, out, dpi, max_cases=6):
    """The drill sweep on the scenes: o_s and o_τ of every weighting, per scene, from above."""
    names = list(OrderedDict((t["scene"], None) for t in traces))
    by_name = {g["scene"]: g for g in geos}
    weights = list(OrderedDict(((t["beta_f"], t["beta_d"]), None) for t in traces))
    # Three scenes to a row, each row of the kind's fixed size.
    cols = min(3, max(1, len(names)))
    rows = -(-len(names) // cols) if names else 1
    w, h = SIZES["drill"]
    fig, axes = plt.subplots(rows, cols, figsize=(w, h * rows), squeeze=False)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    cmap = plt.get_cmap("plasma")
    vary_f, fixed = sweep_axis(weights)
    # Reconfiguration CHOMP's weightings along the colour map, Start-Set CHOMP apart.
    swept = [w for w in weights if not is_start_set(*w)]

    def colour_of(beta_f, beta_d):
        if is_start_set(beta_f, beta_d):
            return "tab:cyan"
        return cmap(0.05 + 0.85 * swept.index((beta_f, beta_d)) / max(1, len(swept) - 1))
    for ax, name in zip(axes.flat, names):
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
                c = colour_of(t["beta_f"], t["beta_d"])
                lab = weight_label(t["beta_f"], t["beta_d"], vary_f)
                draw_object(ax, t["grasp"], size, c, fill_alpha=0.0, lw=1.0, ls="-" if t["success"] else ":",
                            label=lab, zorder=7)
                ax.plot([case[0]["start"][0], t["grasp"][0]], [case[0]["start"][1], t["grasp"][1]], color=c,
                        lw=0.5, zorder=6.5)
            if "arm_base" in case[0]:
                b = case[0]["arm_base"]
                ax.plot(b[0], b[1], "o", color="k", ms=5, zorder=9, label="right arm's first joint")
        ax.set_title(f"{name} ({len(seeds)} cases)", fontsize=10)
    fig.suptitle(f"{title}: the drill's o_s (green) and o_τ of every weighting ({fixed}; cyan: "
                 "Start-Set CHOMP); "
                 "the +x tick points to the chuck; dotted: a failed run", fontsize=10)
    dedup_legend(axes[0][cols - 1], loc="upper left", fontsize=7, bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    return save(fig, out, dpi)
