// The names and one-sentence descriptions of classifier results (kept apart from the rules).
#include <cstdio>
#include <string>

#include "gg/map/state_classifier.h"

namespace gg::map {

const char* toString(StateClass c) {
  switch (c) {
    case StateClass::kFree:
      return "free";
    case StateClass::kOccupied:
      return "occupied";
    case StateClass::kUnknown:
      return "unknown";
    case StateClass::kOutsideWindow:
      return "outside_window";
  }
  return "invalid";
}

const char* toString(StateReason r) {
  switch (r) {
    case StateReason::kNone:
      return "none";
    case StateReason::kOutsideWindow:
      return "outside_window";
    case StateReason::kNotAddressable:
      return "not_addressable";
    case StateReason::kDrop:
      return "drop";
    case StateReason::kStep:
      return "step";
    case StateReason::kRoughTerrain:
      return "rough_terrain";
    case StateReason::kBodyCollision:
      return "body_collision";
    case StateReason::kFloorUnobserved:
      return "floor_unobserved";
    case StateReason::kSlabUnobserved:
      return "slab_unobserved";
  }
  return "invalid";
}

std::string describe(const StateResult& r, const RobotConfig& robot) {
  char buf[256];
  const char* state = toString(r.state);
  switch (r.reason) {
    case StateReason::kNone:
      std::snprintf(buf, sizeof buf, "%s", state);
      break;
    case StateReason::kOutsideWindow:
      std::snprintf(buf, sizeof buf, "outside the planning window");
      break;
    case StateReason::kNotAddressable:
      std::snprintf(buf, sizeof buf, "%s: not finite or outside the map's addressable range",
                    state);
      break;
    case StateReason::kDrop:
      std::snprintf(buf, sizeof buf,
                    "%s: untraversable drop (a footprint column is observed free more than "
                    "%.2f m below the ground, or a ray passed below the floor within the drop "
                    "clearance)",
                    state, robot.max_step);
      break;
    case StateReason::kStep:
      std::snprintf(buf, sizeof buf,
                    "%s: untraversable step of %.2f m (limit %.2f m) from the reference ground",
                    state, r.step_m, robot.max_step);
      break;
    case StateReason::kRoughTerrain:
      std::snprintf(buf, sizeof buf,
                    "%s: untraversable terrain: ground heights under the footprint spread by "
                    "%.2f m, a slope of %.1f deg (limits %.2f m, %.1f deg)",
                    state, r.step_m, r.slope_deg, robot.max_step, robot.max_slope_deg);
      break;
    case StateReason::kBodyCollision:
      std::snprintf(buf, sizeof buf,
                    "%s: body collision with a known obstacle (body centre at (%.2f, %.2f, %.2f))",
                    state, r.body_center.x(), r.body_center.y(), r.body_center.z());
      break;
    case StateReason::kFloorUnobserved:
      std::snprintf(buf, sizeof buf,
                    "%s: unobserved: the floor under the footprint is not observed (fewer than "
                    "%.0f %% of its columns)",
                    state, 100.0 * robot.min_floor_support);
      break;
    case StateReason::kSlabUnobserved:
      std::snprintf(buf, sizeof buf,
                    "%s: unobserved: unknown cells in the +-%.2f m slab around the sensor at z = "
                    "%.2f",
                    state, robot.observed_half_height, r.position.z());
      break;
  }
  return buf;
}

}  // namespace gg::map
