#include "gg/hull/hull_builder.h"

#include <cstddef>

#include "gg/hull/chi_shape.h"
#include "gg/hull/delaunay_2d.h"
#include "gg/hull/narrow_gap_filter.h"

namespace gg::hull {

LabeledPolygon makeLabeledPolygon(const HullSites& sites, const std::vector<int>& ring) {
  LabeledPolygon polygon;
  polygon.vertices.reserve(ring.size());
  polygon.labels.reserve(ring.size());
  for (int id : ring) {
    const auto i = static_cast<std::size_t>(id);
    polygon.vertices.emplace_back(toMetres(sites.points[i].x), toMetres(sites.points[i].y));
    polygon.labels.push_back(sites.labels[i]);
  }
  polygon.blocked.assign(ring.size(), 0);
  return polygon;
}

LabeledPolygon buildHull(const std::vector<HullPoint>& points, const HullConfig& config) {
  config.validate();
  const HullSites sites = snapSites(downsample(points, config), config.label_precedence);
  // snapSites returns sorted distinct sites, so triangulation ids are indices into `sites`.
  const Triangulation dt = delaunay(sites.points);
  LabeledPolygon polygon = makeLabeledPolygon(sites, chiShape(dt, config.max_edge_length));
  filterNarrowGaps(polygon, config.narrow_gap_length, config.narrow_gap_measure);
  return polygon;
}

LabeledPolygon buildHull(const ExplorationTree& tree, const HullConfig& config) {
  return buildHull(collectHullPoints(tree, config.storey_band_m), config);
}

}  // namespace gg::hull
