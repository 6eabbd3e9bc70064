// The map's known columns from OctoMap's leaves against one cellState() lookup per column, on
// maps with pruned free space, occupied voxels, unknown gaps and far frames.
#include <random>
#include <vector>

#include "support/map_builders.h"
#include <gtest/gtest.h>

#include "gg/gain/known_columns.h"

namespace gg::gain {
namespace {

std::uint8_t naiveState(const map::OccupancyMap& map, std::int64_t i, std::int64_t j, double z) {
  const double res = map.resolution();
  const auto key = [](std::int64_t k) { return static_cast<octomap::key_type>(k + 32768); };
  const octomap::OcTreeKey k(key(i), key(j), key(static_cast<std::int64_t>(std::floor(z / res))));
  const CellState c = map.cellState(k);
  return c == CellState::kUnknown ? 0 : (c == CellState::kOccupied ? 2 : 1);
}

TEST(KnownColumnsTest, LeavesGiveWhatOneLookupPerColumnGives) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    map::OccupancyMap m{map::MapConfig()};
    // Free blocks (pruned into large leaves) with unknown gaps between them, and occupied
    // walls across them.
    for (int b = 0; b < 4; ++b) {
      const double x = -9.0 + 9.6 * (b % 2) + u(rng), y = -9.0 + 9.6 * (b / 2) + u(rng);
      test::fillBox(m, Vec3(x, y, 0.0), Vec3(x + 7.2, y + 7.2, 1.8), CellState::kFree);
    }
    for (int w = 0; w < 5; ++w) {
      const double x = -8.0 + 16.0 * u(rng), y = -8.0 + 16.0 * u(rng);
      test::fillBox(m, Vec3(x, y, 0.0), Vec3(x + 0.6 + 3.0 * u(rng), y + 0.3, 1.8),
                    CellState::kOccupied);
    }
    m.updateInner();
    Aabb window;
    window.min = Vec3(-12.0 + u(rng), -11.0 + u(rng), 0.0);
    window.max = Vec3(10.0 + u(rng), 11.5 + u(rng), 1.5);
    const double z = 0.75 + 0.3 * (trial % 3);
    KnownColumns k;
    readKnownColumns(m, z, window, &k);
    ASSERT_EQ(k.known.size(), static_cast<std::size_t>(k.width * k.height));
    int free = 0, occupied = 0, unknown = 0;
    for (std::int64_t j = 0; j < k.height; ++j) {
      for (std::int64_t i = 0; i < k.width; ++i) {
        const std::uint8_t got = k.known[static_cast<std::size_t>(j * k.width + i)];
        ASSERT_EQ(got, naiveState(m, k.i0 + i, k.j0 + j, z))
            << "trial " << trial << " column " << k.i0 + i << ", " << k.j0 + j;
        (got == 0 ? unknown : got == 1 ? free : occupied) += 1;
      }
    }
    // Every kind occurs, so the comparison is not vacuous.
    EXPECT_GT(free, 0);
    EXPECT_GT(occupied, 0);
    EXPECT_GT(unknown, 0);
  }
}

}  // namespace
}  // namespace gg::gain
