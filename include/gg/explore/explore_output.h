#ifndef GG_EXPLORE_EXPLORE_OUTPUT_H_
#define GG_EXPLORE_EXPLORE_OUTPUT_H_

#include <cstdint>
#include <string>
#include <vector>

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
/// trajectory.csv; with `storeys` (one per sample, from sampleStoreys) a last column `storey`.
std::string trajectoryCsv(const explore::ExploreResult& r, const std::vector<int>& storeys = {});
std::string iterationsCsv(const explore::ExploreResult& r);
/// Wall-clock phase times per iteration (not deterministic, hence not in iterations.csv).
std::string phaseTimesCsv(const explore::ExploreResult& r);

/// The top-view rasters the plotting script reads (one pixel per ground-truth column, north
/// up; colours documented in scripts/plot_exploration). With `storey` >= 0 in a world of several
/// storeys, that storey's view: its reachable floor and the map at its sensor height (at the
/// storey's mean ground where it has no floor); otherwise the per-column view (each column at the
/// first floor cell the fill reached, the start's floor where it has none).
io::RgbImage truthRaster(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                         int storey = -1);
io::RgbImage mapRaster(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                       const map::OccupancyMap& map, const map::RobotConfig& robot,
                       int storey = -1);
/// Per trajectory sample, the storey it stands on (world::storeyUnder, -1 off the reachable
/// floor); empty for a world of one storey, whose trajectory.csv has no storey column.
std::vector<int> sampleStoreys(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                               const map::RobotConfig& robot, const ExploreResult& r);
/// top/raster.json: where the rasters lie in the world.
std::string rasterJson(const world::GroundTruth& truth);

/// Writes one snapshot folder (snapshot.json, nodes.csv, edges.csv, vch.csv, hull.csv, map.png).
/// vch.csv's `in_band` says which points the hull was built from (HullConfig::storey_band_m).
/// A world of several storeys adds the robot's storey to snapshot.json, a `storey` column to
/// nodes.csv, map.png at the robot's storey and map_storey_K.png for every storey K.
void writeSnapshot(const std::string& dir, const explore::SnapshotView& view,
                   const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                   const map::RobotConfig& robot, const std::string& method);

}  // namespace gg::explore

#endif  // GG_EXPLORE_EXPLORE_OUTPUT_H_
