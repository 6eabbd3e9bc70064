#include "gg/gain/dtw.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gg::gain {

double dtwDistance(const Vec2* a, std::size_t n, const Vec2* b, std::size_t m,
                   std::vector<double>* scratch) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (n == 0 || m == 0) return kInf;
  std::vector<double> local;
  std::vector<double>& rows = scratch != nullptr ? *scratch : local;
  rows.assign(2 * (m + 1), kInf);
  double* prev = rows.data();
  double* cur = rows.data() + (m + 1);
  prev[0] = 0.0;  // D(0, 0)
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = kInf;
    for (std::size_t j = 1; j <= m; ++j) {
      const double d = (a[i - 1] - b[j - 1]).norm();
      cur[j] = d + std::min({prev[j], cur[j - 1], prev[j - 1]});
    }
    std::swap(prev, cur);
  }
  return prev[m];
}

double branchSimilarityDivisor(double dtw, double direction_coeff, double log_floor) {
  const double product = direction_coeff * dtw;
  if (!(product > 0.0)) return log_floor;  // also catches NaN
  const double l = std::log(product);
  return l > log_floor ? l : log_floor;
}

}  // namespace gg::gain
