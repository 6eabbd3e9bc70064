#ifndef GG_PLANNERS_VIEWPOINT_RANKER_H_
#define GG_PLANNERS_VIEWPOINT_RANKER_H_

#include <memory>
#include <optional>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/planners/support/failure_cell_filter.h"

namespace gg::planners {

/// Scores the nodes of the exploration planner's graph; the hull/gain module implements it.
///
/// The planner calls scoreNodes() with its graph and the expansion failures; the node with the
/// highest positive score becomes the goal of the returned path. Scores <= 0 mean "no
/// exploration gain". When `tree.path_predecessor` is filled (ExplorationRRG does), a ranker
/// that scores paths must score exactly those paths: the planner returns the path to the best
/// node along them.
class ViewpointRanker {
 public:
  virtual ~ViewpointRanker() = default;
  /// One score per node of `tree.nodes`, in the same order.
  virtual std::vector<double> scoreNodes(const ExplorationTree& tree) = 0;
  /// The down-sampling grid of the hull this ranker builds from the failure records, if any.
  /// The planner then keeps one record per cell of exactly that grid, so the hull is unchanged.
  /// Without one the planner uses HullDownsampling's defaults (the hull's defaults).
  virtual std::optional<HullDownsampling> hullDownsampling() const { return std::nullopt; }
};

using ViewpointRankerPtr = std::shared_ptr<ViewpointRanker>;

}  // namespace gg::planners

#endif  // GG_PLANNERS_VIEWPOINT_RANKER_H_
