#ifndef GG_SENSOR_LIDAR_CONFIG_H_
#define GG_SENSOR_LIDAR_CONFIG_H_

namespace gg::sensor {

/// Beam pattern of a spinning multi-beam LiDAR; defaults are a Velodyne VLP-16 with DSVP's
/// 15 m map range and the CMU simulator's 5 Hz.
struct LidarConfig {
  int num_beams = 16;               ///< Beams, evenly spread over the vertical field of view.
  double vertical_min_deg = -15.0;  ///< Lowest beam elevation.
  double vertical_max_deg = 15.0;   ///< Highest beam elevation.
  int horizontal_samples = 360;     ///< Azimuth samples per turn.
  double max_range = 15.0;          ///< Farther returns are misses (m).
  double min_range = 0.1;           ///< Returns closer than this are dropped (blind zone, m).
  double rate_hz = 5.0;             ///< Scans per second of simulated time.
  int threads = 2;                  ///< Threads that cast the rays of one scan.
  /// Whether a ray that reaches a never-observed (kUnknown) ground-truth cell returns a hit
  /// there (opaque, world::UnknownCells::kOpaque) or ends without a return and gives no point
  /// (world::UnknownCells::kUnobserved). See unknownReturnsFor().
  bool unknown_returns = true;

  /// Throws gg::ConfigError naming every invalid field.
  void validate() const;
  bool operator==(const LidarConfig& o) const;
};

}  // namespace gg::sensor

#endif  // GG_SENSOR_LIDAR_CONFIG_H_
