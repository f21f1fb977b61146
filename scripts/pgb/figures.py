"""plot.py's figures in the manner of the paper: Fig. 6 (H1: success rate, cost on the common
successes, planning time) and Fig. 8 (H2: total cost against α), per task."""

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
