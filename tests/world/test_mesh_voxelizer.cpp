#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/world/dense_grid.h"
#include "gg/world/mesh_voxelizer.h"

namespace gg::world {
namespace {

using Fill = MeshVoxelizerConfig::Fill;

// Axis-aligned cube [lo, hi]^3 as 8 vertices and 12 outward-facing triangles.
TriangleMesh cube(double lo, double hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) != 0 ? hi : lo, (i & 2) != 0 ? hi : lo, (i & 4) != 0 ? hi : lo);
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

// Regular octahedron |x - c| + |y - c| + |z - c| <= r with 8 triangles.
TriangleMesh octahedron(const Eigen::Vector3d& c, double r) {
  TriangleMesh m;
  m.vertices = {c + Eigen::Vector3d(r, 0, 0), c - Eigen::Vector3d(r, 0, 0),
                c + Eigen::Vector3d(0, r, 0), c - Eigen::Vector3d(0, r, 0),
                c + Eigen::Vector3d(0, 0, r), c - Eigen::Vector3d(0, 0, r)};
  for (int sx = 0; sx < 2; ++sx) {
    for (int sy = 0; sy < 2; ++sy) {
      for (int sz = 0; sz < 2; ++sz) m.triangles.emplace_back(sx, 2 + sy, 4 + sz);
    }
  }
  return m;
}

MeshVoxelizerConfig config(Fill fill, double padding = 0.3) {
  MeshVoxelizerConfig c;
  c.resolution = 0.1;
  c.fill = fill;
  c.padding_m = padding;
  return c;
}

// True when the global index g of the grid cell at local index l lies in [lo, hi] on every axis.
bool globalIn(const DenseGrid& grid, const Index3& l, int lo, int hi) {
  const Index3 g = grid.origin() + l;
  return (g.array() >= lo).all() && (g.array() <= hi).all();
}

// A temporary directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
            ("gg_mesh_voxelizer_" + std::string(info->name()) + "_" + std::to_string(stamp));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

// The cube [0.05, 1.05]^3 at 0.1 m: its faces lie on the planes of cell centres, half a cell from
// every cell boundary, so each face overlaps exactly one layer of cells with no rounding doubt.
// The cube then touches the 11 x 11 x 11 cells of global index 0..10; the surface cells are that
// block minus its 9 x 9 x 9 interior: 1331 - 729 = 602.
TEST(MeshVoxelizer, UnitCubeSurfaceHasExactCount) {
  const TriangleMesh m = cube(0.05, 1.05);
  const DenseGrid grid = voxelizeMesh(m.vertices, m.triangles, config(Fill::kSurface));
  EXPECT_EQ(grid.count(CellState::kOccupied), 602u);
  EXPECT_EQ(grid.count(CellState::kOccupied) + grid.count(CellState::kFree), grid.size());
  for (int z = 0; z < grid.dims().z(); ++z) {
    for (int y = 0; y < grid.dims().y(); ++y) {
      for (int x = 0; x < grid.dims().x(); ++x) {
        const Index3 l(x, y, z);
        const bool shell = globalIn(grid, l, 0, 10) && !globalIn(grid, l, 1, 9);
        EXPECT_EQ(grid.at(l) == CellState::kOccupied, shell) << l.transpose();
      }
    }
  }
  // The grid covers the cube plus 0.3 m of padding on every side.
  const Aabb b = grid.bounds();
  EXPECT_LE(b.min.maxCoeff(), 0.05 - 0.3 + 1e-9);
  EXPECT_GE(b.max.minCoeff(), 1.05 + 0.3 - 1e-9);
  EXPECT_LT(b.max.maxCoeff(), 1.05 + 0.3 + 0.1 + 1e-9);
}

// Solid fill adds the 9 x 9 x 9 = 729 interior cells: all 1331 cells of the block are occupied.
// The +z rays of the columns at x or y = 0.05 run exactly along the cube's faces and those at
// x = y run along the diagonals of the top and bottom faces, so this also exercises the robust
// crossing count: a wrong parity would fill cells above or below the cube.
TEST(MeshVoxelizer, UnitCubeSolidHasExactCount) {
  const TriangleMesh m = cube(0.05, 1.05);
  const DenseGrid grid = voxelizeMesh(m.vertices, m.triangles, config(Fill::kSolid));
  EXPECT_EQ(grid.count(CellState::kOccupied), 1331u);
  for (int z = 0; z < grid.dims().z(); ++z) {
    for (int y = 0; y < grid.dims().y(); ++y) {
      for (int x = 0; x < grid.dims().x(); ++x) {
        const Index3 l(x, y, z);
        EXPECT_EQ(grid.at(l) == CellState::kOccupied, globalIn(grid, l, 0, 10)) << l.transpose();
      }
    }
  }
}

// The cube [0.02, 0.98]^3 lies strictly inside cells 0..9 on every axis: the surface is the
// 10^3 - 8^3 = 488 shell and the solid all 1000 cells.
TEST(MeshVoxelizer, CubeInsideCellsSurfaceAndSolid) {
  const TriangleMesh m = cube(0.02, 0.98);
  EXPECT_EQ(
      voxelizeMesh(m.vertices, m.triangles, config(Fill::kSurface)).count(CellState::kOccupied),
      488u);
  EXPECT_EQ(voxelizeMesh(m.vertices, m.triangles, config(Fill::kSolid)).count(CellState::kOccupied),
            1000u);
}

// An octahedron whose vertices sit on cell centres and whose edges project onto column centre
// lines: solid = surface plus exactly the cells whose centre is strictly inside.
TEST(MeshVoxelizer, OctahedronSolidMatchesAnalyticInside) {
  const Eigen::Vector3d c(0.55, 0.55, 0.55);
  const double r = 0.4;
  const TriangleMesh m = octahedron(c, r);
  const DenseGrid surface = voxelizeMesh(m.vertices, m.triangles, config(Fill::kSurface));
  const DenseGrid solid = voxelizeMesh(m.vertices, m.triangles, config(Fill::kSolid));
  ASSERT_EQ(surface.dims(), solid.dims());
  ASSERT_EQ(surface.origin(), solid.origin());
  std::size_t inside = 0;
  for (int z = 0; z < solid.dims().z(); ++z) {
    for (int y = 0; y < solid.dims().y(); ++y) {
      for (int x = 0; x < solid.dims().x(); ++x) {
        const Index3 l(x, y, z);
        const double d = (solid.cellCenter(l) - c).lpNorm<1>();
        const bool on_surface = surface.at(l) == CellState::kOccupied;
        if (std::abs(d - r) < 1e-9) {
          EXPECT_TRUE(on_surface) << l.transpose();
          continue;
        }
        inside += d < r ? 1 : 0;
        EXPECT_EQ(solid.at(l) == CellState::kOccupied, on_surface || d < r) << l.transpose();
      }
    }
  }
  // Centres strictly inside: L1 distance of 0, 1, 2 or 3 cells from the centre (1 + 6 + 18 + 38).
  EXPECT_EQ(inside, 63u);
  EXPECT_GT(solid.count(CellState::kOccupied), surface.count(CellState::kOccupied));
}

// A right triangle in the plane z = 0.05 (centre plane of the cell layer z = 0) with legs from
// 0.05 to 0.87 and hypotenuse x + y = 0.92. Cell (i, j), 0 <= i, j <= 8, overlaps it when its
// lowest point max(0.1 i, 0.05) + max(0.1 j, 0.05) is <= 0.92: (0, j) for j = 0..8 (9 cells),
// (i, 0) for i = 1..8 (8 cells) and i, j >= 1 with i + j <= 9 (8 + 7 + ... + 1 = 36 cells): 53.
TEST(MeshVoxelizer, SingleTriangleExactCells) {
  const std::vector<Eigen::Vector3d> v = {
      {0.05, 0.05, 0.05}, {0.87, 0.05, 0.05}, {0.05, 0.87, 0.05}};
  const std::vector<Eigen::Vector3i> t = {{0, 1, 2}};
  for (const double padding : {0.3, 0.0}) {
    const DenseGrid grid = voxelizeMesh(v, t, config(Fill::kSurface, padding));
    EXPECT_EQ(grid.count(CellState::kOccupied), 53u) << "padding " << padding;
    for (int z = 0; z < grid.dims().z(); ++z) {
      for (int y = 0; y < grid.dims().y(); ++y) {
        for (int x = 0; x < grid.dims().x(); ++x) {
          const Index3 l(x, y, z);
          if (grid.at(l) != CellState::kOccupied) continue;
          const Index3 g = grid.origin() + l;
          EXPECT_EQ(g.z(), 0);
          EXPECT_TRUE(g.x() >= 0 && g.y() >= 0 && g.x() <= 8 && g.y() <= 8);
          EXPECT_TRUE(g.x() == 0 || g.y() == 0 || g.x() + g.y() <= 9) << g.transpose();
        }
      }
    }
  }
  // Without padding the flat triangle still gets a grid, one cell thick.
  EXPECT_EQ(voxelizeMesh(v, t, config(Fill::kSurface, 0.0)).dims().z(), 1);
}

// A triangle crossing a cell diagonally near a corner: its bounding box overlaps cell (1, 1, 0)
// but the triangle does not, and only the exact test tells.
TEST(MeshVoxelizer, BoundingBoxOverlapAloneDoesNotMarkCell) {
  const std::vector<Eigen::Vector3d> v = {
      {0.05, 0.05, 0.05}, {0.14, 0.05, 0.05}, {0.05, 0.14, 0.05}};
  const std::vector<Eigen::Vector3i> t = {{0, 1, 2}};
  const DenseGrid grid = voxelizeMesh(v, t, config(Fill::kSurface));
  const Index3 origin = grid.origin();
  EXPECT_EQ(grid.at(Index3(0, 0, 0) - origin), CellState::kOccupied);
  EXPECT_EQ(grid.at(Index3(1, 0, 0) - origin), CellState::kOccupied);
  EXPECT_EQ(grid.at(Index3(0, 1, 0) - origin), CellState::kOccupied);
  EXPECT_EQ(grid.at(Index3(1, 1, 0) - origin), CellState::kFree);
  EXPECT_EQ(grid.count(CellState::kOccupied), 3u);
}

// Random triangles: every cell containing a point of the triangle is occupied (checked by dense
// sampling), and no occupied cell lies outside the cells touched by the triangle's bounding box.
TEST(MeshVoxelizer, RandomTrianglesCoverAllSampledPoints) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coord(-0.5, 0.5);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<Eigen::Vector3d> v = {{coord(rng), coord(rng), coord(rng)},
                                            {coord(rng), coord(rng), coord(rng)},
                                            {coord(rng), coord(rng), coord(rng)}};
    const DenseGrid grid = voxelizeMesh(v, {{0, 1, 2}}, config(Fill::kSurface));
    const int n = 200;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const double a = static_cast<double>(i) / n;
        const double b = static_cast<double>(j) / n;
        const Eigen::Vector3d p = v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]);
        const auto l = grid.localIndex(p);
        ASSERT_TRUE(l.has_value());
        ASSERT_EQ(grid.at(*l), CellState::kOccupied) << "trial " << trial << " p " << p.transpose();
      }
    }
    const Eigen::Vector3d lo = v[0].cwiseMin(v[1]).cwiseMin(v[2]);
    const Eigen::Vector3d hi = v[0].cwiseMax(v[1]).cwiseMax(v[2]);
    for (int z = 0; z < grid.dims().z(); ++z) {
      for (int y = 0; y < grid.dims().y(); ++y) {
        for (int x = 0; x < grid.dims().x(); ++x) {
          const Index3 l(x, y, z);
          if (grid.at(l) != CellState::kOccupied) continue;
          const Eigen::Vector3d cmin = grid.cellMin(l);
          const Eigen::Vector3d cmax = cmin.array() + grid.resolution();
          ASSERT_TRUE((cmax.array() >= lo.array()).all() && (cmin.array() <= hi.array()).all())
              << "trial " << trial << " cell " << l.transpose();
        }
      }
    }
  }
}

TEST(MeshVoxelizer, NoTrianglesThrowsConfigError) {
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  try {
    voxelizeMesh(v, {}, MeshVoxelizerConfig{});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos) << e.what();
  }
}

TEST(MeshVoxelizer, IndexOutOfRangeThrowsConfigError) {
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  try {
    voxelizeMesh(v, {{0, 1, 3}}, MeshVoxelizerConfig{});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
  EXPECT_THROW(voxelizeMesh(v, {{0, -1, 2}}, MeshVoxelizerConfig{}), ConfigError);
}

TEST(MeshVoxelizer, NonFiniteVertexThrowsConfigError) {
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, std::nan("")}, {0, 1, 0}};
  try {
    voxelizeMesh(v, {{0, 1, 2}}, MeshVoxelizerConfig{});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 1 is not finite"), std::string::npos) << e.what();
  }
}

TEST(MeshVoxelizer, InvalidConfigThrowsConfigError) {
  MeshVoxelizerConfig c;
  EXPECT_NO_THROW(c.validate());
  c.resolution = 0.0;
  c.padding_m = -1.0;
  try {
    c.validate();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mesh.resolution"), std::string::npos) << what;
    EXPECT_NE(what.find("mesh.padding_m"), std::string::npos) << what;
  }
  const TriangleMesh m = cube(0.05, 1.05);
  EXPECT_THROW(voxelizeMesh(m.vertices, m.triangles, c), ConfigError);
}

TEST(MeshVoxelizerFile, MissingFileThrowsInputErrorNamingPath) {
  const TempDir dir;
  const std::string path = dir.file("does_not_exist.stl");
  try {
    voxelizeMeshFile(path, MeshVoxelizerConfig{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(MeshVoxelizerFile, GarbageFileThrowsInputError) {
  const TempDir dir;
  for (const char* name : {"garbage.stl", "garbage.obj", "garbage.ply"}) {
    const std::string path = dir.write(name, "this is not a mesh \x01\x02\x03 at all\n");
    try {
      voxelizeMeshFile(path, MeshVoxelizerConfig{});
      FAIL() << "expected InputError for " << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  // Assimp's own reason is part of the message.
  const std::string stl = dir.file("garbage.stl");
  try {
    voxelizeMeshFile(stl, MeshVoxelizerConfig{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("assimp cannot read it: "), std::string::npos) << e.what();
  }
}

TEST(MeshVoxelizerFile, FileWithoutTrianglesThrowsInputError) {
  const TempDir dir;
  const std::string path = dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  try {
    voxelizeMeshFile(path, MeshVoxelizerConfig{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("contains no triangles"), std::string::npos) << what;
  }
}

std::string asciiStl(const TriangleMesh& m) {
  std::string s = "solid test\n";
  for (const Eigen::Vector3i& t : m.triangles) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = m.vertices[t[k]];
      s += "      vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
           std::to_string(p.z()) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid test\n";
}

// The cube of UnitCubeSurfaceHasExactCount, written as ASCII STL, gives the same cells.
TEST(MeshVoxelizerFile, AsciiStlLoadsAndVoxelizes) {
  const TempDir dir;
  const std::string path = dir.write("cube.stl", asciiStl(cube(0.05, 1.05)));
  const TriangleMesh loaded = loadTriangleMesh(path);
  EXPECT_EQ(loaded.triangles.size(), 12u);
  EXPECT_EQ(voxelizeMeshFile(path, config(Fill::kSurface)).count(CellState::kOccupied), 602u);
  EXPECT_EQ(voxelizeMeshFile(path, config(Fill::kSolid)).count(CellState::kOccupied), 1331u);
}

// OBJ quads are triangulated by Assimp.
TEST(MeshVoxelizerFile, ObjQuadsAreTriangulated) {
  const TempDir dir;
  const std::string path = dir.write(
      "quad.obj",
      "v 0.05 0.05 0.05\nv 0.95 0.05 0.05\nv 0.95 0.95 0.05\nv 0.05 0.95 0.05\nf 1 2 3 4\n");
  const TriangleMesh loaded = loadTriangleMesh(path);
  EXPECT_EQ(loaded.triangles.size(), 2u);
  EXPECT_EQ(voxelizeMeshFile(path, config(Fill::kSurface)).count(CellState::kOccupied), 100u);
}

// Node transforms are applied: a COLLADA scene places one triangle under a node translated by
// (10, 20, 30).
TEST(MeshVoxelizerFile, NodeTransformsAreApplied) {
  const TempDir dir;
  const std::string path = dir.write("moved.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1">
          <input semantic="VERTEX" source="#tri-vtx" offset="0"/>
          <p>0 1 2</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="parent" name="parent">
        <translate>10 0 0</translate>
        <node id="child" name="child">
          <translate>0 20 30</translate>
          <instance_geometry url="#tri"/>
        </node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const TriangleMesh loaded = loadTriangleMesh(path);
  ASSERT_EQ(loaded.triangles.size(), 1u);
  Eigen::Vector3d lo = loaded.vertices[loaded.triangles[0][0]];
  Eigen::Vector3d hi = lo;
  for (int k = 0; k < 3; ++k) {
    lo = lo.cwiseMin(loaded.vertices[loaded.triangles[0][k]]);
    hi = hi.cwiseMax(loaded.vertices[loaded.triangles[0][k]]);
  }
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(10, 20, 30), 1e-9)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(11, 21, 30), 1e-9)) << hi.transpose();
}

// The apartment mesh of the shared data folder (396 triangles, about 14.5 x 14.5 x 2.9 m).
TEST(MeshVoxelizerFile, SharedMeshFlatLoads) {
#ifndef GG_SHARED_DATA_DIR
  GTEST_SKIP() << "GG_SHARED_DATA_DIR is not defined";
#else
  const std::string path = std::string(GG_SHARED_DATA_DIR) + "/meshFlat.stl";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not available";
  const TriangleMesh mesh = loadTriangleMesh(path);
  EXPECT_EQ(mesh.triangles.size(), 396u);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertices[t[k]]);
      hi = hi.cwiseMax(mesh.vertices[t[k]]);
    }
  }
  const Eigen::Vector3d extent = hi - lo;
  EXPECT_NEAR(extent.x(), 14.5, 0.1);
  EXPECT_NEAR(extent.y(), 14.5, 0.1);
  EXPECT_NEAR(extent.z(), 2.9, 0.1);

  const MeshVoxelizerConfig c = config(Fill::kSurface);
  const DenseGrid grid = voxelizeMeshFile(path, c);
  EXPECT_GT(grid.count(CellState::kOccupied), 0u);
  EXPECT_GT(grid.count(CellState::kFree), grid.count(CellState::kOccupied));
  const Aabb b = grid.bounds();
  EXPECT_TRUE((b.min.array() <= (lo.array() - c.padding_m + 1e-9)).all()) << b.min.transpose();
  EXPECT_TRUE((b.max.array() >= (hi.array() + c.padding_m - 1e-9)).all()) << b.max.transpose();
  const Eigen::Vector3d size = b.max - b.min;
  EXPECT_NEAR(size.x(), 14.5 + 2 * c.padding_m, 2 * c.resolution + 0.1);
  EXPECT_NEAR(size.y(), 14.5 + 2 * c.padding_m, 2 * c.resolution + 0.1);
  EXPECT_NEAR(size.z(), 2.9 + 2 * c.padding_m, 2 * c.resolution + 0.1);
  // Occupied cells span the mesh itself.
  Index3 omin = grid.dims();
  Index3 omax = Index3::Constant(-1);
  for (int z = 0; z < grid.dims().z(); ++z) {
    for (int y = 0; y < grid.dims().y(); ++y) {
      for (int x = 0; x < grid.dims().x(); ++x) {
        if (grid.at(Index3(x, y, z)) != CellState::kOccupied) continue;
        omin = omin.cwiseMin(Index3(x, y, z));
        omax = omax.cwiseMax(Index3(x, y, z));
      }
    }
  }
  const Eigen::Vector3d occupied_extent = (omax - omin + Index3::Ones()).cast<double>() * 0.1;
  EXPECT_NEAR(occupied_extent.x(), extent.x(), 0.25);
  EXPECT_NEAR(occupied_extent.y(), extent.y(), 0.25);
  EXPECT_NEAR(occupied_extent.z(), extent.z(), 0.25);
#endif
}

}  // namespace
}  // namespace gg::world
