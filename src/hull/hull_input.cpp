#include "gg/hull/hull_input.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <tuple>

namespace gg::hull {

std::vector<HullPoint> collectHullPoints(const ExplorationTree& tree, double storey_band) {
  std::vector<HullPoint> points;
  points.reserve(tree.nodes.size() + tree.failures.size());
  const StoreyBand band(tree, storey_band);
  for (const TreeNode& n : tree.nodes) {
    if (band.contains(n.position))
      points.push_back({n.position.head<2>(), PointLabel::kSuccessful});
  }
  for (const ExpansionFailure& f : tree.failures) {
    if (band.contains(f.position)) points.push_back({f.position.head<2>(), f.label});
  }
  return points;
}

namespace {

// One usable point with its cell and merge rank, sorted so that the representative of a cell
// comes first: cell, then higher rank, then smaller position.
struct Binned {
  std::int64_t ix;
  std::int64_t iy;
  int rank;
  std::size_t index;
};

}  // namespace

std::vector<HullPoint> downsample(const std::vector<HullPoint>& points, const HullConfig& config) {
  std::vector<HullPoint> out;
  const double cell = config.downsample_cell;
  if (!(cell > 0.0)) {
    out.reserve(points.size());
    for (const HullPoint& p : points) {
      if (isUsableHullPosition(p.position)) out.push_back(p);
    }
    return out;
  }
  const std::array<int, 4> ranks = precedenceRanks(config.label_precedence);
  std::vector<Binned> binned;
  binned.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& p = points[i].position;
    if (!isUsableHullPosition(p)) continue;
    // |p / cell| <= 1e6 / 1e-3 = 1e9 (validated cell), so the cast cannot overflow.
    binned.push_back({static_cast<std::int64_t>(std::floor(p.x() / cell)),
                      static_cast<std::int64_t>(std::floor(p.y() / cell)),
                      labelRank(ranks, points[i].label), i});
  }
  std::sort(binned.begin(), binned.end(), [&points](const Binned& a, const Binned& b) {
    if (a.ix != b.ix) return a.ix < b.ix;
    if (a.iy != b.iy) return a.iy < b.iy;
    if (a.rank != b.rank) return a.rank > b.rank;
    const Vec2& pa = points[a.index].position;
    const Vec2& pb = points[b.index].position;
    return std::make_tuple(pa.x(), pa.y()) < std::make_tuple(pb.x(), pb.y());
  });
  for (std::size_t i = 0; i < binned.size(); ++i) {
    if (i > 0 && binned[i].ix == binned[i - 1].ix && binned[i].iy == binned[i - 1].iy) continue;
    out.push_back(points[binned[i].index]);
  }
  return out;
}

HullSites snapSites(const std::vector<HullPoint>& points, const LabelPrecedence& precedence) {
  const std::array<int, 4> ranks = precedenceRanks(precedence);
  struct Snapped {
    SitePoint p;
    int rank;
    PointLabel label;
  };
  std::vector<Snapped> snapped;
  snapped.reserve(points.size());
  for (const HullPoint& hp : points) {
    if (!isUsableHullPosition(hp.position)) continue;
    snapped.push_back({{snapToMillimetres(hp.position.x()), snapToMillimetres(hp.position.y())},
                       labelRank(ranks, hp.label),
                       hp.label});
  }
  std::sort(snapped.begin(), snapped.end(), [](const Snapped& a, const Snapped& b) {
    if (a.p != b.p) return a.p < b.p;
    return a.rank > b.rank;
  });
  HullSites sites;
  sites.points.reserve(snapped.size());
  sites.labels.reserve(snapped.size());
  for (std::size_t i = 0; i < snapped.size(); ++i) {
    if (i > 0 && snapped[i].p == snapped[i - 1].p) continue;
    sites.points.push_back(snapped[i].p);
    sites.labels.push_back(snapped[i].label);
  }
  return sites;
}

}  // namespace gg::hull
