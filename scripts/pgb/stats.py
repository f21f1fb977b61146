"""Statistics of run records, as analyze.py and plot.py report them:

* Wilson 95% score intervals for success rates,
* paired t-tests (``scipy.stats.ttest_rel``) reported as ``t(df) = X, p = Y``,
* the exact McNemar test (two-sided binomial test on the discordant pairs),
* t-based 95% confidence intervals of means, and the cost against α of Fig. 8,
* and, with the scene as the unit (the seeds of a scene share its obstacles and, for Pre-Grasp
  CHOMP, its o*, so they are not independent trials): cluster-bootstrap percentile intervals
  (scenes resampled with replacement, seeded) and the sign-flip permutation test of per-scene
  differences.
"""

import math
from dataclasses import dataclass
from typing import Dict, List, Sequence, Tuple

import numpy as np
from scipy import stats

from .groups import best_per_case, common_successes, order_algorithms
from .records import Run

# Two-sided 95%: the 0.975 quantile of the standard normal distribution.
Z95 = 1.959963984540054


def wilson_interval(successes: int, n: int, z: float = Z95) -> Tuple[float, float]:
    """Wilson score interval for a binomial proportion (95% with the default z).

    centre = (p + z^2/2n) / (1 + z^2/n),
    half   = z sqrt(p(1-p)/n + z^2/4n^2) / (1 + z^2/n).
    For n = 0 the interval is (nan, nan).
    """
    if n <= 0:
        return (math.nan, math.nan)
    if not 0 <= successes <= n:
        raise ValueError(f"successes {successes} outside [0, {n}]")
    p = successes / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2.0 * n)) / denom
    half = z * math.sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denom
    lo, hi = centre - half, centre + half
    if successes == 0:
        lo = 0.0
    if successes == n:
        hi = 1.0
    return (max(0.0, lo), min(1.0, hi))


def mcnemar_exact(b: int, c: int) -> float:
    """Exact two-sided McNemar p-value: binomial test of b successes in b + c
    discordant pairs with p = 1/2, p = min(1, 2 P[X <= min(b, c)]). 1 when b + c = 0."""
    n = b + c
    if n == 0:
        return 1.0
    return float(min(1.0, 2.0 * stats.binom.cdf(min(b, c), n, 0.5)))


@dataclass(frozen=True)
class PairedT:
    n: int            # number of pairs
    df: int           # n - 1
    mean_diff: float  # mean of x - y
    t: float
    p: float

    def report(self) -> str:
        return format_t(self)


def paired_t(x: Sequence[float], y: Sequence[float]) -> PairedT:
    """Paired t-test of x against y (the differences are x - y), two-sided,
    via scipy.stats.ttest_rel. t and p are nan for fewer than 2 pairs or when
    all differences are equal."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.shape != y.shape:
        raise ValueError("paired samples differ in length")
    n = int(x.size)
    mean_diff = float(np.mean(x - y)) if n else math.nan
    if n < 2:
        return PairedT(n, max(n - 1, 0), mean_diff, math.nan, math.nan)
    d = x - y
    if np.all(d == d[0]):
        return PairedT(n, n - 1, mean_diff, math.nan, math.nan)
    res = stats.ttest_rel(x, y)
    return PairedT(n, n - 1, mean_diff, float(res.statistic), float(res.pvalue))


BOOTSTRAP_RESAMPLES = 4000
BOOTSTRAP_SEED = 20130624  # fixed: the intervals are one function of the records
SIGN_FLIP_EXACT_MAX = 16   # scenes up to which the test enumerates all 2^n sign patterns
SIGN_FLIP_DRAWS = 20000


def cluster_bootstrap(clusters: Sequence[Tuple[Sequence[float], Sequence[float]]], statistic,
                      level: float = 0.95, resamples: int = BOOTSTRAP_RESAMPLES,
                      seed: int = BOOTSTRAP_SEED) -> Tuple[float, float, float]:
    """Estimate and percentile interval of statistic(sum_a, n_a, sum_b, n_b) under resampling
    of whole clusters with replacement. Each cluster is (a_values, b_values), the values one
    scene contributes (a and b may have different lengths: e.g. costs of common successes);
    the statistic sees the sums and counts over the resampled clusters, so a cluster weighs by
    its number of cases. A resample whose statistic is not finite is skipped. nan when there
    are no clusters."""
    k = len(clusters)
    if k == 0:
        return (math.nan, math.nan, math.nan)
    sa = np.array([float(np.sum(a)) for a, _ in clusters])
    na = np.array([len(a) for a, _ in clusters], dtype=float)
    sb = np.array([float(np.sum(b)) for _, b in clusters])
    nb = np.array([len(b) for _, b in clusters], dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        estimate = float(statistic(sa.sum(), na.sum(), sb.sum(), nb.sum()))
        rng = np.random.default_rng(seed)
        picks = rng.integers(0, k, size=(resamples, k))
        values = np.array([statistic(sa[i].sum(), na[i].sum(), sb[i].sum(), nb[i].sum())
                           for i in picks], dtype=float)
    values = values[np.isfinite(values)]
    if values.size == 0:
        return (estimate, math.nan, math.nan)
    lo, hi = np.quantile(values, [0.5 - level / 2.0, 0.5 + level / 2.0])
    return (estimate, float(lo), float(hi))


def success_difference_clustered(clusters: Sequence[Tuple[Sequence[int], Sequence[int]]],
                                 **kw) -> Tuple[float, float, float]:
    """Success-rate difference a - b over paired cases (each cluster: a's and b's 0/1 outcomes
    on the same cases), with its cluster-bootstrap interval."""
    return cluster_bootstrap(clusters, lambda sa, na, sb, nb: sa / na - sb / nb, **kw)


def cost_ratio_clustered(clusters: Sequence[Tuple[Sequence[float], Sequence[float]]],
                         **kw) -> Tuple[float, float, float]:
    """Ratio of mean costs a / b over the common successes (each cluster: a's and b's costs on
    the cases of a scene where both succeed), with its cluster-bootstrap interval."""
    return cluster_bootstrap(clusters, lambda sa, na, sb, nb: (sa / na) / (sb / nb), **kw)


def sign_flip_test(differences: Sequence[float], draws: int = SIGN_FLIP_DRAWS,
                   seed: int = BOOTSTRAP_SEED) -> float:
    """Two-sided p-value of the sign-flip (paired permutation) test of the mean of per-scene
    differences: the share of sign patterns whose |mean| is at least the observed one (with a
    relative tolerance of 1e-12). Exact over all 2^n patterns for n <= SIGN_FLIP_EXACT_MAX,
    else from `draws` seeded random patterns ((hits + 1) / (draws + 1)). 1 for no scenes."""
    d = np.asarray(differences, dtype=float)
    n = d.size
    if n == 0:
        return 1.0
    observed = abs(float(d.sum())) * (1.0 - 1e-12)
    if n <= SIGN_FLIP_EXACT_MAX:
        patterns = ((np.arange(2 ** n)[:, None] >> np.arange(n)) & 1) * 2 - 1
        sums = np.abs(patterns @ d)
        return float(np.mean(sums >= observed))
    rng = np.random.default_rng(seed)
    hits = 0
    for start in range(0, draws, 5000):
        m = min(5000, draws - start)
        signs = rng.integers(0, 2, size=(m, n)) * 2 - 1
        hits += int(np.sum(np.abs(signs @ d) >= observed))
    return (hits + 1) / (draws + 1)


def format_p(p: float) -> str:
    if p is None or not math.isfinite(p):
        return "p = n/a"
    if p < 0.001:
        return "p < 0.001"
    return f"p = {p:.3f}"


def format_t(pt: PairedT) -> str:
    """The paper's style: 't(50) = 16.58, p < 0.001'."""
    if not math.isfinite(pt.t):
        return f"t({pt.df}) = n/a (n = {pt.n})"
    return f"t({pt.df}) = {pt.t:.2f}, {format_p(pt.p)}"


def mean_sd(values: Sequence[float]) -> Tuple[float, float]:
    """Mean and sample standard deviation (ddof = 1; nan when undefined)."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return (math.nan, math.nan)
    mean = float(np.mean(v))
    sd = float(np.std(v, ddof=1)) if v.size > 1 else math.nan
    return (mean, sd)


def mean_ci(values: Sequence[float], level: float = 0.95) -> Tuple[float, float, float]:
    """Mean and its t-based confidence interval: mean -/+ t_{(1+level)/2, n-1} sd / sqrt(n).
    With one value the interval collapses to the value; with none all are nan."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return (math.nan, math.nan, math.nan)
    mean = float(np.mean(v))
    if v.size == 1:
        return (mean, mean, mean)
    half = float(stats.t.ppf(0.5 + level / 2.0, v.size - 1) * np.std(v, ddof=1) / math.sqrt(v.size))
    return (mean, mean - half, mean + half)


def improvement_pct(reference_mean: float, other_mean: float) -> float:
    """Relative improvement of the reference over the other in % of the other:
    100 (other - reference) / other (positive: the reference has the lower cost)."""
    if not (math.isfinite(reference_mean) and math.isfinite(other_mean)) or other_mean == 0:
        return math.nan
    return 100.0 * (other_mean - reference_mean) / other_mean


def alpha_curve(runs: Sequence[Run], common: bool = True) -> Dict[str, List[Tuple[float, int, float, float, float]]]:
    """Fig. 8 data for one task's alpha_sweep runs: algorithm -> list of
    (alpha, n, mean, ci_lo, ci_hi) of the total cost. With common=True the cases
    at each alpha are those where every algorithm (of the whole sweep) succeeds;
    otherwise every successful run of the algorithm counts."""
    sweep = [r for r in runs if r.protocol == "alpha_sweep"]
    algorithms = order_algorithms({r.algorithm for r in sweep})
    out: Dict[str, List[Tuple[float, int, float, float, float]]] = {a: [] for a in algorithms}
    for a_value in sorted({r.alpha for r in sweep}):
        best = best_per_case([r for r in sweep if r.alpha == a_value])
        cases = common_successes(best, algorithms) if common else None
        for alg in algorithms:
            per = best.get(alg, {})
            if common:
                vals = [per[c].cost_total for c in cases]
            else:
                vals = [r.cost_total for r in per.values() if r.success]
            mean, lo, hi = mean_ci(vals)
            out[alg].append((a_value, len(vals), mean, lo, hi))
    return out
