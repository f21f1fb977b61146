"""plot.py's figures in the manner of the paper: Fig. 6 (H1: success rate, cost on the common
successes, planning time) and Fig. 8 (H2: total cost against α), per task; and the two read
first: the per-scene forest plot of H1's success difference and the failure modes."""

import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import groups, records, stats  # noqa: E402
from .style import ALGORITHM_COLORS  # noqa: E402

# Figure sizes in inches; the PNG is (width * dpi) x (height * dpi) pixels.
FIG6_SIZE = (12.0, 4.0)
FIG8_SIZE = (6.0, 4.5)
FOREST_WIDTH = 7.0  # inches; 0.3 inch a scene row, plus 1.4 for the pooled row and the axes
FAILURES_SIZE = (8.0, 4.0)
COST_MAP_COLOR = "#a6dba0"  # light green, as the paper's Fig. 6(c)


def color(algorithm: str, index: int) -> str:
    return ALGORITHM_COLORS.get(algorithm, f"C{index % 10}")


SHORT_LABELS = {
    "reconfiguration_chomp": "Reconfig.\nCHOMP",
    "pregrasp_chomp": "Pre-Grasp\nCHOMP",
    "startset_chomp": "Start-Set\nCHOMP",
    "best_of": "best of\nPG / SS",
}


def short_label(algorithm: str) -> str:
    return SHORT_LABELS.get(algorithm, algorithm)


def _bar_ci(ax, xs, means, los, his, colors, **kw):
    yerr = np.array([[max(0.0, m - lo) if math.isfinite(lo) else 0.0 for m, lo in zip(means, los)],
                     [max(0.0, hi - m) if math.isfinite(hi) else 0.0 for m, hi in zip(means, his)]])
    heights = [m if math.isfinite(m) else 0.0 for m in means]
    ax.bar(xs, heights, color=colors, yerr=yerr, capsize=4, edgecolor="black", linewidth=0.5, **kw)


def _success_panel(ax, best, algorithms, xs, cols) -> None:
    """(a) success rate, Wilson 95% intervals."""
    rates, los, his = [], [], []
    for a in algorithms:
        rs = list(best[a].values())
        k, n = sum(r.success for r in rs), len(rs)
        lo, hi = stats.wilson_interval(k, n)
        rates.append(100.0 * k / n)
        los.append(100.0 * lo)
        his.append(100.0 * hi)
    _bar_ci(ax, xs, rates, los, his, cols)
    ax.set_ylim(0, 105)
    ax.set_ylabel("success rate (%)")
    ax.set_title("(a) success rate (Wilson 95%)", fontsize=10)


def _cost_panel(ax, best, algorithms, xs, cols) -> int:
    """(b) total cost on the cases where every algorithm succeeds, mean with 95% CI; returns
    the number of those cases."""
    cases = groups.common_successes(best, algorithms)
    means, los, his = [], [], []
    for a in algorithms:
        m, lo, hi = stats.mean_ci([best[a][c].cost_total for c in cases])
        means.append(m)
        los.append(lo)
        his.append(hi)
    if cases:
        _bar_ci(ax, xs, means, los, his, cols)
    else:
        ax.text(0.5, 0.5, "no case where all succeed", ha="center", va="center", transform=ax.transAxes)
    ax.set_ylabel("total cost")
    ax.set_title(f"(b) cost, common successes (n = {len(cases)})", fontsize=10)
    return len(cases)


def _time_panel(ax, best, algorithms, cols) -> None:
    """(c) single-run planning time, the cost-map part stacked when recorded."""
    stacked = False
    for i, a in enumerate(algorithms):
        rs = list(best[a].values())
        m, lo, hi = stats.mean_ci([r.time_s for r in rs])
        cm = [r.cost_map_s for r in rs if r.cost_map_s is not None]
        cm_mean = float(np.mean(cm)) if len(cm) == len(rs) and cm else 0.0
        yerr = [[max(0.0, m - lo)], [max(0.0, hi - m)]]
        ax.bar([i], [m - cm_mean], color=cols[i], edgecolor="black", linewidth=0.5)
        if cm_mean > 0:
            ax.bar([i], [cm_mean], bottom=[m - cm_mean], color=COST_MAP_COLOR, edgecolor="black",
                   linewidth=0.5, label=None if stacked else "cost map")
            stacked = True
        ax.errorbar([i], [m], yerr=yerr, color="black", capsize=4)
    if stacked:
        ax.legend(loc="upper left", fontsize=8)
    ax.set_ylabel("planning time (s)")
    ax.set_title("(c) single-run time (95% CI)", fontsize=10)


def fig6(runs, task: str, path: str, dpi: float) -> str:
    """Fig. 6 for one task's H1 runs; returns a short description."""
    best = groups.best_per_case(runs)
    algorithms = groups.order_algorithms(best)
    xs = np.arange(len(algorithms))
    cols = [color(a, i) for i, a in enumerate(algorithms)]
    fig, axes = plt.subplots(1, 3, figsize=FIG6_SIZE, dpi=dpi)
    _success_panel(axes[0], best, algorithms, xs, cols)
    n_common = _cost_panel(axes[1], best, algorithms, xs, cols)
    _time_panel(axes[2], best, algorithms, cols)
    for ax in axes:
        ax.set_xticks(xs)
        ax.set_xticklabels([short_label(a) for a in algorithms], fontsize=8)
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle(f"{task}: {runs[0].protocol}", fontsize=11)
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.17, top=0.85, wspace=0.3)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return f"{len(algorithms)} algorithms, {n_common} common successes"


def fig8(runs, task: str, path: str, dpi: float, common: bool) -> str:
    """Fig. 8 for one task's alpha_sweep runs; returns a short description."""
    curves = stats.alpha_curve(runs, common=common)
    fig, ax = plt.subplots(figsize=FIG8_SIZE, dpi=dpi)
    for i, (alg, pts) in enumerate(curves.items()):
        pts = [p for p in pts if p[1] > 0]
        if not pts:
            continue
        a = np.array([p[0] for p in pts])
        m = np.array([p[2] for p in pts])
        lo = np.array([p[3] for p in pts])
        hi = np.array([p[4] for p in pts])
        c = color(alg, i)
        ax.plot(a, m, marker="o", color=c, label=groups.label(alg))
        ax.fill_between(a, lo, hi, color=c, alpha=0.2, linewidth=0)
    ns = sorted({p[1] for pts in curves.values() for p in pts})
    ax.set_xlabel(r"$\alpha$ (0: transport cost only, 1: reconfiguration cost only)")
    ax.set_ylabel("total cost")
    which = "cases where all algorithms succeed" if common else "all successes"
    ax.set_title(f"{task}: cost vs $\\alpha$ ({which}; mean, 95% CI)", fontsize=10)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no successful runs to plot", ha="center", va="center", transform=ax.transAxes)
    fig.subplots_adjust(left=0.12, right=0.97, bottom=0.13, top=0.9)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return f"{len(curves)} algorithms, n per alpha in [{ns[0] if ns else 0}, {ns[-1] if ns else 0}]"


def forest(runs, task: str, path: str, dpi: float, ref: str = records.REFERENCE_ALGORITHM,
           other: str = "startset_chomp") -> str:
    """Each scene's success difference ref - other (percentage points) on its paired cases with
    a 95% bootstrap interval over the scene's cases, sorted, and the pooled difference with
    its scene-clustered interval (stats.success_difference_clustered)."""
    best = groups.best_per_case(runs)
    by_scene = {}
    for c in groups.common_cases(best, [ref, other]):
        by_scene.setdefault(c[0], []).append(c)
    rows = []
    for scene, cs in by_scene.items():
        a = [int(best[ref][c].success) for c in cs]
        b = [int(best[other][c].success) for c in cs]
        est, lo, hi = stats.success_difference_clustered([([x], [y]) for x, y in zip(a, b)])
        rows.append((est, scene, lo, hi, len(cs)))
    rows.sort()
    pooled = stats.success_difference_clustered(
        [([int(best[ref][c].success) for c in cs], [int(best[other][c].success) for c in cs])
         for cs in by_scene.values()])
    height = (3 * (len(rows) + 1) + 14) / 10.0  # exact in tenths: the PNG height is whole
    fig, ax = plt.subplots(figsize=(FOREST_WIDTH, height), dpi=dpi)
    ys = np.arange(len(rows), 0, -1)
    for y, (est, scene, lo, hi, n) in zip(ys, rows):
        ax.plot([100 * lo, 100 * hi], [y, y], color="0.35", lw=1.2)
        ax.plot(100 * est, y, "s", color=color(ref, 0), ms=5)
    est, lo, hi = pooled
    ax.plot([100 * lo, 100 * hi], [0, 0], color="black", lw=2.0)
    ax.plot(100 * est, 0, "D", color="black", ms=7)
    ax.axvline(0.0, color="0.5", lw=0.8, ls="--")
    ax.set_yticks([*ys, 0])
    ax.set_yticklabels([f"{r[1]} ({r[4]})" for r in rows] + ["pooled, scene-clustered"], fontsize=8)
    ax.set_xlabel(f"success difference, {groups.label(ref)} − {groups.label(other)}\n"
                  "(percentage points; 95% bootstrap intervals)", fontsize=8)
    ax.set_title(f"{task}: {runs[0].protocol}, per scene (cases) and pooled", fontsize=10)
    ax.grid(axis="x", alpha=0.3)
    fig.subplots_adjust(left=0.27, right=0.97, bottom=0.9 / height, top=1 - 0.5 / height)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return f"{len(rows)} scenes, pooled {100 * est:+.1f} pp [{100 * lo:+.1f}, {100 * hi:+.1f}]"


def failures(runs, task: str, path: str, dpi: float) -> str:
    """Per algorithm, the best run of each case by status: successes and each failure mode,
    stacked."""
    best = groups.best_per_case(runs)
    algorithms = groups.order_algorithms(best)
    modes = sorted({r.status for a in algorithms for r in best[a].values() if not r.success})
    fig, ax = plt.subplots(figsize=FAILURES_SIZE, dpi=dpi)
    xs = np.arange(len(algorithms))
    bottom = np.zeros(len(algorithms))
    cmap = plt.get_cmap("tab10")
    for i, mode in enumerate(modes):
        counts = np.array([sum(1 for r in best[a].values() if not r.success and r.status == mode)
                           for a in algorithms], dtype=float)
        ax.bar(xs, counts, bottom=bottom, color=cmap(i % 10), edgecolor="black", linewidth=0.5,
               label=mode)
        bottom += counts
    for x, a, total in zip(xs, algorithms, bottom):
        ax.text(x, total, f"{int(total)} of {len(best[a])}", ha="center", va="bottom", fontsize=8)
    ax.set_xticks(xs)
    ax.set_xticklabels([short_label(a) for a in algorithms], fontsize=8)
    ax.set_ylabel("failed cases")
    ax.set_title(f"{task}: {runs[0].protocol}, failure modes (the best run of each case)",
                 fontsize=10)
    if modes:
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    else:
        ax.text(0.5, 0.5, "no failed cases", ha="center", va="center", transform=ax.transAxes)
    ax.set_ylim(0, max(1.0, float(bottom.max()) * 1.15) if len(bottom) else 1.0)
    ax.grid(axis="y", alpha=0.3)
    fig.subplots_adjust(left=0.09, right=0.78, bottom=0.17, top=0.9)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return f"{len(algorithms)} algorithms, {len(modes)} failure modes"


def plot(path: str, out: str, dpi: float, h1_protocol: str, fig8_common: bool) -> int:
    """Fig. 6 and Fig. 8 of every task of ``path`` (a run directory or its runs.jsonl) into
    ``out`` (default DIR/figures); a figure without runs of its protocol is skipped with a
    message. Returns the exit code."""
    try:
        runs = records.load_runs(path)
    except records.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return records.EXIT_BAD_INPUT
    run_dir = path if os.path.isdir(path) else (os.path.dirname(path) or ".")
    outdir = out or os.path.join(run_dir, "figures")
    tasks = sorted({r.task for r in runs})
    try:
        os.makedirs(outdir, exist_ok=True)
        for task in tasks:
            h1 = [r for r in runs if r.task == task and r.protocol == h1_protocol]
            if h1:
                fig_path = os.path.join(outdir, f"fig6_{task}.png")
                print(f"wrote {fig_path} ({fig6(h1, task, fig_path, dpi)})")
                fig_path = os.path.join(outdir, f"failures_{task}.png")
                print(f"wrote {fig_path} ({failures(h1, task, fig_path, dpi)})")
                algs = {r.algorithm for r in h1}
                if {records.REFERENCE_ALGORITHM, "startset_chomp"} <= algs:
                    fig_path = os.path.join(outdir, f"forest_{task}.png")
                    print(f"wrote {fig_path} ({forest(h1, task, fig_path, dpi)})")
            else:
                print(f"skipping Fig. 6 for {task}: no {h1_protocol} runs")
            sweep = [r for r in runs if r.task == task and r.protocol == "alpha_sweep"]
            if sweep:
                fig_path = os.path.join(outdir, f"fig8_{task}.png")
                print(f"wrote {fig_path} ({fig8(sweep, task, fig_path, dpi, fig8_common)})")
            else:
                print(f"skipping Fig. 8 for {task}: no alpha_sweep runs")
    except OSError as e:
        print(f"error: cannot write to {outdir}: {e}", file=sys.stderr)
        return 1
    return records.EXIT_OK
