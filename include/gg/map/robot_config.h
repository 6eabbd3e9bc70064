#ifndef GG_MAP_ROBOT_CONFIG_H_
#define GG_MAP_ROBOT_CONFIG_H_

namespace gg::map {

/// Geometry and terrain limits of the ground robot.
///
/// The body is a cylinder (or a yaw-aligned box, DSVP/CMU's 0.6 x 0.6 x 0.4 m) whose bottom sits
/// `ground_clearance` above the ground, so the floor and obstacles lower than the clearance never
/// collide; those are judged by the terrain rules (step, slope, missing floor) instead. The
/// robot's state position is its sensor: ground height + `sensor_height`.
struct RobotConfig {
  enum class Shape { kCylinder, kBox };
  /// What an unobserved floor under the footprint means. kFrontier (default): the state is
  /// unknown, a frontier. kAssumeLevel: the floor is assumed level with the observed part of the
  /// footprint (or the reference ground), as DSVP's terrain map treats cells without points;
  /// observed drops still count. A VLP-16 at 0.75 m never sees the floor within 2.8 m and only
  /// rings of it beyond, so an exploration run from an empty map needs kAssumeLevel or ground
  /// contact knowledge (see insertRobotFootprint).
  enum class UnobservedFloor { kFrontier, kAssumeLevel };

  Shape shape = Shape::kCylinder;
  double radius = 0.3;            ///< Cylinder radius (m).
  double length = 0.6;            ///< Box extent along the heading (m).
  double width = 0.6;             ///< Box extent across the heading (m).
  double body_height = 0.4;       ///< Height of the collision body (m).
  double ground_clearance = 0.2;  ///< Gap between ground and the bottom of the body (m).
  double sensor_height = 0.75;    ///< Sensor (state) height above the ground (m).
  double max_step = 0.2;          ///< Largest height change the robot drives over (m).
  double max_slope_deg = 30.0;    ///< Steepest traversable ground slope (degrees).
  /// Fraction of the footprint's ground columns that must have observed ground; with less the
  /// footprint is unknown (a frontier). At least one column is always required.
  double min_floor_support = 0.2;
  UnobservedFloor unobserved_floor = UnobservedFloor::kFrontier;
  /// Half height of the slab around the sensor that must be observed (known) for a state to be
  /// free; DSVP checks a 0.4 m tall robot box around its node, i.e. +-0.2 m.
  double observed_half_height = 0.2;

  /// Radius of the disc that contains the footprint (the box's half diagonal).
  double footprintRadius() const;
  /// The terrain rule shared by the map classifier and the ground-truth flood fill: true when
  /// the ground heights under the footprint spread by more than the step limit, or, as a slope
  /// across the footprint's diameter, exceed the slope limit. `tolerance` (half a voxel) absorbs
  /// the height quantisation of a voxel map.
  bool terrainTooRough(double spread, double tolerance) const;
  /// The slope terrainTooRough compares with max_slope_deg: atan of (spread - tolerance, at least
  /// 0) over the footprint's diameter, in degrees. Messages report this figure.
  double slopeDeg(double spread, double tolerance) const;
  /// Throws gg::ConfigError naming every invalid field.
  void validate() const;
  bool operator==(const RobotConfig& o) const;
};

}  // namespace gg::map

#endif  // GG_MAP_ROBOT_CONFIG_H_
