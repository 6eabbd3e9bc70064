// map::walkRayKeys against OctoMap's computeRayKeys, the oracle it reproduces: the same keys in
// the same order on random rays (odd origins, axis-parallel and diagonal rays, rays of a voxel
// or less, ends outside the key range), and a visitor's stop.
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "gg/map/ray_keys.h"

namespace gg::map {
namespace {

std::vector<octomap::OcTreeKey> walked(const octomap::OcTree& tree, const octomap::point3d& a,
                                       const octomap::point3d& b, RayWalk* how) {
  std::vector<octomap::OcTreeKey> keys;
  *how = walkRayKeys(tree, a, b, [&keys](unsigned x, unsigned y, unsigned z) {
    keys.emplace_back(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                      static_cast<octomap::key_type>(z));
    return true;
  });
  return keys;
}

TEST(RayKeysTest, TheWalkVisitsComputeRayKeysKeysInItsOrder) {
  for (const double res : {0.3, 0.1, 0.15}) {
    const octomap::OcTree tree(res);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-40.0F, 40.0F), d(-0.4F, 0.4F);
    octomap::KeyRay oracle;
    int long_rays = 0;
    for (int n = 0; n < 4000; ++n) {
      const octomap::point3d a(u(rng), u(rng), u(rng) * 0.1F);
      octomap::point3d ray_from = a, b;
      switch (n % 4) {
        case 0:  // any direction, up to 40 m
          b = a + octomap::point3d(u(rng), u(rng), u(rng) * 0.1F);
          break;
        case 1:  // along x
          b = a + octomap::point3d(u(rng), 0.0F, 0.0F);
          break;
        case 2: {  // an exact diagonal from a voxel centre, where the DDA's ties decide
          const octomap::point3d c = tree.keyToCoord(tree.coordToKey(a));
          const float s = static_cast<float>(res) * static_cast<float>(1 + n % 17);
          ray_from = c;
          b = c + octomap::point3d(s, (n % 8 < 4 ? s : -s), 0.0F);
          break;
        }
        default:  // within a voxel or two
          b = a + octomap::point3d(d(rng), d(rng), d(rng));
      }
      RayWalk how;
      const std::vector<octomap::OcTreeKey> keys = walked(tree, ray_from, b, &how);
      ASSERT_TRUE(tree.computeRayKeys(ray_from, b, oracle));
      EXPECT_EQ(how, RayWalk::kEnded);
      ASSERT_EQ(keys.size(), oracle.size()) << n;
      std::size_t i = 0;
      for (const octomap::OcTreeKey& k : oracle) ASSERT_EQ(keys[i++], k) << n;
      long_rays += oracle.size() > 10 ? 1 : 0;
    }
    // The sample holds long rays, not only the short ones.
    EXPECT_GT(long_rays, 1000);
  }
}

TEST(RayKeysTest, AVisitorStopsTheWalkAndAnEndOutOfRangeVisitsNothing) {
  const octomap::OcTree tree(0.3);
  int visits = 0;
  const RayWalk stopped =
      walkRayKeys(tree, octomap::point3d(0.1F, 0.2F, 0.3F), octomap::point3d(9.0F, 1.0F, 0.3F),
                  [&visits](unsigned, unsigned, unsigned) { return ++visits < 5; });
  EXPECT_EQ(stopped, RayWalk::kStopped);
  EXPECT_EQ(visits, 5);
  visits = 0;
  // 0.3 m voxels at depth 16 address +-9830 m.
  const RayWalk far =
      walkRayKeys(tree, octomap::point3d(0.0F, 0.0F, 0.0F), octomap::point3d(2.0e4F, 0.0F, 0.0F),
                  [&visits](unsigned, unsigned, unsigned) { return ++visits > 0; });
  EXPECT_EQ(far, RayWalk::kOutOfRange);
  EXPECT_EQ(visits, 0);
  // A ray within one voxel has no key (computeRayKeys' ray is empty too).
  octomap::KeyRay oracle;
  ASSERT_TRUE(tree.computeRayKeys(octomap::point3d(0.01F, 0.01F, 0.01F),
                                  octomap::point3d(0.02F, 0.02F, 0.02F), oracle));
  EXPECT_EQ(oracle.size(), 0U);
  EXPECT_EQ(walkRayKeys(tree, octomap::point3d(0.01F, 0.01F, 0.01F),
                        octomap::point3d(0.02F, 0.02F, 0.02F),
                        [&visits](unsigned, unsigned, unsigned) { return ++visits > 0; }),
            RayWalk::kEnded);
  EXPECT_EQ(visits, 0);
}

}  // namespace
}  // namespace gg::map
