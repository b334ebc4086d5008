#include "texture_classifier.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace gripper_stereo_driver {

/// Nodelet shim for TextureClassifier.
class TextureClassifierNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { impl_ = std::make_unique<TextureClassifier>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<TextureClassifier> impl_;
};

}  // namespace gripper_stereo_driver

PLUGINLIB_EXPORT_CLASS(gripper_stereo_driver::TextureClassifierNodelet, nodelet::Nodelet)
