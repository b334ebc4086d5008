/**
 * @file gripper_model.h
 * @brief Box model of the PR2 parallel-jaw gripper (paper figure 5, design notes section 2).
 */
#pragma once

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp_adjust {

/// Axis-aligned box in the gripper frame G (Gx approach, Gy between the fingertips, Gz by the right-hand rule).
struct Box {
  Eigen::Vector3f min = Eigen::Vector3f::Zero();  ///< min corner, m
  Eigen::Vector3f max = Eigen::Vector3f::Zero();  ///< max corner, m

  /// Closed-interval test, so a point on a face belongs to the box.
  bool contains(const Eigen::Vector3f& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y() && p.z() >= min.z() &&
           p.z() <= max.z();
  }
  Eigen::Vector3f centre() const { return 0.5f * (min + max); }
  Eigen::Vector3f size() const { return max - min; }
  /// The eight corners, bit i of the index choosing max (1) or min (0) along axis i.
  std::array<Eigen::Vector3f, 8> corners() const;
  /// Box grown by @p margin on every side.
  Box inflated(float margin) const;
  /// True when the segment from @p a to @p b meets the box (closed, as contains(); slab method).
  bool intersectsSegment(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const;
};

/// The boxes of the model. kSpace lies between the fingers; kTarget is nested inside kSpace.
enum class BoxId { kPalm = 0, kLeftFinger = 1, kRightFinger = 2, kSpace = 3, kTarget = 4 };
constexpr int kNumBoxes = 5;
/// Lower-case name used in YAML files and marker namespaces ("palm", "left_finger", ...).
const char* boxName(BoxId id);

/// Error in a model file: names the file and the field.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/**
 * @brief Palm, two fingers, the space between them and the target box, in frame G.
 *
 * The defaults are the cluster planner's boxes of the same group and era; the target box size is not published,
 * so ours is recessed 7 mm from the fingertip front and 20 mm from each pad (design notes section 2).
 */
class GripperModel {
 public:
  /// Design-notes defaults (see the table in the package README).
  GripperModel();

  /// Loads a model from YAML: a map of box name -> {min: [x, y, z], max: [x, y, z]}, plus optional
  /// max_opening and sight (a map of palm, left_finger, right_finger -> {min, max}: see sightBox()). Missing boxes
  /// keep their defaults. Throws ModelError naming the file and field.
  static GripperModel fromYamlFile(const std::string& path);
  /// As fromYamlFile, from text; @p source names it in error messages.
  static GripperModel fromYamlString(const std::string& text, const std::string& source = "<string>");

  const Box& box(BoxId id) const { return boxes_[static_cast<int>(id)]; }
  /// Replaces one box; throws ModelError if the result does not validate().
  void setBox(BoxId id, const Box& box);
  const std::array<Box, kNumBoxes>& boxes() const { return boxes_; }
  /**
   * @brief The palm or a finger (@p id kPalm, kLeftFinger or kRightFinger) as the camera sees it: what hides the
   * points behind it (removeHandPoints). The collision boxes are larger than the real links (a margin for the
   * search), and real surfaces seen beside a link would be lost behind its collision box; a model file gives the
   * links' true extent under `sight`. Without it, the collision box.
   */
  const Box& sightBox(BoxId id) const;

  /// Empty if the model is consistent, otherwise what is wrong (non-finite or inverted box, target outside space).
  std::string validate() const;

  /// Centre of the palm's front face (x = palm max x), the reference of the centroid feature.
  Eigen::Vector3f palmFrontCentre() const;
  /// Smallest box holding all boxes of the model.
  Box bounds() const;
  /// Largest distance from @p pivot to a corner of bounds(): how far any model point moves per radian about it.
  float radiusAbout(const Eigen::Vector3f& pivot) const;
  /// Maximum finger gap, m (PR2: 0.09).
  double maxOpening() const { return max_opening_; }

  /// Bit mask (1 << BoxId) of the boxes containing @p p_g, a point in frame G.
  unsigned classify(const Eigen::Vector3f& p_g) const;
  /// Indices of the points (given in the world frame) inside box @p id of the model posed at @p world_from_gripper.
  std::vector<int> pointsInBox(const std::vector<Eigen::Vector3f>& points_world,
                               const Eigen::Isometry3f& world_from_gripper, BoxId id) const;

 private:
  std::array<Box, kNumBoxes> boxes_;
  double max_opening_ = 0.09;
  /// sightBox()'s boxes for palm, left and right finger (BoxId order), where a model file gave them.
  std::array<Box, 3> sight_;
  std::array<bool, 3> has_sight_{};
};

}  // namespace grasp_adjust
