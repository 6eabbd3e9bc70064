#include "gg/sensor/simulated_lidar.h"

#include <cmath>
#include <limits>
#include <thread>

#include "gg/common/config_checks.h"

namespace gg::sensor {
namespace {

constexpr double kDegToRad = 0.017453292519943295;
constexpr double kInsideNudge = 1e-4;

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
  const long stride[3] = {1, dims.x(), static_cast<long>(dims.x()) * dims.y()};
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
  const std::uint8_t* cells = grid_.raw().data();
  long idx = cell.x() * stride[0] + cell.y() * stride[1] + cell.z() * stride[2];
  double t_entry = t0;
  for (;;) {
    if (t_entry > config_.max_range) return -1.0;
    if (cells[idx] != static_cast<std::uint8_t>(CellState::kFree)) {
      *hit = static_cast<CellState>(cells[idx]);
      return t_entry;
    }
    const int a =
        t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    cell[a] += step[a];
    if (cell[a] < 0 || cell[a] >= dims[a]) return -1.0;
    idx += step[a] * stride[a];
    t_entry = t_max[a];
    t_max[a] += t_delta[a];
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
