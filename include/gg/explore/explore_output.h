#ifndef GG_EXPLORE_EXPLORE_OUTPUT_H_
#define GG_EXPLORE_EXPLORE_OUTPUT_H_

#include <cstdint>
#include <string>

#include "gg/explore/explorer.h"
#include "gg/io/png_writer.h"

namespace gg::explore {

/// What identifies a run in metrics.json.
struct RunInfo {
  std::string method;
  std::string world;
  std::string config_file;
  std::uint64_t config_hash = 0;
  unsigned seed = 1;
  bool shadow_gain = false;
};

/// FNV-1a over bytes: the config hash (stable across machines and runs).
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 14695981039346656037ull);

/// The bytes of a file (empty when it cannot be read): what the config hash is taken over.
std::string readFileBytes(const std::string& path);

/// metrics.json: every figure outside "wall" is deterministic for a config and seed.
std::string metricsJson(const explore::ExploreResult& r, const RunInfo& info,
                        const explore::ExploreConfig& config);
std::string coverageCsv(const explore::ExploreResult& r);
std::string trajectoryCsv(const explore::ExploreResult& r);
std::string iterationsCsv(const explore::ExploreResult& r);
/// Wall-clock phase times per iteration (not deterministic, hence not in iterations.csv).
std::string phaseTimesCsv(const explore::ExploreResult& r);

/// The top-view rasters the plotting script reads (one pixel per ground-truth column, north
/// up; colours documented in scripts/plot_exploration).
io::RgbImage truthRaster(const world::GroundTruth& truth, const world::FloorAnalysis& floor);
io::RgbImage mapRaster(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                       const map::OccupancyMap& map, const map::RobotConfig& robot);
/// top/raster.json: where the rasters lie in the world.
std::string rasterJson(const world::GroundTruth& truth);

/// Writes one snapshot folder (snapshot.json, nodes.csv, edges.csv, vch.csv, hull.csv, map.png).
void writeSnapshot(const std::string& dir, const explore::SnapshotView& view,
                   const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                   const map::RobotConfig& robot, const std::string& method);

}  // namespace gg::explore

#endif  // GG_EXPLORE_EXPLORE_OUTPUT_H_
