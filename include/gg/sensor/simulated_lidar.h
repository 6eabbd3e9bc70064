#ifndef GG_SENSOR_SIMULATED_LIDAR_H_
#define GG_SENSOR_SIMULATED_LIDAR_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gg/common/types.h"
#include "gg/sensor/lidar_config.h"
#include "gg/world/dense_grid.h"
#include "gg/world/ground_truth.h"

namespace gg::sensor {

/// One simulated scan in the world frame.
struct Scan {
  Vec3 origin = Vec3::Zero();
  /// Returns: hit points, and for misses a point `miss_distance` along the beam (beyond the
  /// maximum range), so that inserting the scan with max_range carves free space (OctoMap
  /// ignores points it is not given, issue #301).
  std::vector<Vec3> points;
  std::size_t hits = 0;  ///< Number of hit points (the rest are misses).
  double stamp_s = 0.0;  ///< Simulated time of the scan (s).
};

/// Ray-casts a LiDAR beam pattern into a ground-truth grid with a 3-D DDA (Amanatides-Woo).
///
/// A ray ends at the first cell that is occupied or unknown (real-data ground truth keeps
/// never-observed cells; LidarConfig::unknown_returns says whether they return); the hit point is
/// where the ray enters that cell, nudged 1e-4 m inside so that it falls into the same cell of a
/// coarser, aligned map. Deterministic and noiseless. Thread safety: scan() is const and may run
/// concurrently on distinct outputs.
///
/// The sensor copies the grid's cells at construction into 4 x 4 x 4 bricks of one cache line
/// each: a ray's consecutive cells then mostly share a line, where the grid's row-major layout
/// puts every step along y or z into another one (the ray walk was memory bound). The grid must
/// not change while the sensor is used.
class SimulatedLidar {
 public:
  using Config = LidarConfig;

  /// Keeps a reference to `grid`, which must outlive the sensor.
  /// @throws ConfigError when the config is invalid.
  SimulatedLidar(const world::DenseGrid& grid, const LidarConfig& config);

  const LidarConfig& config() const { return config_; }
  /// Distance at which misses are reported (beyond max_range).
  double missDistance() const { return miss_distance_; }

  /// Simulates one scan from the sensor position with heading yaw at simulated time `stamp_s`
  /// into `out` (its storage is reused, so repeated scans do not allocate).
  void scan(const Vec3& origin, double yaw, Scan& out, double stamp_s = 0.0) const;

  /// Simulated time between two scans (1 / rate_hz).
  double scanPeriod() const { return 1.0 / config_.rate_hz; }

  /// Casts one ray; returns the hit distance or a negative value for a miss within max_range.
  double castRay(const Vec3& origin, const Vec3& unit_direction) const;
  /// As castRay, and reports the state of the cell hit (occupied or unknown).
  double castRay(const Vec3& origin, const Vec3& unit_direction, CellState* hit) const;

 private:
  const world::DenseGrid& grid_;
  LidarConfig config_;
  // The grid's cells in bricks (see the class comment): cell (x, y, z) is at
  // brick_storage_[brick_start_ + brick_offset_[0][x] + brick_offset_[1][y] + brick_offset_[2][z]],
  // where brick_start_ aligns the bricks to a cache line.
  std::vector<std::uint8_t> brick_storage_;
  std::size_t brick_start_ = 0;
  std::vector<long> brick_offset_[3];
  std::vector<Vec3> directions_;  // sensor-frame unit vectors, beam-major
  double miss_distance_;
};

/// `base` with unknown_returns set from the ground truth's never-observed-cell policy: rays
/// return from unknown cells unless the policy is world::UnknownCells::kUnobserved.
LidarConfig lidarConfigFor(const world::GroundTruth& truth, LidarConfig base = LidarConfig());

}  // namespace gg::sensor

#endif  // GG_SENSOR_SIMULATED_LIDAR_H_
