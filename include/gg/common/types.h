#ifndef GG_COMMON_TYPES_H_
#define GG_COMMON_TYPES_H_

#include <Eigen/Core>

namespace gg {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// Axis-aligned box in the world frame (metres).
struct Aabb {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();

  /// True when the point lies inside or on the boundary.
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  /// Box volume; zero for an empty or inverted box.
  double volume() const {
    const Vec3 d = (max - min).cwiseMax(0.0);
    return d.x() * d.y() * d.z();
  }
};

/// Planar robot pose: position of the robot's ground contact centre and heading.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

}  // namespace gg

#endif  // GG_COMMON_TYPES_H_
