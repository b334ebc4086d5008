#include "projector_sync.h"

namespace gripper_stereo_driver {

ServiceProjectorBackend::ServiceProjectorBackend(ros::NodeHandle nh, const std::string& service, double timeout)
    : client_(nh.serviceClient<SetProjectorMode>(service)), service_(nh.resolveName(service)), timeout_(timeout) {}

bool ServiceProjectorBackend::setMode(ProjectorModeValue mode, std::string& error) {
  if (!client_.waitForExistence(ros::Duration(timeout_))) {
    error = "service " + client_.getService() + " is not available";
    return false;
  }
  SetProjectorMode srv;
  srv.request.mode = static_cast<uint8_t>(mode);
  if (!client_.call(srv)) {
    error = "call to " + client_.getService() + " failed";
    return false;
  }
  if (!srv.response.success) {
    error = client_.getService() + " refused: " + srv.response.message;
    return false;
  }
  return true;
}

uint32_t ProjectorSync::Outputs::subscribers() const {
  return image[0].getNumSubscribers() + image[1].getNumSubscribers() + info[0].getNumSubscribers() +
         info[1].getNumSubscribers();
}

ProjectorSync::ProjectorSync(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      inputs_(nh, {"left/image_raw", "left/camera_info", "right/image_raw", "right/camera_info"},
              checkedParam(
                  pnh, "queue_size", 5, [](int q) { return q > 0; }, "positive"),
              checkedParam(
                  pnh, "max_stamp_difference", 0.001, [](double d) { return d >= 0; }, ">= 0"),
              "projector_sync",
              [this](const auto& l, const auto& li, const auto& r, const auto& ri) { onPair(l, li, r, ri); }),
      // s: frames wait this long (in stamp time) for their projector state, and stamps match within 1 ms
      matcher_(0.001,
               checkedParam(
                   pnh, "state_timeout", 0.5, [](double t) { return t > 0; }, "positive"),
               10),
      // mean |Laplacian| (grey levels) between dark and lit frames; see the classifier test frames
      classifier_(checkedParam(
          pnh, "texture_threshold", 8.0, [](double t) { return t > 0; }, "positive")),
      updater_(nh, pnh) {
  // ~mode: 0 off, 1 on, 2 alternate (default: the robot's alternate mode, textured and plain streams both at half
  // the camera rate).
  const int mode = checkedParam(
      pnh_, "mode", 2, [](int m) { return m >= 0 && m <= 2; }, "0, 1 or 2");
  mode_ = static_cast<ProjectorModeValue>(mode);
  // ~backend: service (simulator or robot driver), serial (projector board, see SerialProjectorBackend), none
  // (free-running projector that cannot be commanded: frames are classified by texture).
  const std::string backend = pnh_.param<std::string>("backend", "service");
  if (backend == "service") {
    backend_ = std::make_unique<ServiceProjectorBackend>(
        nh_, pnh_.param<std::string>("projector_service", "set_projector_mode"), 0.5);
  } else if (backend == "serial") {
    backend_ = std::make_unique<SerialProjectorBackend>(pnh_.param<std::string>("serial_device", "/dev/ttyACM0"),
                                                        pnh_.param("serial_baud", 115200), 0.5);
  } else if (backend != "none") {
    ROS_ERROR("projector_sync: ~backend must be service, serial or none, not '%s'; using none", backend.c_str());
  }
  // ~state_source: topic (projector_state stamped like the frames) or texture (classify each frame).
  const std::string source = pnh_.param<std::string>("state_source", backend_ ? "topic" : "texture");
  use_state_topic_ = source != "texture";
  if (source != "topic" && source != "texture")
    ROS_ERROR("projector_sync: ~state_source must be topic or texture, not '%s'; using topic", source.c_str());
  // ~check_texture: also compute each frame's texture energy and count frames that contradict their state.
  check_texture_ = pnh_.param("check_texture", false);

  updater_.setHardwareID("gripper projector");
  updater_.add("projector sync", this, &ProjectorSync::diagnose);
  diagnostics_timer_ = startDiagnostics(nh_, updater_);
  mode_srv_ = pnh_.advertiseService("set_projector_mode", &ProjectorSync::onSetMode, this);
  if (backend_) {
    // The backend (e.g. the simulator) may start after us: retry until the mode is set.
    mode_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
      std::string error;
      std::lock_guard<std::mutex> lock(mutex_);
      if (mode_applied_) return;
      if (!applyMode(error)) ROS_WARN_THROTTLE(10.0, "projector_sync: cannot set the mode yet: %s", error.c_str());
    });
  }

  auto status = [this](const ros::SingleSubscriberPublisher&) { connect(); };
  std::lock_guard<std::mutex> lock(connect_mutex_);
  const char* sides[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const std::string t = std::string("textured/") + sides[k], p = std::string("plain/") + sides[k];
    textured_.image[k] = nh_.advertise<sensor_msgs::Image>(t + "/image_raw", 2, status, status);
    textured_.info[k] = nh_.advertise<sensor_msgs::CameraInfo>(t + "/camera_info", 2, status, status);
    plain_.image[k] = nh_.advertise<sensor_msgs::Image>(p + "/image_raw", 2, status, status);
    plain_.info[k] = nh_.advertise<sensor_msgs::CameraInfo>(p + "/camera_info", 2, status, status);
  }
}

bool ProjectorSync::applyMode(std::string& error) {
  mode_applied_ = !backend_ || backend_->setMode(mode_, error);
  mode_error_ = mode_applied_ ? "" : error;
  return mode_applied_;
}

bool ProjectorSync::onSetMode(SetProjectorMode::Request& req, SetProjectorMode::Response& res) {
  if (req.mode > 2) {
    res.success = false;
    res.message = "mode must be 0 (off), 1 (on) or 2 (alternate), not " + std::to_string(req.mode);
    return true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  mode_ = static_cast<ProjectorModeValue>(req.mode);
  std::string error;
  res.success = applyMode(error);
  res.message = res.success ? "" : error;
  return true;
}

void ProjectorSync::connect() {
  std::lock_guard<std::mutex> lock(connect_mutex_);
  if (textured_.subscribers() + plain_.subscribers() == 0) {
    inputs_.unsubscribe();
    state_sub_.shutdown();
  } else {
    inputs_.subscribe();
    if (use_state_topic_ && !state_sub_)
      state_sub_ = nh_.subscribe("projector_state", 20, &ProjectorSync::onState, this);
  }
}

double ProjectorSync::energyOf(const sensor_msgs::Image& image) {
  std::string error;
  const cv::Mat raw = viewOf(image, error);
  cv::Mat grey;
  if (raw.empty() || !debayer(raw, parseEncoding(image.encoding), grey, nullptr, error)) {
    ROS_ERROR_THROTTLE(2.0, "projector_sync: cannot read the left image ('%s'): %s", image.encoding.c_str(),
                       error.c_str());
    return -1;
  }
  return textureEnergy(grey);
}

void ProjectorSync::onPair(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::CameraInfoConstPtr& left_info,
                           const sensor_msgs::ImageConstPtr& right, const sensor_msgs::CameraInfoConstPtr& right_info) {
  Pair pair;
  pair.image[0] = left;
  pair.image[1] = right;
  pair.info[0] = left_info;
  pair.info[1] = right_info;
  std::vector<StateMatcher<Pair>::Routed> routed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!last_stamp_.isZero() && left->header.stamp < last_stamp_) matcher_.clear();  // time went back: a reset
    last_stamp_ = left->header.stamp;
    if (use_state_topic_) {
      matcher_.addFrame(static_cast<int64_t>(left->header.stamp.toNSec()), pair, routed);
    } else {
      const double energy = energyOf(*left);
      if (energy < 0) return;
      routed.push_back({pair, classifier_.classify(energy)});
    }
  }
  for (const auto& r : routed) route(r.frame, r.lit);
}

void ProjectorSync::onState(const ProjectorStateConstPtr& state) {
  std::vector<StateMatcher<Pair>::Routed> routed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    matcher_.addState(static_cast<int64_t>(state->header.stamp.toNSec()), state->lit, routed);
  }
  for (const auto& r : routed) route(r.frame, r.lit);
}

void ProjectorSync::route(const Pair& pair, bool lit) {
  if (check_texture_ && use_state_topic_) {
    const double energy = energyOf(*pair.image[0]);
    std::lock_guard<std::mutex> lock(mutex_);
    if (energy >= 0 && (energy > classifier_.threshold()) != lit) ++matcher_.counters().misclassified;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++(lit ? matcher_.counters().textured : matcher_.counters().plain);
  }
  const Outputs& out = lit ? textured_ : plain_;
  for (int k = 0; k < 2; ++k) {
    out.image[k].publish(pair.image[k]);
    out.info[k].publish(pair.info[k]);
  }
}

void ProjectorSync::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  const SyncCounters& c = matcher_.counters();
  const char* names[3] = {"off", "on", "alternate"};
  stat.summary(diagnostic_msgs::DiagnosticStatus::OK, std::string("projector ") + names[static_cast<int>(mode_)]);
  inputs_.report(stat);
  if (!mode_error_.empty()) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::ERROR, mode_error_);
  if (c.unmatched + c.dropped > 0)
    stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "frames without a projector state");
  stat.add("backend", backend_ ? backend_->description() : "none (free-running projector)");
  stat.add("state source", use_state_topic_ ? "projector_state topic" : "texture energy");
  stat.add("textured frames", c.textured);
  stat.add("plain frames", c.plain);
  stat.add("unmatched frames", c.unmatched);
  stat.add("dropped frames", c.dropped);
  stat.add("misclassified frames", c.misclassified);
}

}  // namespace gripper_stereo_driver
