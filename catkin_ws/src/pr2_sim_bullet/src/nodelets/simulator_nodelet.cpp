#include "simulator.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace pr2_sim_bullet {

/// Nodelet shim for Simulator (so the stereo driver can share its manager and receive frames zero-copy).
class SimulatorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { impl_ = std::make_unique<Simulator>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<Simulator> impl_;
};

}  // namespace pr2_sim_bullet

PLUGINLIB_EXPORT_CLASS(pr2_sim_bullet::SimulatorNodelet, nodelet::Nodelet)
