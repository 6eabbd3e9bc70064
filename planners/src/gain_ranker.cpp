#include "gg/planners/gain_ranker.h"

#include <ompl/util/Exception.h>

namespace gg::planners {

GainRanker::GainRanker(std::shared_ptr<gain::ExplorationRanker> ranker)
    : ranker_(std::move(ranker)) {
  if (!ranker_) throw ompl::Exception("GainRanker: the exploration ranker is null");
}

std::vector<double> GainRanker::scoreNodes(const ExplorationTree& tree) {
  last_ = ranker_->rank(tree);
  return last_.score;
}

std::optional<HullDownsampling> GainRanker::hullDownsampling() const {
  const hull::HullConfig& c = ranker_->hullConfig();
  return HullDownsampling{c.downsample_cell, c.label_precedence};
}

}  // namespace gg::planners
