#include "pressure_markers.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

namespace reactive_tactile {

/// Nodelet shim for PressureMarkers.
class PressureMarkersNodelet : public nodelet::Nodelet {
 private:
  void onInit() override { impl_ = std::make_unique<PressureMarkers>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<PressureMarkers> impl_;
};

}  // namespace reactive_tactile

PLUGINLIB_EXPORT_CLASS(reactive_tactile::PressureMarkersNodelet, nodelet::Nodelet)
