// Exact integer predicates on the millimetre lattice (internal to the gain module).
//
// Coordinates are below 2^30 in magnitude (see lattice.h), so differences fit in 31 bits,
// orientation determinants and dot products in 63 bits, and products of two of those in 126
// bits (__int128). Nothing here rounds.
#ifndef GG_SRC_GAIN_EXACT_GEOMETRY_H_
#define GG_SRC_GAIN_EXACT_GEOMETRY_H_

#include <cstdint>

#include "gg/gain/lattice.h"

namespace gg::gain::detail {

__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;

/// Twice the signed area of (a, b, c): > 0 when c is left of a -> b.
inline std::int64_t orient(const LatticePoint& a, const LatticePoint& b, const LatticePoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Floor and ceiling of n / d for d > 0 (C++ division truncates toward zero).
inline std::int64_t floorDiv(std::int64_t n, std::int64_t d) {
  const std::int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}
inline std::int64_t ceilDiv(std::int64_t n, std::int64_t d) {
  const std::int64_t q = n / d;
  return (n % d != 0 && n > 0) ? q + 1 : q;
}
inline Int128 floorDiv128(Int128 n, Int128 d) {
  const Int128 q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}

/// A parameter t = num / den along a segment, with den > 0 and num >= 0.
struct Fraction {
  std::int64_t num = 0;
  std::int64_t den = 1;
};

/// Sign of a - b.
inline int compare(const Fraction& a, const Fraction& b) {
  const Int128 l = static_cast<Int128>(a.num) * b.den;
  const Int128 r = static_cast<Int128>(b.num) * a.den;
  return (l > r) - (l < r);
}

/// Whether the closed edge [a, b] meets the half-open segment S = (v, c], and the infimum t of
/// the parameters along v -> c of the common points. The viewpoint itself is excluded, so an
/// edge through v counts only where it runs along S (a collinear overlap, t = 0). A zero-length
/// edge is a point. @pre v != c.
inline bool crossing(const LatticePoint& v, const LatticePoint& c, const LatticePoint& a,
                     const LatticePoint& b, Fraction* t) {
  const std::int64_t o1 = orient(v, c, a);
  const std::int64_t o2 = orient(v, c, b);
  if ((o1 > 0 && o2 > 0) || (o1 < 0 && o2 < 0)) return false;
  if (o1 == 0 && o2 == 0) {
    // Collinear: intersect the projections on v -> c with (0, |c - v|^2].
    const std::int64_t dx = c.x - v.x;
    const std::int64_t dy = c.y - v.y;
    const std::int64_t len2 = dx * dx + dy * dy;
    const std::int64_t sa = (a.x - v.x) * dx + (a.y - v.y) * dy;
    const std::int64_t sb = (b.x - v.x) * dx + (b.y - v.y) * dy;
    const std::int64_t lo = sa < sb ? sa : sb;
    const std::int64_t hi = sa < sb ? sb : sa;
    if (hi <= 0 || lo > len2) return false;
    t->num = lo > 0 ? lo : 0;
    t->den = len2;
    return true;
  }
  // The lines are not parallel here, so the common point is unique.
  const std::int64_t o3 = orient(a, b, v);
  const std::int64_t o4 = orient(a, b, c);
  if ((o3 > 0 && o4 > 0) || (o3 < 0 && o4 < 0)) return false;
  if (o3 == 0) return false;  // the common point is v itself
  // t = o3 / (o3 - o4); o3 - o4 is the cross product (b - a) x (v - c), below 2^63.
  const std::int64_t den = (b.x - a.x) * (v.y - c.y) - (b.y - a.y) * (v.x - c.x);
  t->num = o3 > 0 ? o3 : -o3;
  t->den = den > 0 ? den : -den;
  return true;
}

/// Squared distance from v to the closed segment [a, b] as an exact fraction num / den.
struct Distance2 {
  UInt128 num = 0;
  std::uint64_t den = 1;
};

inline Distance2 squaredDistance(const LatticePoint& v, const LatticePoint& a,
                                 const LatticePoint& b) {
  const std::int64_t ex = b.x - a.x;
  const std::int64_t ey = b.y - a.y;
  const std::int64_t ax = v.x - a.x;
  const std::int64_t ay = v.y - a.y;
  Distance2 d;
  if (ex * ax + ey * ay <= 0) {
    d.num = static_cast<UInt128>(ax * ax + ay * ay);
    return d;
  }
  const std::int64_t bx = v.x - b.x;
  const std::int64_t by = v.y - b.y;
  if (ex * bx + ey * by >= 0) {
    d.num = static_cast<UInt128>(bx * bx + by * by);
    return d;
  }
  const std::int64_t cross = ex * ay - ey * ax;
  const UInt128 c = static_cast<UInt128>(cross < 0 ? -cross : cross);
  d.num = c * c;
  d.den = static_cast<std::uint64_t>(ex * ex + ey * ey);
  return d;
}

/// Sign of a - b for exact squared distances (192-bit products, from two 128 x 64 halves).
inline int compare(const Distance2& a, const Distance2& b) {
  const auto widen = [](UInt128 n, std::uint64_t m, UInt128* hi, std::uint64_t* lo) {
    const UInt128 low = static_cast<UInt128>(static_cast<std::uint64_t>(n)) * m;
    *hi = (n >> 64) * m + (low >> 64);
    *lo = static_cast<std::uint64_t>(low);
  };
  UInt128 lh = 0, rh = 0;
  std::uint64_t ll = 0, rl = 0;
  widen(a.num, b.den, &lh, &ll);
  widen(b.num, a.den, &rh, &rl);
  if (lh != rh) return lh > rh ? 1 : -1;
  return (ll > rl) - (ll < rl);
}

}  // namespace gg::gain::detail

#endif  // GG_SRC_GAIN_EXACT_GEOMETRY_H_
