#ifndef GG_PLANNERS_VIEWPOINT_RANKER_H_
#define GG_PLANNERS_VIEWPOINT_RANKER_H_

#include <memory>
#include <vector>

#include "gg/common/exploration_tree.h"

namespace gg::planners {

/// Scores the nodes of the exploration planner's graph; the hull/gain module implements it.
///
/// The planner calls scoreNodes() with its graph and the expansion failures; the node with the
/// highest positive score becomes the goal of the returned path. Scores <= 0 mean "no
/// exploration gain".
class ViewpointRanker {
 public:
  virtual ~ViewpointRanker() = default;
  /// One score per node of `tree.nodes`, in the same order.
  virtual std::vector<double> scoreNodes(const ExplorationTree& tree) = 0;
};

using ViewpointRankerPtr = std::shared_ptr<ViewpointRanker>;

}  // namespace gg::planners

#endif  // GG_PLANNERS_VIEWPOINT_RANKER_H_
