#include "push/distance_transform.h"

#include <algorithm>
#include <limits>

namespace pgb {
namespace {

constexpr double kFar = 1e20;

// 1-D lower envelope of parabolas: d[q] = min_p (q - p)^2 + f[p].
void transform1d(const double* f, int n, int stride, double* out, std::vector<int>& v,
                 std::vector<double>& z) {
  int k = 0;
  v[0] = 0;
  const double inf = std::numeric_limits<double>::infinity();
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      const int p = v[k];
      s = ((f[q * stride] + double(q) * q) - (f[p * stride] + double(p) * p)) / (2.0 * (q - p));
      if (s <= z[k]) {  // never at k == 0, where z[0] = -inf
        --k;
        continue;
      }
      ++k;
      v[k] = q;
      z[k] = s;
      z[k + 1] = inf;
      break;
    }
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const int p = v[k];
    out[q * stride] = std::min(kFar, double(q - p) * (q - p) + f[p * stride]);
  }
}

}  // namespace

std::vector<double> squaredDistanceTransform(const std::vector<std::uint8_t>& mask, int nx,
                                             int ny) {
  std::vector<double> f(mask.size()), g(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) f[i] = mask[i] ? 0.0 : kFar;
  const int n = std::max(nx, ny);
  std::vector<int> v(n + 1);
  std::vector<double> z(n + 2);
  for (int x = 0; x < nx; ++x) transform1d(f.data() + x, ny, nx, g.data() + x, v, z);
  for (int y = 0; y < ny; ++y) transform1d(g.data() + y * nx, nx, 1, f.data() + y * nx, v, z);
  return f;
}

}  // namespace pgb
