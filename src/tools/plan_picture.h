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
/// black), the chosen path (magenta) and the root (ringed), with a legend naming every colour
/// and a scale bar on the right. The map part covers the graph, its
/// failures, the hull and the path with a 2 m margin, within root +- half_extent_m, at
/// pixels_per_m raised so that its long side has at least 800 px (a small area is upscaled)
/// and lowered so that it stays within 4096 px; markers and text grow with it. Only distances are
/// drawn, never coordinates, so a map far from the origin looks the same.
io::RgbImage drawPlan(const map::OccupancyMap& map, const ExplorationTree& tree,
                      const hull::LabeledPolygon& hull, const std::vector<Vec3>& path,
                      double half_extent_m, double pixels_per_m);

}  // namespace gg::tools

#endif  // GG_TOOLS_PLAN_PICTURE_H_
