#include "pr2_sim_bullet/world.h"

#include "bullet_util.h"
#include "hand.h"

#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <HACD/hacdHACD.h>

#include <cmath>
#include <initializer_list>
#include <map>
#include <stdexcept>

namespace pr2_sim_bullet {

namespace {
/// Vertices of a convex polyhedron whose face planes are moved outward by @p offset (negative: inward), each
/// rebuilt from the planes that meet there (least squares; exact where three or more meet).
std::vector<btVector3> offsetVertices(const btConvexPolyhedron& poly, double offset) {
  std::vector<btVector3> out(poly.m_vertices.size());
  for (int v = 0; v < poly.m_vertices.size(); ++v) {
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (int f = 0; f < poly.m_faces.size(); ++f) {
      const btFace& face = poly.m_faces[f];
      if (face.m_indices.findLinearSearch(v) == face.m_indices.size()) continue;
      const Eigen::Vector3d n(face.m_plane[0], face.m_plane[1], face.m_plane[2]);
      ata += n * n.transpose();
      atb += n * (-face.m_plane[3] + offset);
    }
    out[v] = toBullet(Eigen::Vector3d(ata.ldlt().solve(atb)));
  }
  return out;
}
}  // namespace

btVector3 inertiaOf(ShapeType shape, const Eigen::Vector3d& size, double mass) {
  const double x = size.x(), y = size.y(), z = size.z();
  switch (shape) {
    case ShapeType::kBox:
      return btVector3(mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12);
    case ShapeType::kCylinder: {
      const double r2 = 0.25 * x * x, side = mass * (3 * r2 + z * z) / 12;
      return btVector3(side, side, 0.5 * mass * r2);
    }
    case ShapeType::kSphere:
      return btVector3(1, 1, 1) * (0.1 * mass * x * x);  // 2/5 m r^2
    case ShapeType::kMesh:  // the solid bounding box: a fair estimate without the mesh's mass distribution
      return inertiaOf(ShapeType::kBox, size, mass);
  }
  throw std::logic_error("unknown shape");
}

std::unique_ptr<btCollisionShape> makeShape(ShapeType shape, const Eigen::Vector3d& size) {
  switch (shape) {
    case ShapeType::kBox:
      return std::make_unique<btBoxShape>(btVector3(0.5 * size.x(), 0.5 * size.y(), 0.5 * size.z()));
    case ShapeType::kCylinder: {
      // A 32-sided prism with polyhedral features rather than btCylinderShape: GJK on Bullet's implicit cylinder
      // gives a flat pad one contact point with a tilted normal, and a squeezed can squirts out of the grasp. The
      // hull's faces get proper face contacts (clipping). Its points lie inside by the margin, which Bullet adds
      // back, so the faces are at the cylinder's radius. (A zero margin loses the grasp: GJK needs it.)
      auto hull = std::make_unique<btConvexHullShape>();
      const double margin = 0.001;  // m (Bullet's default of 4 cm is for metre-sized bodies)
      hull->setMargin(margin);
      const double c = std::cos(M_PI / kCylinderSides);
      const double r = (0.5 * size.x() - margin) / c, h = 0.5 * size.z() - margin;
      for (int k = 0; k < kCylinderSides; ++k) {
        const double a = 2.0 * M_PI * k / kCylinderSides;
        for (double z : {-h, h}) hull->addPoint(btVector3(r * std::cos(a), r * std::sin(a), z), false);
      }
      hull->recalcLocalAabb();
      hull->initializePolyhedralFeatures();
      return hull;
    }
    case ShapeType::kSphere:
      return std::make_unique<btSphereShape>(0.5 * size.x());
    case ShapeType::kMesh:
      break;
  }
  throw std::logic_error("makeShape: meshes need their triangles (makeMeshHull)");
}

namespace {

/// Convex hull of @p points as a collision shape whose surface is the hull itself (see makeMeshHull).
std::unique_ptr<btConvexHullShape> hullOf(const std::vector<btVector3>& points) {
  const double margin = 0.001;
  btConvexHullShape full;
  for (const btVector3& p : points) full.addPoint(p, false);
  full.recalcLocalAabb();
  full.optimizeConvexHull();
  full.initializePolyhedralFeatures();
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(margin);
  if (!full.getConvexPolyhedron()) return hull;
  for (const btVector3& p : offsetVertices(*full.getConvexPolyhedron(), -margin)) hull->addPoint(p, false);
  hull->recalcLocalAabb();
  hull->initializePolyhedralFeatures();
  return hull;
}

std::unique_ptr<btCollisionShape> makeMeshDecomposition(const TriangleMesh& mesh,
                                                        std::vector<std::unique_ptr<btCollisionShape>>& parts) {
  // Bullet's HACD (hierarchical approximate convex decomposition): a compound of convex pieces, so that a mug's
  // inside or a channel stays open where one hull would close it. HACD works in the units it is given: millimetres
  // keep its concavity threshold meaningful.
  std::vector<HACD::Vec3<HACD::Real>> points;
  std::vector<HACD::Vec3<long>> triangles;
  for (const Eigen::Vector3f& v : mesh.vertices) points.emplace_back(v.x() * 1000.0, v.y() * 1000.0, v.z() * 1000.0);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    triangles.emplace_back(mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]);
  }
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  hacd.SetNClusters(1);
  hacd.SetNVerticesPerCH(64);
  hacd.SetConcavity(1.0);  // mm of allowed concavity per piece
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddFacesPoints(true);
  auto compound = std::make_unique<btCompoundShape>();
  if (!hacd.Compute()) return compound;
  for (size_t c = 0; c < hacd.GetNClusters(); ++c) {
    std::vector<HACD::Vec3<HACD::Real>> ch(hacd.GetNPointsCH(c));
    std::vector<HACD::Vec3<long>> tris(hacd.GetNTrianglesCH(c));
    hacd.GetCH(c, ch.data(), tris.data());
    std::vector<btVector3> piece;
    for (const auto& p : ch) piece.emplace_back(p.X() / 1000.0, p.Y() / 1000.0, p.Z() / 1000.0);
    parts.push_back(hullOf(piece));
    compound->addChildShape(btTransform::getIdentity(), parts.back().get());
  }
  return compound;
}

}  // namespace

std::unique_ptr<btCollisionShape> makeMeshHull(const TriangleMesh& mesh) {
  // The convex hull of the vertices, shrunk by the margin that Bullet adds back, so that the collision surface is
  // the hull's own faces (edges rounded by the 1 mm margin).
  std::vector<btVector3> points;
  for (const Eigen::Vector3f& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  return hullOf(points);
}

namespace {
/// Convex pairs get several contact points per manifold update (perturbed GJK) instead of one: a can squeezed
/// between two flat pads otherwise sees one point with a tilted normal and squirts out of the grasp.
btDefaultCollisionConfiguration multipointConfig() {
  btDefaultCollisionConfiguration config;
  config.setConvexConvexMultipointIterations(3, 3);
  config.setPlaneConvexMultipointIterations(3, 3);
  return config;
}
}  // namespace

namespace {

/// Triangles of a collision shape's surface in its own frame, appended to @p mesh through @p at.
void appendSurface(const btCollisionShape* shape, const btTransform& at, btTriangleMesh& mesh) {
  auto tri = [&](const btVector3& a, const btVector3& b, const btVector3& c) {
    mesh.addTriangle(at * a, at * b, at * c);
  };
  if (shape->getShapeType() == COMPOUND_SHAPE_PROXYTYPE) {
    const auto* compound = static_cast<const btCompoundShape*>(shape);
    for (int i = 0; i < compound->getNumChildShapes(); ++i) {
      appendSurface(compound->getChildShape(i), at * compound->getChildTransform(i), mesh);
    }
  } else if (shape->getShapeType() == BOX_SHAPE_PROXYTYPE) {
    const btVector3 e = static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin();
    auto corner = [&](int i) {
      return btVector3(i & 1 ? e.x() : -e.x(), i & 2 ? e.y() : -e.y(), i & 4 ? e.z() : -e.z());
    };
    const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : faces) {
      tri(corner(f[0]), corner(f[1]), corner(f[2]));
      tri(corner(f[0]), corner(f[2]), corner(f[3]));
    }
  } else if (shape->getShapeType() == CONVEX_HULL_SHAPE_PROXYTYPE) {
    // The collision surface is the hull grown by the margin: offset every face plane by it and rebuild each vertex
    // from the planes that meet there (least squares; exact where three or more meet). Edges come out sharp where
    // Bullet rounds them by the margin (1 mm), which differs by under 0.5 mm and only on the edges.
    const auto* hull = static_cast<const btConvexHullShape*>(shape);
    const btConvexPolyhedron* poly = hull->getConvexPolyhedron();
    if (!poly) return;
    const std::vector<btVector3> grown = offsetVertices(*poly, hull->getMargin());
    for (int f = 0; f < poly->m_faces.size(); ++f) {
      const auto& idx = poly->m_faces[f].m_indices;
      for (int k = 1; k + 1 < idx.size(); ++k) tri(grown[idx[0]], grown[idx[k]], grown[idx[k + 1]]);
    }
  } else if (shape->getShapeType() == SPHERE_SHAPE_PROXYTYPE) {
    // 96 x 48 facets: within 0.03 % of the radius (the renderer draws the same tessellation density).
    const double r = static_cast<const btSphereShape*>(shape)->getRadius();
    const int slices = 96, stacks = 48;
    auto p = [&](int i, int j) {
      const double phi = M_PI * i / stacks, theta = 2 * M_PI * j / slices;
      return btVector3(r * std::sin(phi) * std::cos(theta), r * std::sin(phi) * std::sin(theta), r * std::cos(phi));
    };
    for (int i = 0; i < stacks; ++i) {
      for (int j = 0; j < slices; ++j) {
        tri(p(i, j), p(i + 1, j), p(i, j + 1));
        tri(p(i, j + 1), p(i + 1, j), p(i + 1, j + 1));
      }
    }
  }
}

}  // namespace

/// Exact ray tests for rayCast(). Bullet's convex ray casts are tuned for metre-sized bodies: the subsimplex cast
/// stops up to a centimetre short here and the GJK cast misses parts of hulls. Its triangle-mesh ray test is exact,
/// so rays are tested against triangle meshes of the bodies' collision surfaces, built once per body.
struct RayWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  struct Entry {
    const btCollisionObject* source;
    std::unique_ptr<btTriangleMesh> mesh;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
    std::unique_ptr<btCollisionObject> object;
  };
  std::vector<Entry> entries;

  ~RayWorld() {
    for (auto& e : entries) world.removeCollisionObject(e.object.get());
  }

  explicit RayWorld(const btCollisionWorld& source) {
    const btCollisionObjectArray& objects = source.getCollisionObjectArray();
    for (int i = 0; i < objects.size(); ++i) {
      Entry e;
      e.source = objects[i];
      e.mesh = std::make_unique<btTriangleMesh>();
      appendSurface(objects[i]->getCollisionShape(), btTransform::getIdentity(), *e.mesh);
      if (e.mesh->getNumTriangles() == 0) continue;
      e.shape = std::make_unique<btBvhTriangleMeshShape>(e.mesh.get(), true);
      e.object = std::make_unique<btCollisionObject>();
      e.object->setCollisionShape(e.shape.get());
      e.object->setWorldTransform(objects[i]->getWorldTransform());
      world.addCollisionObject(e.object.get());
      entries.push_back(std::move(e));
    }
  }

  void update() {
    for (auto& e : entries) e.object->setWorldTransform(e.source->getWorldTransform());
    world.updateAabbs();
  }
};

/// One Bullet world with everything it owns; destroyed bodies first, then the world, then its parts.
struct World::Impl {
  btDefaultCollisionConfiguration config = multipointConfig();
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
  std::unique_ptr<Hand> hand;              // removed from the world before the bodies and the world go
  mutable std::unique_ptr<RayWorld> rays;  // built on the first rayCast()

  ~Impl() {
    rays.reset();
    hand.reset();
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }

  btRigidBody* add(std::unique_ptr<btCollisionShape> shape, double mass, double friction, const Eigen::Isometry3d& pose,
                   const std::string& name, const btVector3& inertia = btVector3(0, 0, 0)) {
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

namespace {
/// One slab of the bin, in the world frame.
struct BinPart {
  Eigen::Vector3d size;
  Eigen::Isometry3d pose;
};

/// The bin's bottom and four walls (1 cm thick), standing on the floor; the inside is bin.size x bin.depth.
std::vector<BinPart> binParts(const BinDescription& bin) {
  constexpr double kWall = 0.01;
  const double bottom_top = bin.rim_height - bin.depth;
  const Eigen::Vector3d c(bin.centre.x(), bin.centre.y(), 0.0);
  const double ox = 0.5 * bin.size.x() + 0.5 * kWall, oy = 0.5 * bin.size.y() + 0.5 * kWall;
  auto at = [&](double x, double y, double z) {
    return Eigen::Isometry3d(Eigen::Translation3d(c + Eigen::Vector3d(x, y, z)));
  };
  std::vector<BinPart> parts;
  // The bottom is a solid block down to the floor, so the bin needs no legs.
  parts.push_back(
      {Eigen::Vector3d(bin.size.x() + 2 * kWall, bin.size.y() + 2 * kWall, bottom_top), at(0, 0, 0.5 * bottom_top)});
  const double wall_z = bottom_top + 0.5 * bin.depth;
  parts.push_back({Eigen::Vector3d(kWall, bin.size.y() + 2 * kWall, bin.depth), at(-ox, 0, wall_z)});
  parts.push_back({Eigen::Vector3d(kWall, bin.size.y() + 2 * kWall, bin.depth), at(ox, 0, wall_z)});
  parts.push_back({Eigen::Vector3d(bin.size.x(), kWall, bin.depth), at(0, -oy, wall_z)});
  parts.push_back({Eigen::Vector3d(bin.size.x(), kWall, bin.depth), at(0, oy, wall_z)});
  return parts;
}

void requirePositive(double v, const char* name) {
  if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be positive and finite");
}
}  // namespace

World::World(const WorldParams& params, const HandParams& hand) : params_(params), hand_params_(hand) {
  requirePositive(params.time_step, "WorldParams::time_step");
  requirePositive(params.solver_iterations, "WorldParams::solver_iterations");
  if (params.friction_directions != 1 && params.friction_directions != 2) {
    throw std::invalid_argument("WorldParams::friction_directions must be 1 or 2, not " +
                                std::to_string(params.friction_directions));
  }
  requirePositive(params.table_thickness, "WorldParams::table_thickness");
  for (const auto& [v, name] :
       std::initializer_list<std::pair<double, const char*>>{{hand.arm_mass, "arm_mass"},
                                                             {hand.arm_inertia, "arm_inertia"},
                                                             {hand.stiffness, "stiffness"},
                                                             {hand.rot_stiffness, "rot_stiffness"},
                                                             {hand.max_force, "max_force"},
                                                             {hand.max_torque, "max_torque"},
                                                             {hand.angular_speed, "angular_speed"},
                                                             {hand.stop_force, "stop_force"},
                                                             {hand.reach_position, "reach_position"},
                                                             {hand.reach_angle, "reach_angle"},
                                                             {hand.blocked_error, "blocked_error"},
                                                             {hand.blocked_time, "blocked_time"},
                                                             {hand.finger_gain, "finger_gain"},
                                                             {hand.coupling_gain, "coupling_gain"},
                                                             {hand.coupling_force, "coupling_force"},
                                                             {hand.finger_inertia, "finger_inertia"},
                                                             {hand.pad_stiffness, "pad_stiffness"},
                                                             {hand.stall_speed, "stall_speed"},
                                                             {hand.stall_time, "stall_time"},
                                                             {hand.finger_tolerance, "finger_tolerance"}}) {
    requirePositive(v, (std::string("HandParams::") + name).c_str());
  }
  load(SceneDescription());
}

World::~World() = default;

void World::load(const SceneDescription& scene) {
  auto next = std::make_unique<Impl>();
  next->world.setGravity(btVector3(0, 0, -params_.gravity));
  next->world.getSolverInfo().m_numIterations = params_.solver_iterations;
  // Bullet's default solver mode makes one friction row per contact point, along the slip velocity of the moment
  // (an arbitrary tangent at rest), so nothing resists sliding across it until the next step turns the row. A lying
  // cylinder squeezed between the pads then rolls and walks out of the hand: of 45 top grasps of a lying 5 cm bottle
  // (1.6 cm of depth, 0.4 rad of yaw, 50 N, 10 cm lift and 30 cm carry) 7 held with one direction and 45 with two,
  // 10-11 and 45 for 6.5 cm cans; the 20-object physics benchmark ran within its noise either way.
  if (params_.friction_directions == 2) next->world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  next->scene = scene;
  const TableDescription& t = scene.table;
  Eigen::Isometry3d table_pose(
      Eigen::Translation3d(t.centre.x(), t.centre.y(), t.height - 0.5 * params_.table_thickness));
  next->add(std::make_unique<btBoxShape>(btVector3(0.5 * t.size.x(), 0.5 * t.size.y(), 0.5 * params_.table_thickness)),
            0.0, t.friction, table_pose, "table");
  // The floor (z = 0), so that a dropped or fallen object comes to rest instead of falling for ever.
  next->add(std::make_unique<btBoxShape>(btVector3(5.0, 5.0, 0.05)), 0.0, 1.0,
            Eigen::Isometry3d(Eigen::Translation3d(t.centre.x(), t.centre.y(), -0.05)), "floor");
  if (scene.bin.enabled) {
    auto bin = std::make_unique<btCompoundShape>();
    for (const BinPart& part : binParts(scene.bin)) {
      next->shapes.push_back(std::make_unique<btBoxShape>(toBullet(0.5 * part.size)));
      bin->addChildShape(toBullet(part.pose), next->shapes.back().get());
    }
    next->add(std::move(bin), 0.0, 0.6, Eigen::Isometry3d::Identity(), "bin");
  }
  for (const ObjectDescription& o : scene.objects) {
    if (!o.collision_parts.empty()) {
      // A URDF object: a compound of its collision parts; inertia of the compound's bounding box.
      auto compound = std::make_unique<btCompoundShape>();
      for (const ShapePart& part : o.collision_parts) {
        next->shapes.push_back(part.shape == ShapeType::kMesh ? makeMeshHull(*part.mesh)
                                                              : makeShape(part.shape, part.size));
        compound->addChildShape(toBullet(part.origin), next->shapes.back().get());
      }
      btVector3 inertia;
      compound->calculateLocalInertia(o.mass, inertia);
      next->objects[o.name] = next->add(std::move(compound), o.mass, o.friction, o.pose, o.name, inertia);
      continue;
    }
    std::unique_ptr<btCollisionShape> shape;
    if (o.shape == ShapeType::kMesh && o.decompose) {
      shape = makeMeshDecomposition(*o.mesh, next->shapes);
      if (static_cast<btCompoundShape*>(shape.get())->getNumChildShapes() == 0) {
        throw SceneError(scene.source + ": objects " + o.name + ".collision: the convex decomposition of '" +
                         o.mesh_path + "' failed");
      }
    } else {
      shape = o.shape == ShapeType::kMesh ? makeMeshHull(*o.mesh) : makeShape(o.shape, o.size);
    }
    next->objects[o.name] =
        next->add(std::move(shape), o.mass, o.friction, o.pose, o.name, inertiaOf(o.shape, o.size, o.mass));
  }
  if (gripper_) {
    next->hand = std::make_unique<Hand>(next->world, next->body_names, *gripper_, hand_params_, gripper_home_,
                                        params_.time_step);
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
    if (impl_->hand) impl_->hand->preStep();
    impl_->world.stepSimulation(params_.time_step, 0);
    if (impl_->hand) impl_->hand->postStep();
    impl_->time += params_.time_step;
  }
}

double World::time() const { return impl_->time; }

const SceneDescription& World::scene() const { return impl_->scene; }

std::vector<VisualPart> World::visuals() const {
  std::vector<VisualPart> out;
  const TableDescription& t = impl_->scene.table;
  VisualPart table;
  table.shape = ShapeType::kBox;
  table.size = Eigen::Vector3d(t.size.x(), t.size.y(), params_.table_thickness);
  table.pose = Eigen::Translation3d(t.centre.x(), t.centre.y(), t.height - 0.5 * params_.table_thickness) *
               Eigen::Isometry3d::Identity();
  table.colour = Eigen::Vector3d(0.62, 0.50, 0.36);  // light wood
  table.texture_seed = 9001;
  out.push_back(table);
  if (impl_->scene.bin.enabled) {
    for (const BinPart& part : binParts(impl_->scene.bin)) {
      VisualPart v;
      v.shape = ShapeType::kBox;
      v.size = part.size;
      v.pose = part.pose;
      v.colour = Eigen::Vector3d(0.25, 0.35, 0.45);  // blue-grey plastic
      v.texture_seed = 0;
      out.push_back(v);
    }
  }
  uint32_t seed = 1;
  for (const ObjectDescription& o : impl_->scene.objects) {
    if (!o.visual_parts.empty()) {
      const Eigen::Isometry3d pose = objectPose(o.name);
      for (const ShapePart& part : o.visual_parts) {
        VisualPart v;
        v.shape = part.shape;
        v.size = part.shape == ShapeType::kMesh ? Eigen::Vector3d::Ones() : part.size;
        v.pose = pose * part.origin;
        v.colour = o.colour;
        v.mesh = part.mesh;
        v.texture_seed = seed;
        out.push_back(v);
      }
      ++seed;
      continue;
    }
    VisualPart v;
    v.shape = o.shape;
    v.size = o.size;
    v.pose = objectPose(o.name);
    v.colour = o.colour;
    v.mesh = o.mesh;
    if (o.shape == ShapeType::kMesh) v.size = Eigen::Vector3d::Ones();  // the triangles are in metres already
    v.texture_seed = seed++;
    out.push_back(v);
  }
  if (impl_->hand) impl_->hand->appendVisuals(out);
  return out;
}

bool World::rayCast(const Eigen::Vector3d& from, const Eigen::Vector3d& to, Eigen::Vector3d& hit) const {
  if (!impl_->rays) impl_->rays = std::make_unique<RayWorld>(impl_->world);
  impl_->rays->update();
  btCollisionWorld::ClosestRayResultCallback result(toBullet(from), toBullet(to));
  impl_->rays->world.rayTest(toBullet(from), toBullet(to), result);
  if (!result.hasHit()) return false;
  hit = fromBullet(result.m_hitPointWorld);
  return true;
}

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

void World::setGripper(const GripperDescription& gripper, const Eigen::Isometry3d& home) {
  gripper_ = std::make_shared<const GripperDescription>(gripper);
  gripper_home_ = home;
  try {
    load(impl_->scene);
  } catch (...) {
    gripper_.reset();
    throw;
  }
}

bool World::hasGripper() const { return impl_->hand != nullptr; }

namespace {
Hand& handOf(const std::unique_ptr<Hand>& hand) {
  if (!hand) throw std::logic_error("the world has no gripper: call setGripper() first");
  return *hand;
}
}  // namespace

const GripperDescription& World::gripper() const {
  handOf(impl_->hand);
  return *gripper_;
}
void World::startMove(const Eigen::Isometry3d& target, double speed, bool stop_on_contact, double stop_force) {
  handOf(impl_->hand).startMove(target, speed, stop_on_contact, stop_force);
}
void World::stopMove() { handOf(impl_->hand).stopMove(); }
const MoveStatus& World::moveStatus() const { return handOf(impl_->hand).moveStatus(); }
void World::commandFingers(double gap, double max_effort) { handOf(impl_->hand).commandFingers(gap, max_effort); }
FingerStatus World::fingerStatus() const { return handOf(impl_->hand).fingerStatus(); }
void World::teleportHand(const Eigen::Isometry3d& pose, double gap) { handOf(impl_->hand).teleport(pose, gap); }
Eigen::Isometry3d World::palmPose() const { return handOf(impl_->hand).palmPose(); }
Eigen::Isometry3d World::fingertipPose(int finger) const { return handOf(impl_->hand).fingertipPose(finger); }
Eigen::Isometry3d World::gripperFramePose(const std::string& frame) const {
  return handOf(impl_->hand).palmPose() * gripper_->frames.at(frame);
}
double World::fingerPosition(int finger) const { return handOf(impl_->hand).fingerPosition(finger); }
std::vector<FingertipContact> World::fingertipContacts() const { return handOf(impl_->hand).fingertipContacts(); }
double World::handContactForce() const { return handOf(impl_->hand).contactForce(); }

ObjectLocation World::objectLocation(const std::string& name) const {
  const Eigen::Vector3d p = objectPose(name).translation();
  const BinDescription& b = impl_->scene.bin;
  if (b.enabled && std::abs(p.x() - b.centre.x()) <= 0.5 * b.size.x() &&
      std::abs(p.y() - b.centre.y()) <= 0.5 * b.size.y() && p.z() >= b.rim_height - b.depth &&
      p.z() <= b.rim_height + 0.05)
    return ObjectLocation::kInBin;
  if (impl_->hand) {
    for (const FingertipContact& c : fingertipContacts()) {
      if (c.body == name) return ObjectLocation::kElsewhere;  // in the hand
    }
  }
  const TableDescription& t = impl_->scene.table;
  if (std::abs(p.x() - t.centre.x()) <= 0.5 * t.size.x() && std::abs(p.y() - t.centre.y()) <= 0.5 * t.size.y() &&
      p.z() > t.height && p.z() < t.height + kOnTableHeight)
    return ObjectLocation::kOnTable;
  return ObjectLocation::kElsewhere;
}

}  // namespace pr2_sim_bullet
