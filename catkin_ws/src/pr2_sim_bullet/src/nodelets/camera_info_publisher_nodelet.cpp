#include "camera_info_publisher.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace pr2_sim_bullet {

/// Nodelet shim for CameraInfoPublisher.
class CameraInfoPublisherNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { impl_ = std::make_unique<CameraInfoPublisher>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<CameraInfoPublisher> impl_;
};

}  // namespace pr2_sim_bullet

PLUGINLIB_EXPORT_CLASS(pr2_sim_bullet::CameraInfoPublisherNodelet, nodelet::Nodelet)
