/**
 * @file stereo_rig.h
 * @brief The gripper's stereo camera and dot projector as one sensor: projector modes and frame tagging.
 */
#pragma once

#include "pr2_sim_bullet/renderer.h"
#include "pr2_sim_bullet/world.h"

#include <cstdint>
#include <string>

namespace pr2_sim_bullet {

/// Projector modes of the robot's gripper camera driver: off, on, or on every other frame (textured frames for
/// stereo, plain frames for people, as the PR2's "alternate" camera topics).
enum class ProjectorMode { kOff, kOn, kAlternate };

/// One exposure of both cameras: the same instant, the same projector state.
struct StereoFrame {
  uint64_t sequence = 0;      ///< counts captures from 0
  bool projector_on = false;  ///< the projector state during this exposure
  RenderOutput left, right;
};

/// Frame names of the gripper URDF the rig renders from.
struct StereoRigFrames {
  std::string left = "r_gripper_stereo_left_optical_frame";
  std::string right = "r_gripper_stereo_right_optical_frame";
  std::string projector = "r_gripper_projector_optical_frame";
};

/**
 * @brief Renders both gripper cameras at the hand's current pose, with the projector lit according to the mode.
 * In alternate mode the first frame after setMode() is lit, then every other one.
 */
class StereoRig {
 public:
  StereoRig(Renderer& renderer, const CameraModel& camera, const ProjectorSpec& projector = ProjectorSpec(),
            const StereoRigFrames& frames = StereoRigFrames());
  void setMode(ProjectorMode mode);
  ProjectorMode mode() const { return mode_; }
  /// The next pair; its depth images are left empty without @p with_depth. Throws std::logic_error when the world
  /// has no gripper, std::out_of_range for a missing frame.
  StereoFrame capture(const World& world, bool with_depth = true);
  const CameraModel& camera() const { return camera_; }

 private:
  Renderer& renderer_;
  CameraModel camera_;
  ProjectorSpec projector_;
  StereoRigFrames frames_;
  ProjectorMode mode_ = ProjectorMode::kOff;
  uint64_t sequence_ = 0;
  uint64_t since_mode_ = 0;
};

}  // namespace pr2_sim_bullet
