#ifndef GG_WORLD_REACHABILITY_H_
#define GG_WORLD_REACHABILITY_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gg/map/robot_config.h"
#include "gg/world/ground_truth.h"

namespace gg::world {

/// One reachable floor cell: a column and the ground the robot stands on there. A column holds
/// one cell per storey the robot can reach in it (a deck and the deck above it).
struct FloorCell {
  int i = 0;            ///< Column index along x.
  int j = 0;            ///< Column index along y.
  double ground = 0.0;  ///< Ground height under the robot with its centre at the column's centre.
  int storey = 0;       ///< Index into FloorAnalysis::storeys.
};

/// A storey of the reachable floor (see labelStoreys for the definition).
struct Storey {
  std::size_t cells = 0;
  double area_m2 = 0.0;
  double min_ground = 0.0;
  double max_ground = 0.0;
  double mean_ground = 0.0;
};

/// Per-column floor analysis of a ground truth: the ground truth for coverage.
struct FloorAnalysis {
  int nx = 0;  ///< Columns along x (the grid's x dimension).
  int ny = 0;  ///< Columns along y.
  /// Every reachable floor cell of every storey, in the fill's order (the ground truth for
  /// coverage and graph reach).
  std::vector<FloorCell> cells;
  /// Storeys in ascending order of their mean ground; one for a world without stacked floor.
  std::vector<Storey> storeys;
  int start_storey = 0;  ///< The storey of the start's cell.
  /// Per column: its first cell in `cells`, or -1 (the head of the column's list).
  std::vector<std::int32_t> column_first;
  /// Per cell: the next cell of the same column, or -1.
  std::vector<std::int32_t> next_in_column;
  /// The least height between two cells of one column: the body's top (ground clearance + body
  /// height), the gap between two floors the robot could stand on. A robot whose ground lies
  /// within it of a cell's stands on that cell's storey.
  double layer_gap = 0.0;
  // The per-column views below show one cell per column: the first one the fill reached, which is
  // the only one in a world without stacked floor.
  /// What a column shows, for pictures: at its own ground where reachable, else at the start's
  /// level.
  enum class Column : std::uint8_t { kNoFloor = 0, kFloor = 1, kObstacle = 2 };
  std::vector<Column> columns;
  /// A world of several storeys: `columns` per storey, at the column's cell of that storey or
  /// else the storey's mean ground (empty for one storey).
  std::vector<std::vector<Column>> storey_columns;
  /// Ground height under the robot at reachable columns; NaN elsewhere.
  std::vector<double> ground;
  /// 1 where the robot's centre can be reached from the start with its whole footprint.
  std::vector<std::uint8_t> reachable;
  std::size_t reachable_cells = 0;  ///< cells.size(): the reachable floor of every storey.
  double reachable_area_m2 = 0.0;   ///< reachable_cells x resolution^2.
  double start_ground_z = 0.0;      ///< The start's floor surface (top of its ground-truth cell).
  std::string start_ground_source;  ///< How it was found (probe height or lowest surface).

  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
  /// The cell of column (i, j) whose ground is nearest `ground` and within `tolerance` of it, or
  /// -1 (outside the grid, no reachable cell there, or none near that height).
  std::int32_t cellAt(int i, int j, double ground, double tolerance) const;
  /// The cell of storey `storey` in column `column` (an index()), or -1: a storey holds at most
  /// one cell per column.
  std::int32_t storeyCell(std::size_t column, int storey) const;
};

/// Flood-fills the floor that the robot's centre can reach from the start pose, on every storey
/// it can drive to.
///
/// The fill's state is a floor cell (a column and a ground), not a column: a column reached at a
/// ground that differs from each of its cells by more than the body's top (ground_clearance +
/// body_height, the least height between two floors the robot could stand on) gets a new cell,
/// so ramps lead onto decks that lie above floor already reached. labelStoreys() then splits the
/// cells into storeys.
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

/// Splits the reachable floor into storeys (sets FloorCell::storey, FloorAnalysis::storeys and
/// start_storey). `links` holds each cell's four neighbours on its own surface (-x, +x, -y, +y;
/// -1 where the fill found none).
///
/// A storey is a connected part of the reachable floor in which no two cells share a column. It
/// is built from level regions: a cell is level when the slope of its surface, measured over
/// `kStoreySlopeBaseM` each way along x and y, is at most `kStoreyMaxSlopeDeg` (a sloped deck
/// of a garage, about 3 degrees, is level; a ramp between decks, steeper, is not), and a level
/// region is a connected set of level cells; every other cell is a region of its own. Regions are
/// taken largest first; each starts a storey that absorbs its neighbouring regions breadth first
/// as long as none of their cells shares a column with a cell of the storey. So a world whose floor
/// is nowhere stacked is one storey, whatever its slopes; ramps join the storey that reaches them
/// first. Storeys are numbered by ascending mean ground.
void labelStoreys(FloorAnalysis& floor, const std::vector<std::array<std::int32_t, 4>>& links,
                  double resolution);

/// The storey a robot with its sensor at `sensor` (world frame) stands on: that of the reachable
/// floor cell of the column under the sensor whose ground lies within the layer gap of
/// `sensor.z - sensor_height`; -1 off the reachable floor or the world. The loop's figures per
/// storey, the trajectory's storey column and the snapshots' storey all use this one rule.
int storeyUnder(const GroundTruth& truth, const FloorAnalysis& floor, const Vec3& sensor,
                double sensor_height);

/// Slope limit of a level cell for labelStoreys (degrees).
constexpr double kStoreyMaxSlopeDeg = 5.0;
/// Baseline each way over which labelStoreys measures a cell's slope (m).
constexpr double kStoreySlopeBaseM = 1.5;

}  // namespace gg::world

#endif  // GG_WORLD_REACHABILITY_H_
