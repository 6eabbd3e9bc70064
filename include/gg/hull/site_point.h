#ifndef GG_HULL_SITE_POINT_H_
#define GG_HULL_SITE_POINT_H_

#include <cmath>
#include <cstdint>

namespace gg::hull {

/// Largest accepted |x| or |y| of a hull input point (m). Snapped to millimetres such a
/// coordinate stays below 2^30, so every coordinate difference fits in 31 bits and every
/// orientation determinant and squared length fits exactly in `int64_t`. Points beyond it (and
/// non-finite points) are ignored by the hull (see hull_input.h).
constexpr double kMaxHullCoordinate = 1.0e6;

/// A hull site: a point snapped to integer millimetres (world frame, x/y only).
///
/// The triangulation and the chi-shape work on these integers only, so all of their geometric
/// decisions (orientation, edge-length comparisons) are exact.
struct SitePoint {
  std::int32_t x = 0;  ///< Millimetres.
  std::int32_t y = 0;  ///< Millimetres.

  bool operator==(const SitePoint& o) const { return x == o.x && y == o.y; }
  bool operator!=(const SitePoint& o) const { return !(*this == o); }
  /// Lexicographic order (x, then y): the order that defines stable site ids.
  bool operator<(const SitePoint& o) const { return x < o.x || (x == o.x && y < o.y); }
};

/// Rounds metres to the nearest millimetre (halves away from zero).
/// @pre |metres| <= kMaxHullCoordinate.
inline std::int32_t snapToMillimetres(double metres) {
  return static_cast<std::int32_t>(std::llround(metres * 1000.0));
}

/// Converts millimetres back to metres. The division is correctly rounded, so
/// snapToMillimetres(toMetres(v)) == v for every snapped value.
inline double toMetres(std::int32_t millimetres) { return millimetres / 1000.0; }

/// Twice the signed area of the triangle (a, b, c): > 0 when c lies left of a→b
/// (counter-clockwise), 0 when the three are collinear. Exact for coordinates within
/// ±kMaxHullCoordinate (in millimetres).
inline std::int64_t orient2d(const SitePoint& a, const SitePoint& b, const SitePoint& c) {
  const std::int64_t abx = std::int64_t{b.x} - a.x;
  const std::int64_t aby = std::int64_t{b.y} - a.y;
  const std::int64_t acx = std::int64_t{c.x} - a.x;
  const std::int64_t acy = std::int64_t{c.y} - a.y;
  return abx * acy - aby * acx;
}

/// Squared distance in mm²; exact for coordinates within ±kMaxHullCoordinate.
inline std::int64_t squaredDistance(const SitePoint& a, const SitePoint& b) {
  const std::int64_t dx = std::int64_t{b.x} - a.x;
  const std::int64_t dy = std::int64_t{b.y} - a.y;
  return dx * dx + dy * dy;
}

}  // namespace gg::hull

#endif  // GG_HULL_SITE_POINT_H_
