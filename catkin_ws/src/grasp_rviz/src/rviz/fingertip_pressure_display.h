/**
 * @file fingertip_pressure_display.h
 * @brief rviz display of reactive_tactile/PressureState: both fingertips' 22 cells at their true geometry.
 */
#pragma once

#ifndef Q_MOC_RUN
#include "grasp_rviz/colour_map.h"
#include "reactive_tactile/PressureState.h"
#include "reactive_tactile/contact_detector.h"

#include <ros/ros.h>
#include <rviz/display.h>

#include <array>
#include <memory>
#endif

namespace Ogre {
class SceneNode;
}
namespace rviz {
class BoolProperty;
class EnumProperty;
class FloatProperty;
class IntProperty;
class RosTopicProperty;
class Shape;
class TfFrameProperty;
}  // namespace rviz

namespace grasp_rviz {

/**
 * @brief Draws the cells of both fingertips in their tf frames, coloured by pressure above a baseline.
 *
 * The baseline is reactive_tactile's ContactDetector (the same zeroing, margins and drift tracking the reactive
 * grasp uses), zeroed from the first samples after the display starts or is reset, so what rviz shows as a contact
 * is what the grasp controller reacts to. Cells in contact get a white frame; the status lists the touched regions.
 */
class FingertipPressureDisplay : public rviz::Display {
  Q_OBJECT
 public:
  FingertipPressureDisplay();
  ~FingertipPressureDisplay() override;

  void onInitialize() override;
  void update(float wall_dt, float ros_dt) override;
  /// Also re-zeroes the baseline (rviz's "Reset" button), so a drifted sensor can be zeroed from the GUI.
  void reset() override;

 protected:
  void onEnable() override;
  void onDisable() override;

 private Q_SLOTS:
  void updateTopic();
  void updateGeometry();
  void updateZeroing();

 private:
  struct FingerVisual {
    Ogre::SceneNode* node = nullptr;
    std::array<std::unique_ptr<rviz::Shape>, reactive_tactile::kCellsPerFinger> cells;
    std::array<std::unique_ptr<rviz::Shape>, reactive_tactile::kCellsPerFinger> frames;  // contact outline
  };

  void subscribe();
  void unsubscribe();
  void onMessage(const reactive_tactile::PressureStateConstPtr& msg);
  void recolour();
  void placeFinger(int f, const std::string& frame);

  rviz::RosTopicProperty* topic_property_;
  rviz::TfFrameProperty* frame_property_[2];
  rviz::FloatProperty* full_scale_property_;
  rviz::EnumProperty* colour_map_property_;
  rviz::FloatProperty* scale_property_;
  rviz::BoolProperty* show_contacts_property_;
  rviz::IntProperty* zero_samples_property_;

  ros::Subscriber sub_;
  std::unique_ptr<reactive_tactile::ContactDetector> detector_;
  std::array<FingerVisual, 2> fingers_;
  std::array<std::array<bool, reactive_tactile::kCellsPerFinger>, 2> framed_{};  ///< cells drawn with a frame
  bool have_sample_ = false;
  uint64_t samples_ = 0;
  bool baseline_logged_ = false;
};

}  // namespace grasp_rviz
