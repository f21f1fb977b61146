// CHOMP's smooth hinge on a clearance d (m) with margin eps (m):
//   c(d) = -d + eps/2         d < 0
//          (d - eps)^2/(2eps) 0 <= d <= eps
//          0                  d > eps
// continuous with a continuous first derivative at 0 and eps.
#pragma once

namespace pgb {

/// c(d); writes dc/dd into *slope.
inline double chompPenalty(double d, double eps, double* slope) {
  if (d < 0.0) {
    *slope = -1.0;
    return -d + 0.5 * eps;
  }
  if (d <= eps) {
    const double e = d - eps;
    *slope = e / eps;
    return 0.5 * e * e / eps;
  }
  *slope = 0.0;
  return 0.0;
}

}  // namespace pgb
