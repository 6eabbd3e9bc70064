#include "gg/planners/gain_ranker.h"

#include <ompl/util/Exception.h>

namespace gg::planners {

GainRanker::GainRanker(std::shared_ptr<gain::ExplorationRanker> ranker)
    : ranker_(std::move(ranker)) {
  if (!ranker_) throw ompl::Exception("GainRanker: the exploration ranker is null");
}

std::vector<double> GainRanker::scoreNodes(const ExplorationTree& tree) {
  last_ = ranker_->rank(tree);
  const gain::RankingTimings& t = last_.timings;
  totals_.hull_ms += t.hull_ms;
  totals_.gain_ms += t.gain_ms;
  totals_.score_ms += t.score_ms;
  totals_.total_ms += t.total_ms;
  ++rankings_;
  return last_.score;
}

std::optional<HullDownsampling> GainRanker::hullDownsampling() const {
  const hull::HullConfig& c = ranker_->hullConfig();
  return HullDownsampling{c.downsample_cell, c.label_precedence};
}

}  // namespace gg::planners
