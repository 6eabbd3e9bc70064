#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "commands.h"

#include "gg/common/error.h"
#include "gg/io/top_view.h"
#include "gg/world/reachability.h"

namespace gg::tools {

void WorldOptions::add(CLI::App& app) {
  app.add_option("--config", config, "World: YAML, or .bt/.ot/.stl/.obj/.ply with --start")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--start", start, "Start pose 'x,y[,yaw]' (overrides the world's)");
  app.add_option("--probe-z", probe_z,
                 "Height at or above the start's floor and below anything above it, to pick a "
                 "storey (default: the lowest standable surface of the start column for files, "
                 "floor + 0.75 for YAML worlds)");
  app.add_option("--mesh-resolution", mesh_resolution, "Voxel size for mesh files (m)")
      ->check(CLI::PositiveNumber);
}

Pose2 parseStartOption(const std::string& option, const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw ConfigError(option + " '" + text + "': expected numbers 'x,y' or 'x,y,yaw'");
    }
  }
  if (v.size() < 2 || v.size() > 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) ||
      (v.size() == 3 && !std::isfinite(v[2]))) {
    throw ConfigError(option + " '" + text + "': expected finite numbers 'x,y' or 'x,y,yaw'");
  }
  return Pose2{v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

config::WorldOverrides WorldOptions::overrides(const CLI::App& app) const {
  config::WorldOverrides o;
  if (!start.empty()) o.start = parseStartOption("--start", start);
  if (app.count("--probe-z") > 0) o.start_probe_z = probe_z;
  if (app.count("--mesh-resolution") > 0) o.mesh_resolution = mesh_resolution;
  return o;
}

Command addWorldCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "world", "Voxelize a world: writes ground_truth.bt and top_view.png, prints its facts");
  auto opts = std::make_shared<WorldOptions>();
  auto out = std::make_shared<std::string>();
  opts->add(*cmd);
  cmd->add_option("--out", *out, "Output folder (created if missing)")->required();
  return [cmd, opts, out]() {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const world::GroundTruth truth = config::loadWorld(opts->config, opts->overrides(*cmd));
    const auto t1 = Clock::now();
    const world::FloorAnalysis floor = world::analyzeFloor(truth, map::RobotConfig());
    const auto t2 = Clock::now();
    std::filesystem::create_directories(*out);
    const std::string bt = (std::filesystem::path(*out) / "ground_truth.bt").string();
    const std::string png = (std::filesystem::path(*out) / "top_view.png").string();
    truth.writeOctree(bt);
    io::writePng(png, io::renderTopView(truth, floor));
    const auto ms = [](auto a, auto b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    const Aabb b = truth.bounds();
    const world::Index3& d = truth.grid().dims();
    std::printf("world:            %s\n", truth.name().c_str());
    std::printf("bounds (m):       [%.2f, %.2f] x [%.2f, %.2f] x [%.2f, %.2f]\n", b.min.x(),
                b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z());
    std::printf("resolution (m):   %.3f (%d x %d x %d cells, %zu occupied, %zu unknown)\n",
                truth.resolution(), d.x(), d.y(), d.z(), truth.grid().count(CellState::kOccupied),
                truth.grid().count(CellState::kUnknown));
    std::printf("start:            x %.2f  y %.2f  yaw %.3f  ground z %.2f (%s)\n", truth.start().x,
                truth.start().y, truth.start().yaw, floor.start_ground_z,
                floor.start_ground_source.c_str());
    if (const auto& f = truth.scanFloor()) {
      const double cell = truth.resolution() * truth.resolution();
      std::printf(
          "scan floor:       from z %.2f: %zu floor columns, %zu set to their local "
          "median, %zu kept; holes: %.2f m^2 filled, %.2f m^2 left (never observed); "
          "drops the scan saw: %.2f m^2\n",
          f->reference_z, f->floor_columns, f->smoothed_columns, f->kept_columns,
          static_cast<double>(f->hole_columns_filled) * cell,
          static_cast<double>(f->hole_columns_left) * cell,
          static_cast<double>(f->drop_columns) * cell);
    }
    std::printf("reachable floor:  %.2f m^2 (%zu cells)\n", floor.reachable_area_m2,
                floor.reachable_cells);
    // Storeys only when there are several: a single-storey world's summary stays as it was.
    if (floor.storeys.size() > 1) {
      for (std::size_t k = 0; k < floor.storeys.size(); ++k) {
        const world::Storey& s = floor.storeys[k];
        std::printf("storey %zu:%s %.2f m^2, ground z %.2f to %.2f (mean %.2f)%s\n", k,
                    k < 10 ? "        " : "       ", s.area_m2, s.min_ground, s.max_ground,
                    s.mean_ground,
                    static_cast<int>(k) == floor.start_storey ? ", the start's" : "");
      }
    }
    std::printf("time (ms):        load %.0f, flood fill %.0f\n", ms(t0, t1), ms(t1, t2));
    std::printf("wrote:            %s\n                  %s\n", bt.c_str(), png.c_str());
    return 0;
  };
}

}  // namespace gg::tools
