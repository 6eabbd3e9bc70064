#include "gg/world/mesh_voxelizer.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "gg/common/config_checks.h"
#include "gg/common/error.h"

namespace gg::world {

namespace {

using Vec2d = Eigen::Vector2d;

// The +z rays of the solid fill start a tiny, fixed distance away from the cell centre. Meshes
// from CAD tools often have vertices and axis-aligned edges exactly at cell centres; the offset
// (an irrational-looking fraction of a cell, different in x and y) moves the rays off such
// structures so that they almost never hit an edge or vertex exactly. The exact-hit tie rule in
// pointInProjectedTriangle() handles the remaining cases consistently.
constexpr double kRayOffsetX = 1.0e-6 * 0.7548776662466927;
constexpr double kRayOffsetY = 1.0e-6 * 0.5698402909980532;

// Coordinates are converted to int cell indices; keeping them well below INT_MAX cells avoids
// undefined behaviour in the conversion for absurd inputs.
constexpr double kMaxCellCoordinate = 1.0e9;

std::string formatVector(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

// True when the projections of the triangle (a, b, c) and of the box of half-size `half`
// centred at the origin onto `axis` are disjoint. The box is closed, so touching intervals do
// not separate. A zero axis (from parallel edges) never separates, which is what the
// separating-axis theorem needs: such an axis carries no information.
bool separatedOnAxis(const Eigen::Vector3d& axis, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& half) {
  const double pa = axis.dot(a);
  const double pb = axis.dot(b);
  const double pc = axis.dot(c);
  const double radius =
      half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()) + half.z() * std::abs(axis.z());
  return std::min({pa, pb, pc}) > radius || std::max({pa, pb, pc}) < -radius;
}

// Exact overlap test of a triangle with a closed axis-aligned box, by the separating-axis
// theorem. Two convex polyhedra are disjoint exactly when some axis separates them, and for a
// triangle and a box the candidates are the three box face normals, the triangle normal and the
// nine cross products of a triangle edge with a box edge direction. Degenerate triangles
// (segments or points) are handled too: their normal and some cross products vanish, and the
// remaining axes are exactly the candidates for a segment or point against a box.
bool triangleOverlapsBox(const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                         const Eigen::Vector3d& v2, const Eigen::Vector3d& box_center,
                         const Eigen::Vector3d& half) {
  // Working relative to the box centre keeps the numbers small and the box symmetric.
  const Eigen::Vector3d a = v0 - box_center;
  const Eigen::Vector3d b = v1 - box_center;
  const Eigen::Vector3d c = v2 - box_center;

  // Box face normals: this is the bounding-box test.
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({a[k], b[k], c[k]});
    const double hi = std::max({a[k], b[k], c[k]});
    if (lo > half[k] || hi < -half[k]) return false;
  }

  const Eigen::Vector3d edges[3] = {b - a, c - b, a - c};

  // Triangle normal: the plane of the triangle may pass beside the box.
  if (separatedOnAxis(edges[0].cross(edges[1]), a, b, c, half)) return false;

  // Edge-edge axes: these catch the cases where the box sits beside an edge of the triangle
  // although it overlaps both the triangle's bounding box and its plane.
  for (const Eigen::Vector3d& e : edges) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d axis = Eigen::Vector3d(Eigen::Vector3d::Unit(k)).cross(e);
      if (separatedOnAxis(axis, a, b, c, half)) return false;
    }
  }
  return true;
}

// Edge function of the directed edge p -> q at point x: positive when x is left of the edge.
// The value is always computed from the lexicographically smaller endpoint, so two triangles
// sharing an edge get bit-identical magnitudes with opposite signs. Without this, rounding could
// put a point on a shared edge inside both triangles or inside neither, which would flip the
// parity of the whole column.
double edgeFunction(const Vec2d& p, const Vec2d& q, const Vec2d& x) {
  const bool p_first = p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  const Vec2d& s = p_first ? p : q;
  const Vec2d& t = p_first ? q : p;
  const double w = (t.x() - s.x()) * (x.y() - s.y()) - (t.y() - s.y()) * (x.x() - s.x());
  return p_first ? w : -w;
}

// Whether a point exactly on the directed edge p -> q of a counter-clockwise triangle belongs to
// the triangle. The rule equals moving the point by an infinitesimal (e, e^2) with e > 0, so for
// every point exactly one triangle of a consistent partition of the plane claims it, including
// points on shared vertices.
bool edgeOwnsBoundary(const Vec2d& p, const Vec2d& q) {
  const Vec2d d = q - p;
  return d.y() < 0.0 || (d.y() == 0.0 && d.x() > 0.0);
}

// Projects the triangle onto the xy plane and, when the vertical line through `x` crosses it,
// returns the z of the crossing. Triangles with a vertical (zero-area) projection are never
// crossed: a vertical ray that grazes a wall does not change the inside/outside parity.
bool verticalCrossing(const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                      const Eigen::Vector3d& v2, const Vec2d& x, double* z) {
  Vec2d p[3] = {v0.head<2>(), v1.head<2>(), v2.head<2>()};
  double pz[3] = {v0.z(), v1.z(), v2.z()};
  const double area2 = edgeFunction(p[0], p[1], p[2]);
  if (area2 == 0.0 || !std::isfinite(area2)) return false;
  if (area2 < 0.0) {
    // Make the projected triangle counter-clockwise so that "inside" means all edge functions
    // are positive.
    std::swap(p[1], p[2]);
    std::swap(pz[1], pz[2]);
  }
  double w[3];  // w[i] belongs to the edge opposite vertex i.
  for (int i = 0; i < 3; ++i) {
    const Vec2d& from = p[(i + 1) % 3];
    const Vec2d& to = p[(i + 2) % 3];
    w[i] = edgeFunction(from, to, x);
    if (w[i] < 0.0 || (w[i] == 0.0 && !edgeOwnsBoundary(from, to))) return false;
  }
  const double sum = w[0] + w[1] + w[2];
  const double zmin = std::min({pz[0], pz[1], pz[2]});
  const double zmax = std::max({pz[0], pz[1], pz[2]});
  // Barycentric interpolation of the plane height; clamped because rounding may push it a hair
  // outside the triangle's own z range.
  const double zi =
      sum > 0.0 ? (w[0] * pz[0] + w[1] * pz[1] + w[2] * pz[2]) / sum : (pz[0] + pz[1] + pz[2]) / 3;
  *z = std::clamp(zi, zmin, zmax);
  return true;
}

// Inclusive local index range of the cells that may touch the box [lo, hi], clamped to the grid.
// It reaches one cell further on each side than the cells containing lo and hi, because a
// triangle lying exactly on a cell face also touches the neighbouring cell; the exact test then
// decides.
void cellRange(const DenseGrid& grid, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
               Index3* first, Index3* last) {
  const Index3 dims_max = grid.dims() - Index3::Ones();
  *first = (grid.globalIndex(lo) - grid.origin() - Index3::Ones()).cwiseMax(Index3::Zero());
  *last = (grid.globalIndex(hi) - grid.origin() + Index3::Ones()).cwiseMin(dims_max);
}

void checkInput(const std::vector<Eigen::Vector3d>& vertices,
                const std::vector<Eigen::Vector3i>& triangles) {
  if (triangles.empty()) throw ConfigError("mesh: no triangles to voxelize");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      throw ConfigError("mesh: vertex " + std::to_string(i) + " is not finite " +
                        formatVector(vertices[i]));
    }
  }
  const auto n = static_cast<long long>(vertices.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const long long idx = triangles[t][k];
      if (idx < 0 || idx >= n) {
        throw ConfigError("mesh: triangle " + std::to_string(t) + " has vertex index " +
                          std::to_string(idx) + " out of range [0, " + std::to_string(n) + ")");
      }
    }
  }
}

// Marks the cells whose centre is inside the closed mesh. For each column of cells, the +z ray
// through the (slightly offset) column centre is intersected with every triangle whose
// projection covers it; a cell centre is inside when an odd number of crossings lies above it.
// Each triangle visits only the columns under its own bounding box.
void fillSolid(const std::vector<Eigen::Vector3d>& vertices,
               const std::vector<Eigen::Vector3i>& triangles, DenseGrid* grid) {
  const Index3& dims = grid->dims();
  const double res = grid->resolution();
  const Vec2d offset(kRayOffsetX * res, kRayOffsetY * res);
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(dims.x()) * dims.y());

  for (const Eigen::Vector3i& tri : triangles) {
    const Eigen::Vector3d& v0 = vertices[tri[0]];
    const Eigen::Vector3d& v1 = vertices[tri[1]];
    const Eigen::Vector3d& v2 = vertices[tri[2]];
    Index3 first;
    Index3 last;
    cellRange(*grid, v0.cwiseMin(v1).cwiseMin(v2), v0.cwiseMax(v1).cwiseMax(v2), &first, &last);
    for (int y = first.y(); y <= last.y(); ++y) {
      for (int x = first.x(); x <= last.x(); ++x) {
        const Vec2d ray = grid->cellCenter(Index3(x, y, 0)).head<2>() + offset;
        double z = 0.0;
        if (verticalCrossing(v0, v1, v2, ray, &z)) {
          crossings[static_cast<std::size_t>(y) * dims.x() + x].push_back(z);
        }
      }
    }
  }

  for (int y = 0; y < dims.y(); ++y) {
    for (int x = 0; x < dims.x(); ++x) {
      std::vector<double>& zs = crossings[static_cast<std::size_t>(y) * dims.x() + x];
      if (zs.empty()) continue;
      std::sort(zs.begin(), zs.end());
      std::size_t below = 0;  // Crossings at or below the current cell centre.
      for (int z = 0; z < dims.z(); ++z) {
        const Index3 cell(x, y, z);
        const double zc = grid->cellCenter(cell).z();
        while (below < zs.size() && zs[below] <= zc) ++below;
        if ((zs.size() - below) % 2 == 1) grid->set(cell, CellState::kOccupied);
      }
    }
  }
}

}  // namespace

void MeshVoxelizerConfig::validate() const {
  ConfigChecker check("mesh");
  check.positive("resolution", resolution);
  check.nonNegative("padding_m", padding_m);
  check.require(fill == Fill::kSurface || fill == Fill::kSolid, "fill must be surface or solid");
  check.throwIfAny();
}

DenseGrid voxelizeMesh(const std::vector<Eigen::Vector3d>& vertices,
                       const std::vector<Eigen::Vector3i>& triangles,
                       const MeshVoxelizerConfig& config) {
  config.validate();
  checkInput(vertices, triangles);

  // Only referenced vertices define the extent, so stray unused vertices do not inflate the grid.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3i& tri : triangles) {
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(vertices[tri[k]]);
      hi = hi.cwiseMax(vertices[tri[k]]);
    }
  }
  lo.array() -= config.padding_m;
  hi.array() += config.padding_m;
  // A flat mesh without padding has zero extent on one axis; DenseGrid needs max > min, and one
  // layer of cells is what such a mesh occupies.
  for (int k = 0; k < 3; ++k) {
    if (!(hi[k] > lo[k])) hi[k] = lo[k] + 1e-3 * config.resolution;
  }
  const double largest = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  if (largest / config.resolution > kMaxCellCoordinate) {
    std::ostringstream os;
    os << "mesh: coordinates up to " << largest << " m are too large for resolution "
       << config.resolution << " m";
    throw ConfigError(os.str());
  }

  DenseGrid grid(config.resolution, lo, hi, CellState::kFree);
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * config.resolution);

  for (const Eigen::Vector3i& tri : triangles) {
    const Eigen::Vector3d& v0 = vertices[tri[0]];
    const Eigen::Vector3d& v1 = vertices[tri[1]];
    const Eigen::Vector3d& v2 = vertices[tri[2]];
    Index3 first;
    Index3 last;
    cellRange(grid, v0.cwiseMin(v1).cwiseMin(v2), v0.cwiseMax(v1).cwiseMax(v2), &first, &last);
    for (int z = first.z(); z <= last.z(); ++z) {
      for (int y = first.y(); y <= last.y(); ++y) {
        for (int x = first.x(); x <= last.x(); ++x) {
          const Index3 cell(x, y, z);
          if (grid.at(cell) == CellState::kOccupied) continue;
          if (triangleOverlapsBox(v0, v1, v2, grid.cellCenter(cell), half)) {
            grid.set(cell, CellState::kOccupied);
          }
        }
      }
    }
  }

  if (config.fill == MeshVoxelizerConfig::Fill::kSolid) fillSolid(vertices, triangles, &grid);
  return grid;
}

TriangleMesh loadTriangleMesh(const std::string& path) {
  const std::string where = "mesh file '" + path + "': ";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(where + "does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(where + "is not a regular file");
  }

  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 ||
      scene->mRootNode == nullptr) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "the scene is incomplete";
    throw InputError(where + "assimp cannot read it: " + reason);
  }

  TriangleMesh mesh;
  // Walk the node hierarchy with an explicit stack (deep hierarchies must not overflow the call
  // stack). A mesh referenced by several nodes is instanced once per node, each time with the
  // node's accumulated transform.
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack;
  stack.emplace_back(scene->mRootNode, scene->mRootNode->mTransformation);
  while (!stack.empty()) {
    const auto [node, transform] = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < node->mNumChildren; ++i) {
      const aiNode* child = node->mChildren[i];
      stack.emplace_back(child, transform * child->mTransformation);
    }
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene->mNumMeshes) {
        throw InputError(where + "a node references missing mesh " +
                         std::to_string(node->mMeshes[m]));
      }
      const aiMesh* ai_mesh = scene->mMeshes[node->mMeshes[m]];
      const std::size_t base = mesh.vertices.size();
      if (base + ai_mesh->mNumVertices > static_cast<std::size_t>(INT_MAX)) {
        throw InputError(where + "has too many vertices");
      }
      for (unsigned v = 0; v < ai_mesh->mNumVertices; ++v) {
        const aiVector3D p = transform * ai_mesh->mVertices[v];
        const Eigen::Vector3d q(p.x, p.y, p.z);
        if (!q.allFinite()) {
          throw InputError(where + "vertex " + std::to_string(v) + " of mesh " +
                           std::to_string(node->mMeshes[m]) + " is not finite");
        }
        mesh.vertices.push_back(q);
      }
      for (unsigned f = 0; f < ai_mesh->mNumFaces; ++f) {
        const aiFace& face = ai_mesh->mFaces[f];
        // After aiProcess_Triangulate, faces with other index counts are points or lines, which
        // have no surface to voxelize.
        if (face.mNumIndices != 3) continue;
        Eigen::Vector3i tri;
        for (int k = 0; k < 3; ++k) {
          if (face.mIndices[k] >= ai_mesh->mNumVertices) {
            throw InputError(where + "face " + std::to_string(f) + " has an index out of range");
          }
          tri[k] = static_cast<int>(base + face.mIndices[k]);
        }
        mesh.triangles.push_back(tri);
      }
    }
  }
  if (mesh.triangles.empty()) throw InputError(where + "contains no triangles");
  return mesh;
}

DenseGrid voxelizeMeshFile(const std::string& path, const MeshVoxelizerConfig& config) {
  // Validating first reports a bad config without paying for the file load.
  config.validate();
  const TriangleMesh mesh = loadTriangleMesh(path);
  return voxelizeMesh(mesh.vertices, mesh.triangles, config);
}

}  // namespace gg::world
