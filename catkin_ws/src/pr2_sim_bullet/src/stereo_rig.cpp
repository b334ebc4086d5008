#include "pr2_sim_bullet/stereo_rig.h"

namespace pr2_sim_bullet {

StereoRig::StereoRig(Renderer& renderer, const CameraModel& camera, const ProjectorSpec& projector,
                     const StereoRigFrames& frames)
    : renderer_(renderer), camera_(camera), projector_(projector), frames_(frames) {}

void StereoRig::setMode(ProjectorMode mode) {
  mode_ = mode;
  since_mode_ = 0;
}

StereoFrame StereoRig::capture(const World& world, bool with_depth) {
  StereoFrame frame;
  frame.sequence = sequence_++;
  frame.projector_on = mode_ == ProjectorMode::kOn || (mode_ == ProjectorMode::kAlternate && since_mode_ % 2 == 0);
  ++since_mode_;
  // One world state for both exposures: the pair is synchronised like the WGE100s (sub-millisecond).
  const std::vector<VisualPart> parts = world.visuals();
  ProjectorSpec lit = projector_;
  lit.pose = world.gripperFramePose(frames_.projector);
  const ProjectorSpec* p = frame.projector_on ? &lit : nullptr;
  frame.left = renderer_.render(camera_, world.gripperFramePose(frames_.left), parts, p, with_depth);
  frame.right = renderer_.render(camera_, world.gripperFramePose(frames_.right), parts, p, with_depth);
  return frame;
}

}  // namespace pr2_sim_bullet
