#ifndef GG_GAIN_GAIN_EVALUATOR_H_
#define GG_GAIN_GAIN_EVALUATOR_H_

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "gg/common/types.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::gain {

/// The volumetric gain of one viewpoint.
struct GainValue {
  /// Gain in m^3; 0 when the counted volume is below the minimum effective gain.
  double volume_m3 = 0.0;
  /// Counted 3-D cells before the minimum-effective-gain threshold (Graph Gain: counted
  /// columns x z levels; Unknown Gain: visible unknown voxels).
  std::int64_t cells = 0;

  bool operator==(const GainValue& o) const { return volume_m3 == o.volume_m3 && cells == o.cells; }
  bool operator!=(const GainValue& o) const { return !(*this == o); }
};

/// Which map columns the robot's map already knows, read once per planning iteration (Graph
/// Gain's GainConfig::known_cell_weight): column (i, j) covers [i r, (i + 1) r) x [j r, (j + 1) r)
/// in the map frame at the map resolution r, and is known when its voxel at the robot's sensor
/// height is free or occupied. Columns beyond the raster are unknown.
struct KnownColumns {
  double resolution = 0.0;
  std::int64_t i0 = 0, j0 = 0;  ///< The first column of the raster.
  std::int64_t width = 0, height = 0;
  std::vector<std::uint8_t> known;  ///< Row-major: 0 unknown, 1 free, 2 occupied.
  /// Changes whenever the raster is read again, so that what an evaluator derives from it can
  /// be kept while it does not (the rankings of one solve share one raster).
  std::uint64_t revision = 0;

  /// Whether the column holding (x, y) is known.
  bool at(double x, double y) const {
    const auto i = static_cast<std::int64_t>(std::floor(x / resolution)) - i0;
    const auto j = static_cast<std::int64_t>(std::floor(y / resolution)) - j0;
    if (i < 0 || j < 0 || i >= width || j >= height) return false;
    return known[static_cast<std::size_t>(j * width + i)] != 0;
  }
};

/// What an evaluator needs besides the viewpoint, fixed for one planning iteration.
struct GainContext {
  /// The filtered concave hull P_ch; required by Graph Gain, ignored by Unknown Gain. It is
  /// read during prepare() only (evaluators copy what they need).
  const hull::LabeledPolygon* hull = nullptr;
  /// The sliding window [min, max) (world frame); cells outside it are not counted. None: no
  /// clipping.
  std::optional<Aabb> window;
  /// The map's known columns over the window; required by Graph Gain when
  /// GainConfig::known_cell_weight is below 1, ignored otherwise. Read during prepare() only.
  const KnownColumns* known = nullptr;
};

/// A volumetric gain: one interface for Graph Gain and Unknown Gain (see gain_factory.h).
///
/// Call prepare() once per planning iteration (hull or map changed), then evaluate() per
/// viewpoint. Evaluators keep scratch buffers so that evaluate() does not allocate; they are
/// therefore not thread-safe: use one evaluator per thread.
class GainEvaluator {
 public:
  virtual ~GainEvaluator() = default;
  /// "graph" or "unknown".
  virtual const char* name() const = 0;
  /// Precomputes what every viewpoint of this iteration shares.
  /// @throws std::invalid_argument when the context lacks what the method needs.
  virtual void prepare(const GainContext& context) = 0;
  /// The gain of a viewpoint (sensor position, world frame). A non-finite viewpoint, or one
  /// beyond ±kMaxLatticeCoordinate, has zero gain. @pre prepare() was called.
  virtual GainValue evaluate(const Vec3& viewpoint) = 0;
};

}  // namespace gg::gain

#endif  // GG_GAIN_GAIN_EVALUATOR_H_
