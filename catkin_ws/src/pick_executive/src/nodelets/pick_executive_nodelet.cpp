#include "pick_executive.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace pick_executive {

/// Nodelet shim for PickExecutive. The multi-threaded handles let the subscriptions and the sub-actions' callbacks
/// run while the action's execute thread waits on them.
class PickExecutiveNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { impl_ = std::make_unique<PickExecutive>(getMTNodeHandle(), getMTPrivateNodeHandle()); }
  std::unique_ptr<PickExecutive> impl_;
};

}  // namespace pick_executive

PLUGINLIB_EXPORT_CLASS(pick_executive::PickExecutiveNodelet, nodelet::Nodelet)
