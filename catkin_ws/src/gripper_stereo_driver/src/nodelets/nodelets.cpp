// Nodelet shims: each loads one ROS-layer class with the nodelet's (nh, pnh).
#include "camera_source.h"
#include "projector_sync.h"
#include "stereo_cloud.h"
#include "stereo_disparity.h"
#include "stereo_rectify.h"
#include "texture_classifier.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace gripper_stereo_driver {

template <class T>
class Shim : public nodelet::Nodelet {
  void onInit() override { impl_ = std::make_unique<T>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<T> impl_;
};

class CameraSourceNodelet : public Shim<CameraSource> {};
class ProjectorSyncNodelet : public Shim<ProjectorSync> {};
class RectifyNodelet : public Shim<StereoRectify> {};
class DisparityNodelet : public Shim<StereoDisparity> {};
class PointCloudNodelet : public Shim<StereoCloud> {};
class TextureClassifierNodelet : public Shim<TextureClassifier> {};

}  // namespace gripper_stereo_driver

PLUGINLIB_EXPORT_CLASS(gripper_stereo_driver::CameraSourceNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(gripper_stereo_driver::ProjectorSyncNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(gripper_stereo_driver::RectifyNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(gripper_stereo_driver::DisparityNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(gripper_stereo_driver::PointCloudNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(gripper_stereo_driver::TextureClassifierNodelet, nodelet::Nodelet)
