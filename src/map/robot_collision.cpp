#include "gg/map/robot_collision.h"

#include <cmath>
#include <limits>

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

namespace gg::map {

struct RobotCollision::Impl {
  std::shared_ptr<const octomap::OcTree> tree;
  std::shared_ptr<fcl::CollisionGeometryd> body;
  std::shared_ptr<fcl::OcTreed> fcl_tree;
  std::unique_ptr<fcl::CollisionObjectd> map_object;
};

RobotCollision::RobotCollision(std::shared_ptr<const octomap::OcTree> tree,
                               const RobotConfig& robot, double occupancy_threshold)
    : impl_(std::make_unique<Impl>()) {
  robot.validate();
  impl_->tree = std::move(tree);
  if (robot.shape == RobotConfig::Shape::kCylinder) {
    impl_->body = std::make_shared<fcl::Cylinderd>(robot.radius, robot.body_height);
  } else {
    impl_->body = std::make_shared<fcl::Boxd>(robot.length, robot.width, robot.body_height);
  }
  impl_->fcl_tree = std::make_shared<fcl::OcTreed>(impl_->tree);
  // FCL copies OctoMap's threshold only at construction and has a separate free threshold
  // (default p = 0.5). Setting both next to the map's threshold removes FCL's "uncertain" band,
  // so a cell collides in FCL exactly when OctoMap calls it occupied.
  impl_->fcl_tree->setOccupancyThres(occupancy_threshold);
  impl_->fcl_tree->setFreeThres(
      std::nextafter(occupancy_threshold, -std::numeric_limits<double>::infinity()));
  impl_->map_object = std::make_unique<fcl::CollisionObjectd>(impl_->fcl_tree);
  impl_->map_object->computeAABB();
}

RobotCollision::~RobotCollision() = default;
RobotCollision::RobotCollision(RobotCollision&&) noexcept = default;
RobotCollision& RobotCollision::operator=(RobotCollision&&) noexcept = default;

bool RobotCollision::collides(const Vec3& body_center, double yaw) const {
  // An empty tree has a null root; FCL's distance crashes on it and nothing can collide anyway.
  if (impl_->tree->getRoot() == nullptr) return false;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = body_center;
  tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // A stack-local object keeps the query thread safe; the geometry itself is shared and const.
  fcl::CollisionObjectd robot(impl_->body, tf);
  robot.computeAABB();
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&robot, impl_->map_object.get(), request, result);
  return result.isCollision();
}

}  // namespace gg::map
