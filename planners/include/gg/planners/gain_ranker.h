#ifndef GG_PLANNERS_GAIN_RANKER_H_
#define GG_PLANNERS_GAIN_RANKER_H_

#include <memory>
#include <vector>

#include "gg/gain/exploration_ranker.h"
#include "gg/planners/viewpoint_ranker.h"

namespace gg::planners {

/// The planner's ViewpointRanker implemented by the gain module: each node's score is DSVP's
/// path score over Graph Gain or Unknown Gain (gg::gain::ExplorationRanker). The last result
/// (volumetric gains, best node, hull, timings) stays available for pictures and metrics.
class GainRanker : public ViewpointRanker {
 public:
  explicit GainRanker(std::shared_ptr<gain::ExplorationRanker> ranker);

  std::vector<double> scoreNodes(const ExplorationTree& tree) override;
  /// The hull configuration's down-sampling cell and label precedence.
  std::optional<HullDownsampling> hullDownsampling() const override;

  const gain::RankingResult& lastResult() const { return last_; }
  gain::ExplorationRanker& ranker() { return *ranker_; }

 private:
  std::shared_ptr<gain::ExplorationRanker> ranker_;
  gain::RankingResult last_;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_GAIN_RANKER_H_
