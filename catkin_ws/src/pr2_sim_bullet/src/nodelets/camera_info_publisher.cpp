#include "camera_info_publisher.h"

#include "pr2_sim_bullet/camera_model.h"

#include <sensor_msgs/CameraInfo.h>

#include <algorithm>

namespace pr2_sim_bullet {

namespace {
sensor_msgs::CameraInfoPtr toMsg(const Calibration& c, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::CameraInfoPtr msg(new sensor_msgs::CameraInfo);
  msg->header.frame_id = frame;
  msg->header.stamp = stamp;
  msg->width = c.width;
  msg->height = c.height;
  msg->distortion_model = "plumb_bob";
  msg->D.assign(c.D.begin(), c.D.end());
  std::copy(c.K.begin(), c.K.end(), msg->K.begin());
  std::copy(c.R.begin(), c.R.end(), msg->R.begin());
  std::copy(c.P.begin(), c.P.end(), msg->P.begin());
  return msg;
}
}  // namespace

CameraInfoPublisher::CameraInfoPublisher(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  double rate = 30.0;  // Hz, the WGE100 frame rate
  pnh_.param("rate", rate, rate);
  pnh_.param("baseline", baseline_, baseline_);  // m, 30 mm on the paper's gripper camera
  pnh_.param<std::string>("left_frame", left_frame_, "gripper_stereo_left_optical_frame");
  pnh_.param<std::string>("right_frame", right_frame_, "gripper_stereo_right_optical_frame");
  if (!(rate > 0 && rate <= 1000)) {
    ROS_ERROR("~rate must be in (0, 1000] Hz, not %f; using 30", rate);
    rate = 30.0;
  }
  if (!(baseline_ > 0 && baseline_ < 1)) {
    ROS_ERROR("~baseline must be in (0, 1) m, not %f; using 0.03", baseline_);
    baseline_ = 0.03;
  }
  left_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("gripper_stereo/left/camera_info", 1);
  right_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("gripper_stereo/right/camera_info", 1);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &CameraInfoPublisher::tick, this);
}

void CameraInfoPublisher::tick(const ros::TimerEvent&) {
  if (left_pub_.getNumSubscribers() == 0 && right_pub_.getNumSubscribers() == 0) return;
  const CameraModel model = CameraModel::wge100Gripper();
  const ros::Time stamp = ros::Time::now();  // one stamp for both cameras of the pair
  left_pub_.publish(toMsg(model.calibration(0.0), left_frame_, stamp));
  right_pub_.publish(toMsg(model.calibration(baseline_), right_frame_, stamp));
}

}  // namespace pr2_sim_bullet
