/**
 * @file bullet_util.h
 * @brief Private helpers shared by the Bullet parts of the simulator core (not installed).
 */
#pragma once

#include "pr2_sim_bullet/urdf_loader.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

#include <memory>

namespace pr2_sim_bullet {

inline btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

inline Eigen::Isometry3d fromBullet(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  const btVector3 p = t.getOrigin();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  return out;
}

inline btVector3 toBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d fromBullet(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

/// Sides of the prism that stands in for a cylinder in collisions (and in rendering).
constexpr int kCylinderSides = 32;

/// Collision shape of one primitive (box, cylinder along z, sphere) of the given size.
std::unique_ptr<btCollisionShape> makeShape(ShapeType shape, const Eigen::Vector3d& size);
/// Collision shape of a mesh object: its convex hull.
std::unique_ptr<btCollisionShape> makeMeshHull(const TriangleMesh& mesh);
/// Principal moments of inertia of the solid primitive about its centre.
btVector3 inertiaOf(ShapeType shape, const Eigen::Vector3d& size, double mass);

/// Collision groups: hand bodies do not collide with each other (the joints keep them apart).
constexpr int kGroupHand = 64;  // above Bullet's own filter bits (static bodies use 2)

}  // namespace pr2_sim_bullet
