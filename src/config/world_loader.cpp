#include "gg/config/world_loader.h"

#include <filesystem>
#include <fstream>
#include <memory>

#include "yaml_reader.h"
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include "gg/common/error.h"
#include "gg/map/occupancy_map.h"
#include "gg/world/mesh_voxelizer.h"
#include "gg/world/world_builder.h"

namespace gg::config {
namespace {

namespace fs = std::filesystem;

std::string extensionOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool isOctree(const std::string& ext) { return ext == ".bt" || ext == ".ot"; }
bool isMesh(const std::string& ext) { return ext == ".stl" || ext == ".obj" || ext == ".ply"; }

// `base`: the height of the surface an element stands on (unset = the floor's height).
std::optional<double> readBase(YamlMap& m) {
  if (!m.has("base")) return std::nullopt;
  return m.number("base");
}

void readPrimitives(YamlMap& top, world::WorldSpec& spec) {
  top.forEach("walls", [&](YamlMap& m) {
    world::WallSpec w;
    w.from = m.vec2("from");
    w.to = m.vec2("to");
    w.thickness = m.number("thickness", w.thickness);
    w.height = m.number("height", w.height);
    m.forEach("doors", [&](YamlMap& d) {
      world::DoorSpec door;
      door.at = d.number("at");
      door.width = d.number("width", door.width);
      door.height = d.number("height", door.height);
      w.doors.push_back(door);
    });
    w.base = readBase(m);
    spec.walls.push_back(w);
  });
  top.forEach("boxes", [&](YamlMap& m) { spec.boxes.push_back({m.vec3("min"), m.vec3("max")}); });
  top.forEach("cylinders", [&](YamlMap& m) {
    world::CylinderSpec c;
    c.center = m.vec2("center");
    c.radius = m.number("radius", c.radius);
    c.height = m.number("height", c.height);
    c.base = readBase(m);
    spec.cylinders.push_back(c);
  });
  top.forEach("railings", [&](YamlMap& m) {
    world::RailingSpec r;
    r.from = m.vec2("from");
    r.to = m.vec2("to");
    r.post_spacing = m.number("post_spacing", r.post_spacing);
    r.post_size = m.number("post_size", r.post_size);
    r.height = m.number("height", r.height);
    r.rails = m.numbers("rails", r.rails);
    r.rail_thickness = m.number("rail_thickness", r.rail_thickness);
    r.base = readBase(m);
    spec.railings.push_back(r);
  });
  top.forEach("shrubs", [&](YamlMap& m) {
    world::ShrubSpec s;
    const std::string kind = m.string("kind", "shrub");
    if (kind == "cone") {
      s.kind = world::ShrubSpec::Kind::kCone;
    } else if (kind != "shrub") {
      m.fail("kind", "expected 'shrub' or 'cone', got '" + kind + "'");
    }
    s.center = m.vec2("center");
    s.radius = m.number("radius", s.radius);
    s.height = m.number("height", s.height);
    s.base = readBase(m);
    spec.shrubs.push_back(s);
  });
  top.forEach("steps", [&](YamlMap& m) {
    world::StepSpec s;
    s.min = m.vec2("min");
    s.max = m.vec2("max");
    s.height = m.number("height", s.height);
    s.base = readBase(m);
    spec.steps.push_back(s);
  });
  top.forEach("ditches", [&](YamlMap& m) {
    world::DitchSpec d;
    d.min = m.vec2("min");
    d.max = m.vec2("max");
    d.depth = m.number("depth", d.depth);
    spec.ditches.push_back(d);
  });
  top.forEach("ramps", [&](YamlMap& m) {
    world::RampSpec r;
    r.from = m.vec2("from");
    r.to = m.vec2("to");
    r.width = m.number("width", r.width);
    r.rise = m.number("rise", r.rise);
    r.base = readBase(m);
    if (m.has("thickness")) r.thickness = m.number("thickness");
    spec.ramps.push_back(r);
  });
  top.forEach("slabs", [&](YamlMap& m) {
    world::SlabSpec s;
    s.min = m.vec2("min");
    s.max = m.vec2("max");
    s.z = m.number("z");
    s.thickness = m.number("thickness", s.thickness);
    m.forEach("openings", [&](YamlMap& o) {
      s.openings.push_back({o.vec2("min"), o.vec2("max")});
    });
    spec.slabs.push_back(s);
  });
}

std::unique_ptr<octomap::OcTree> readOctree(const std::string& path) {
  // OccupancyMap::fromFile does the checked reading; its tree is moved out here.
  map::OccupancyMap m = map::OccupancyMap::fromFile(path, map::MapConfig());
  return std::make_unique<octomap::OcTree>(*m.octree());
}

// `source.unknown`: auto (nullopt) or one of the UnknownCells spellings.
std::optional<world::UnknownCells> parseUnknown(YamlMap& m, const std::string& v) {
  if (v == "auto") return std::nullopt;
  for (const world::UnknownCells u : {world::UnknownCells::kUnobserved,
                                      world::UnknownCells::kOpaque, world::UnknownCells::kFree}) {
    if (v == world::toString(u)) return u;
  }
  m.fail("unknown", "expected 'auto', 'unobserved', 'occupied' or 'free', got '" + v + "'");
}

// `source.floor`: the scan floor model and its sizes.
world::ScanFloorConfig parseFloor(YamlMap& f) {
  world::ScanFloorConfig c;
  const std::string model = f.string("model", world::toString(c.model));
  bool known = false;
  for (const auto m : {world::ScanFloorConfig::Model::kAuto, world::ScanFloorConfig::Model::kNone,
                       world::ScanFloorConfig::Model::kScan}) {
    if (model == world::toString(m)) {
      c.model = m;
      known = true;
    }
  }
  if (!known) f.fail("model", "expected 'auto', 'none' or 'scan', got '" + model + "'");
  c.noise_m = f.number("noise_m", c.noise_m);
  c.window_m = f.number("window_m", c.window_m);
  c.max_hole_m = f.number("max_hole_m", c.max_hole_m);
  c.band_m = f.number("band_m", c.band_m);
  f.finish();
  return c;
}

world::GroundTruth fromFile(const std::string& path, const std::string& name,
                            std::optional<world::UnknownCells> unknown, bool solid, double mesh_res,
                            const Pose2& start, std::optional<double> probe_z,
                            const world::ScanFloorConfig& floor = world::ScanFloorConfig()) {
  const std::string ext = extensionOf(path);
  if (isOctree(ext)) {
    const auto tree = readOctree(path);
    if (!unknown) {
      // A file with no free cell at all stores only obstacles (graphgain's ground_truth.bt), so
      // its unknown cells are free space; a scan's octree has free cells and its unknown cells are
      // never observed.
      unknown =
          world::hasFreeLeaf(*tree) ? world::UnknownCells::kUnobserved : world::UnknownCells::kFree;
    }
    return world::groundTruthFromOctree(*tree, *unknown, name, start, probe_z, floor);
  }
  if (isMesh(ext)) {
    world::MeshVoxelizerConfig mc;
    mc.resolution = mesh_res;
    mc.fill = solid ? world::MeshVoxelizerConfig::Fill::kSolid
                    : world::MeshVoxelizerConfig::Fill::kSurface;
    return world::GroundTruth(name, world::voxelizeMeshFile(path, mc), start, probe_z);
  }
  throw InputError(path + ": unsupported world file type '" + ext +
                   "' (expected .yaml, .bt, .ot, .stl, .obj or .ply)");
}

}  // namespace

world::WorldSpec loadWorldSpec(const std::string& path) {
  YamlMap top(loadYamlFile(path), path, "");
  world::WorldSpec spec;
  spec.name = top.string("name", fs::path(path).stem().string());
  spec.resolution = top.number("resolution", spec.resolution);
  if (!top.has("bounds") && !top.has("source")) {
    top.fail("bounds", "is required for a world built from primitives");
  }
  if (top.has("bounds")) {
    YamlMap b = top.map("bounds");
    spec.bounds.min = b.vec3("min");
    spec.bounds.max = b.vec3("max");
    b.finish();
  }
  YamlMap start = top.map("start");
  spec.start.x = start.number("x");
  spec.start.y = start.number("y");
  spec.start.yaw = start.number("yaw", 0.0);
  if (start.has("probe_z")) spec.start_probe_z = start.number("probe_z");
  start.finish();
  if (top.has("floor")) {
    YamlMap f = top.map("floor");
    spec.has_floor = f.boolean("enabled", true);
    spec.floor_height = f.number("height", spec.floor_height);
    spec.floor_thickness = f.number("thickness", spec.floor_thickness);
    if (f.has("slope")) spec.terrain.slope = f.vec2("slope");
    if (f.has("noise")) {
      YamlMap n = f.map("noise");
      spec.terrain.noise_amplitude = n.number("amplitude", spec.terrain.noise_amplitude);
      spec.terrain.noise_spacing = n.number("spacing", spec.terrain.noise_spacing);
      spec.terrain.noise_seed =
          static_cast<unsigned>(n.whole("seed", spec.terrain.noise_seed, 0, 4294967295LL));
      n.finish();
    }
    f.finish();
  }
  if (top.has("source")) {
    YamlMap s = top.map("source");
    const std::string file = s.string("file", "");
    if (file.empty()) s.fail("file", "is required");
    spec.source_file =
        fs::path(file).is_absolute() ? file : (fs::path(path).parent_path() / file).string();
    spec.source_unknown = parseUnknown(s, s.string("unknown", "auto"));
    const std::string fill = s.string("fill", "surface");
    if (fill != "surface" && fill != "solid") s.fail("fill", "expected 'surface' or 'solid'");
    spec.source_solid = fill == "solid";
    if (s.has("floor")) {
      YamlMap f = s.map("floor");
      spec.source_floor = parseFloor(f);
      try {
        spec.source_floor.validate();
      } catch (const ConfigError& e) {
        throw ConfigError(path + ": " + e.what());
      }
    }
    s.finish();
  }
  readPrimitives(top, spec);
  top.finish();
  if (spec.source_file.empty()) {
    try {
      spec.validate();
    } catch (const ConfigError& e) {
      throw ConfigError(path + ": " + e.what());
    }
  } else if (!spec.walls.empty() || !spec.boxes.empty() || !spec.railings.empty() ||
             !spec.shrubs.empty() || !spec.steps.empty() || !spec.ditches.empty() ||
             !spec.ramps.empty() || !spec.cylinders.empty() || !spec.slabs.empty()) {
    throw ConfigError(path + ": a world with a source file cannot also list primitives");
  } else if (!spec.terrain.flat()) {
    throw ConfigError(path +
                      ": a world with a source file cannot also have floor.slope or "
                      "floor.noise (the file brings its own ground)");
  }
  return spec;
}

world::GroundTruth loadWorld(const std::string& path, const WorldOverrides& o) {
  const std::string ext = extensionOf(path);
  const double mesh_res = o.mesh_resolution.value_or(0.1);
  if (ext == ".yaml" || ext == ".yml") {
    world::WorldSpec spec = loadWorldSpec(path);
    if (o.start) spec.start = *o.start;
    if (o.start_probe_z) spec.start_probe_z = o.start_probe_z;
    if (spec.source_file.empty()) return world::buildWorld(spec);
    // A source file carries no start height: without a probe the start stands on the lowest
    // standable surface of its column (analyzeFloor).
    const std::optional<double> probe = o.start_probe_z ? o.start_probe_z : spec.start_probe_z;
    return fromFile(spec.source_file, spec.name, spec.source_unknown, spec.source_solid,
                    o.mesh_resolution.value_or(spec.resolution), spec.start, probe,
                    spec.source_floor);
  }
  if (!o.start) {
    throw ConfigError(path + ": an octree or mesh file carries no start pose; pass one (--start)");
  }
  return fromFile(path, fs::path(path).stem().string(), std::nullopt, false, mesh_res, *o.start,
                  o.start_probe_z);
}

}  // namespace gg::config
