#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "commands.h"

#include "gg/common/error.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_footprint.h"
#include "gg/map/state_classifier.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/reachability.h"

namespace gg::tools {

Command addScanCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "scan", "Simulate LiDAR scans at the start pose into the robot's map (writes map.bt)");
  auto opts = std::make_shared<WorldOptions>();
  auto out = std::make_shared<std::string>();
  auto scans = std::make_shared<int>(10);
  opts->add(*cmd);
  cmd->add_option("--out", *out, "Output folder (created if missing)")->required();
  cmd->add_option("--scans", *scans, "Scans to simulate (the robot turns 36 degrees per scan)")
      ->check(CLI::PositiveNumber);
  return [cmd, opts, out, scans]() {
    using Clock = std::chrono::steady_clock;
    const world::GroundTruth truth = config::loadWorld(opts->config, opts->overrides(*cmd));
    const map::RobotConfig robot;
    const world::FloorAnalysis floor = world::analyzeFloor(truth, robot);
    map::OccupancyMap map(map::MapConfig(),
                          map::chooseFrameOrigin(truth.bounds(), map::MapConfig()));
    const Vec3 sensor = map::standingSensorPosition(map, robot, truth.start().x, truth.start().y,
                                                    floor.start_ground_z);
    sensor::SimulatedLidar lidar(truth.grid(), sensor::lidarConfigFor(truth));
    sensor::Scan scan;
    std::vector<double> ms;
    for (int i = 0; i < *scans; ++i) {
      const auto t0 = Clock::now();
      lidar.scan(sensor, truth.start().yaw + 0.2 * M_PI * i, scan);
      map.insertScan(scan.points, scan.origin);
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    Aabb window{sensor - Vec3(15, 15, 2), sensor + Vec3(15, 15, 2)};
    const map::KnownVolume v = map.knownVolume(window);
    map::StateClassifier classifier(map, robot);
    int counts[4] = {0, 0, 0, 0};
    for (double dx = -10.0; dx <= 10.0; dx += 0.5) {
      for (double dy = -10.0; dy <= 10.0; dy += 0.5) {
        ++counts[static_cast<int>(
            classifier
                .classifyAt(sensor.x() + dx, sensor.y() + dy, sensor.z() - robot.sensor_height)
                .state)];
      }
    }
    std::filesystem::create_directories(*out);
    const std::string path = (std::filesystem::path(*out) / "map.bt").string();
    const bool world_frame = map.writeBinary(path);
    std::printf("scans:            %d x %zu rays from (%.2f, %.2f, %.2f)\n", *scans,
                scan.points.size(), sensor.x(), sensor.y(), sensor.z());
    std::printf("scan+insert (ms): median %.2f, max %.2f\n", ms[ms.size() / 2], ms.back());
    std::printf("known in window:  free %.1f m^3, occupied %.1f m^3 (30 x 30 x 4 m box)\n", v.free,
                v.occupied);
    std::printf("states (0.5 m grid, 20 x 20 m): free %d, occupied %d, unknown %d\n", counts[0],
                counts[1], counts[2]);
    std::printf("wrote:            %s%s\n", path.c_str(),
                world_frame ? "" : " (in the map frame: see map.bt.frame.yaml)");
    return 0;
  };
}

}  // namespace gg::tools
