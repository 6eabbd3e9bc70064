#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/map_builders.h"
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_footprint.h"
#include "gg/sensor/simulated_lidar.h"

namespace gg::map {
namespace {

TEST(MapConfigTest, DefaultsAreDsvpAndValid) {
  MapConfig c;
  EXPECT_DOUBLE_EQ(c.resolution, 0.3);
  EXPECT_DOUBLE_EQ(c.prob_hit, 0.65);
  EXPECT_DOUBLE_EQ(c.prob_miss, 0.4);
  EXPECT_DOUBLE_EQ(c.clamp_min, 0.12);
  EXPECT_DOUBLE_EQ(c.clamp_max, 0.97);
  EXPECT_DOUBLE_EQ(c.occupancy_threshold, 0.7);
  EXPECT_NO_THROW(c.validate());
}

TEST(MapConfigTest, RejectsNegativeAndNanWithKeyName) {
  MapConfig c;
  c.resolution = -0.1;
  try {
    c.validate();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("map.resolution"), std::string::npos) << e.what();
  }
  c = MapConfig();
  c.max_range = std::nan("");
  EXPECT_THROW(c.validate(), ConfigError);
  c = MapConfig();
  c.occupancy_threshold = 0.99;
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(OccupancyMapTest, ScanCarvesFreeSpaceAndMarksHitsAfterTwoScans) {
  OccupancyMap map{MapConfig()};
  const Vec3 origin(0.15, 0.15, 0.75);
  const std::vector<Vec3> hit = {Vec3(3.15, 0.15, 0.75)};
  map.insertScan(hit, origin);
  EXPECT_EQ(map.cellState(Vec3(1.5, 0.15, 0.75)), CellState::kFree);
  // DSVP's hit probability 0.65 is below its 0.7 threshold: one hit leaves the cell free.
  EXPECT_EQ(map.cellState(Vec3(3.15, 0.15, 0.75)), CellState::kFree);
  map.insertScan(hit, origin);
  EXPECT_EQ(map.cellState(Vec3(3.15, 0.15, 0.75)), CellState::kOccupied);
  EXPECT_EQ(map.cellState(Vec3(-3.0, 0.15, 0.75)), CellState::kUnknown);
}

TEST(OccupancyMapTest, ReadingAFilePrintsNothingAndABadOneSaysWhyInTheError) {
  OccupancyMap map{MapConfig()};
  const std::vector<Vec3> hit = {Vec3(3.15, 0.15, 0.75)};
  map.insertScan(hit, Vec3(0.15, 0.15, 0.75));
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/gg_read_quiet.bt";
  ASSERT_TRUE(map.writeBinary(good));
  ::testing::internal::CaptureStderr();
  const OccupancyMap back = OccupancyMap::fromFile(good, MapConfig());
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");  // OctoMap's "Reading binary ..."
  EXPECT_EQ(back.cellState(Vec3(1.5, 0.15, 0.75)), CellState::kFree);
  const std::string bad = dir + "/gg_read_bad.bt";
  std::ofstream(bad) << "# Octomap OcTree binary file\nid OcTree\n";
  ::testing::internal::CaptureStderr();
  try {
    OccupancyMap::fromFile(bad, MapConfig());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad), std::string::npos) << what;
    EXPECT_NE(what.find("OctoMap: "), std::string::npos) << what;
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(OccupancyMapTest, MissBeyondMaxRangeCarvesFreeSpaceOnly) {
  MapConfig c;
  c.max_range = 5.0;
  OccupancyMap map{c};
  const Vec3 origin(0.15, 0.15, 0.75);
  const std::vector<Vec3> miss = {Vec3(0.15 + 5.3, 0.15, 0.75)};
  map.insertScan(miss, origin);
  map.insertScan(miss, origin);
  EXPECT_EQ(map.cellState(Vec3(4.5, 0.15, 0.75)), CellState::kFree);
  EXPECT_EQ(map.cellState(Vec3(5.4, 0.15, 0.75)), CellState::kUnknown);
}

TEST(OccupancyMapTest, KnownVolumeClipsToBox) {
  OccupancyMap map{MapConfig()};
  test::fillBox(map, Vec3(0, 0, 0), Vec3(3, 3, 0.3), CellState::kOccupied);
  test::fillBox(map, Vec3(0, 0, 0.3), Vec3(3, 3, 2.1), CellState::kFree);
  Aabb box{Vec3(0, 0, 0), Vec3(1.5, 3, 2.1)};
  const KnownVolume v = map.knownVolume(box);
  EXPECT_NEAR(v.occupied, 1.5 * 3 * 0.3, 1e-6);
  EXPECT_NEAR(v.free, 1.5 * 3 * 1.8, 1e-6);
  EXPECT_NEAR(map.knownVolume(Aabb{Vec3(10, 10, 0), Vec3(11, 11, 1)}).known(), 0.0, 1e-12);
}

// Bit-for-bit comparison of two octrees: the same nodes (inner nodes and pruned leaves
// included) with the same log-odds, and optionally the same .bt bytes (OctoMap logs a line).
std::uint32_t bits(float v) {
  std::uint32_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

// `path` holds the child indices from the root to the nodes compared (for the message).
::testing::AssertionResult sameSubtree(const octomap::OcTree& a, const octomap::OcTreeNode* na,
                                       const octomap::OcTree& b, const octomap::OcTreeNode* nb,
                                       std::string& path) {
  if (bits(na->getLogOdds()) != bits(nb->getLogOdds())) {
    return ::testing::AssertionFailure() << "log-odds differ at child path '" << path
                                         << "': " << na->getLogOdds() << " vs " << nb->getLogOdds();
  }
  for (unsigned i = 0; i < 8; ++i) {
    const bool ea = a.nodeChildExists(na, i), eb = b.nodeChildExists(nb, i);
    if (ea != eb) return ::testing::AssertionFailure() << "child " << i << " of '" << path << "'";
    if (!ea) continue;
    path.push_back(static_cast<char>('0' + i));
    auto r = sameSubtree(a, a.getNodeChild(na, i), b, b.getNodeChild(nb, i), path);
    if (!r) return r;
    path.pop_back();
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameTree(const OccupancyMap& fast, const OccupancyMap& reference,
                                    bool compare_files = false) {
  const octomap::OcTree& a = *fast.octree();
  const octomap::OcTree& b = *reference.octree();
  if (a.size() != b.size() || a.getNumLeafNodes() != b.getNumLeafNodes()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " vs " << b.size();
  }
  if ((a.getRoot() == nullptr) != (b.getRoot() == nullptr)) {
    return ::testing::AssertionFailure() << "one tree is empty";
  }
  if (a.getRoot() != nullptr) {
    std::string path;
    auto r = sameSubtree(a, a.getRoot(), b, b.getRoot(), path);
    if (!r) return r;
  }
  if (compare_files) {
    std::stringstream sa, sb;
    a.writeBinaryConst(sa);
    b.writeBinaryConst(sb);
    if (sa.str() != sb.str()) return ::testing::AssertionFailure() << ".bt bytes differ";
  }
  return ::testing::AssertionSuccess() << a.size() << " nodes";
}

// A fast map and a reference map (OctoMap's own insertPointCloud) fed the same writes.
struct MapPair {
  OccupancyMap fast, reference;
  explicit MapPair(const MapConfig& c, const Vec3& frame = Vec3::Zero())
      : fast(c, frame), reference(c, frame) {
    reference.setFastInsert(false);
  }
  void insertScan(const std::vector<Vec3>& pts, const Vec3& origin, bool update_inner) {
    fast.insertScan(pts, origin, update_inner);
    reference.insertScan(pts, origin, update_inner);
  }
  void setCells(const std::vector<Vec3>& pts, CellState state, bool update_inner) {
    fast.setCells(pts, state, update_inner);
    reference.setCells(pts, state, update_inner);
  }
  void footprint(const Vec3& sensor, bool update_inner) {
    insertRobotFootprint(fast, RobotConfig(), sensor, update_inner);
    insertRobotFootprint(reference, RobotConfig(), sensor, update_inner);
  }
};

// Simulated VLP-16 scans of the railing room along a slow drive (5 scans per second, 0.1 m per
// scan; every fifth scan repeats the previous pose), made once per test process.
const std::vector<sensor::Scan>& railingRoomScans() {
  static const std::vector<sensor::Scan> scans = [] {
    const world::GroundTruth truth =
        config::loadWorld(std::string(GG_CONFIGS_DIR) + "/worlds/railing_room.yaml");
    const sensor::SimulatedLidar lidar(truth.grid(), sensor::LidarConfig());
    const OccupancyMap frame{MapConfig()};
    std::vector<sensor::Scan> out(14);
    for (int i = 0; i < 14; ++i) {
      const int step = i % 5 == 4 ? i - 1 : i;
      const Vec3 sensor =
          standingSensorPosition(frame, RobotConfig(), 4.0 + 0.1 * step, 6.0 + 0.05 * step, 0.0);
      lidar.scan(sensor, 1.57 + 0.02 * step, out[i]);
    }
    return out;
  }();
  return scans;
}

// Inserts the railing room scans, shifted by `world_shift`, with the robot's footprint written
// after every scan as the exploration loop does and cells forced to every state now and then:
// some on the scan's endpoints and rays, so that remembered voxels are overwritten.
void driveRailingRoom(MapPair& maps, const Vec3& world_shift) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const std::vector<sensor::Scan>& scans = railingRoomScans();
  for (std::size_t i = 0; i < scans.size(); ++i) {
    std::vector<Vec3> points = scans[i].points;
    for (Vec3& p : points) p += world_shift;
    const Vec3 sensor = scans[i].origin + world_shift;
    const bool inner = i % 4 == 3;
    maps.insertScan(points, sensor, inner);
    maps.footprint(sensor, inner);
    if (i % 4 == 1) {
      std::vector<Vec3> pts;
      for (std::size_t k = i; k < points.size() && pts.size() < 60; k += 97) {
        if ((points[k] - sensor).norm() < 10.0) pts.push_back(points[k]);  // hits seen again
      }
      for (int k = 0; k < 60; ++k) pts.push_back(sensor + Vec3(u(rng), u(rng), 0.3 * u(rng)));
      const CellState states[] = {CellState::kOccupied, CellState::kFree, CellState::kUnknown};
      maps.setCells(pts, states[(i / 4) % 3], i % 2 == 0);
    }
    if (i % 3 == 2) {
      ASSERT_TRUE(sameTree(maps.fast, maps.reference)) << "after scan " << i;
    }
  }
  maps.fast.updateInner();
  maps.reference.updateInner();
  EXPECT_TRUE(sameTree(maps.fast, maps.reference, /*compare_files=*/true));
}

TEST(OccupancyMapFastInsertTest, RailingRoomScansGiveTheReferenceTree) {
  MapPair maps{MapConfig()};
  driveRailingRoom(maps, Vec3::Zero());
}

TEST(OccupancyMapFastInsertTest, FarFrameScansGiveTheReferenceTree) {
  const Vec3 far(12000.0, -9000.0, 30.0);
  MapPair maps{MapConfig(), chooseFrameOrigin(Aabb{far, far + Vec3(21, 21, 3)}, MapConfig())};
  ASSERT_FALSE(maps.fast.frameOrigin().isZero());
  driveRailingRoom(maps, far);
}

TEST(OccupancyMapFastInsertTest, KeepOccupiedScansGiveTheReferenceTree) {
  MapConfig c;
  c.keep_occupied = true;
  MapPair maps{c};
  driveRailingRoom(maps, Vec3::Zero());
}

// With keep_occupied a voxel that two hits made occupied stays occupied while later rays pass
// through it (a rail between the rays); OctoMap's rule lets the misses clear it. setCells()
// still clears a kept voxel.
TEST(OccupancyMapTest, KeptVoxelsSurviveTheMissesOfLaterRays) {
  const Vec3 origin(0.15, 0.15, 0.15);
  const Vec3 rail(1.05, 0.15, 0.15), beyond(3.05, 0.15, 0.15);
  for (const bool keep : {false, true}) {
    for (const bool fast : {true, false}) {
      MapConfig c;
      c.keep_occupied = keep;
      OccupancyMap map{c};
      map.setFastInsert(fast);
      map.insertScan({rail}, origin);
      map.insertScan({rail}, origin);
      ASSERT_EQ(map.cellState(rail), CellState::kOccupied);
      for (int i = 0; i < 10; ++i) map.insertScan({beyond}, origin);
      EXPECT_EQ(map.cellState(rail), keep ? CellState::kOccupied : CellState::kFree)
          << "keep " << keep << ", fast " << fast;
      EXPECT_EQ(map.cellState(beyond), CellState::kOccupied);
      map.setCells({rail}, CellState::kFree);
      EXPECT_EQ(map.cellState(rail), CellState::kFree);
    }
  }
}

// Random scans: hits and misses, points on voxel faces, duplicates, points in the sensor's own
// voxel, ranges around the insertion range, far points whose keys wrap, repeated origins, and
// pruned free and occupied regions in the tree.
TEST(OccupancyMapFastInsertTest, RandomScansGiveTheReferenceTree) {
  MapConfig c;
  c.max_range = 4.5;
  MapPair maps{c};
  // A free room over an occupied floor, pruned into large nodes that the scans expand.
  for (OccupancyMap* m : {&maps.fast, &maps.reference}) {
    test::fillBox(*m, Vec3(-2.4, -2.4, -1.2), Vec3(2.4, 2.4, 1.2), CellState::kFree);
    test::fillBox(*m, Vec3(-4.8, -4.8, -2.4), Vec3(4.8, 4.8, -1.2), CellState::kOccupied);
  }
  for (OccupancyMap* m : {&maps.fast, &maps.reference}) {
    m->octree()->prune();  // an external write: the documented contract applies
    m->invalidateCache();
  }
  ASSERT_TRUE(sameTree(maps.fast, maps.reference));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), dist(0.0, 6.0);
  Vec3 origin(0.15, 0.15, 0.15);
  for (int scan = 0; scan < 40; ++scan) {
    if (scan % 3 != 0) origin += Vec3(0.3 * unit(rng), 0.3 * unit(rng), 0.1 * unit(rng));
    std::vector<Vec3> pts;
    for (int k = 0; k < 800; ++k) {
      Vec3 d(unit(rng), unit(rng), 0.5 * unit(rng));
      Vec3 p = origin + dist(rng) * d.normalized();
      if (k % 7 == 0) p = (p / c.resolution).array().round().matrix() * c.resolution;
      if (k % 11 == 0) p.x() = origin.x() + c.max_range;  // near the range cut
      if (k % 13 == 0 && !pts.empty()) p = pts.back();
      if (k % 101 == 0) p = origin;
      pts.push_back(p);
    }
    pts.push_back(origin + Vec3(21000.0, 0.0, 0.0));  // beyond the key range: the key wraps
    maps.insertScan(pts, origin, scan % 2 == 0);
    if (scan % 8 == 4) {
      maps.setCells({pts[3], pts[5], origin}, CellState::kOccupied, false);
      maps.setCells({pts[7], pts[9]}, CellState::kUnknown, false);
    }
    ASSERT_TRUE(sameTree(maps.fast, maps.reference)) << "after scan " << scan;
  }
  EXPECT_TRUE(sameTree(maps.fast, maps.reference, /*compare_files=*/true));
}

// updateInner() refreshes only the ancestors of the voxels written since the last refresh; the
// result must be OctoMap's whole-tree pass on the same leaves, node for node. Checked after runs
// of scans, footprints and forced cells without refresh, as the exploration loop writes.
TEST(OccupancyMapInnerTest, IncrementalRefreshEqualsTheWholeTreePass) {
  OccupancyMap map{MapConfig()};
  const std::vector<sensor::Scan>& scans = railingRoomScans();
  const auto checkAgainstWholePass = [&map](const char* when, std::size_t i) {
    map.updateInner();
    EXPECT_FALSE(map.innerPending());
    octomap::OcTree whole(*map.octree());
    whole.updateInnerOccupancy();
    std::string path;
    ASSERT_NE(map.octree()->getRoot(), nullptr);
    EXPECT_TRUE(sameSubtree(*map.octree(), map.octree()->getRoot(), whole, whole.getRoot(), path))
        << when << " " << i;
  };
  for (std::size_t i = 0; i < scans.size(); ++i) {
    map.insertScan(scans[i].points, scans[i].origin, /*update_inner=*/false);
    insertRobotFootprint(map, RobotConfig(), scans[i].origin, /*update_inner=*/false);
    EXPECT_TRUE(map.innerPending());
    if (i % 5 == 2) {
      const Vec3 o = scans[i].origin;
      map.setCells({o + Vec3(1.0, 0.0, 0.0), o + Vec3(0.0, 2.0, 0.3)}, CellState::kOccupied, false);
      map.setCells({o + Vec3(2.0, 1.0, 0.0)}, CellState::kUnknown, false);
    }
    if (i % 3 == 1) checkAgainstWholePass("after scan", i);
  }
  // After an external write the whole-tree pass is the fallback.
  map.octree()->setNodeValue(octomap::point3d(4.05F, 6.05F, 0.75F), 3.0F, /*lazy_eval=*/true);
  map.invalidateCache();
  EXPECT_TRUE(map.innerPending());
  checkAgainstWholePass("after an external write", 0);
}

TEST(OccupancyMapFastInsertTest, CopiesAndExternalWritesStayExact) {
  MapPair maps{MapConfig()};
  const std::vector<Vec3> ray = {Vec3(3.15, 0.15, 0.75)};
  const Vec3 origin(0.15, 0.15, 0.75);
  for (int i = 0; i < 6; ++i) maps.insertScan(ray, origin, true);  // clamps the ray's voxels
  // A copy shares the tree and the remembered voxels, so writes through it are seen.
  OccupancyMap copy = maps.fast;
  copy.setCells({Vec3(1.5, 0.15, 0.75)}, CellState::kOccupied);
  maps.reference.setCells({Vec3(1.5, 0.15, 0.75)}, CellState::kOccupied);
  maps.insertScan(ray, origin, true);
  EXPECT_TRUE(sameTree(maps.fast, maps.reference));
  // A value-only write to octree() needs invalidateCache().
  for (OccupancyMap* m : {&maps.fast, &maps.reference}) {
    m->octree()->setNodeValue(octomap::point3d(2.1F, 0.15F, 0.75F), 0.0F, true);
    m->invalidateCache();
  }
  maps.insertScan(ray, origin, true);
  EXPECT_TRUE(sameTree(maps.fast, maps.reference));
  // A write to octree() that changes the node count is detected even without the call.
  for (OccupancyMap* m : {&maps.fast, &maps.reference}) {
    m->octree()->deleteNode(octomap::point3d(2.4F, 0.15F, 0.75F));
  }
  maps.insertScan(ray, origin, true);
  EXPECT_TRUE(sameTree(maps.fast, maps.reference));
}

}  // namespace
}  // namespace gg::map
