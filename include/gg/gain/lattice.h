#ifndef GG_GAIN_LATTICE_H_
#define GG_GAIN_LATTICE_H_

#include <cmath>
#include <cstdint>

#include "gg/common/types.h"
#include "gg/hull/site_point.h"

namespace gg::gain {

/// Lattice units per metre: the gain module decides every geometric question exactly on the
/// integer millimetre lattice, the unit the hull already snaps its vertices to.
constexpr double kLatticeUnitsPerMetre = 1000.0;

/// Largest accepted |x| or |y| of a viewpoint or polygon vertex (m), the hull's own limit. With
/// the gain range capped at 1 km every cell centre stays below 2^30 mm, so every coordinate
/// difference fits in 31 bits and every orientation determinant exactly in `int64_t`.
constexpr double kMaxLatticeCoordinate = hull::kMaxHullCoordinate;

/// A point of the millimetre lattice (world frame, x/y).
struct LatticePoint {
  std::int64_t x = 0;  ///< Millimetres.
  std::int64_t y = 0;  ///< Millimetres.
  bool operator==(const LatticePoint& o) const { return x == o.x && y == o.y; }
  bool operator!=(const LatticePoint& o) const { return !(*this == o); }
};

/// True when both coordinates are finite and within ±kMaxLatticeCoordinate.
inline bool isLatticeRepresentable(const Vec2& p) {
  return std::abs(p.x()) <= kMaxLatticeCoordinate && std::abs(p.y()) <= kMaxLatticeCoordinate;
}

/// Rounds metres to the nearest millimetre (halves away from zero), as the hull does.
/// @pre |metres| <= kMaxLatticeCoordinate + 2 km.
inline std::int64_t toLatticeUnits(double metres) {
  return static_cast<std::int64_t>(std::llround(metres * kLatticeUnitsPerMetre));
}

/// The lattice point nearest to `p`. @pre isLatticeRepresentable(p).
inline LatticePoint toLattice(const Vec2& p) {
  return LatticePoint{toLatticeUnits(p.x()), toLatticeUnits(p.y())};
}

}  // namespace gg::gain

#endif  // GG_GAIN_LATTICE_H_
