#include "gg/world/world_spec.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "gg/common/config_checks.h"

namespace gg::world {
namespace {

std::string at(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

void finite2(ConfigChecker& c, const char* key, const Vec2& v) {
  c.finite((std::string(key) + ".x").c_str(), v.x());
  c.finite((std::string(key) + ".y").c_str(), v.y());
}

// `base`, when given, must be finite.
void base(ConfigChecker& c, const std::optional<double>& b) {
  if (b) c.finite("base", *b);
}

}  // namespace

void WorldSpec::validate() const {
  ConfigChecker c("world");
  c.positive("resolution", resolution);
  c.require(bounds.min.allFinite() && bounds.max.allFinite(), "bounds must be finite");
  c.require((bounds.max.array() > bounds.min.array()).all(),
            "bounds.max must exceed bounds.min on every axis");
  c.finite("start.x", start.x);
  c.finite("start.y", start.y);
  c.finite("start.yaw", start.yaw);
  if (start_probe_z) c.finite("start.probe_z", *start_probe_z);
  c.finite("floor.height", floor_height);
  c.positive("floor.thickness", floor_thickness);
  c.require(terrain.slope.allFinite() && terrain.slope.cwiseAbs().maxCoeff() <= 0.5,
            "floor.slope must be finite rise per metre within [-0.5, 0.5]");
  c.inRange("floor.noise.amplitude", terrain.noise_amplitude, 0.0, 1.0);
  c.inRange("floor.noise.spacing", terrain.noise_spacing, 0.05, 100.0);
  if (!terrain.flat() && bounds.min.allFinite() && bounds.max.allFinite()) {
    // The raised floor must stay inside the box: the terrain's extremes over the bounds, plus
    // the half cell its rounding may add. (What stands on it and rises above bounds.max.z is
    // cut off there, as anywhere in a world.)
    const Vec2 lo = bounds.min.head<2>(), ext = bounds.max.head<2>() - lo;
    const double round_up = std::isfinite(resolution) ? 0.5 * resolution : 0.0;
    const double rise = std::max(0.0, terrain.slope.x()) * ext.x() +
                        std::max(0.0, terrain.slope.y()) * ext.y() + terrain.noise_amplitude +
                        round_up;
    const double fall = std::min(0.0, terrain.slope.x()) * ext.x() +
                        std::min(0.0, terrain.slope.y()) * ext.y() - terrain.noise_amplitude -
                        round_up;
    c.require(floor_height + fall - floor_thickness >= bounds.min.z(),
              "the terrain's lowest floor lies below bounds.min.z");
    c.require(floor_height + rise + 0.75 < bounds.max.z(),
              "the terrain's highest floor plus 0.75 m lies above bounds.max.z");
  }
  c.throwIfAny();
  for (std::size_t i = 0; i < walls.size(); ++i) {
    ConfigChecker w("world." + at("walls", i));
    finite2(w, "from", walls[i].from);
    finite2(w, "to", walls[i].to);
    w.positive("thickness", walls[i].thickness);
    w.positive("height", walls[i].height);
    w.require((walls[i].to - walls[i].from).norm() > 0.0, "from and to must differ");
    base(w, walls[i].base);
    for (std::size_t k = 0; k < walls[i].doors.size(); ++k) {
      const DoorSpec& d = walls[i].doors[k];
      ConfigChecker dc("world." + at("walls", i) + "." + at("doors", k));
      dc.finite("at", d.at);
      dc.positive("width", d.width);
      dc.positive("height", d.height);
      dc.throwIfAny();
    }
    w.throwIfAny();
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    ConfigChecker b("world." + at("boxes", i));
    b.require(boxes[i].min.allFinite() && boxes[i].max.allFinite(), "min and max must be finite");
    b.require((boxes[i].max.array() > boxes[i].min.array()).all(), "max must exceed min");
    b.throwIfAny();
  }
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    ConfigChecker k("world." + at("cylinders", i));
    finite2(k, "center", cylinders[i].center);
    k.positive("radius", cylinders[i].radius);
    k.positive("height", cylinders[i].height);
    base(k, cylinders[i].base);
    k.throwIfAny();
  }
  for (std::size_t i = 0; i < railings.size(); ++i) {
    const RailingSpec& r = railings[i];
    ConfigChecker k("world." + at("railings", i));
    finite2(k, "from", r.from);
    finite2(k, "to", r.to);
    k.require((r.to - r.from).norm() > 0.0, "from and to must differ");
    k.positive("post_spacing", r.post_spacing);
    k.positive("post_size", r.post_size);
    k.positive("height", r.height);
    k.positive("rail_thickness", r.rail_thickness);
    for (double h : r.rails) k.positive("rails[]", h);
    base(k, r.base);
    k.throwIfAny();
  }
  for (std::size_t i = 0; i < shrubs.size(); ++i) {
    ConfigChecker k("world." + at("shrubs", i));
    finite2(k, "center", shrubs[i].center);
    k.positive("radius", shrubs[i].radius);
    k.positive("height", shrubs[i].height);
    base(k, shrubs[i].base);
    k.throwIfAny();
  }
  const auto rect = [](ConfigChecker& k, const Vec2& lo, const Vec2& hi) {
    finite2(k, "min", lo);
    finite2(k, "max", hi);
    k.require((hi.array() > lo.array()).all(), "max must exceed min");
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    ConfigChecker k("world." + at("steps", i));
    rect(k, steps[i].min, steps[i].max);
    k.positive("height", steps[i].height);
    base(k, steps[i].base);
    k.throwIfAny();
  }
  for (std::size_t i = 0; i < ditches.size(); ++i) {
    ConfigChecker k("world." + at("ditches", i));
    rect(k, ditches[i].min, ditches[i].max);
    k.positive("depth", ditches[i].depth);
    k.require(floor_height - ditches[i].depth - floor_thickness >= bounds.min.z(),
              "the ditch bottom lies below bounds.min.z");
    k.throwIfAny();
  }
  for (std::size_t i = 0; i < ramps.size(); ++i) {
    ConfigChecker k("world." + at("ramps", i));
    finite2(k, "from", ramps[i].from);
    finite2(k, "to", ramps[i].to);
    k.require((ramps[i].to - ramps[i].from).norm() > 0.0, "from and to must differ");
    k.positive("width", ramps[i].width);
    k.positive("rise", ramps[i].rise);
    base(k, ramps[i].base);
    if (ramps[i].thickness) k.positive("thickness", *ramps[i].thickness);
    k.throwIfAny();
  }
  for (std::size_t i = 0; i < slabs.size(); ++i) {
    const SlabSpec& s = slabs[i];
    ConfigChecker k("world." + at("slabs", i));
    rect(k, s.min, s.max);
    k.finite("z", s.z);
    k.positive("thickness", s.thickness);
    k.throwIfAny();
    for (std::size_t o = 0; o < s.openings.size(); ++o) {
      ConfigChecker oc("world." + at("slabs", i) + "." + at("openings", o));
      rect(oc, s.openings[o].min, s.openings[o].max);
      oc.require(s.openings[o].min.x() < s.max.x() && s.openings[o].max.x() > s.min.x() &&
                     s.openings[o].min.y() < s.max.y() && s.openings[o].max.y() > s.min.y(),
                 "the opening must overlap its slab");
      oc.throwIfAny();
    }
  }
}

}  // namespace gg::world
