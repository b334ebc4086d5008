#include "texture_classifier.h"

#include "gripper_stereo_driver/ProjectorState.h"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

namespace gripper_stereo_driver {

namespace {
double thresholdParam(ros::NodeHandle& pnh) {
  double t = 8.0;  // mean |Laplacian| in grey levels separating lit from unlit frames (see test frames)
  pnh.param("threshold", t, t);
  if (!(t > 0)) {
    ROS_ERROR("~threshold must be positive, not %f; using 8", t);
    t = 8.0;
  }
  return t;
}
}  // namespace

TextureClassifier::TextureClassifier(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), classifier_(thresholdParam(pnh_)) {
  auto status = [this](const ros::SingleSubscriberPublisher&) { connect(); };
  std::lock_guard<std::mutex> lock(mutex_);
  pub_ = nh_.advertise<ProjectorState>("projector_state", 10, status, status);
}

void TextureClassifier::connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pub_.getNumSubscribers() == 0) {
    sub_.shutdown();
  } else if (!sub_) {
    sub_ = nh_.subscribe("image", 2, &TextureClassifier::callback, this);
  }
}

void TextureClassifier::callback(const sensor_msgs::ImageConstPtr& image) {
  namespace enc = sensor_msgs::image_encodings;
  cv_bridge::CvImageConstPtr grey;
  try {
    if (image->encoding == enc::MONO8) {
      grey = cv_bridge::toCvShare(image);
    } else if (enc::isBayer(image->encoding) || enc::isColor(image->encoding)) {
      grey = cv_bridge::toCvCopy(image, enc::MONO8);  // debayers or converts, into a new buffer
    } else {
      ROS_ERROR_THROTTLE(2.0, "texture_classifier: unsupported encoding '%s'", image->encoding.c_str());
      return;
    }
  } catch (const cv_bridge::Exception& e) {
    ROS_ERROR_THROTTLE(2.0, "texture_classifier: cannot read image: %s", e.what());
    return;
  }
  ProjectorStatePtr state(new ProjectorState);
  state->header = image->header;
  state->mode = ProjectorState::MODE_ALTERNATE;  // a free-running projector: the state is only observed
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state->lit = classifier_.classify(textureEnergy(grey->image));
  }
  pub_.publish(state);
}

}  // namespace gripper_stereo_driver
