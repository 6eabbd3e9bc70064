#include "gg/world/body_check.h"

#include "floor_search.h"

namespace gg::world {

BodyCheck::BodyCheck(const DenseGrid& grid, const map::RobotConfig& robot, UnknownCells unknown)
    : robot_(robot), search_(std::make_unique<detail::FloorSearch>(grid, robot_, unknown)) {
  robot_.validate();
}

BodyCheck::~BodyCheck() = default;

double BodyCheck::groundAt(double x, double y, double ref_ground, std::string* why) const {
  return search_->standAtPoint(x, y, ref_ground, why);
}

}  // namespace gg::world
