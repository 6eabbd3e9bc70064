#include "gg/sensor/simulated_lidar.h"

#include <cmath>
#include <limits>
#include <thread>

#include "gg/common/config_checks.h"

namespace gg::sensor {
namespace {

constexpr double kDegToRad = 0.017453292519943295;
constexpr double kInsideNudge = 1e-4;
constexpr int kBrick = 4;          // cells per brick edge
constexpr std::size_t kLine = 64;  // bytes per brick: kBrick^3 cells

}  // namespace

void LidarConfig::validate() const {
  ConfigChecker c("lidar");
  c.require(num_beams >= 1, "lidar.num_beams must be >= 1");
  c.require(horizontal_samples >= 1, "lidar.horizontal_samples must be >= 1");
  c.inRange("vertical_min_deg", vertical_min_deg, -90.0, 90.0);
  c.inRange("vertical_max_deg", vertical_max_deg, -90.0, 90.0);
  c.require(vertical_min_deg <= vertical_max_deg,
            "lidar.vertical_min_deg must be <= vertical_max_deg");
  c.positive("max_range", max_range);
  c.nonNegative("min_range", min_range);
  c.require(min_range < max_range, "lidar.min_range must be < max_range");
  c.positive("rate_hz", rate_hz);
  c.require(threads >= 1 && threads <= 64, "lidar.threads must be in [1, 64]");
  c.throwIfAny();
}

bool LidarConfig::operator==(const LidarConfig& o) const {
  return num_beams == o.num_beams && vertical_min_deg == o.vertical_min_deg &&
         vertical_max_deg == o.vertical_max_deg && horizontal_samples == o.horizontal_samples &&
         max_range == o.max_range && min_range == o.min_range && rate_hz == o.rate_hz &&
         threads == o.threads && unknown_returns == o.unknown_returns;
}

SimulatedLidar::SimulatedLidar(const world::DenseGrid& grid, const LidarConfig& config)
    : grid_(grid), config_(config) {
  config_.validate();
  miss_distance_ = config_.max_range * 1.01 + 1.0;
  directions_.reserve(static_cast<std::size_t>(config_.num_beams) * config_.horizontal_samples);
  for (int b = 0; b < config_.num_beams; ++b) {
    const double el =
        config_.num_beams == 1
            ? config_.vertical_min_deg
            : config_.vertical_min_deg + (config_.vertical_max_deg - config_.vertical_min_deg) * b /
                                             (config_.num_beams - 1);
    for (int h = 0; h < config_.horizontal_samples; ++h) {
      const double az = 2.0 * M_PI * h / config_.horizontal_samples;
      const double ce = std::cos(el * kDegToRad);
      directions_.emplace_back(ce * std::cos(az), ce * std::sin(az), std::sin(el * kDegToRad));
    }
  }
  const world::Index3& dims = grid_.dims();
  long bricks[3], stride = static_cast<long>(kLine);
  for (int a = 0; a < 3; ++a) bricks[a] = (dims[a] + kBrick - 1) / kBrick;
  // Within a brick x varies fastest, then y, then z; bricks are laid out the same way.
  const long inner[3] = {1, kBrick, kBrick * kBrick};
  for (int a = 0; a < 3; ++a) {
    brick_offset_[a].resize(static_cast<std::size_t>(dims[a]));
    for (int i = 0; i < dims[a]; ++i) {
      brick_offset_[a][i] = (i / kBrick) * stride + (i % kBrick) * inner[a];
    }
    stride *= bricks[a];
  }
  brick_storage_.assign(static_cast<std::size_t>(stride) + kLine,
                        static_cast<std::uint8_t>(CellState::kOccupied));
  const auto address = reinterpret_cast<std::uintptr_t>(brick_storage_.data());
  brick_start_ = (kLine - address % kLine) % kLine;
  std::uint8_t* out = brick_storage_.data() + brick_start_;
  const std::uint8_t* cells = grid_.raw().data();
  for (int z = 0; z < dims.z(); ++z) {
    for (int y = 0; y < dims.y(); ++y) {
      const long row = brick_offset_[1][y] + brick_offset_[2][z];
      for (int x = 0; x < dims.x(); ++x) out[row + brick_offset_[0][x]] = *cells++;
    }
  }
}

double SimulatedLidar::castRay(const Vec3& o, const Vec3& d) const {
  CellState ignored;
  return castRay(o, d, &ignored);
}

double SimulatedLidar::castRay(const Vec3& o, const Vec3& d, CellState* hit) const {
  const world::Index3& dims = grid_.dims();
  const double res = grid_.resolution();
  const Aabb box = grid_.bounds();
  // Clip the ray to the grid box (slab method) so rays from outside still enter correctly.
  double t0 = 0.0, t1 = config_.max_range;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < box.min[a] || o[a] >= box.max[a]) return -1.0;
      continue;
    }
    double ta = (box.min[a] - o[a]) / d[a], tb = (box.max[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return -1.0;
  const Vec3 p = o + (t0 + 1e-9) * d;
  world::Index3 cell = grid_.globalIndex(p) - grid_.origin();
  cell = cell.cwiseMax(world::Index3::Zero()).cwiseMin(dims - world::Index3::Ones());
  int step[3];
  double t_max[3], t_delta[3];
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 0) {
      step[a] = 1;
      t_max[a] = ((grid_.origin()[a] + cell[a] + 1) * res - o[a]) / d[a];
      t_delta[a] = res / d[a];
    } else if (d[a] < 0) {
      step[a] = -1;
      t_max[a] = ((grid_.origin()[a] + cell[a]) * res - o[a]) / d[a];
      t_delta[a] = -res / d[a];
    } else {
      step[a] = 0;
      t_max[a] = std::numeric_limits<double>::infinity();
      t_delta[a] = std::numeric_limits<double>::infinity();
    }
  }
  // The walk keeps each axis in its own scalars (no arrays indexed by the stepped axis), so that
  // they stay in registers: the loop is the sensor's whole cost.
  const long* const ox = brick_offset_[0].data();
  const long* const oy = brick_offset_[1].data();
  const long* const oz = brick_offset_[2].data();
  const std::uint8_t* const bricks = brick_storage_.data() + brick_start_;
  const double max_range = config_.max_range;
  int cx = cell.x(), cy = cell.y(), cz = cell.z();
  long offx = ox[cx], offy = oy[cy], offz = oz[cz];
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  double t_entry = t0;
  for (;;) {
    if (t_entry > max_range) return -1.0;
    const std::uint8_t c = bricks[offx + offy + offz];
    if (c != static_cast<std::uint8_t>(CellState::kFree)) {
      *hit = static_cast<CellState>(c);
      return t_entry;
    }
    // The axis whose boundary comes first; ties go to z, then y (as an argmin over x, y, z).
    if (tx < ty && tx < tz) {
      cx += step[0];
      if (cx < 0 || cx >= dims.x()) return -1.0;
      offx = ox[cx];
      t_entry = tx;
      tx += t_delta[0];
    } else if (!(tx < ty) && ty < tz) {
      cy += step[1];
      if (cy < 0 || cy >= dims.y()) return -1.0;
      offy = oy[cy];
      t_entry = ty;
      ty += t_delta[1];
    } else {
      cz += step[2];
      if (cz < 0 || cz >= dims.z()) return -1.0;
      offz = oz[cz];
      t_entry = tz;
      tz += t_delta[2];
    }
  }
}

void SimulatedLidar::scan(const Vec3& origin, double yaw, Scan& out, double stamp_s) const {
  out.origin = origin;
  out.stamp_s = stamp_s;
  out.points.resize(directions_.size());
  const double c = std::cos(yaw), s = std::sin(yaw);
  // Each ray writes its own slot, so the rays split over threads without sharing anything;
  // blind-zone returns are marked NaN and compacted afterwards in ray order (deterministic).
  const auto cast = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3& dir = directions_[i];
      const Vec3 d(c * dir.x() - s * dir.y(), s * dir.x() + c * dir.y(), dir.z());
      CellState hit = CellState::kOccupied;
      const double t = castRay(origin, d, &hit);
      // Blind-zone returns, and rays that end in never-observed space without a return.
      if ((t >= 0.0 && t < config_.min_range) ||
          (t >= 0.0 && hit == CellState::kUnknown && !config_.unknown_returns)) {
        out.points[i] = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      } else {
        out.points[i] = origin + (t >= 0.0 ? t + kInsideNudge : miss_distance_) * d;
      }
    }
  };
  const std::size_t n = directions_.size();
  if (config_.threads <= 1 || n < 1024) {
    cast(0, n);
  } else {
    std::vector<std::thread> workers;
    const std::size_t chunk = (n + config_.threads - 1) / config_.threads;
    for (int t = 1; t < config_.threads; ++t) {
      workers.emplace_back(cast, std::min(n, t * chunk), std::min(n, (t + 1) * chunk));
    }
    cast(0, std::min(n, chunk));
    for (std::thread& w : workers) w.join();
  }
  std::size_t kept = 0;
  out.hits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = out.points[i];
    if (std::isnan(p.x())) continue;
    // Hits lie within max range plus the nudge; misses at miss_distance_.
    if ((p - origin).norm() < config_.max_range + 1e-3) ++out.hits;
    out.points[kept++] = p;
  }
  out.points.resize(kept);
}

LidarConfig lidarConfigFor(const world::GroundTruth& truth, LidarConfig base) {
  base.unknown_returns = truth.unknownCells() != world::UnknownCells::kUnobserved;
  return base;
}

}  // namespace gg::sensor
