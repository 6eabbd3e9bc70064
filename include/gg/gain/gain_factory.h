#ifndef GG_GAIN_GAIN_FACTORY_H_
#define GG_GAIN_GAIN_FACTORY_H_

#include <memory>

#include "gg/gain/gain_config.h"
#include "gg/gain/gain_evaluator.h"
#include "gg/map/occupancy_map.h"

namespace gg::gain {

/// The evaluator selected by `config.method` (YAML `gain.method: graph | unknown`): GraphGain
/// at the map's resolution, or UnknownGain on the map. The map must outlive the evaluator.
/// @throws gg::ConfigError for an invalid config.
std::unique_ptr<GainEvaluator> makeGainEvaluator(const map::OccupancyMap& map,
                                                 const GainConfig& config);

}  // namespace gg::gain

#endif  // GG_GAIN_GAIN_FACTORY_H_
