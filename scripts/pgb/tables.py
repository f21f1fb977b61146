"""The tables analyze.py writes per group (task, protocol, α): success rates, paired costs and
successes against Reconfiguration CHOMP, times, per-case budgets, failures, cost against α, and
the OMPL baselines against their CHOMP counterparts."""

import math
from typing import List

import numpy as np

from . import groups, records, stats
from .table import Table, fnum, fpct


def success_table(best, algorithms) -> Table:
    t = Table("success", "Success rate (Wilson 95% interval)",
              ["algorithm", "n", "successes", "rate", "wilson_lo", "wilson_hi"])
    for a in algorithms:
        runs = list(best.get(a, {}).values())
        n = len(runs)
        k = sum(r.success for r in runs)
        lo, hi = stats.wilson_interval(k, n)
        rate = k / n if n else math.nan
        t.add([a, n, k, rate, lo, hi],
              [a, str(n), str(k), fpct(100 * rate), fpct(100 * lo), fpct(100 * hi)])
    t.notes.append("n = cases (scene, seed) with a run; the best run per case counts.")
    return t


def comparison(best, ref: str, other: str) -> dict:
    """Paired quantities of ref against other on one group."""
    both = groups.common_cases(best, [ref, other])
    rb, ob = best.get(ref, {}), best.get(other, {})
    counts = {"both": 0, "ref_only": 0, "other_only": 0, "neither": 0}
    for c in both:
        s1, s2 = rb[c].success, ob[c].success
        counts["both" if s1 and s2 else "ref_only" if s1 else "other_only" if s2 else "neither"] += 1
    cs = groups.common_successes(best, [ref, other])
    ref_cost = [rb[c].cost_total for c in cs]
    other_cost = [ob[c].cost_total for c in cs]
    return {
        "paired_cases": len(both), "counts": counts, "common": cs,
        "ref_cost": ref_cost, "other_cost": other_cost,
        "cost_t": stats.paired_t(other_cost, ref_cost),
        "mcnemar_p": stats.mcnemar_exact(counts["ref_only"], counts["other_only"]),
    }


def cost_table(best, algorithms, ref: str) -> Table:
    t = Table("cost", f"Total cost where both succeed ({ref} vs each)",
              ["reference", "other", "n_pairs", "reference_mean", "reference_sd", "other_mean",
               "other_sd", "improvement_pct", "t", "df", "p", "report"])
    for other in algorithms:
        if other == ref or ref not in best:
            continue
        cmp = comparison(best, ref, other)
        rm, rs = stats.mean_sd(cmp["ref_cost"])
        om, osd = stats.mean_sd(cmp["other_cost"])
        imp = stats.improvement_pct(rm, om)
        ct = cmp["cost_t"]
        t.add([ref, other, ct.n, rm, rs, om, osd, imp, ct.t, ct.df, ct.p, ct.report()],
              [ref, other, str(ct.n), f"{fnum(rm)} ± {fnum(rs)}", "", f"{fnum(om)} ± {fnum(osd)}", "",
               fpct(imp), fnum(ct.t), str(ct.df), stats.format_p(ct.p), ct.report()])
    # Markdown folds mean and sd into one column each; the CSV keeps them apart.
    t.md_columns = ["reference", "other", "n_pairs", "reference mean ± sd", "other mean ± sd",
                    "improvement", "t", "df", "p", "report"]
    t.md_rows = [[r[0], r[1], r[2], r[3], r[5], r[7], r[8], r[9], r[10], r[11]] for r in t.md_rows]
    t.notes.append("improvement = 100 (other mean - reference mean) / other mean; "
                   "t = paired t-test (scipy.stats.ttest_rel) of other - reference "
                   "(positive: the reference is cheaper), df = n_pairs - 1.")
    return t


def paired_success_table(best, algorithms, ref: str) -> Table:
    t = Table("paired_success", f"Paired success, exact McNemar test ({ref} vs each)",
              ["reference", "other", "n_pairs", "both_succeed", "reference_only", "other_only",
               "both_fail", "reference_rate", "other_rate", "difference_pp", "relative_pct", "mcnemar_p"])
    for other in algorithms:
        if other == ref or ref not in best:
            continue
        cmp = comparison(best, ref, other)
        c, n = cmp["counts"], cmp["paired_cases"]
        rr = (c["both"] + c["ref_only"]) / n if n else math.nan
        orr = (c["both"] + c["other_only"]) / n if n else math.nan
        diff = 100 * (rr - orr) if n else math.nan
        rel = 100 * (rr - orr) / orr if n and orr > 0 else math.nan
        p = cmp["mcnemar_p"]
        t.add([ref, other, n, c["both"], c["ref_only"], c["other_only"], c["neither"], rr, orr, diff, rel, p],
              [ref, other, str(n), str(c["both"]), str(c["ref_only"]), str(c["other_only"]),
               str(c["neither"]), fpct(100 * rr), fpct(100 * orr), f"{diff:+.1f}" if n else "n/a",
               f"{rel:+.1f}%" if math.isfinite(rel) else "n/a", stats.format_p(p)])
    t.notes.append("Cases where both algorithms have a run. McNemar: two-sided exact binomial test "
                   "on the discordant pairs (reference_only vs other_only, p = 1/2). "
                   "difference_pp: success-rate difference in percentage points; "
                   "relative_pct: the difference relative to the other's rate.")
    return t


def _by_scene(cases):
    out = {}
    for c in cases:
        out.setdefault(c[0], []).append(c)
    return out


def scene_clustered_table(best, algorithms, ref: str) -> Table:
    """Success and cost of ref against each other algorithm with the scene as the unit."""
    t = Table("scene_clustered", f"By scene: {ref} vs each, scene-clustered 95% intervals",
              ["reference", "other", "scenes", "paired_cases", "difference_pp", "difference_lo_pp",
               "difference_hi_pp", "success_scene_p", "cost_scenes", "common_successes",
               "cost_ratio", "cost_ratio_lo", "cost_ratio_hi", "cost_scene_p"])
    for other in algorithms:
        if other == ref or ref not in best:
            continue
        rb, ob = best[ref], best.get(other, {})
        paired = _by_scene(groups.common_cases(best, [ref, other]))
        clusters = [([int(rb[c].success) for c in cs], [int(ob[c].success) for c in cs])
                    for cs in paired.values()]
        diff, lo, hi = stats.success_difference_clustered(clusters)
        per_scene = [float(np.mean(a)) - float(np.mean(b)) for a, b in clusters]
        p_success = stats.sign_flip_test(per_scene)
        common = _by_scene(groups.common_successes(best, [ref, other]))
        cost_clusters = [([rb[c].cost_total for c in cs], [ob[c].cost_total for c in cs])
                         for cs in common.values()]
        ratio, rlo, rhi = stats.cost_ratio_clustered(cost_clusters)
        p_cost = stats.sign_flip_test([float(np.mean(b)) - float(np.mean(a))
                                       for a, b in cost_clusters])
        n_pairs = sum(len(cs) for cs in paired.values())
        n_common = sum(len(cs) for cs in common.values())
        t.add([ref, other, len(paired), n_pairs, 100 * diff, 100 * lo, 100 * hi, p_success,
               len(common), n_common, ratio, rlo, rhi, p_cost],
              [ref, other, str(len(paired)), str(n_pairs),
               f"{100 * diff:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]" if clusters else "n/a",
               "", "", stats.format_p(p_success), str(len(common)), str(n_common),
               f"{fnum(ratio)} [{fnum(rlo)}, {fnum(rhi)}]" if cost_clusters else "n/a", "", "",
               stats.format_p(p_cost)])
    t.md_columns = ["reference", "other", "scenes", "paired_cases", "success difference (pp) [95%]",
                    "scene test", "cost scenes", "common successes", "cost ratio [95%]",
                    "cost scene test"]
    t.md_rows = [[r[0], r[1], r[2], r[3], r[4], r[7], r[8], r[9], r[10], r[13]] for r in t.md_rows]
    t.notes.append(
        "The scene is the unit: intervals are percentile intervals of a cluster bootstrap (scenes "
        f"resampled with replacement, {stats.BOOTSTRAP_RESAMPLES} resamples, seed "
        f"{stats.BOOTSTRAP_SEED}); scene test = two-sided sign-flip permutation test of the "
        "per-scene differences (success: reference rate - other rate; cost: other mean - "
        f"reference mean), exact up to {stats.SIGN_FLIP_EXACT_MAX} scenes. cost ratio = "
        "reference mean / other mean over the common successes (< 1: the reference is cheaper). "
        "Quote these, not the per-case tests, for claims about the method.")
    return t


def time_table(best, algorithms, protocol: str) -> Table:
    cols = ["algorithm", "n", "mean_s", "median_s", "sd_s", "cost_map_mean_s", "optimize_mean_s"]
    if protocol == "time_matched":
        cols += ["restarts_mean"]
    t = Table("time", "Single-run planning time (s)", cols)
    for a in algorithms:
        runs = list(best.get(a, {}).values())
        times = [r.time_s for r in runs]
        m, sd = stats.mean_sd(times)
        med = float(np.median(times)) if times else math.nan
        cm = [r.cost_map_s for r in runs if r.cost_map_s is not None]
        op = [r.optimize_s for r in runs if r.optimize_s is not None]
        row = [a, len(runs), m, med, sd, stats.mean_sd(cm)[0] if cm else None, stats.mean_sd(op)[0] if op else None]
        if protocol == "time_matched":
            rs = [r.restarts for r in runs if r.restarts is not None]
            row.append(stats.mean_sd(rs)[0] if rs else None)
        t.add(row)
    t.notes.append("time_s of each case's recorded run (it includes what the algorithm needs, "
                   "e.g. the cost map); cost_map/optimize: means of time.cost_map_s / time.optimize_s "
                   "where present.")
    return t


def time_test_table(best, algorithms, baseline: str) -> Table:
    t = Table("time_test", f"Paired t-test of time against {baseline} (cases where both succeed)",
              ["algorithm", "baseline", "n_pairs", "mean_s", "baseline_mean_s", "mean_diff_s",
               "t", "df", "p", "report"])
    if baseline not in best:
        t.notes.append(f"baseline algorithm {baseline} has no runs in this group.")
        return t
    for a in algorithms:
        if a == baseline:
            continue
        cs = groups.common_successes(best, [a, baseline])
        x = [best[a][c].time_s for c in cs]
        y = [best[baseline][c].time_s for c in cs]
        pt = stats.paired_t(x, y)
        t.add([a, baseline, pt.n, stats.mean_sd(x)[0], stats.mean_sd(y)[0], pt.mean_diff, pt.t, pt.df, pt.p,
               pt.report()],
              [a, baseline, str(pt.n), fnum(stats.mean_sd(x)[0]), fnum(stats.mean_sd(y)[0]), fnum(pt.mean_diff),
               fnum(pt.t), str(pt.df), stats.format_p(pt.p), pt.report()])
    t.notes.append("t of algorithm - baseline (positive: the algorithm is slower), df = n_pairs - 1.")
    return t


def budget_table(best, algorithms) -> Table:
    cols = ["scene", "seed", "budget_s"]
    for a in algorithms:
        cols += [f"{a}_time_s", f"{a}_restarts"]
    t = Table("budget", "Per-case time budget (time_matched)", cols)
    cases = sorted({c for per in best.values() for c in per})
    budgets = []
    for c in cases:
        times = [best[a][c].time_s for a in algorithms if c in best.get(a, {})]
        b = max(times)
        budgets.append(b)
        row = [c[0], c[1], b]
        for a in algorithms:
            r = best.get(a, {}).get(c)
            row += [r.time_s if r else None, r.restarts if r else None]
        t.add(row, [str(v) if isinstance(v, (str, int)) else fnum(v) for v in row])
    if budgets:
        t.notes.append(f"budget = the slowest algorithm's time_s in the case; over {len(budgets)} cases: "
                       f"mean {fnum(float(np.mean(budgets)))} s, median {fnum(float(np.median(budgets)))} s, "
                       f"min {fnum(min(budgets))} s, max {fnum(max(budgets))} s.")
    return t


# The reconfiguration's two ways to fail, listed for the book even when no case fails so
# (the paper's most common cause of failure is the first).
RECONFIGURATION_FAILURES = ("unreachable", "push_arm")


def failure_table(best, algorithms, task=None) -> Table:
    t = Table("failures", "Failure statuses (counts of failed cases)", ["status"] + list(algorithms))
    counts = {a: {} for a in algorithms}
    for a in algorithms:
        for r in best.get(a, {}).values():
            if not r.success:
                counts[a][r.status] = counts[a].get(r.status, 0) + 1
    statuses = [s for s in records.STATUSES
                if any(s in counts[a] for a in algorithms)
                or (task == "book" and s in RECONFIGURATION_FAILURES)]
    for s in statuses:
        t.add([s] + [counts[a].get(s, 0) for a in algorithms])
    t.add(["total"] + [sum(counts[a].values()) for a in algorithms])
    if task == "book":
        t.notes.append("unreachable: the pose the algorithm chose (or, for Pre-Grasp, every "
                       "graspable pose of the surface) is not reachable by pushing; push_arm: "
                       "it is, but no push to it can be followed by the push arm.")
    return t


def scene_failure_table(best, algorithms) -> Table:
    """The book's failures per scene and algorithm, the reconfiguration's two ways first."""
    t = Table("failures_by_scene", "Failed cases per scene (book)",
              ["scene", "algorithm", "cases", "unreachable", "push_arm", "collision", "other"])
    scenes = sorted({c[0] for a in algorithms for c in best.get(a, {})})
    for scene in scenes:
        for a in algorithms:
            rs = [r for c, r in best.get(a, {}).items() if c[0] == scene]
            if not rs:
                continue
            failed = [r.status for r in rs if not r.success]
            known = RECONFIGURATION_FAILURES + ("collision",)
            t.add([scene, a, len(rs)] + [failed.count(k) for k in known]
                  + [sum(1 for f in failed if f not in known)])
    t.notes.append("cases = (scene, seed) pairs with a run; other: every other failure status.")
    return t


def alpha_table(runs, task: str) -> Table:
    t = Table("cost_vs_alpha", f"Total cost vs alpha ({task}, cases where all algorithms succeed)",
              ["alpha", "algorithm", "n", "mean", "ci95_lo", "ci95_hi"])
    curves = stats.alpha_curve(runs, common=True)
    for alg, pts in curves.items():
        for (a, n, m, lo, hi) in pts:
            t.add([a, alg, n, m, lo, hi])
    t.rows.sort(key=lambda r: (r[0], groups.order_algorithms(curves).index(r[1])))
    t.md_rows = [[fnum(r[0]), r[1], str(r[2]), fnum(r[3]), fnum(r[4]), fnum(r[5])] for r in t.rows]
    t.notes.append("95% CI: mean ± t(0.975, n-1) sd / sqrt(n).")
    return t


# The CHOMP variant each OMPL baseline stands in for (same start rule).
COUNTERPARTS = {
    "pregrasp_rrtconnect": "pregrasp_chomp",
    "startset_rrtconnect": "startset_chomp",
    "pregrasp_rrtstar": "pregrasp_chomp",
}


def common_cost_table(best, algorithms, ref: str) -> Table:
    """Cost of every algorithm on the cases where all of them succeed, as a ratio to ref."""
    cs = groups.common_successes(best, algorithms)
    t = Table("common_cost", f"Cost on the {len(cs)} cases where every algorithm succeeds",
              ["algorithm", "n", "cost_mean", "cost_sd", "transport_mean", "reconfiguration_mean",
               "ratio_to_reference", "time_mean_s"])
    ref_mean = stats.mean_sd([best[ref][c].cost_total for c in cs])[0] if ref in best else math.nan
    for a in algorithms:
        costs = [best[a][c].cost_total for c in cs]
        m, sd = stats.mean_sd(costs)
        tr = stats.mean_sd([best[a][c].cost_transport for c in cs])[0]
        rc = stats.mean_sd([best[a][c].cost_reconfiguration for c in cs])[0]
        tm = stats.mean_sd([best[a][c].time_s for c in cs])[0]
        ratio = m / ref_mean if cs and ref_mean and math.isfinite(ref_mean) else math.nan
        t.add([a, len(cs), m, sd, tr, rc, ratio, tm],
              [a, str(len(cs)), f"{fnum(m)} ± {fnum(sd)}", "", fnum(tr), fnum(rc),
               fnum(ratio, 3), fnum(tm)])
    t.md_columns = ["algorithm", "n", "cost mean ± sd", "transport", "reconfiguration",
                    f"cost / {ref}", "time_s mean"]
    t.md_rows = [[r[0], r[1], r[2], r[4], r[5], r[6], r[7]] for r in t.md_rows]
    t.notes.append("Means over the same cases for every row (the best run of each case); "
                   "transport and reconfiguration are the unweighted parts, "
                   "total = alpha reconfiguration + (1 - alpha) transport.")
    return t


def counterpart_table(best, algorithms) -> Table:
    """Each OMPL baseline against the CHOMP variant with the same start rule."""
    t = Table("baselines", "OMPL baselines against their CHOMP counterparts (paired by case)",
              ["baseline", "chomp", "n_pairs", "baseline_rate", "chomp_rate", "mcnemar_p",
               "n_common", "baseline_cost_mean", "chomp_cost_mean", "cost_ratio", "cost_t",
               "cost_df", "cost_p", "baseline_time_mean_s", "chomp_time_mean_s", "time_ratio",
               "time_t", "time_p"])
    for b in algorithms:
        c = COUNTERPARTS.get(b)
        if c is None or c not in best or b not in best:
            continue
        cmp = comparison(best, b, c)
        k, n = cmp["counts"], cmp["paired_cases"]
        br = (k["both"] + k["ref_only"]) / n if n else math.nan
        cr = (k["both"] + k["other_only"]) / n if n else math.nan
        cs = cmp["common"]
        bm, cm = stats.mean_sd(cmp["ref_cost"])[0], stats.mean_sd(cmp["other_cost"])[0]
        ct = stats.paired_t(cmp["ref_cost"], cmp["other_cost"])  # baseline - chomp
        bt = [best[b][x].time_s for x in cs]
        chomp_t = [best[c][x].time_s for x in cs]
        btm, ctm = stats.mean_sd(bt)[0], stats.mean_sd(chomp_t)[0]
        tt = stats.paired_t(bt, chomp_t)
        cost_ratio = bm / cm if cs and cm else math.nan
        time_ratio = btm / ctm if cs and ctm else math.nan
        t.add([b, c, n, br, cr, cmp["mcnemar_p"], len(cs), bm, cm, cost_ratio, ct.t, ct.df, ct.p,
               btm, ctm, time_ratio, tt.t, tt.p],
              [b, c, str(n), fpct(100 * br), fpct(100 * cr), stats.format_p(cmp["mcnemar_p"]),
               str(len(cs)), fnum(bm), fnum(cm), fnum(cost_ratio, 3), ct.report(), "", "",
               fnum(btm), fnum(ctm), fnum(time_ratio, 3), tt.report(), ""])
    t.md_columns = ["baseline", "chomp", "cases", "baseline success", "chomp success", "McNemar",
                    "common successes", "baseline cost", "chomp cost", "cost ratio",
                    "cost paired t (baseline - chomp)", "baseline time_s", "chomp time_s",
                    "time ratio", "time paired t"]
    t.md_rows = [[r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10], r[13], r[14],
                  r[15], r[16]] for r in t.md_rows]
    t.notes.append("Counterparts share the start rule: Pre-Grasp = o_tau fixed at argmin u_R*, "
                   "Start-Set = start on the surface. Cost and time on the cases where both succeed; "
                   "ratio = baseline mean / CHOMP mean; paired t-test (scipy.stats.ttest_rel) of "
                   "baseline - CHOMP; McNemar exact on the paired successes.")
    return t


# --------------------------------------------------------------------------- per group

def group_tables(key: groups.GroupKey, runs, baseline: str) -> List[Table]:
    best = groups.best_per_case(runs)
    algorithms = groups.order_algorithms(best)
    ref = records.REFERENCE_ALGORITHM
    tables = [success_table(best, algorithms)]
    if ref in best:
        tables += [cost_table(best, algorithms, ref), paired_success_table(best, algorithms, ref),
                   scene_clustered_table(best, algorithms, ref)]
    if any(a in COUNTERPARTS for a in algorithms):
        tables += [common_cost_table(best, algorithms, ref if ref in best else algorithms[0]),
                   counterpart_table(best, algorithms)]
    tables += [time_table(best, algorithms, key.protocol), time_test_table(best, algorithms, baseline)]
    if key.protocol == "time_matched":
        tables.append(budget_table(best, algorithms))
    tables.append(failure_table(best, algorithms, key.task))
    if key.task == "book":
        tables.append(scene_failure_table(best, algorithms))
    return tables
