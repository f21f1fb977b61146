// Statistics of the summary (paper §VI): Wilson score intervals for success rates, paired
// t-tests for costs, and the Student t distribution they need. Implemented here so that the
// tool needs no statistics library; scripts/pgb/stats.py computes the same with scipy.
#pragma once

#include <limits>
#include <vector>

namespace pgb::bench {

/// Two-sided 95%: the 0.975 quantile of the standard normal distribution.
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

/// Wilson score interval of successes / n: centre = (p + z²/2n) / (1 + z²/n),
/// half-width = z √(p(1−p)/n + z²/4n²) / (1 + z²/n), clipped to [0, 1] (exactly 0 for no
/// successes and 1 for all). NaN bounds for n = 0. Requires 0 <= successes <= n.
Interval wilsonInterval(int successes, int n, double z = kZ95);

/// Regularised incomplete beta function I_x(a, b) for a, b > 0, x in [0, 1], by the
/// continued fraction of Numerical Recipes §6.4 (modified Lentz), relative error ~1e-14.
double incompleteBeta(double a, double b, double x);

/// P[T <= t] for Student's t with df > 0 degrees of freedom:
/// two-sided tail P[|T| >= |t|] = I_{df/(df+t²)}(df/2, 1/2).
double studentTCdf(double t, double df);

/// Paired t-test of x against y on the differences d = x − y:
/// t = mean(d) / (sd(d) / √n), df = n − 1, two-sided p. t and p are NaN for fewer than two
/// pairs or when every difference is the same (as scipy.stats.ttest_rel would not report).
struct PairedT {
  int n = 0;
  int df = 0;
  double mean_diff = std::numeric_limits<double>::quiet_NaN();
  double t = std::numeric_limits<double>::quiet_NaN();
  double p = std::numeric_limits<double>::quiet_NaN();
};
PairedT pairedT(const std::vector<double>& x, const std::vector<double>& y);

/// Arithmetic mean; NaN for no values.
double mean(const std::vector<double>& v);
/// Median (mean of the two middle values for an even count); NaN for no values.
double median(std::vector<double> v);

}  // namespace pgb::bench
