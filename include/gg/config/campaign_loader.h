#ifndef GG_CONFIG_CAMPAIGN_LOADER_H_
#define GG_CONFIG_CAMPAIGN_LOADER_H_

#include <string>

#include "gg/bench/campaign.h"

namespace gg::config {

/// Loads an exploration campaign (configs/campaigns/*.yaml): `worlds` (explore configs, relative
/// to the campaign file), `methods`, `seeds`, and optionally `name`, `max_sim_time_s`,
/// `timeout_s`, `shadow_gain`, `progress_period_s`. Keys are checked strictly, and every explore
/// config is loaded once, so that a campaign with a broken config fails before any run starts.
/// @throws InputError (missing or malformed file) or ConfigError naming the file and the key.
bench::Campaign loadCampaign(const std::string& path);

}  // namespace gg::config

#endif  // GG_CONFIG_CAMPAIGN_LOADER_H_
