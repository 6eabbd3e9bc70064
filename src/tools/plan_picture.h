#ifndef GG_TOOLS_PLAN_PICTURE_H_
#define GG_TOOLS_PLAN_PICTURE_H_

#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/hull/labeled_polygon.h"
#include "gg/io/png_writer.h"
#include "gg/map/occupancy_map.h"

namespace gg::tools {

/// Top view of one planning iteration around the root: the map at the sensor's height (free
/// light, occupied dark, unknown grey-blue), the graph (blue), the expansion failures (occupied
/// red, unknown orange, beyond window purple), the filtered hull (green; blocked vertices
/// black) and the chosen path (magenta).
io::RgbImage drawPlan(const map::OccupancyMap& map, const ExplorationTree& tree,
                      const hull::LabeledPolygon& hull, const std::vector<Vec3>& path,
                      double half_extent_m, double pixels_per_m);

}  // namespace gg::tools

#endif  // GG_TOOLS_PLAN_PICTURE_H_
