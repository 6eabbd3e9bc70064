#include "gg/world/body_check.h"

#include "floor_search.h"

namespace gg::world {

BodyCheck::BodyCheck(const DenseGrid& grid, const map::RobotConfig& robot, UnknownCells unknown)
    : robot_(robot), search_(std::make_unique<detail::FloorSearch>(grid, robot_, unknown)) {
  robot_.validate();
}

BodyCheck::~BodyCheck() = default;

const char* toString(RefusalKind kind) {
  switch (kind) {
    case RefusalKind::kNone:
      return "none";
    case RefusalKind::kOutsideWorld:
      return "outside_world";
    case RefusalKind::kDrop:
      return "drop";
    case RefusalKind::kStepOrWall:
      return "step_or_wall";
    case RefusalKind::kUnobservedFloor:
      return "unobserved_floor";
    case RefusalKind::kRoughTerrain:
      return "rough_terrain";
    case RefusalKind::kStep:
      return "step";
    case RefusalKind::kBodyCollision:
      return "body_collision";
  }
  return "invalid";
}

double BodyCheck::groundAt(double x, double y, double ref_ground, Refusal* why) const {
  return search_->standAtPoint(x, y, ref_ground, why);
}

}  // namespace gg::world
