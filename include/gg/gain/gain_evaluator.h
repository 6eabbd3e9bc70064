#ifndef GG_GAIN_GAIN_EVALUATOR_H_
#define GG_GAIN_GAIN_EVALUATOR_H_

#include <cstdint>
#include <optional>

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

/// What an evaluator needs besides the viewpoint, fixed for one planning iteration.
struct GainContext {
  /// The filtered concave hull P_ch; required by Graph Gain, ignored by Unknown Gain. It is
  /// read during prepare() only (evaluators copy what they need).
  const hull::LabeledPolygon* hull = nullptr;
  /// The sliding window [min, max) (world frame); cells outside it are not counted. None: no
  /// clipping.
  std::optional<Aabb> window;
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
