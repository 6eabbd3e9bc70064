#ifndef GG_EXPLORE_GRAPH_REACH_METER_H_
#define GG_EXPLORE_GRAPH_REACH_METER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gg/common/types.h"
#include "gg/world/ground_truth.h"
#include "gg/world/reachability.h"

namespace gg::explore {

/// Graph reach over time: graphReach() (coverage_meter.h, kept as the test oracle) kept up to
/// date as nodes are added, for a coverage sample every simulated second.
///
/// The global graph only ever gains nodes, so a reachable floor cell, once reached, stays reached:
/// each new node marks the reachable cells (of any storey) of its disc of `radius` whose ground
/// is within `step` of the node's ground (its height minus `sensor_height`), and the fraction is
/// the count of marked cells over the reachable ones. A node costs one disc of (2 radius /
/// resolution)^2 columns, whatever the size of the world; fraction() is O(1).
class GraphReachMeter {
 public:
  /// @param[in] truth, floor the ground truth and its reachable floor; both must outlive this.
  GraphReachMeter(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                  double sensor_height, double step, double radius = 1.0);

  /// Marks the columns that nodes[from, end) reach; call with the graph's whole node list and
  /// the count already given (so nodes added since the last call are the ones counted).
  void addNodes(const std::vector<Vec3>& nodes, std::size_t from);
  /// addNodes() from the first node not yet given: the graph's node list grows at its end.
  void update(const std::vector<Vec3>& nodes) { addNodes(nodes, seen_); }

  /// Reached reachable cells / reachable cells (0 without reachable floor).
  double fraction() const;
  /// fraction() on one storey (FloorAnalysis::storeys); throws std::out_of_range for another.
  double storeyFraction(int storey) const;
  std::size_t reachedColumns() const { return reached_; }

 private:
  const world::GroundTruth* truth_;
  const world::FloorAnalysis* floor_;
  double sensor_height_;
  double step_;
  double radius_;
  std::vector<std::uint8_t> marked_;
  std::size_t reached_ = 0;
  std::vector<std::size_t> reached_per_storey_;
  std::size_t seen_ = 0;
};

}  // namespace gg::explore

#endif  // GG_EXPLORE_GRAPH_REACH_METER_H_
