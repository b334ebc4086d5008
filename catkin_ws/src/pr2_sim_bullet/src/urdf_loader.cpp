#include "pr2_sim_bullet/urdf_loader.h"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <sstream>

namespace pr2_sim_bullet {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& what) {
  throw SceneError(source + ": " + where + ": " + what);
}

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  const Eigen::Quaterniond q(w, x, y, z);
  if (!std::isfinite(q.norm()) || q.norm() < 1e-9) throw std::invalid_argument("non-finite rotation");
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  if (!t.matrix().allFinite()) throw std::invalid_argument("non-finite pose");
  return t;
}

/// @p mesh_directory: where relative mesh file names are resolved; empty refuses meshes (the gripper).
ShapePart toPart(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const std::string& source,
                 const std::string& where, const std::string* mesh_directory) {
  if (!g) fail(source, where, "missing geometry");
  ShapePart part;
  try {
    part.origin = toEigen(origin);
  } catch (const std::invalid_argument& e) {
    fail(source, where + ".origin", e.what());
  }
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      part.shape = ShapeType::kBox;
      part.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      part.shape = ShapeType::kCylinder;
      part.size = Eigen::Vector3d(2 * c.radius, 2 * c.radius, c.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*g);
      part.shape = ShapeType::kSphere;
      part.size = Eigen::Vector3d::Constant(2 * s.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      if (!mesh_directory) fail(source, where, "the gripper's links must be boxes, cylinders or spheres");
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      std::string file = m.filename;
      if (file.rfind("file://", 0) == 0) file = file.substr(7);
      if (file.rfind("package://", 0) == 0) {
        fail(source, where, "package:// mesh URIs need ROS; give a path relative to the URDF file");
      }
      if (file.empty() || file[0] != '/') file = *mesh_directory + file;
      part.shape = ShapeType::kMesh;
      part.mesh = loadMeshFile(file, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z), source + ": " + where);
      Eigen::AlignedBox3f box;
      for (const Eigen::Vector3f& v : part.mesh->vertices) box.extend(v);
      part.size = box.sizes().cast<double>();
      return part;
    }
    default:
      fail(source, where, "unsupported geometry");
  }
  if (!part.size.allFinite() || part.size.minCoeff() <= 0) fail(source, where + ".size", "must be finite and positive");
  return part;
}

LinkDescription toLink(const urdf::Link& link, const std::string& source, const std::string* mesh_directory) {
  LinkDescription out;
  out.name = link.name;
  const std::string where = "link " + link.name;
  for (size_t i = 0; i < link.collision_array.size(); ++i) {
    const auto& c = link.collision_array[i];
    out.collision.push_back(
        toPart(c->geometry, c->origin, source, where + ".collision[" + std::to_string(i) + "]", mesh_directory));
  }
  for (size_t i = 0; i < link.visual_array.size(); ++i) {
    const auto& v = link.visual_array[i];
    out.visual.push_back(
        toPart(v->geometry, v->origin, source, where + ".visual[" + std::to_string(i) + "]", mesh_directory));
    if (i == 0 && v->material) {
      const urdf::Color& c = v->material->color;
      out.colour = Eigen::Vector3d(c.r, c.g, c.b);
    }
  }
  if (out.collision.empty()) fail(source, where, "has no collision geometry");
  // Links drawn from their collision geometry when they have no visual of their own.
  if (out.visual.empty()) out.visual = out.collision;
  if (!link.inertial) fail(source, where + ".inertial", "missing (mass is needed for physics)");
  out.mass = link.inertial->mass;
  if (!std::isfinite(out.mass) || out.mass <= 0) fail(source, where + ".inertial.mass", "must be positive");
  const urdf::Vector3& com = link.inertial->origin.position;
  out.centre_of_mass = Eigen::Vector3d(com.x, com.y, com.z);
  if (!out.centre_of_mass.allFinite()) fail(source, where + ".inertial.origin", "must be finite");
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  // urdfdom prints its own parse errors to the console; ours names the file.
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model || !model->getRoot()) throw SceneError(source + ": not a valid URDF document");
  return model;
}

}  // namespace

GripperDescription parseGripperUrdf(const std::string& xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = parse(xml, source);
  GripperDescription out;
  out.source = source;
  const urdf::LinkConstSharedPtr root = model->getRoot();
  out.palm = toLink(*root, source, nullptr);
  std::vector<FingerDescription> fingers;
  for (const urdf::JointSharedPtr& j : root->child_joints) {
    const std::string where = "joint " + j->name;
    if (j->type == urdf::Joint::FIXED) {
      const urdf::LinkConstSharedPtr frame = model->getLink(j->child_link_name);
      if (!frame || !frame->collision_array.empty() || !frame->visual_array.empty() || !frame->child_joints.empty()) {
        fail(source, where, "fixed joints may only carry sensor frames (links without geometry or children)");
      }
      try {
        out.frames[j->child_link_name] = toEigen(j->parent_to_joint_origin_transform);
      } catch (const std::invalid_argument& e) {
        fail(source, where + ".origin", e.what());
      }
      continue;
    }
    if (j->type != urdf::Joint::PRISMATIC) fail(source, where, "gripper fingers must be prismatic joints");
    FingerDescription f;
    f.joint = j->name;
    try {
      f.origin = toEigen(j->parent_to_joint_origin_transform);
    } catch (const std::invalid_argument& e) {
      fail(source, where + ".origin", e.what());
    }
    Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9) fail(source, where + ".axis", "must be a non-zero vector");
    // URDF gives the axis in the joint frame; the palm frame is what the simulator drives.
    f.axis = f.origin.linear() * axis.normalized();
    if (!j->limits) fail(source, where + ".limit", "missing (lower, upper, effort and velocity are needed)");
    f.lower = j->limits->lower;
    f.upper = j->limits->upper;
    f.effort = j->limits->effort;
    f.velocity = j->limits->velocity;
    if (!(f.lower <= f.upper) || !std::isfinite(f.lower) || !std::isfinite(f.upper)) {
      fail(source, where + ".limit", "needs finite lower <= upper");
    }
    if (!(f.effort > 0) || !(f.velocity > 0)) fail(source, where + ".limit", "effort and velocity must be positive");
    const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
    if (!child) fail(source, where + ".child", "link " + j->child_link_name + " does not exist");
    if (!child->child_joints.empty()) fail(source, "link " + child->name, "a fingertip link must be a leaf");
    f.link = toLink(*child, source, nullptr);
    fingers.push_back(f);
  }
  if (fingers.size() != 2) {
    fail(source, "link " + root->name,
         "needs exactly two prismatic finger joints, has " + std::to_string(fingers.size()));
  }
  // Left is the finger that opens towards +y of the palm (frame G).
  if (fingers[0].axis.y() < fingers[1].axis.y()) std::swap(fingers[0], fingers[1]);
  if (!(fingers[0].axis.y() > 0) || !(fingers[1].axis.y() < 0)) {
    fail(source, "joint " + fingers[0].joint, "the two fingers must open in opposite directions along the palm's y");
  }
  out.fingers = {fingers[0], fingers[1]};
  return out;
}

GripperDescription loadGripperUrdf(const std::string& path) { return parseGripperUrdf(readFile(path), path); }

LinkDescription loadObjectUrdf(const std::string& path) {
  const urdf::ModelInterfaceSharedPtr model = parse(readFile(path), path);
  const size_t slash = path.rfind('/');
  const std::string directory = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  return toLink(*model->getRoot(), path, &directory);
}

}  // namespace pr2_sim_bullet
