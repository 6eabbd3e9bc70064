#include "gg/hull/narrow_gap_filter.h"

#include <cassert>
#include <cstddef>

namespace gg::hull {
namespace {

bool passableLabel(PointLabel l) {
  return l == PointLabel::kSuccessful || l == PointLabel::kUnknown;
}

}  // namespace

void filterNarrowGaps(LabeledPolygon& polygon, double narrow_gap_length, NarrowGapMeasure measure) {
  const std::size_t n = polygon.vertices.size();
  assert(polygon.labels.size() == n);
  polygon.blocked.assign(n, 0);
  if (n == 0 || polygon.labels.size() != n) return;
  const auto edge = [&polygon, n](std::size_t i) {  // length of edge i → i + 1
    return (polygon.vertices[(i + 1) % n] - polygon.vertices[i]).norm();
  };

  double perimeter = 0.0;
  for (std::size_t i = 0; i < n; ++i) perimeter += edge(i);
  std::size_t first_delimiter = n;
  for (std::size_t i = 0; i < n && first_delimiter == n; ++i) {
    if (!passableLabel(polygon.labels[i])) first_delimiter = i;
  }
  if (first_delimiter == n) {
    if (perimeter < narrow_gap_length) polygon.blocked.assign(n, 1);
    return;
  }

  // Walk once around from the first delimiter; each time the next delimiter is reached, the run
  // between it and the previous one is measured: the opening between the two, or the chain
  // walked since the previous one.
  std::size_t prev = first_delimiter;
  double chain = 0.0;
  for (std::size_t step = 1; step <= n; ++step) {
    const std::size_t i = (first_delimiter + step) % n;
    chain += edge((i + n - 1) % n);
    if (passableLabel(polygon.labels[i])) continue;
    // Vertices strictly between prev and i; n - 1 when i is prev (a single delimiter, which
    // leaves no opening to measure, so the chain decides under both rules).
    const std::size_t run = (i + n - prev - 1) % n;
    // A run longer than the rest of the ring wraps around the hull: prev and i then bound one
    // obstacle (a pillar), not a doorway, and the chain decides (see the header).
    const bool doorway =
        measure == NarrowGapMeasure::kOpening && i != prev && chain <= perimeter - chain;
    const double length = doorway ? (polygon.vertices[i] - polygon.vertices[prev]).norm() : chain;
    if (run > 0 && length < narrow_gap_length) {
      for (std::size_t k = 1; k <= run; ++k) polygon.blocked[(prev + k) % n] = 1;
    }
    prev = i;
    chain = 0.0;
  }
}

}  // namespace gg::hull
