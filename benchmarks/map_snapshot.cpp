#include "map_snapshot.h"

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "gg/config/world_loader.h"
#include "gg/map/robot_footprint.h"
#include "gg/sensor/simulated_lidar.h"

namespace gg::bench {

MapSnapshot::MapSnapshot() {
  const char* env = std::getenv("GG_BENCH_WORLD");
  truth = config::loadWorld(env != nullptr
                                ? std::string(env)
                                : std::string(GG_CONFIGS_DIR) + "/worlds/indoor_corridors.yaml");
  const map::RobotConfig robot;
  floor = world::analyzeFloor(truth, robot);
  map = std::make_unique<map::OccupancyMap>(map::MapConfig());
  sensor::SimulatedLidar lidar(truth.grid(), sensor::LidarConfig());
  sensor::Scan scan;
  sensor = Vec3(truth.start().x, truth.start().y, floor.start_ground_z + robot.sensor_height);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    for (int tries = 0; tries < 100; ++tries) {
      const Vec3 p = i == 0 ? sensor : sensor + Vec3(6.0 * u(rng), 6.0 * u(rng), 0.0);
      const auto l = truth.grid().localIndex(p);
      if (l && floor.reachable[floor.index(l->x(), l->y())]) {
        // Two scans per pose: DSVP's hit probability needs two hits to mark a cell occupied.
        for (int k = 0; k < 2; ++k) {
          lidar.scan(p, 0.0, scan);
          map->insertScan(scan.points, scan.origin);
        }
        map::insertRobotFootprint(*map, robot, p);
        break;
      }
    }
  }
  classifier = std::make_unique<map::StateClassifier>(*map, robot);
}

std::vector<std::pair<Vec3, Vec3>> MapSnapshot::motions1m(std::size_t n) const {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-8.0, 8.0), a(0.0, 6.283185307179586);
  std::vector<std::pair<Vec3, Vec3>> motions(n);
  for (auto& m : motions) {
    const double t = a(rng);
    m.first = sensor + Vec3(u(rng), u(rng), 0.0);
    m.second = m.first + Vec3(std::cos(t), std::sin(t), 0.0);
  }
  return motions;
}

const MapSnapshot& MapSnapshot::get() {
  static const MapSnapshot snapshot;
  return snapshot;
}

}  // namespace gg::bench
