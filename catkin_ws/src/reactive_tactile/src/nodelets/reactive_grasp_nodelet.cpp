#include "reactive_grasp_server.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace reactive_tactile {

/// Nodelet shim for ReactiveGraspServer. The multi-threaded handles let a blocking service run beside the action's
/// goal and cancel callbacks.
class ReactiveGraspNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { impl_ = std::make_unique<ReactiveGraspServer>(getMTNodeHandle(), getMTPrivateNodeHandle()); }
  std::unique_ptr<ReactiveGraspServer> impl_;
};

}  // namespace reactive_tactile

PLUGINLIB_EXPORT_CLASS(reactive_tactile::ReactiveGraspNodelet, nodelet::Nodelet)
