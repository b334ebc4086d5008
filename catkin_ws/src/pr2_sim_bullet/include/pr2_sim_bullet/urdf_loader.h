/**
 * @file urdf_loader.h
 * @brief Rigid links and the PR2 gripper read from plain URDF files through urdfdom.
 */
#pragma once

#include "pr2_sim_bullet/scene.h"

#include <Eigen/Geometry>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace pr2_sim_bullet {

/// A rigid link: geometry, colour and inertia (URDF's link element).
struct LinkDescription {
  std::string name;
  std::vector<ShapePart> collision;
  std::vector<ShapePart> visual;
  Eigen::Vector3d colour = Eigen::Vector3d(0.5, 0.5, 0.5);   ///< first visual's material colour
  double mass = 0;                                           ///< kg
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  ///< in the link frame
};

/// A prismatic finger of the gripper.
struct FingerDescription {
  std::string joint;
  LinkDescription link;                                      ///< the fingertip link, where the pads sit
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< palm_from_fingertip at joint value 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();           ///< joint axis in the palm frame, unit
  double lower = 0, upper = 0;                               ///< m, joint limits
  double effort = 0;                                         ///< N, the finger's maximum force
  double velocity = 0;                                       ///< m/s, the finger's maximum speed
};

/// The gripper: a palm (the root link, whose frame is the planner's frame G) and two prismatic fingers.
struct GripperDescription {
  std::string source;
  LinkDescription palm;
  std::array<FingerDescription, 2> fingers;  ///< [0] left (axis towards +y of the palm), [1] right
  /// Sensor frames on fixed joints from the palm (links without geometry): name -> palm_from_frame.
  std::map<std::string, Eigen::Isometry3d> frames;
  /// Largest gap between the pads, m: the sum of the two upper limits.
  double maxOpening() const { return fingers[0].upper + fingers[1].upper; }
};

/// Reads the gripper URDF: the root link is the palm, two prismatic joints carry the fingertips, fixed joints to
/// links without geometry are sensor frames. Throws SceneError naming the file, the link or joint and the field:
/// not exactly two prismatic joints from the root, a fixed joint to a link with geometry, a link without collision
/// geometry, a mesh (not supported for the gripper), a non-positive mass or size, bad limits.
GripperDescription loadGripperUrdf(const std::string& path);
/// As loadGripperUrdf, from text; @p source names it in errors.
GripperDescription parseGripperUrdf(const std::string& xml, const std::string& source);

/// The first link of an object URDF (its visual, collision and inertial elements), for scene objects given as
/// URDF files; mesh geometry is read from files relative to the URDF (package:// URIs need ROS and are refused).
/// Throws SceneError naming the file, the link and the field when the link has no collision geometry, no positive
/// mass, or a mesh that cannot be read.
LinkDescription loadObjectUrdf(const std::string& path);

}  // namespace pr2_sim_bullet
