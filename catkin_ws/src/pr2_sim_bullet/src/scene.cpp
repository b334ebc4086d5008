#include "pr2_sim_bullet/scene.h"

#include "pr2_sim_bullet/urdf_loader.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace pr2_sim_bullet {

namespace {

double number(const YAML::Node& node, const std::string& where) {
  double v;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    throw SceneError(where + ": not a number");
  }
  if (!std::isfinite(v)) throw SceneError(where + ": not finite");
  return v;
}

Eigen::Vector3d vector3(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() != 3) throw SceneError(where + ": expected a list of three numbers");
  return {number(node[0], where + "[0]"), number(node[1], where + "[1]"), number(node[2], where + "[2]")};
}

double positive(const YAML::Node& node, const std::string& where) {
  const double v = number(node, where);
  if (!(v > 0)) throw SceneError(where + ": must be positive");
  return v;
}

void checkKeys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) throw SceneError(where + ": unknown field '" + key + "'");
  }
}

ObjectDescription parseObject(const YAML::Node& node, const std::string& where, const std::string& directory) {
  if (!node.IsMap()) throw SceneError(where + ": expected a map");
  checkKeys(node, {"name", "shape", "size", "mass", "friction", "colour", "pose", "file", "scale", "collision"}, where);
  ObjectDescription o;
  if (!node["name"]) throw SceneError(where + ": missing field 'name'");
  o.name = node["name"].as<std::string>();
  const std::string at = where + " (" + o.name + ")";
  if (!node["shape"]) throw SceneError(at + ": missing field 'shape'");
  const std::string shape = node["shape"].as<std::string>();
  if (shape == "urdf") {
    // An object given as a URDF file: its first link's geometry, mass and colour (overridable below).
    if (!node["file"]) throw SceneError(at + ": missing field 'file' (a URDF file)");
    if (node["size"] || node["scale"]) throw SceneError(at + ": a URDF object takes its geometry from the file");
    const std::string file = node["file"].as<std::string>();
    o.urdf_path = !file.empty() && file[0] == '/' ? file : directory + file;
    LinkDescription link;
    try {
      link = loadObjectUrdf(o.urdf_path);
    } catch (const SceneError& e) {
      throw SceneError(at + ".file: " + e.what());
    }
    o.shape = ShapeType::kBox;  // the bounding box stands for the object where one shape is needed
    o.collision_parts = link.collision;
    o.visual_parts = link.visual;
    o.mass = link.mass;
    o.colour = link.colour;
    Eigen::AlignedBox3d box;
    for (const ShapePart& part : link.collision) {
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
        box.extend(part.origin * corner.cwiseProduct(part.size));
      }
    }
    o.size = box.sizes();
  } else if (shape == "mesh") {
    // size comes from the mesh; file is relative to the scene file.
    if (!node["file"]) throw SceneError(at + ": missing field 'file' (an OBJ, STL or DAE mesh)");
    const std::string file = node["file"].as<std::string>();
    o.mesh_path = !file.empty() && file[0] == '/' ? file : directory + file;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    if (node["scale"]) {
      scale = node["scale"].IsSequence() ? vector3(node["scale"], at + ".scale")
                                         : Eigen::Vector3d::Constant(number(node["scale"], at + ".scale"));
      if (!(scale.array() > 0).all()) throw SceneError(at + ".scale: must be positive");
    }
    o.shape = ShapeType::kMesh;
    if (node["collision"]) {
      const std::string c = node["collision"].as<std::string>();
      if (c != "hull" && c != "decomposition") {
        throw SceneError(at + ".collision: '" + c + "' is neither hull nor decomposition");
      }
      o.decompose = c == "decomposition";
    }
    o.mesh = loadMeshFile(o.mesh_path, scale, at + ".file");
    Eigen::AlignedBox3f box;
    for (const Eigen::Vector3f& v : o.mesh->vertices) box.extend(v);
    o.size = box.sizes().cast<double>();
    if (!(o.size.minCoeff() > 0)) throw SceneError(at + ".file: the mesh is flat (no volume to collide with)");
  } else if (!node["size"]) {
    throw SceneError(at + ": missing field 'size'");
  } else if (node["file"] || node["scale"] || node["collision"]) {
    throw SceneError(at + ": 'file', 'scale' and 'collision' belong to mesh and urdf objects");
  } else if (shape == "box") {
    o.shape = ShapeType::kBox;
    const YAML::Node s = node["size"];
    if (!s.IsSequence() || s.size() != 3) throw SceneError(at + ".size: a box needs [x, y, z]");
    o.size = Eigen::Vector3d(positive(s[0], at + ".size[0]"), positive(s[1], at + ".size[1]"),
                             positive(s[2], at + ".size[2]"));
  } else if (shape == "cylinder") {
    o.shape = ShapeType::kCylinder;
    const YAML::Node s = node["size"];
    if (!s.IsMap() || !s["diameter"] || !s["height"]) {
      throw SceneError(at + ".size: a cylinder needs {diameter, height}");
    }
    const double d = positive(s["diameter"], at + ".size.diameter");
    o.size = Eigen::Vector3d(d, d, positive(s["height"], at + ".size.height"));
    if (s["inner_diameter"]) {
      const double inner = positive(s["inner_diameter"], at + ".size.inner_diameter");
      if (inner >= d) throw SceneError(at + ".size.inner_diameter: must be less than the diameter");
      makeHollowCylinder(o, inner);
    }
  } else if (shape == "sphere") {
    o.shape = ShapeType::kSphere;
    const YAML::Node s = node["size"];
    if (!s.IsMap() || !s["diameter"]) throw SceneError(at + ".size: a sphere needs {diameter}");
    o.size.setConstant(positive(s["diameter"], at + ".size.diameter"));
  } else {
    throw SceneError(at + ".shape: unknown shape '" + shape + "' (box, cylinder, sphere, mesh, urdf)");
  }
  if (node["mass"]) o.mass = positive(node["mass"], at + ".mass");
  if (node["friction"]) {
    o.friction = number(node["friction"], at + ".friction");
    if (o.friction < 0) throw SceneError(at + ".friction: must not be negative");
  }
  if (node["colour"]) {
    o.colour = vector3(node["colour"], at + ".colour");
    if ((o.colour.array() < 0).any() || (o.colour.array() > 1).any()) {
      throw SceneError(at + ".colour: components must lie in [0, 1]");
    }
  }
  if (!node["pose"]) throw SceneError(at + ": missing field 'pose'");
  const YAML::Node pose = node["pose"];
  if (!pose.IsMap() || !pose["xyz"]) throw SceneError(at + ".pose: expected {xyz: [x, y, z], rpy: [r, p, y]}");
  checkKeys(pose, {"xyz", "rpy"}, at + ".pose");
  const Eigen::Vector3d xyz = vector3(pose["xyz"], at + ".pose.xyz");
  const Eigen::Vector3d rpy = pose["rpy"] ? vector3(pose["rpy"], at + ".pose.rpy") : Eigen::Vector3d::Zero();
  o.pose = Eigen::Translation3d(xyz) * Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
  return o;
}

}  // namespace

void makeHollowCylinder(ObjectDescription& o, double inner_diameter) {
  if (o.shape != ShapeType::kCylinder) throw SceneError(o.name + ": only a cylinder can be hollow");
  if (!(inner_diameter > 0 && inner_diameter < o.size.x())) {
    throw SceneError(o.name + ": the inner diameter must lie between 0 and the diameter");
  }
  const double outer = 0.5 * o.size.x(), inner = 0.5 * inner_diameter;
  o.inner_diameter = inner_diameter;
  o.collision_parts.clear();
  for (int k = 0; k < kHollowCylinderSegments; ++k) {
    const double a = 2.0 * M_PI * k / kHollowCylinderSegments;
    ShapePart part;
    part.shape = ShapeType::kBox;
    // As long as the outer 16-gon's side, so that neighbours meet at the outer surface (they overlap inside).
    part.size = Eigen::Vector3d(outer - inner, 2.0 * outer * std::tan(M_PI / kHollowCylinderSegments), o.size.z());
    part.origin = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0.5 * (outer + inner), 0, 0);
    o.collision_parts.push_back(part);
  }
  o.visual_parts = o.collision_parts;
}

BinDescription defaultBin(const TableDescription& table) {
  BinDescription bin;
  bin.centre = table.centre + Eigen::Vector2d(0.0, -(0.5 * table.size.y() + 0.25));
  return bin;
}

SceneDescription parseScene(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(source + ": malformed YAML: " + e.what());
  }
  if (!root.IsMap()) throw SceneError(source + ": expected a map with 'table' and 'objects'");
  SceneDescription scene;
  scene.source = source;
  try {
    checkKeys(root, {"table", "bin", "objects", "settle_time"}, source);
    if (const YAML::Node t = root["table"]) {
      const std::string where = source + ": table";
      if (!t.IsMap()) throw SceneError(where + ": expected a map");
      checkKeys(t, {"height", "centre", "size", "friction"}, where);
      if (t["height"]) scene.table.height = number(t["height"], where + ".height");
      if (t["centre"]) {
        if (!t["centre"].IsSequence() || t["centre"].size() != 2) throw SceneError(where + ".centre: expected [x, y]");
        scene.table.centre = {number(t["centre"][0], where + ".centre[0]"),
                              number(t["centre"][1], where + ".centre[1]")};
      }
      if (t["size"]) {
        if (!t["size"].IsSequence() || t["size"].size() != 2) throw SceneError(where + ".size: expected [x, y]");
        scene.table.size = {positive(t["size"][0], where + ".size[0]"), positive(t["size"][1], where + ".size[1]")};
      }
      if (t["friction"]) scene.table.friction = number(t["friction"], where + ".friction");
    }
    // The bin's default place follows the table; `bin: none` removes it.
    scene.bin = defaultBin(scene.table);
    if (const YAML::Node b = root["bin"]) {
      const std::string where = source + ": bin";
      if (b.IsScalar() && b.as<std::string>() == "none") {
        scene.bin.enabled = false;
      } else {
        if (!b.IsMap()) throw SceneError(where + ": expected a map or 'none'");
        checkKeys(b, {"centre", "size", "rim_height", "depth"}, where);
        if (b["centre"]) {
          if (!b["centre"].IsSequence() || b["centre"].size() != 2)
            throw SceneError(where + ".centre: expected [x, y]");
          scene.bin.centre = {number(b["centre"][0], where + ".centre[0]"),
                              number(b["centre"][1], where + ".centre[1]")};
        }
        if (b["size"]) {
          if (!b["size"].IsSequence() || b["size"].size() != 2) throw SceneError(where + ".size: expected [x, y]");
          scene.bin.size = {positive(b["size"][0], where + ".size[0]"), positive(b["size"][1], where + ".size[1]")};
        }
        if (b["rim_height"]) scene.bin.rim_height = positive(b["rim_height"], where + ".rim_height");
        if (b["depth"]) scene.bin.depth = positive(b["depth"], where + ".depth");
        if (scene.bin.depth >= scene.bin.rim_height)
          throw SceneError(where + ".depth: must be less than rim_height (the bin stands on the floor at z = 0)");
      }
    }
    if (root["settle_time"]) {
      scene.settle_time = number(root["settle_time"], source + ": settle_time");
      if (scene.settle_time < 0) throw SceneError(source + ": settle_time: must not be negative");
    }
    const YAML::Node objects = root["objects"];
    if (objects && !objects.IsSequence()) throw SceneError(source + ": objects: expected a list");
    std::set<std::string> names;
    for (size_t i = 0; objects && i < objects.size(); ++i) {
      const size_t slash = source.rfind('/');
      const std::string directory = slash == std::string::npos ? std::string() : source.substr(0, slash + 1);
      ObjectDescription o = parseObject(objects[i], source + ": objects[" + std::to_string(i) + "]", directory);
      if (!names.insert(o.name).second) {
        throw SceneError(source + ": objects[" + std::to_string(i) + "] (" + o.name + "): duplicate name");
      }
      scene.objects.push_back(o);
    }
  } catch (const YAML::Exception& e) {
    throw SceneError(source + ": " + e.what());
  }
  return scene;
}

std::string sceneToYaml(const SceneDescription& scene) {
  std::ostringstream out;
  // Shortest text that reads back to the same double: exact, and 0.6 stays "0.6". (Exactness matters: a can on its
  // side is a rotation near gimbal lock, which amplifies rounding of its angles.)
  auto n = [](double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, r.ptr);
  };
  const TableDescription& t = scene.table;
  out << "table: {height: " << n(t.height) << ", centre: [" << n(t.centre.x()) << ", " << n(t.centre.y())
      << "], size: [" << n(t.size.x()) << ", " << n(t.size.y()) << "], friction: " << n(t.friction) << "}\n";
  if (scene.bin.enabled) {
    const BinDescription& b = scene.bin;
    out << "bin: {centre: [" << n(b.centre.x()) << ", " << n(b.centre.y()) << "], size: [" << n(b.size.x()) << ", "
        << n(b.size.y()) << "], rim_height: " << n(b.rim_height) << ", depth: " << n(b.depth) << "}\n";
  } else {
    out << "bin: none\n";
  }
  out << "settle_time: " << n(scene.settle_time) << "\n";
  out << "objects:\n";
  for (const ObjectDescription& o : scene.objects) {
    out << "  - name: " << o.name << "\n";
    if (!o.urdf_path.empty()) {
      out << "    shape: urdf\n    file: " << o.urdf_path << "\n";
    } else if (o.shape == ShapeType::kMesh) {
      out << "    shape: mesh\n    file: " << o.mesh_path << "\n";
      if (o.decompose) out << "    collision: decomposition\n";
    } else if (o.shape == ShapeType::kBox) {
      out << "    shape: box\n    size: [" << n(o.size.x()) << ", " << n(o.size.y()) << ", " << n(o.size.z()) << "]\n";
    } else if (o.shape == ShapeType::kCylinder) {
      out << "    shape: cylinder\n    size: {diameter: " << n(o.size.x()) << ", height: " << n(o.size.z());
      if (o.inner_diameter > 0) out << ", inner_diameter: " << n(o.inner_diameter);
      out << "}\n";
    } else {
      out << "    shape: sphere\n    size: {diameter: " << n(o.size.x()) << "}\n";
    }
    out << "    mass: " << n(o.mass) << "\n    friction: " << n(o.friction) << "\n";
    out << "    colour: [" << n(o.colour.x()) << ", " << n(o.colour.y()) << ", " << n(o.colour.z()) << "]\n";
    // rpy as the loader composes it: Rz(yaw) Ry(pitch) Rx(roll).
    const Eigen::Vector3d ypr = o.pose.linear().eulerAngles(2, 1, 0);
    const Eigen::Vector3d p = o.pose.translation();
    out << "    pose: {xyz: [" << n(p.x()) << ", " << n(p.y()) << ", " << n(p.z()) << "], rpy: [" << n(ypr.z()) << ", "
        << n(ypr.y()) << ", " << n(ypr.x()) << "]}\n";
  }
  return out.str();
}

SceneDescription loadSceneFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), path);
}

}  // namespace pr2_sim_bullet
