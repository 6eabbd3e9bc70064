// libFuzzer target over Graph Gain: arbitrary (often self-intersecting or degenerate) labelled
// polygons, viewpoints and rules. The production evaluator must equal the naive oracle exactly
// (gain/naive_graph_gain.h), and pointInPolygon() the oracle's side test; a difference or an
// exception aborts.
//
// Input layout: byte 0 flags (bits 0-1 crossing rule mod 3, bit 2 passability, bits 3-4 cell
// size 0.2 / 0.25 / 0.3 / map resolution, bit 5 window, bits 6-7 vertex snapping 1 / 50 / 100 /
// 150 mm); byte 1 the range 0.5 + (b mod 21) * 0.1 m; byte 2 the vertex count mod 25; then per
// vertex a label byte (bits 0-1 label, bit 2 blocked) and x, y as little-endian int16 mapped to
// [-2, 2] m; then up to three viewpoints of x, y (int16) and z (one byte).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <vector>

#include "gain/naive_graph_gain.h"

#include "gg/gain/graph_gain.h"
#include "gg/gain/point_in_polygon.h"

namespace {

using namespace gg;

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool has(std::size_t n) const { return size_ - pos_ >= n; }
  std::uint8_t byte() { return has(1) ? data_[pos_++] : 0; }
  std::int16_t int16() {
    std::int16_t v = 0;
    if (has(2)) {
      std::memcpy(&v, data_ + pos_, 2);
      pos_ += 2;
    }
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// An int16 as a coordinate in [-2, 2] m, a multiple of `snap_mm` millimetres.
double coordinate(std::int16_t v, int snap_mm) {
  const int mm = (static_cast<int>(v) % 4001 + 4001) % 4001 - 2000;
  return static_cast<double>(mm / snap_mm * snap_mm) / 1000.0;
}

[[noreturn]] void fail(const char* what, const hull::LabeledPolygon& p, const Vec3& v) {
  std::fprintf(stderr, "fuzz_gain: %s at viewpoint (%.3f, %.3f, %.3f), polygon:", what, v.x(),
               v.y(), v.z());
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::fprintf(stderr, " (%.3f, %.3f, %d%s)", p.vertices[i].x(), p.vertices[i].y(),
                 static_cast<int>(p.labels[i]), p.blocked[i] != 0 ? " blocked" : "");
  }
  std::fprintf(stderr, "\n");
  std::abort();
}

void run(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const std::uint8_t flags = in.byte();
  gain::GainConfig c;
  c.crossing_rule = static_cast<gain::CrossingRule>((flags & 3) % 3);
  c.edge_passability =
      (flags & 4) != 0 ? gain::EdgePassability::kAtLeastOne : gain::EdgePassability::kBoth;
  const double cells[] = {0.2, 0.25, 0.3, 0.0};
  c.cell_size_m = cells[(flags >> 3) & 3];
  const int snaps[] = {1, 50, 100, 150};
  const int snap = snaps[(flags >> 6) & 3];
  c.range_m = 0.5 + (in.byte() % 21) * 0.1;
  c.min_effective_gain = 0.0;
  std::optional<Aabb> window;
  if ((flags & 32) != 0) {
    Aabb w;
    w.min = Vec3(-1.0, -1.5, 0.0);
    w.max = Vec3(1.5, 1.0, 2.0);
    window = w;
  }
  hull::LabeledPolygon p;
  const int n = in.byte() % 25;
  for (int i = 0; i < n && in.has(5); ++i) {
    const std::uint8_t l = in.byte();
    const double x = coordinate(in.int16(), snap);
    const double y = coordinate(in.int16(), snap);
    p.vertices.emplace_back(x, y);
    p.labels.push_back(static_cast<PointLabel>(l & 3));
    p.blocked.push_back((l & 4) != 0 ? 1 : 0);
  }
  std::vector<Vec3> viewpoints;
  while (viewpoints.size() < 3 && in.has(5)) {
    const double x = coordinate(in.int16(), 1);
    const double y = coordinate(in.int16(), 1);
    viewpoints.emplace_back(x, y, 0.3 + in.byte() / 255.0);
  }
  if (viewpoints.empty()) viewpoints.emplace_back(0.0, 0.0, 0.75);

  const double map_res = 0.3;
  gain::GraphGain fast(c, map_res);
  gain::GainContext ctx;
  ctx.hull = &p;
  ctx.window = window;
  fast.prepare(ctx);
  std::vector<gain::test::MmPoint> ring;
  for (const Vec2& q : p.vertices)
    ring.push_back({gain::test::toMm(q.x()), gain::test::toMm(q.y())});
  for (const Vec3& v : viewpoints) {
    if (fast.evaluate(v) != gain::test::naiveGraphGain(p, v, c, map_res, window)) {
      fail("fast and naive Graph Gain differ", p, v);
    }
    const auto side = gain::pointInPolygon(p, v.head<2>());
    const auto naive =
        gain::test::naiveSide(ring, {gain::test::toMm(v.x()), gain::test::toMm(v.y())});
    const bool same =
        (side == gain::PolygonSide::kInside && naive == gain::test::NaiveSide::kInside) ||
        (side == gain::PolygonSide::kOnBoundary && naive == gain::test::NaiveSide::kBoundary) ||
        (side == gain::PolygonSide::kOutside && naive == gain::test::NaiveSide::kOutside);
    if (!same) fail("pointInPolygon and the oracle's side differ", p, v);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    run(data, size);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_gain: unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
