#include "fingertip_pressure_display.h"

#include "reactive_tactile/fingertip_layout.h"

#include <OgreSceneManager.h>
#include <OgreSceneNode.h>
#include <rviz/display_context.h>
#include <rviz/frame_manager.h>
#include <rviz/ogre_helpers/shape.h>
#include <rviz/properties/bool_property.h>
#include <rviz/properties/enum_property.h>
#include <rviz/properties/float_property.h>
#include <rviz/properties/int_property.h>
#include <rviz/properties/ros_topic_property.h>
#include <rviz/properties/tf_frame_property.h>
#include <pluginlib/class_list_macros.hpp>

#include <string>

namespace grasp_rviz {

using reactive_tactile::Cell;
using reactive_tactile::ContactDetector;
using reactive_tactile::ContactParams;
using reactive_tactile::Finger;
using reactive_tactile::FingertipLayout;
using reactive_tactile::kCellsPerFinger;
using reactive_tactile::Region;

namespace {
constexpr float kCellThickness = 0.002f;  // m: the cells are drawn as thin tiles on the fingertip's faces
constexpr float kFrameGrowth = 1.35f;     // contact outline, relative to the cell
const char* const kFingerName[2] = {"left", "right"};
Finger fingerOf(int f) { return f == 0 ? Finger::kLeft : Finger::kRight; }
}  // namespace

FingertipPressureDisplay::FingertipPressureDisplay() {
  topic_property_ = new rviz::RosTopicProperty(
      "Topic", "pressure", QString::fromStdString(ros::message_traits::datatype<reactive_tactile::PressureState>()),
      "reactive_tactile/PressureState topic (the PR2's pr2_msgs/PressureState layout).", this, SLOT(updateTopic()));
  // The frames of the PR2's right gripper, which the simulator and the pipelines use.
  frame_property_[0] =
      new rviz::TfFrameProperty("Left frame", "r_gripper_l_finger_tip_link",
                                "tf frame of the left fingertip (cells in its coordinates).", this, nullptr, false);
  frame_property_[1] = new rviz::TfFrameProperty("Right frame", "r_gripper_r_finger_tip_link",
                                                 "tf frame of the right fingertip.", this, nullptr, false);
  full_scale_property_ = new rviz::FloatProperty(
      "Full scale", 2.0, "N above the baseline drawn at the top of the colour map (a light touch is 0.2-1 N per cell).",
      this, SLOT(updateGeometry()));
  full_scale_property_->setMin(0.01f);
  colour_map_property_ = new rviz::EnumProperty("Colour map", colourMapName(ColourMap::kViridis), "Pressure to colour.",
                                                this, SLOT(updateGeometry()));
  for (ColourMap m : colourMaps()) colour_map_property_->addOptionStd(colourMapName(m), static_cast<int>(m));
  scale_property_ = new rviz::FloatProperty(
      "Scale", 1.0, "Size of the drawn cells relative to the real ones (larger to read them from far away).", this,
      SLOT(updateGeometry()));
  scale_property_->setMin(0.1f);
  scale_property_->setMax(10.0f);
  show_contacts_property_ = new rviz::BoolProperty(
      "Show contacts", true, "Frame the cells the contact detector reports as touching.", this, SLOT(updateGeometry()));
  zero_samples_property_ = new rviz::IntProperty(
      "Zero samples", ContactParams().full_reset_samples,
      "Samples (one per 50 ms) that make the baseline after the display starts or Reset is pressed.", this,
      SLOT(updateZeroing()));
  zero_samples_property_->setMin(1);
  zero_samples_property_->setMax(1000);
}

FingertipPressureDisplay::~FingertipPressureDisplay() {
  unsubscribe();
  for (FingerVisual& v : fingers_) {
    for (auto& c : v.cells) c.reset();
    for (auto& c : v.frames) c.reset();
    if (v.node) scene_manager_->destroySceneNode(v.node);
  }
}

void FingertipPressureDisplay::onInitialize() {
  for (int f = 0; f < 2; ++f) {
    frame_property_[f]->setFrameManager(context_->getFrameManager());
    FingerVisual& v = fingers_[f];
    v.node = scene_node_->createChildSceneNode();
    for (int i = 0; i < kCellsPerFinger; ++i) {
      v.cells[i] = std::make_unique<rviz::Shape>(rviz::Shape::Cube, scene_manager_, v.node);
      v.frames[i] = std::make_unique<rviz::Shape>(rviz::Shape::Cube, scene_manager_, v.node);
    }
  }
  updateZeroing();
  updateGeometry();
}

void FingertipPressureDisplay::updateZeroing() {
  ContactParams p;
  p.full_reset_samples = zero_samples_property_->getInt();
  p.short_reset_samples = std::min(p.short_reset_samples, p.full_reset_samples);
  detector_ = std::make_unique<ContactDetector>(p);
  detector_->reset(ContactDetector::Reset::kFull);
  samples_ = 0;
  baseline_logged_ = false;
  setStatus(rviz::StatusProperty::Warn, "Baseline", "zeroing: keep the fingertips free");
  recolour();
}

void FingertipPressureDisplay::reset() {
  rviz::Display::reset();
  updateZeroing();
}

void FingertipPressureDisplay::onEnable() { subscribe(); }
void FingertipPressureDisplay::onDisable() {
  unsubscribe();
  scene_node_->setVisible(false);
}

void FingertipPressureDisplay::updateTopic() {
  unsubscribe();
  reset();
  subscribe();
}

void FingertipPressureDisplay::subscribe() {
  if (!isEnabled() || topic_property_->getTopicStd().empty()) return;
  try {
    // update_nh_ is served by rviz's render loop: the callback runs in the GUI thread, next to the Ogre objects.
    sub_ = update_nh_.subscribe(topic_property_->getTopicStd(), 10, &FingertipPressureDisplay::onMessage, this);
    setStatus(rviz::StatusProperty::Ok, "Topic", "subscribed");
  } catch (const ros::Exception& e) {
    setStatus(rviz::StatusProperty::Error, "Topic", QString("cannot subscribe: ") + e.what());
  }
}

void FingertipPressureDisplay::unsubscribe() { sub_.shutdown(); }

void FingertipPressureDisplay::onMessage(const reactive_tactile::PressureStateConstPtr& msg) {
  const std::string error = detector_->update(msg->header.stamp.toSec(), msg->l_finger_tip, msg->r_finger_tip);
  if (!error.empty()) {
    // A bad sample changes nothing: the last good colours stay.
    setStatusStd(rviz::StatusProperty::Error, "Message", error);
    ROS_ERROR_THROTTLE(5.0, "grasp_rviz: fingertip pressure on %s: %s", topic_property_->getTopicStd().c_str(),
                       error.c_str());
    return;
  }
  deleteStatus("Message");
  have_sample_ = true;
  ++samples_;
  if (detector_->zeroed() && !baseline_logged_) {
    // Once per zeroing, so a log (or a test) can tell when the colours start to mean something.
    ROS_INFO("grasp_rviz: fingertip pressure: baseline set from %d samples", zero_samples_property_->getInt());
    baseline_logged_ = true;
  }
  if (detector_->zeroed()) {
    setStatusStd(rviz::StatusProperty::Ok, "Baseline",
                 "set (" + std::to_string(zero_samples_property_->getInt()) + " samples; Reset re-zeroes)");
  }
  std::string contacts;
  for (int f = 0; f < 2; ++f) {
    const auto& c = detector_->finger(fingerOf(f));
    std::string regions;
    for (Region r : {Region::kPad, Region::kTip, Region::kSide, Region::kBack}) {
      if (c.touches(r)) regions += std::string(regions.empty() ? "" : "+") + reactive_tactile::regionName(r);
    }
    char force[32];
    std::snprintf(force, sizeof(force), " %.2f N", c.force);
    contacts += std::string(f ? "; " : "") + kFingerName[f] + ": " + (regions.empty() ? "none" : regions + force);
  }
  setStatusStd(rviz::StatusProperty::Ok, "Contacts", detector_->zeroed() ? contacts : "(baseline not set)");
  recolour();
}

void FingertipPressureDisplay::updateGeometry() {
  const float scale = scale_property_->getFloat();
  for (int f = 0; f < 2; ++f) {
    const FingertipLayout& layout = FingertipLayout::get(fingerOf(f));
    for (const Cell& cell : layout.cells()) {
      const Eigen::Vector3f size = cell.boxSize(kCellThickness) * scale;
      // Cells stay centred on the true surface; scaling grows them about their centre.
      fingers_[f].cells[cell.index]->setPosition(Ogre::Vector3(cell.centre.x(), cell.centre.y(), cell.centre.z()));
      fingers_[f].cells[cell.index]->setScale(Ogre::Vector3(size.x(), size.y(), size.z()));
      const Eigen::Vector3f frame = cell.boxSize(kCellThickness * 0.5f) * scale * kFrameGrowth;
      const Eigen::Vector3f inset = cell.centre - cell.normal * kCellThickness * scale;
      fingers_[f].frames[cell.index]->setPosition(Ogre::Vector3(inset.x(), inset.y(), inset.z()));
      fingers_[f].frames[cell.index]->setScale(Ogre::Vector3(frame.x(), frame.y(), frame.z()));
    }
  }
  recolour();
}

void FingertipPressureDisplay::recolour() {
  if (!detector_ || !fingers_[0].node) return;
  const auto map = static_cast<ColourMap>(colour_map_property_->getOptionInt());
  const double full = full_scale_property_->getFloat();
  const bool zeroed = detector_->zeroed() && have_sample_;
  for (int f = 0; f < 2; ++f) {
    const auto& contact = detector_->finger(fingerOf(f));
    for (int i = 0; i < kCellsPerFinger; ++i) {
      // Until the baseline is set every cell shows the low end: raw counts differ per cell by hundreds.
      const Rgb c = colourAt(map, zeroed ? normalise(contact.newtons[i], 0.0, full) : 0.0);
      fingers_[f].cells[i]->setColor(c.r, c.g, c.b, 1.0f);
      framed_[f][i] = zeroed && show_contacts_property_->getBool() && contact.cell[i];
      fingers_[f].frames[i]->setColor(1.0f, 1.0f, 1.0f, 0.6f);
    }
  }
}

void FingertipPressureDisplay::placeFinger(int f, const std::string& frame) {
  Ogre::Vector3 position;
  Ogre::Quaternion orientation;
  if (!context_->getFrameManager()->getTransform(frame, ros::Time(), position, orientation)) {
    fingers_[f].node->setVisible(false);
    setStatusStd(rviz::StatusProperty::Error, std::string("Transform ") + kFingerName[f],
                 "no transform from '" + frame + "' to the fixed frame '" + fixed_frame_.toStdString() + "'");
    return;
  }
  deleteStatusStd(std::string("Transform ") + kFingerName[f]);
  fingers_[f].node->setVisible(true);
  fingers_[f].node->setPosition(position);
  fingers_[f].node->setOrientation(orientation);
}

void FingertipPressureDisplay::update(float /*wall_dt*/, float /*ros_dt*/) {
  scene_node_->setVisible(have_sample_);
  if (!have_sample_) {
    setStatus(rviz::StatusProperty::Warn, "Topic", "no message received yet");
    return;
  }
  setStatus(rviz::StatusProperty::Ok, "Topic", QString::number(samples_) + " messages received");
  for (int f = 0; f < 2; ++f) {
    placeFinger(f, frame_property_[f]->getFrameStd());
    // After the parents' setVisible, which cascades to every child: only the touching cells keep their frame.
    for (int i = 0; i < kCellsPerFinger; ++i) fingers_[f].frames[i]->getRootNode()->setVisible(framed_[f][i]);
  }
}

}  // namespace grasp_rviz

PLUGINLIB_EXPORT_CLASS(grasp_rviz::FingertipPressureDisplay, rviz::Display)
