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

  /// Sums of the timings of every ranking since resetTotals(), and their number: what one
  /// solve() spent in hull and gain (the planner's early stop ranks the graph once per new node
  /// from min_new_nodes_with_gain on, not just once at the end).
  const gain::RankingTimings& totals() const { return totals_; }
  int rankings() const { return rankings_; }
  void resetTotals() {
    totals_ = gain::RankingTimings();
    rankings_ = 0;
  }

 private:
  std::shared_ptr<gain::ExplorationRanker> ranker_;
  gain::RankingResult last_;
  gain::RankingTimings totals_;
  int rankings_ = 0;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_GAIN_RANKER_H_
