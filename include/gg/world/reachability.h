#ifndef GG_WORLD_REACHABILITY_H_
#define GG_WORLD_REACHABILITY_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gg/map/robot_config.h"
#include "gg/world/ground_truth.h"

namespace gg::world {

/// Per-column floor analysis of a ground truth: the ground truth for coverage.
struct FloorAnalysis {
  int nx = 0;  ///< Columns along x (the grid's x dimension).
  int ny = 0;  ///< Columns along y.
  /// What a column shows, for pictures: at its own ground where reachable, else at the start's
  /// level.
  enum class Column : std::uint8_t { kNoFloor = 0, kFloor = 1, kObstacle = 2 };
  std::vector<Column> columns;
  /// Ground height under the robot at reachable columns; NaN elsewhere.
  std::vector<double> ground;
  /// 1 where the robot's centre can be reached from the start with its whole footprint.
  std::vector<std::uint8_t> reachable;
  std::size_t reachable_cells = 0;
  double reachable_area_m2 = 0.0;   ///< reachable_cells x resolution^2.
  double start_ground_z = 0.0;      ///< The start's floor surface (top of its ground-truth cell).
  std::string start_ground_source;  ///< How it was found (probe height or lowest surface).

  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
};

/// Flood-fills the floor that the robot's centre can reach from the start pose.
///
/// A column is standable when every column under the footprint (cell centres within the
/// footprint radius of the column centre) has ground, the heights pass
/// RobotConfig::terrainTooRough with half a cell of tolerance, and no solid cell overlaps the
/// body ([ground + clearance, ground + clearance + body height) over the footprint). Unknown
/// cells of real-data ground truth count as solid. Neighbouring columns (4-connected) are joined
/// when both are standable and their grounds differ by at most the step limit (plus tolerance).
/// Each column's ground is searched within +-(max_step + tolerance) of the ground of the column
/// the fill came from, so ramps are followed and steps are not climbed. The fill visits columns
/// in a fixed order (breadth first, neighbours -x, +x, -y, +y), so results are deterministic.
/// The start's ground: with GroundTruth::startProbeZ() the first surface below the probe height;
/// without it (real maps carry no start height) the lowest standable surface of the start's
/// column (a surface is the top of a solid cell with a non-solid cell above it).
/// @throws ConfigError when the start is outside the world or not standable, naming the start
///         coordinates and the precise reason: the body overlapping a solid cell (where), a step
///         of h m or a slope of a degrees, a drop under the footprint, or a probe height outside
///         the world's z bounds (naming them and --probe-z).
FloorAnalysis analyzeFloor(const GroundTruth& truth, const map::RobotConfig& robot);

}  // namespace gg::world

#endif  // GG_WORLD_REACHABILITY_H_
