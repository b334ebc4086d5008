#include "adjust_grasp_server.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace grasp_adjust {

/// Nodelet shim: the server runs on the manager's multi-threaded callback queue.
class AdjustGraspNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { server_ = std::make_unique<AdjustGraspServer>(getMTNodeHandle(), getMTPrivateNodeHandle()); }
  std::unique_ptr<AdjustGraspServer> server_;
};

}  // namespace grasp_adjust

PLUGINLIB_EXPORT_CLASS(grasp_adjust::AdjustGraspNodelet, nodelet::Nodelet)
