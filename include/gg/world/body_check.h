#ifndef GG_WORLD_BODY_CHECK_H_
#define GG_WORLD_BODY_CHECK_H_

#include <memory>
#include <string>

#include "gg/map/robot_config.h"
#include "gg/world/dense_grid.h"
#include "gg/world/ground_truth.h"
#include "gg/world/refusal.h"

namespace gg::world {

namespace detail {
class FloorSearch;
}

/// The ground truth's verdict on the robot standing with its centre exactly at (x, y): the rules
/// of analyzeFloor (ground within the step and slope limits under the footprint, no drop, no
/// solid cell in the body's height range) with the footprint placed at the exact position
/// instead of the centre of the column it falls in.
///
/// The floor analysis quantises the robot's centre to a 0.1 m column, so its body test can be
/// up to half a diagonal (7 cm) early or late: it refused a robot that only came near a door
/// jamb and could miss one that touched it. Here the body meets every ground-truth cell whose
/// square the footprint disc overlaps (touching a face is not a collision) and the ground is
/// sampled at the columns whose centres lie within the footprint radius.
class BodyCheck {
 public:
  /// Keeps a reference to `grid`, which must outlive it.
  BodyCheck(const DenseGrid& grid, const map::RobotConfig& robot, UnknownCells unknown);
  ~BodyCheck();
  BodyCheck(const BodyCheck&) = delete;
  BodyCheck& operator=(const BodyCheck&) = delete;

  /// The ground height of the robot standing at (x, y) with its ground searched within the step
  /// limit (plus half a cell) of `ref_ground`, or NaN when it cannot stand there; `why` (when
  /// given) then receives the rule that refused it and the reason in words.
  double groundAt(double x, double y, double ref_ground, Refusal* why = nullptr) const;

 private:
  map::RobotConfig robot_;
  std::unique_ptr<detail::FloorSearch> search_;
};

}  // namespace gg::world

#endif  // GG_WORLD_BODY_CHECK_H_
