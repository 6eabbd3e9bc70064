// libFuzzer target over the hull pipeline: arbitrary point sets, labels and parameters. Every
// documented invariant is checked (support/hull_checks.h); a violation or an exception aborts.
//
// Input layout: byte 0 picks R, byte 1 the down-sampling cell, byte 2 the narrow-gap length
// (b mod 5) and measure (opening when (b / 5) is even, chain otherwise), byte 3 the label
// precedence (one of the 24 permutations), byte 4 the coordinate encoding; then points, each a
// label byte followed by its coordinates in that encoding.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <vector>

#include "support/hull_checks.h"

#include "gg/hull/hull_builder.h"

namespace {

using gg::PointLabel;
using gg::hull::HullPoint;

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool has(std::size_t n) const { return size_ - pos_ >= n; }
  template <typename T>
  T read() {
    T v{};
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

constexpr std::array<double, 7> kLengths = {0.001, 0.3, 0.6, 1.2, 5.0, 1000.0, 1.0e6};
constexpr std::array<double, 5> kCells = {0.0, 0.001, 0.25, 0.5, 2.0};
constexpr std::array<double, 5> kGaps = {0.0, 0.5, 1.2, 10.0, 1.0e6};
// Degeneracies need few points; larger sets mostly cost executions per second.
constexpr std::size_t kMaxPoints = 300;

// Reads one point in `encoding`; false when the input is exhausted.
bool readPoint(Reader& r, int encoding, HullPoint& p) {
  switch (encoding) {
    case 0:  // a coarse 0.25 m lattice: duplicates, collinear and cocircular sets
      if (!r.has(2)) return false;
      p.position.x() = 0.25 * r.read<std::int8_t>();
      p.position.y() = 0.25 * r.read<std::int8_t>();
      return true;
    case 1:  // millimetres within ±32 m
      if (!r.has(4)) return false;
      p.position.x() = 0.001 * r.read<std::int16_t>();
      p.position.y() = 0.001 * r.read<std::int16_t>();
      return true;
    case 2:  // the full accepted range and a little beyond it
      if (!r.has(8)) return false;
      p.position.x() = r.read<std::int32_t>() * (1.1e6 / 2147483648.0);
      p.position.y() = r.read<std::int32_t>() * (1.1e6 / 2147483648.0);
      return true;
    default:  // raw doubles: NaN, infinities, subnormals
      if (!r.has(16)) return false;
      p.position.x() = r.read<double>();
      p.position.y() = r.read<double>();
      return true;
  }
}

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_hull: invariant violated: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader r(data, size);
  if (!r.has(5)) return 0;
  gg::hull::HullConfig config;
  config.max_edge_length = kLengths[r.read<std::uint8_t>() % kLengths.size()];
  config.downsample_cell = kCells[r.read<std::uint8_t>() % kCells.size()];
  const std::uint8_t gap = r.read<std::uint8_t>();
  config.narrow_gap_length = kGaps[gap % kGaps.size()];
  config.narrow_gap_measure = (gap / kGaps.size()) % 2 == 0 ? gg::hull::NarrowGapMeasure::kOpening
                                                            : gg::hull::NarrowGapMeasure::kChain;
  const int permutation = r.read<std::uint8_t>() % 24;
  std::sort(config.label_precedence.begin(), config.label_precedence.end());
  for (int i = 0; i < permutation; ++i) {
    std::next_permutation(config.label_precedence.begin(), config.label_precedence.end());
  }
  const int mode = r.read<std::uint8_t>() % 5;  // 4: a per-point encoding byte

  std::vector<HullPoint> points;
  while (points.size() < kMaxPoints && r.has(1)) {
    HullPoint p;
    const std::uint8_t label = r.read<std::uint8_t>();
    p.label = static_cast<PointLabel>(label % 4);
    int encoding = mode;
    if (mode == 4) encoding = (label >> 2) % 4;
    if (!readPoint(r, encoding, p)) break;
    points.push_back(p);
  }

  try {
    const gg::hull::LabeledPolygon polygon = gg::hull::buildHull(points, config);
    const std::string problem = gg::test::hullProblem(points, config, polygon);
    if (!problem.empty()) fail(problem.c_str());
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
