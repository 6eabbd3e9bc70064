#include <algorithm>
#include <cmath>

#include "gg/common/config_checks.h"
#include "gg/map/map_config.h"
#include "gg/map/robot_config.h"

namespace gg::map {

void MapConfig::validate() const {
  ConfigChecker c("map");
  c.positive("resolution", resolution);
  c.inRange("prob_hit", prob_hit, 0.5, 1.0);
  c.inRange("prob_miss", prob_miss, 0.0, 0.5);
  c.inRange("clamp_min", clamp_min, 0.0, 1.0);
  c.inRange("clamp_max", clamp_max, 0.0, 1.0);
  c.inRange("occupancy_threshold", occupancy_threshold, 0.0, 1.0);
  c.positive("max_range", max_range);
  c.nonNegative("terrain_resolution", terrain_resolution);
  c.nonNegative("drop_clearance", drop_clearance);
  c.require(!exact_footprint || terrain_resolution > 0.0,
            "exact_footprint needs terrain_resolution > 0 (the evidence checks the rim)");
  c.require(prob_hit > 0.5 && prob_miss < 0.5, "prob_hit must be > 0.5 and prob_miss < 0.5");
  c.require(clamp_min < occupancy_threshold && occupancy_threshold < clamp_max,
            "clamp_min < occupancy_threshold < clamp_max must hold");
  c.throwIfAny();
}

bool MapConfig::operator==(const MapConfig& o) const {
  return resolution == o.resolution && prob_hit == o.prob_hit && prob_miss == o.prob_miss &&
         clamp_min == o.clamp_min && clamp_max == o.clamp_max &&
         occupancy_threshold == o.occupancy_threshold && max_range == o.max_range &&
         keep_occupied == o.keep_occupied && terrain_resolution == o.terrain_resolution &&
         drop_clearance == o.drop_clearance && exact_footprint == o.exact_footprint &&
         step_shadows == o.step_shadows;
}

double RobotConfig::footprintRadius() const {
  return shape == Shape::kCylinder ? radius : 0.5 * std::hypot(length, width);
}

double RobotConfig::slopeDeg(double spread, double tolerance) const {
  constexpr double kRadToDeg = 57.29577951308232;
  return std::atan2(std::max(0.0, spread - tolerance), 2.0 * footprintRadius()) * kRadToDeg;
}

bool RobotConfig::terrainTooRough(double spread, double tolerance) const {
  return spread > max_step + tolerance || slopeDeg(spread, tolerance) > max_slope_deg;
}

void RobotConfig::validate() const {
  ConfigChecker c("robot");
  c.positive("radius", radius);
  c.positive("length", length);
  c.positive("width", width);
  c.positive("body_height", body_height);
  c.nonNegative("ground_clearance", ground_clearance);
  c.positive("sensor_height", sensor_height);
  c.nonNegative("max_step", max_step);
  c.inRange("max_slope_deg", max_slope_deg, 0.0, 89.0);
  c.inRange("min_floor_support", min_floor_support, 0.0, 1.0);
  c.nonNegative("observed_half_height", observed_half_height);
  c.throwIfAny();
}

bool RobotConfig::operator==(const RobotConfig& o) const {
  return shape == o.shape && radius == o.radius && length == o.length && width == o.width &&
         body_height == o.body_height && ground_clearance == o.ground_clearance &&
         sensor_height == o.sensor_height && max_step == o.max_step &&
         max_slope_deg == o.max_slope_deg && min_floor_support == o.min_floor_support &&
         observed_half_height == o.observed_half_height && unobserved_floor == o.unobserved_floor;
}

}  // namespace gg::map
