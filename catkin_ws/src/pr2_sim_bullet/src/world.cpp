#include "pr2_sim_bullet/world.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace pr2_sim_bullet {

namespace {
btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

Eigen::Isometry3d fromBullet(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  const btVector3 p = t.getOrigin();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  return out;
}
}  // namespace

/// One Bullet world with everything it owns; destroyed bodies first, then the world, then its parts.
struct World::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::string> body_names;  // index = user index of the body; 0 is the table
  std::map<std::string, btRigidBody*> objects;
  SceneDescription scene;
  double time = 0;

  ~Impl() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }

  btRigidBody* add(std::unique_ptr<btCollisionShape> shape, double mass, double friction, const Eigen::Isometry3d& pose,
                   const std::string& name) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    motion_states.push_back(std::make_unique<btDefaultMotionState>(toBullet(pose)));
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion_states.back().get(), shape.get(), inertia);
    info.m_friction = friction;
    // A little rolling and spinning resistance (m), so that cans and balls come to rest on a flat table as real
    // ones do instead of rolling for ever.
    info.m_rollingFriction = mass > 0 ? 0.0005 : 0.0;
    info.m_spinningFriction = mass > 0 ? 0.0005 : 0.0;
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = bodies.back().get();
    body->setUserIndex(static_cast<int>(body_names.size()));
    body_names.push_back(name);
    shapes.push_back(std::move(shape));
    world.addRigidBody(body);
    return body;
  }
};

World::World(const WorldParams& params) : params_(params) { load(SceneDescription()); }

World::~World() = default;

void World::load(const SceneDescription& scene) {
  auto next = std::make_unique<Impl>();
  next->world.setGravity(btVector3(0, 0, -params_.gravity));
  next->world.getSolverInfo().m_numIterations = params_.solver_iterations;
  next->scene = scene;
  const TableDescription& t = scene.table;
  Eigen::Isometry3d table_pose(
      Eigen::Translation3d(t.centre.x(), t.centre.y(), t.height - 0.5 * params_.table_thickness));
  next->add(std::make_unique<btBoxShape>(btVector3(0.5 * t.size.x(), 0.5 * t.size.y(), 0.5 * params_.table_thickness)),
            0.0, t.friction, table_pose, "table");
  for (const ObjectDescription& o : scene.objects) {
    std::unique_ptr<btCollisionShape> shape;
    switch (o.shape) {
      case ShapeType::kBox:
        shape = std::make_unique<btBoxShape>(btVector3(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.size.z()));
        break;
      case ShapeType::kCylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(0.5 * o.size.x(), 0.5 * o.size.x(), 0.5 * o.size.z()));
        break;
      case ShapeType::kSphere:
        shape = std::make_unique<btSphereShape>(0.5 * o.size.x());
        break;
    }
    next->objects[o.name] = next->add(std::move(shape), o.mass, o.friction, o.pose, o.name);
  }
  // Objects that overlap at start would be thrown apart: reject the scene, naming the deepest pair.
  next->world.performDiscreteCollisionDetection();
  double deepest = 0;
  std::string pair;
  for (int m = 0; m < next->dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = next->dispatcher.getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const double depth = -manifold->getContactPoint(c).getDistance();
      if (depth > deepest) {
        deepest = depth;
        pair = next->body_names[manifold->getBody0()->getUserIndex()] + " and " +
               next->body_names[manifold->getBody1()->getUserIndex()];
      }
    }
  }
  if (deepest > params_.max_start_penetration) {
    throw SceneError((scene.source.empty() ? std::string("scene") : scene.source) + ": objects " + pair +
                     " interpenetrate by " + std::to_string(deepest * 1000.0) + " mm at start; move them apart");
  }
  impl_ = std::move(next);
  const int settle_steps = static_cast<int>(std::ceil(scene.settle_time / params_.time_step));
  step(settle_steps);
  impl_->time = 0;
}

void World::step(int steps) {
  for (int i = 0; i < steps; ++i) {
    // maxSubSteps = 0: exactly one step of time_step, no interpolation, so runs are reproducible.
    impl_->world.stepSimulation(params_.time_step, 0);
    impl_->time += params_.time_step;
  }
}

double World::time() const { return impl_->time; }

const SceneDescription& World::scene() const { return impl_->scene; }

std::vector<std::string> World::objectNames() const {
  std::vector<std::string> names;
  for (const ObjectDescription& o : impl_->scene.objects) names.push_back(o.name);
  return names;
}

Eigen::Isometry3d World::objectPose(const std::string& name) const {
  const btRigidBody* body = impl_->objects.at(name);
  return fromBullet(body->getWorldTransform());
}

Eigen::Vector3d World::objectLinearVelocity(const std::string& name) const {
  const btVector3 v = impl_->objects.at(name)->getLinearVelocity();
  return {v.x(), v.y(), v.z()};
}

}  // namespace pr2_sim_bullet
