#ifndef GG_WORLD_MESH_VOXELIZER_H_
#define GG_WORLD_MESH_VOXELIZER_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gg/world/dense_grid.h"

namespace gg::world {

/// Settings of the triangle-mesh voxelizer.
struct MeshVoxelizerConfig {
  /// Edge length of a cell in metres.
  double resolution = 0.1;
  /// What becomes occupied: only the cells the triangles overlap (kSurface), or in addition every
  /// cell whose centre lies inside the closed mesh (kSolid).
  enum class Fill { kSurface, kSolid } fill = Fill::kSurface;
  /// Free margin in metres added around the mesh bounding box on every side, so that a sensor or
  /// planner can move around the outside of the object.
  double padding_m = 0.3;

  /// @throws ConfigError (context "mesh") when the resolution is not a positive finite number or
  /// the padding is negative or not finite.
  void validate() const;
};

/// A triangle soup in the world frame: vertex positions in metres and, per triangle, three
/// indices into `vertices`.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/// Voxelizes a triangle mesh into a dense grid.
///
/// The grid covers the bounding box of the referenced vertices plus `padding_m` on every side.
/// Every cell is kFree except the cells whose closed box a triangle overlaps (exact
/// separating-axis test, so a triangle touching a cell's face, edge or corner marks it), which are
/// kOccupied. With Fill::kSolid the cells whose centre lies inside the mesh are also kOccupied;
/// "inside" is decided by the parity of crossings of a ray cast along +z from the cell centre, so
/// the result is only meaningful for a closed (watertight) mesh.
///
/// @param[in] vertices vertex positions in metres; all must be finite.
/// @param[in] triangles vertex indices, three per triangle; at least one triangle is required.
/// @param[in] config resolution, fill mode and padding.
/// @return the voxelized grid.
/// @throws ConfigError when the config is invalid, there is no triangle, an index is out of
/// range or a vertex is not finite (the message names the triangle or vertex).
DenseGrid voxelizeMesh(const std::vector<Eigen::Vector3d>& vertices,
                       const std::vector<Eigen::Vector3i>& triangles,
                       const MeshVoxelizerConfig& config);

/// Loads every triangle of a mesh file (any format Assimp reads, e.g. .stl, .obj, .ply) in the
/// world frame: the node transforms of the scene hierarchy are applied, and polygons are
/// triangulated. Points and lines in the file are ignored.
///
/// @param[in] path the mesh file.
/// @return the triangles of all meshes of the scene.
/// @throws InputError naming the file when it is missing, Assimp cannot read it, or it contains no
/// triangles.
TriangleMesh loadTriangleMesh(const std::string& path);

/// Loads a mesh file with loadTriangleMesh() and voxelizes it with voxelizeMesh().
///
/// @param[in] path the mesh file.
/// @param[in] config resolution, fill mode and padding.
/// @return the voxelized grid.
/// @throws InputError naming the file when it is missing, Assimp cannot read it, or it contains no
/// triangles.
/// @throws ConfigError when the config is invalid or the mesh is degenerate (e.g. a vertex that
/// is not finite).
DenseGrid voxelizeMeshFile(const std::string& path, const MeshVoxelizerConfig& config);

}  // namespace gg::world

#endif  // GG_WORLD_MESH_VOXELIZER_H_
