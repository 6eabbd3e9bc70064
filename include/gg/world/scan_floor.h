#ifndef GG_WORLD_SCAN_FLOOR_H_
#define GG_WORLD_SCAN_FLOOR_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "gg/common/types.h"
#include "gg/world/dense_grid.h"

namespace gg::world {

/// The floor model for scanned ground truth (`source.floor` of a world file): how a real scan's
/// floor is read before the LiDAR, the floor analysis and the body check see it. A scan's floor
/// is a noisy band of returns a few cells thick with holes where no ray came back (under
/// furniture, at grazing angles); read literally, its noise is a field of small steps and its
/// holes are drops or "unobserved floor". See docs/map-and-terrain.md#scanned-floors.
struct ScanFloorConfig {
  enum class Model : std::uint8_t {
    kAuto,  ///< kScan for octrees that hold free cells (scans), kNone otherwise.
    kNone,  ///< The file's cells as they are (graphgain's own ground_truth.bt, meshes).
    kScan   ///< The scan model below.
  };
  Model model = Model::kAuto;
  /// Returns within this height of the local floor are the floor's noise (m).
  double noise_m = 0.1;
  /// Radius of the neighbourhood whose median return is the local floor (m).
  double window_m = 0.3;
  /// Holes in the observed floor up to this width are floor (m); wider ones stay.
  double max_hole_m = 0.6;
  /// The floor is searched within this height of the neighbouring floor (m): as far as the
  /// floor may rise or fall between two columns; a column solid at this height is an obstacle.
  double band_m = 0.3;

  /// @throws ConfigError naming `source.floor.<key>` for a non-positive or non-finite size, or a
  ///         band not above the noise.
  void validate() const;
};

const char* toString(ScanFloorConfig::Model m);

/// What the scan floor model did to a ground truth.
struct ScanFloorReport {
  double reference_z = 0.0;             ///< The floor at the start that the model grew from.
  std::size_t floor_columns = 0;        ///< Columns with a floor return in the band.
  std::size_t smoothed_columns = 0;     ///< Floor columns set to their local median.
  std::size_t kept_columns = 0;         ///< Floor columns further than the noise from it (kept).
  std::size_t hole_columns_filled = 0;  ///< Columns without a return that became floor.
  std::size_t hole_columns_left = 0;    ///< Columns the scan never saw into, left open.
  std::size_t drop_columns = 0;  ///< Columns without a return the scan saw down into (drops).
  /// Per column (x fastest, the grid's x-y layout): 1 where a hole the model left lies whose
  /// cells the scan never observed, so that a ground-truth refusal there can be named a scan
  /// hole, not a collision. A drop the scan saw down into (observed free cells, no return) is
  /// not a hole: a refusal there is a collision.
  std::vector<std::uint8_t> hole_left;
};

/// Applies the scan floor model to a ground-truth grid, in place.
///
/// From the floor at the start, the model grows over the columns (4-connected, all reachable
/// floor before any hole is crossed, in a fixed order):
/// each column's floor return is the top of its highest occupied cell within band_m of its
/// neighbour's floor; a column occupied at band_m above it is an obstacle and stops the growth;
/// a column without a return is a hole candidate, crossed at its neighbour's height. Then:
/// - noise: each floor column's floor is the median of the returns within window_m. A column
///   within noise_m of it is set to it (occupied from noise_m below up to the median, free for
///   noise_m above, so rays end on it); a column further away is a real feature and kept.
/// - holes: a hole candidate gets floor at the median of the floor around it when each of the 8
///   axis and diagonal directions meets floor or an obstacle within max_hole_m and at least 4
///   meet floor (occupied from noise_m below, free for band_m above); so a drop or opening
///   wider than max_hole_m in any direction stays. The others are recorded in
///   ScanFloorReport::hole_left.
/// The start's floor: with `start_probe_z` the top of the first occupied cell below it in the
/// start column, else the column's lowest surface; with noise, the top of the returns within
/// noise_m above that. One storey: floor the growth never reaches is left as it is.
/// @throws ConfigError when the config is invalid or the start column holds no floor return.
ScanFloorReport applyScanFloor(DenseGrid& grid, const Pose2& start,
                               std::optional<double> start_probe_z, const ScanFloorConfig& config);

}  // namespace gg::world

#endif  // GG_WORLD_SCAN_FLOOR_H_
