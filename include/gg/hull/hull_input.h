#ifndef GG_HULL_HULL_INPUT_H_
#define GG_HULL_HULL_INPUT_H_

#include <cmath>
#include <cstddef>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"
#include "gg/hull/hull_config.h"
#include "gg/hull/site_point.h"

namespace gg::hull {

/// One point of V_ch projected to the ground plane (world frame, metres).
struct HullPoint {
  Vec2 position = Vec2::Zero();
  PointLabel label = PointLabel::kSuccessful;
};

/// True when the point can enter the hull: both coordinates finite and within
/// ±kMaxHullCoordinate. Every step below silently skips other points; the hull's guarantees
/// (containment in particular) hold for the usable points.
inline bool isUsableHullPosition(const Vec2& p) {
  return std::abs(p.x()) <= kMaxHullCoordinate && std::abs(p.y()) <= kMaxHullCoordinate;
}

/// The height band of a tree's root storey: the points collectHullPoints keeps with a
/// `storey_band` > 0 (HullConfig::storey_band_m). Nodes and failures are sensor positions, so
/// their heights compare with the root's directly.
class StoreyBand {
 public:
  /// The band around `tree`'s root; it holds every point when `storey_band` <= 0 or the tree has
  /// no root.
  StoreyBand(const ExplorationTree& tree, double storey_band)
      : split_(storey_band > 0.0 && tree.root >= 0 &&
               static_cast<std::size_t>(tree.root) < tree.nodes.size()),
        z_(split_ ? tree.nodes[static_cast<std::size_t>(tree.root)].position.z() : 0.0),
        band_(storey_band) {}
  /// Whether `p` lies on the root's storey (within the band of its height).
  bool contains(const Vec3& p) const { return !split_ || std::abs(p.z() - z_) <= band_; }

 private:
  bool split_;
  double z_;
  double band_;
};

/// V_ch = V_rrt ∪ V_fail: every tree node (label successful, the root included) followed by
/// every failure record (its own label), in container order, projected to x/y. With
/// `storey_band` > 0, only the points within that height of the root's (HullConfig::
/// storey_band_m): the root's storey (StoreyBand).
std::vector<HullPoint> collectHullPoints(const ExplorationTree& tree, double storey_band = 0.0);

/// Grid down-sampling (the paper's voxel filter, without PCL's label averaging).
///
/// Points are binned into square cells of `config.downsample_cell` aligned with the world
/// origin. Each non-empty cell keeps exactly one input point unchanged (position and label): the
/// one whose label has the highest precedence under `config.label_precedence`, ties broken by
/// the lexicographically smallest position (x, then y). Points that tie on all of these are
/// identical, so the result depends only on the set of input points, never on their order.
/// Keeping a real point (rather than the cell centre or a centroid) keeps failure points where
/// the failure happened. The output is sorted by cell (x index, then y index).
/// `downsample_cell == 0` returns the usable points unchanged, in input order.
std::vector<HullPoint> downsample(const std::vector<HullPoint>& points, const HullConfig& config);

/// Hull sites: distinct millimetre points sorted lexicographically, so the index of a site is
/// its stable id, with one label per site.
struct HullSites {
  std::vector<SitePoint> points;
  std::vector<PointLabel> labels;
};

/// Snaps usable points to integer millimetres and merges points that land on the same
/// millimetre; the merged site takes the label of highest precedence (positions are equal, so
/// nothing else needs breaking).
HullSites snapSites(const std::vector<HullPoint>& points, const LabelPrecedence& precedence);

}  // namespace gg::hull

#endif  // GG_HULL_HULL_INPUT_H_
