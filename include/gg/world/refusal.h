#ifndef GG_WORLD_REFUSAL_H_
#define GG_WORLD_REFUSAL_H_

#include <string>

namespace gg::world {

/// Which ground-truth rule refused the robot a pose (BodyCheck, the floor analysis).
enum class RefusalKind {
  kNone,             ///< Not refused.
  kOutsideWorld,     ///< The pose or its footprint lies beyond the world's edge.
  kDrop,             ///< A footprint column has no floor within the step limit.
  kStepOrWall,       ///< A footprint column is solid above the step limit (a wall, a high step).
  kUnobservedFloor,  ///< Too few footprint columns have observed ground (a scan's hole).
  kRoughTerrain,     ///< The footprint's ground spans more than the step or slope limit.
  kStep,             ///< The ground is higher or lower than the robot's by more than a step.
  kBodyCollision,    ///< The body overlaps a solid (or opaque never-observed) cell.
};

/// Snake-case name of a kind ("unobserved_floor", ...).
const char* toString(RefusalKind kind);

/// A refusal: its rule and one sentence saying where and by how much, e.g. "untraversable: a
/// step of 0.35 m (limit 0.25 m)". Consumers decide by `kind`; `text` is for people.
struct Refusal {
  RefusalKind kind = RefusalKind::kNone;
  std::string text;
};

}  // namespace gg::world

#endif  // GG_WORLD_REFUSAL_H_
