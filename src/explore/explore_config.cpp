#include "gg/explore/explore_config.h"

#include "gg/common/config_checks.h"

namespace gg::explore {

void LoopConfig::validate() const {
  ConfigChecker c("loop");
  c.positive("max_speed_mps", max_speed_mps);
  c.positive("max_yaw_rate_dps", max_yaw_rate_dps);
  c.inRange("control_dt_s", control_dt_s, 1e-3, 1.0);
  c.inRange("turn_in_place_deg", turn_in_place_deg, 0.0, 90.0);
  c.positive("waypoint_tolerance_m", waypoint_tolerance_m);
  c.positive("replan_period_s", replan_period_s);
  c.nonNegative("lookahead_m", lookahead_m);
  c.inRange("planning_margin_m", planning_margin_m, 0.0, 0.5);
  c.inRange("backoff_m", backoff_m, 0.0, 5.0);
  c.require(no_gain_windows >= 1, "no_gain_windows must be >= 1");
  c.nonNegative("clean_radius_m", clean_radius_m);
  c.require(reach_attempts >= 1, "reach_attempts must be >= 1");
  c.inRange("reach_radius_m", reach_radius_m, 0.1, 10.0);
  c.nonNegative("progress_timeout_s", progress_timeout_s);
  c.nonNegative("candidate_refresh_m", candidate_refresh_m);
  c.inRange("frontier_lattice_m", frontier_lattice_m, 0.05, 10.0);
  c.positive("frontier_reach_m", frontier_reach_m);
  c.nonNegative("link_radius_m", link_radius_m);
  c.inRange("merge_distance_m", merge_distance_m, 0.0, 1.0);
  c.positive("coverage_period_s", coverage_period_s);
  c.require(max_iterations >= 1, "max_iterations must be >= 1");
  c.positive("max_sim_time_s", max_sim_time_s);
  c.positive("stall_time_s", stall_time_s);
  c.inRange("stall_min_gain", stall_min_gain, 0.0, 1.0);
  c.nonNegative("gainless_distance_m", gainless_distance_m);
  c.inRange("gainless_min_gain", gainless_min_gain, 0.0, 1.0);
  c.positive("planner_time_limit_s", planner_time_limit_s);
  // The robot must not cross a waypoint's tolerance disc in one step, or it would circle it.
  c.require(max_speed_mps * control_dt_s <= 1.0,
            "max_speed_mps x control_dt_s must be <= 1 m (one control step)");
  c.throwIfAny();
}

void ExploreConfig::validate() const {
  robot.validate();
  sensor.validate();
  map.validate();
  gain.validate();
  hull.validate();
  loop.validate();
}

}  // namespace gg::explore
