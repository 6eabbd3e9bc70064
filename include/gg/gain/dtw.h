#ifndef GG_GAIN_DTW_H_
#define GG_GAIN_DTW_H_

#include <cstddef>
#include <vector>

#include "gg/common/types.h"

namespace gg::gain {

/// Dynamic-time-warping distance between two planar point sequences, as in DSVP's
/// `DualStateGraph::DTW`: D(i, j) = |a_i - b_j| + min(D(i-1, j), D(i, j-1), D(i-1, j-1)),
/// D(0, 0) = 0, every other border infinite; the result is D(n, m). Infinity when either
/// sequence is empty. O(n m) time; `scratch` (two rows) is reused when given.
double dtwDistance(const Vec2* a, std::size_t n, const Vec2* b, std::size_t m,
                   std::vector<double>* scratch = nullptr);

/// Convenience overload on vectors.
inline double dtwDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return dtwDistance(a.data(), a.size(), b.data(), b.size());
}

/// DSVP's branch-similarity divisor: ln(direction_coeff * dtw), guarded. DSVP divides a
/// node's gain by the unguarded logarithm, which is negative when direction_coeff * dtw < 1
/// (turning a gain into a penalty), infinite at 1 and zero-crossing in between. The guard
/// returns max(ln(direction_coeff * dtw), log_floor), so the divisor is always >= log_floor
/// > 0, continuous and non-decreasing in dtw: a more similar branch never scores lower, and
/// the factor 1 / divisor is at most 1 / log_floor. NaN or non-positive products give
/// log_floor.
double branchSimilarityDivisor(double dtw, double direction_coeff, double log_floor);

}  // namespace gg::gain

#endif  // GG_GAIN_DTW_H_
