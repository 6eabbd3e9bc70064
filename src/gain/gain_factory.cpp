#include "gg/gain/gain_factory.h"

#include "gg/common/error.h"
#include "gg/gain/graph_gain.h"
#include "gg/gain/unknown_gain.h"

namespace gg::gain {

std::unique_ptr<GainEvaluator> makeGainEvaluator(const map::OccupancyMap& map,
                                                 const GainConfig& config) {
  config.validate();
  switch (config.method) {
    case GainMethod::kGraph:
      return std::make_unique<GraphGain>(config, map.resolution());
    case GainMethod::kUnknown:
      return std::make_unique<UnknownGain>(map, config);
  }
  throw ConfigError("gain.method must be graph or unknown");
}

}  // namespace gg::gain
