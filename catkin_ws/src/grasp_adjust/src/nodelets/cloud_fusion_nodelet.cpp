#include "cloud_fusion_server.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace grasp_adjust {

/// Nodelet shim for CloudFusionServer.
class CloudFusionNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { server_ = std::make_unique<CloudFusionServer>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<CloudFusionServer> server_;
};

}  // namespace grasp_adjust

PLUGINLIB_EXPORT_CLASS(grasp_adjust::CloudFusionNodelet, nodelet::Nodelet)
