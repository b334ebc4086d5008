/**
 * @file scene.h
 * @brief Scene files: a table and objects, loaded from YAML and validated (the format is in the package README).
 */
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pr2_sim_bullet {

/// Error in a scene file: the message names the file, the object and the field.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Shapes of scene objects and links. Meshes collide as their convex hull.
enum class ShapeType { kBox, kCylinder, kSphere, kMesh };

/// A triangle mesh in an object's frame (m), as read from a mesh file and scaled.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<uint32_t> indices;  ///< three per triangle
};

/// Reads every mesh of an OBJ, STL or DAE file (through assimp, node transforms applied), scaled per axis.
/// Throws SceneError naming @p where when the file is missing, unreadable or holds no triangles.
std::shared_ptr<const TriangleMesh> loadMeshFile(const std::string& path, const Eigen::Vector3d& scale,
                                                 const std::string& where);

/// One primitive or mesh of an object's or a link's geometry.
struct ShapePart {
  ShapeType shape = ShapeType::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();            ///< as ObjectDescription::size
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< link_from_part
  std::shared_ptr<const TriangleMesh> mesh;                  ///< kMesh only
};

/// One object of a scene.
struct ObjectDescription {
  std::string name;
  ShapeType shape = ShapeType::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: x y z extents; cylinder: diameter, diameter, height
                                                   ///< (axis z); sphere: diameter (all three); mesh: the extents of
                                                   ///< its bounding box, m
  /// Cylinders only, m: 0 for a solid cylinder; between 0 and the diameter for a hollow one (a roll of tape), which
  /// then collides and renders as its collision_parts and visual_parts (makeHollowCylinder).
  double inner_diameter = 0;
  std::shared_ptr<const TriangleMesh> mesh;  ///< kMesh only: the surface, in the object frame
  std::string mesh_path;                     ///< kMesh only: the file it came from
  bool decompose = false;                    ///< kMesh only: collide as convex pieces (HACD), not one hull
  /// Objects given as URDF files: the link's collision and visual parts (then shape, size and mesh describe only
  /// their bounding box, for placing the object).
  std::vector<ShapePart> collision_parts, visual_parts;
  std::string urdf_path;
  double mass = 0.1;  ///< kg, > 0
  /// Friction factor. Bullet multiplies the two bodies' factors; the table's 1.0 makes this the coefficient
  /// against the table, and the fingertip pads' 1.0 the coefficient against the pads.
  double friction = 0.6;
  Eigen::Vector3d colour = Eigen::Vector3d(0.7, 0.7, 0.7);  ///< RGB in [0, 1]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();   ///< world_from_object (object centred at its origin)
};

/// Segments of a hollow cylinder's wall (makeHollowCylinder).
constexpr int kHollowCylinderSegments = 16;

/**
 * @brief Makes the cylinder @p o hollow with @p inner_diameter (0 < inner_diameter < o.size.x(), m): its collision and
 * visual parts become kHollowCylinderSegments boxes as thick as the wall and as tall as the cylinder, their outer
 * faces the 16-gon around the outer diameter and their inner faces the one around the inner diameter.
 *
 * Boxes rather than a triangle mesh because Bullet collides a moving mesh as its convex hull, which fills the hole
 * (a decomposition works, but gives pieces that depend on HACD's parameters); a finger fits in the hole of the
 * paper's roll of duct tape, and the hole is what a hand grasps it by. Throws SceneError when @p o is no cylinder or
 * @p inner_diameter is out of range.
 */
void makeHollowCylinder(ObjectDescription& o, double inner_diameter);

/// The table: a static box whose top face is at `height`, centred at (x, y).
struct TableDescription {
  double height = 0.75;                              ///< m, top face in the world frame
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m
  Eigen::Vector2d size = Eigen::Vector2d(1.2, 0.8);  ///< m, x and y extents
  double friction = 1.0;                             ///< friction factor (see ObjectDescription::friction)
};

/// The bin beside the table that clear_table drops objects into: a static open box (bottom and four walls, 1 cm
/// thick) standing on the floor (z = 0), on the robot's right of the table by default.
struct BinDescription {
  bool enabled = true;
  Eigen::Vector2d centre = Eigen::Vector2d(0.0, -0.65);  ///< m, x, y; parseScene: table centre, 0.25 m past its -y edge
  Eigen::Vector2d size = Eigen::Vector2d(0.36, 0.36);    ///< m, inner x and y extents
  double rim_height = 0.55;                              ///< m, z of the walls' top (below the table top)
  double depth = 0.25;                                   ///< m, inner depth (rim to the bottom's top face)
};

struct SceneDescription {
  std::string source;  ///< file it came from
  TableDescription table;
  BinDescription bin;
  std::vector<ObjectDescription> objects;
  double settle_time = 0.0;  ///< s of simulation before the scene starts (objects come to rest)
};

/// The bin's default for @p table: same x as its centre, 0.25 m past its -y edge (the robot's right).
BinDescription defaultBin(const TableDescription& table);

/// Parses a scene file. Throws SceneError naming the file, the object (index and name) and the field.
SceneDescription loadSceneFile(const std::string& path);
/// The scene in the file format (mesh and URDF objects by their resolved paths); parseScene() reads it back.
std::string sceneToYaml(const SceneDescription& scene);
/// As loadSceneFile, from text; @p source names it in errors.
SceneDescription parseScene(const std::string& yaml_text, const std::string& source);

}  // namespace pr2_sim_bullet
