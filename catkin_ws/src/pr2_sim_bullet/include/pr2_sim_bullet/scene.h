/**
 * @file scene.h
 * @brief Scene files: a table and objects, loaded from YAML and validated (the format is in the package README).
 */
#pragma once

#include <Eigen/Geometry>

#include <stdexcept>
#include <string>
#include <vector>

namespace pr2_sim_bullet {

/// Error in a scene file: the message names the file, the object and the field.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Primitive shapes; meshes and URDF objects are later work of the simulator issue.
enum class ShapeType { kBox, kCylinder, kSphere };

/// One object of a scene.
struct ObjectDescription {
  std::string name;
  ShapeType shape = ShapeType::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: x y z extents; cylinder: diameter, diameter, height
                                                   ///< (axis z); sphere: diameter (all three), m
  double mass = 0.1;                               ///< kg, > 0
  /// Friction factor. Bullet multiplies the two bodies' factors; the table's 1.0 makes this the coefficient
  /// against the table, and the fingertip pads' 1.0 the coefficient against the pads.
  double friction = 0.6;
  Eigen::Vector3d colour = Eigen::Vector3d(0.7, 0.7, 0.7);  ///< RGB in [0, 1]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();   ///< world_from_object (object centred at its origin)
};

/// The table: a static box whose top face is at `height`, centred at (x, y).
struct TableDescription {
  double height = 0.75;                              ///< m, top face in the world frame
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m
  Eigen::Vector2d size = Eigen::Vector2d(1.2, 0.8);  ///< m, x and y extents
  double friction = 1.0;                             ///< friction factor (see ObjectDescription::friction)
};

struct SceneDescription {
  std::string source;  ///< file it came from
  TableDescription table;
  std::vector<ObjectDescription> objects;
  double settle_time = 0.0;  ///< s of simulation before the scene starts (objects come to rest)
};

/// Parses a scene file. Throws SceneError naming the file, the object (index and name) and the field.
SceneDescription loadSceneFile(const std::string& path);
/// As loadSceneFile, from text; @p source names it in errors.
SceneDescription parseScene(const std::string& yaml_text, const std::string& source);

}  // namespace pr2_sim_bullet
