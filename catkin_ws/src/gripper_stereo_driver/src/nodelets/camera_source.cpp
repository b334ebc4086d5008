#include "camera_source.h"

#include <cv_bridge/cv_bridge.h>

#include <boost/make_shared.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace gripper_stereo_driver {

namespace {

constexpr double kErrorLogPeriod = 5.0;                     // s between repeats of one error message in the log
constexpr double kErrorRecentWindow = 2.0;                  // s an error counts as current for the diagnostics
constexpr auto kIdlePoll = std::chrono::milliseconds(100);  // subscriber poll while idle

template <typename T>
std::string show(const T& v) {
  std::ostringstream s;
  s << std::boolalpha << v;
  return s.str();
}
std::string show(const std::string& v) { return "\"" + v + "\""; }

/// Reads ~name; a value failing @p valid is reported (naming @p requirement) and replaced by @p fallback.
template <typename T>
T param(ros::NodeHandle& pnh, const std::string& name, const T& fallback, const std::function<bool(const T&)>& valid,
        const char* requirement) {
  T v = fallback;
  pnh.param<T>(name, v, fallback);
  if (!valid(v)) {
    ROS_ERROR("camera_source: ~%s %s, not %s; using %s", name.c_str(), requirement, show(v).c_str(),
              show(fallback).c_str());
    v = fallback;
  }
  return v;
}

template <typename T>
T param(ros::NodeHandle& pnh, const std::string& name, const T& fallback) {
  return param<T>(
      pnh, name, fallback, [](const T&) { return true; }, "");
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

CameraSource::CameraSource(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), it_(nh_), updater_(nh_, pnh_, pnh_.getNamespace()) {
  input_kind_ = param<std::string>(
      pnh_, "input", "v4l2", [](const std::string& s) { return s == "v4l2" || s == "replay"; },
      "must be \"v4l2\" or \"replay\"");
  const std::string encoding = param<std::string>(
      pnh_, "encoding", "mono8",
      [](const std::string& s) {
        PixelEncoding e;
        return parseEncoding(s, e);
      },
      "must be \"mono8\" or \"bgr8\"");
  parseEncoding(encoding, encoding_);
  frame_id_ = param<std::string>(
      pnh_, "frame_id", "r_gripper_stereo_left_optical_frame", [](const std::string& s) { return !s.empty(); },
      "must not be empty");

  // One calibration per side, each under its own namespace so the services are left/set_camera_info and
  // right/set_camera_info: what camera_calibration's stereo mode calls (left_camera:=<ns>/left, ...).
  const std::string left_name = param<std::string>(pnh_, "left_camera_name", "gripper_stereo_left");
  const std::string right_name = param<std::string>(pnh_, "right_camera_name", "gripper_stereo_right");
  const std::string left_url = param<std::string>(pnh_, "left_camera_info_url", "");
  const std::string right_url = param<std::string>(pnh_, "right_camera_info_url", "");
  left_info_ =
      std::make_unique<camera_info_manager::CameraInfoManager>(ros::NodeHandle(nh_, "left"), left_name, left_url);
  right_info_ =
      std::make_unique<camera_info_manager::CameraInfoManager>(ros::NodeHandle(nh_, "right"), right_name, right_url);
  for (auto side : {std::make_pair("left", left_info_.get()), std::make_pair("right", right_info_.get())}) {
    if (!side.second->isCalibrated()) {  // also loads the file now, so a bad URL is reported at start
      ROS_WARN(
          "camera_source: %s camera is not calibrated (~%s_camera_info_url); its camera_info has K = 0 until "
          "camera_calibration sets one",
          side.first, side.first);
    }
  }

  try {
    input_ = makeInput();
    description_ = input_->description();
    nominal_rate_ = input_->nominalRate();
  } catch (const std::invalid_argument& e) {
    // The parameters were validated above, so this is a bug; keep the node up and say so on /diagnostics.
    ROS_ERROR("camera_source: cannot create the %s input: %s", input_kind_.c_str(), e.what());
    description_ = input_kind_ + " (not created: " + e.what() + ")";
  }
  ROS_INFO("camera_source: %s, frame '%s', %s", description_.c_str(), frame_id_.c_str(), encodingName(encoding_));

  left_pub_ = it_.advertiseCamera("left/image_raw", 1);
  right_pub_ = it_.advertiseCamera("right/image_raw", 1);

  updater_.setHardwareID(input_kind_ == "v4l2" ? description_ : "none");
  updater_.add("camera source", this, &CameraSource::diagnose);
  // A wall timer: the hardware runs on wall time, and a replay under /use_sim_time without /clock still reports.
  diagnostics_timer_ =
      nh_.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) { updater_.update(); });

  thread_ = std::thread(&CameraSource::captureLoop, this);
}

CameraSource::~CameraSource() {
  diagnostics_timer_.stop();  // waits for a running diagnostics callback
  running_ = false;
  if (input_) input_->interrupt();
  {
    // Taking the lock orders running_ with the capture thread's predicate check, so this notify cannot be lost.
    std::lock_guard<std::mutex> lock(wake_mutex_);
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (input_) input_->close();
}

std::unique_ptr<StereoInput> CameraSource::makeInput() {
  const auto positive = [](const double& v) { return v > 0 && finite(v); };
  const auto non_empty = [](const std::string& s) { return !s.empty(); };
  const double backoff_max = param<double>(
      pnh_, "reopen_backoff_max", 5.0, [](const double& v) { return v >= 0.5 && finite(v); }, "must be at least 0.5 s");
  if (input_kind_ == "replay") {
    ReplayConfig c;
    c.left_source = param<std::string>(pnh_, "left_source", "", non_empty, "is required with ~input replay");
    c.right_source = param<std::string>(pnh_, "right_source", "", non_empty, "is required with ~input replay");
    c.rate_hz = param<double>(pnh_, "rate", 10.0, positive, "must be a positive rate in Hz");
    c.loop = param<bool>(pnh_, "loop", true);
    c.start_index = param<int>(pnh_, "start_index", -1);
    c.realtime = true;
    c.encoding = encoding_;
    c.backoff_max_s = backoff_max;
    return std::make_unique<ReplayInput>(c);
  }
  V4l2PairConfig c;
  c.left_device = param<std::string>(pnh_, "left_device", c.left_device, non_empty, "must name a device");
  c.right_device = param<std::string>(pnh_, "right_device", c.right_device, non_empty, "must name a device");
  const auto size = [](const int& v) { return v >= 0 && v <= 16384; };
  c.width = param<int>(pnh_, "width", c.width, size, "must be 0 (driver default) or a width in px");
  c.height = param<int>(pnh_, "height", c.height, size, "must be 0 (driver default) or a height in px");
  c.fps = param<double>(
      pnh_, "fps", c.fps, [](const double& v) { return v > 0 && v <= 1000; }, "must be a frame rate in (0, 1000] Hz");
  c.fourcc = param<std::string>(
      pnh_, "fourcc", c.fourcc, [](const std::string& s) { return s.empty() || s.size() == 4; },
      "must be empty or 4 characters (MJPG, YUYV, ...)");
  c.exposure_ms = param<double>(pnh_, "exposure", c.exposure_ms, finite, "must be a time in ms, or < 0 for auto");
  c.pair_tolerance_s = param<double>(
      pnh_, "pair_tolerance", c.pair_tolerance_s, [](const double& v) { return finite(v) && v < 1.0; },
      "must be a time in s below 1, or < 0 for half a frame period");
  if (c.pair_tolerance_s > 0.5 / c.fps) {
    ROS_WARN(
        "camera_source: ~pair_tolerance %.4f s exceeds half a frame period (%.4f s): a frame may be paired with "
        "the neighbour of its true partner",
        c.pair_tolerance_s, 0.5 / c.fps);
  }
  c.encoding = encoding_;
  c.backoff_max_s = backoff_max;
  return std::make_unique<V4l2PairInput>(c);
}

bool CameraSource::wanted() const { return left_pub_.getNumSubscribers() + right_pub_.getNumSubscribers() > 0; }

void CameraSource::captureLoop() {
  bool finished = false;
  while (running_) {
    if (!input_ || !wanted()) {
      // Nobody listens: release the cameras (other programs may use them, and no USB bandwidth or CPU is spent).
      // A replay starts again from its first frame when someone subscribes again.
      if (input_ && input_->isOpen()) input_->close();
      finished = false;
      {
        std::lock_guard<std::mutex> lock(status_mutex_);
        status_.streaming = false;
        status_.open = false;
        status_.finished = false;
      }
      std::unique_lock<std::mutex> lock(wake_mutex_);
      wake_.wait_for(lock, kIdlePoll, [this] { return !running_; });
      continue;
    }
    {
      std::lock_guard<std::mutex> lock(status_mutex_);
      if (!status_.streaming) status_.streaming_since = ros::WallTime::now();
      status_.streaming = true;
    }
    if (finished) {
      std::unique_lock<std::mutex> lock(wake_mutex_);
      wake_.wait_for(lock, kIdlePoll, [this] { return !running_; });
      continue;
    }
    StereoFrame frame;
    std::string error;
    const GrabStatus result = input_->grab(frame, error);
    for (const std::string& w : input_->takeWarnings()) ROS_WARN("camera_source: %s", w.c_str());
    {
      std::lock_guard<std::mutex> lock(status_mutex_);
      status_.open = input_->isOpen();
      status_.input = input_->stats();
    }
    if (!running_) break;
    switch (result) {
      case GrabStatus::kOk:
        if (in_error_) {
          ROS_INFO("camera_source: good pairs again from %s", description_.c_str());
          in_error_ = false;
        }
        publish(frame);
        break;
      case GrabStatus::kError:
        reportError(error);
        break;
      case GrabStatus::kEndOfStream: {
        finished = true;
        std::lock_guard<std::mutex> lock(status_mutex_);
        status_.finished = true;
        ROS_INFO("camera_source: replay finished after %llu pairs (~loop is false)",
                 static_cast<unsigned long long>(status_.input.pairs));
        break;
      }
    }
  }
}

void CameraSource::reportError(const std::string& error) {
  const ros::WallTime now = ros::WallTime::now();
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    ++status_.errors;
    status_.last_error = error;
    status_.last_error_time = now;
  }
  // Throttled per message rather than per call site: a new problem is logged at once, a repeating one every few s.
  auto it = logged_errors_.find(error);
  if (it == logged_errors_.end() || (now - it->second).toSec() >= kErrorLogPeriod) {
    ROS_ERROR("camera_source: %s", error.c_str());
    in_error_ = true;  // only a logged error earns a "good again" line, so recoveries are throttled with it
    if (logged_errors_.size() > 64) logged_errors_.clear();  // messages carry file names; keep the map bounded
    logged_errors_[error] = now;
  }
}

ros::Time CameraSource::toRosTime(double steady_stamp) const {
  // The capture time is on the monotonic clock; the stamp is ROS time now minus the frame's age.
  const double age = std::max(0.0, steadyClockSeconds() - steady_stamp);
  const ros::Time now = ros::Time::now();
  if (now.toSec() <= age) return now;
  return now - ros::Duration(age);
}

sensor_msgs::CameraInfoPtr CameraSource::cameraInfo(camera_info_manager::CameraInfoManager& manager,
                                                    const std::string& side, const cv::Size& size,
                                                    std::string& problem) {
  auto info = boost::make_shared<sensor_msgs::CameraInfo>(manager.getCameraInfo());
  if (info->width == 0 && info->height == 0) {
    // Uncalibrated: still tell consumers the image size; K stays zero, which image_geometry treats as uncalibrated.
    info->width = static_cast<uint32_t>(size.width);
    info->height = static_cast<uint32_t>(size.height);
  } else if (info->width != static_cast<uint32_t>(size.width) || info->height != static_cast<uint32_t>(size.height)) {
    problem = side + " calibration is for " + std::to_string(info->width) + "x" + std::to_string(info->height) +
              " but the images are " + std::to_string(size.width) + "x" + std::to_string(size.height) +
              ": recalibrate, or set ~width/~height to the calibrated size";
  }
  return info;
}

void CameraSource::publish(const StereoFrame& frame) {
  std_msgs::Header header;
  header.stamp = toRosTime(frame.stamp);  // one stamp for both images and both infos
  header.frame_id = frame_id_;            // the left optical frame on both sides, by ROS stereo convention
  const std::string encoding = encodingName(encoding_);
  // Fresh messages every time: subscribers in the same nodelet manager share them without copying.
  const sensor_msgs::ImagePtr left = cv_bridge::CvImage(header, encoding, frame.left).toImageMsg();
  const sensor_msgs::ImagePtr right = cv_bridge::CvImage(header, encoding, frame.right).toImageMsg();
  std::string left_problem, right_problem;
  const sensor_msgs::CameraInfoPtr left_info = cameraInfo(*left_info_, "left", frame.left.size(), left_problem);
  const sensor_msgs::CameraInfoPtr right_info = cameraInfo(*right_info_, "right", frame.right.size(), right_problem);
  left_info->header = header;
  right_info->header = header;
  left_pub_.publish(left, left_info);
  right_pub_.publish(right, right_info);

  std::string problem = left_problem;
  if (!right_problem.empty()) problem += (problem.empty() ? "" : "; ") + right_problem;
  if (!problem.empty()) ROS_WARN_THROTTLE(kErrorLogPeriod, "camera_source: %s", problem.c_str());
  std::lock_guard<std::mutex> lock(status_mutex_);
  ++status_.published;
  status_.last_frame_time = ros::WallTime::now();
  status_.max_skew = std::max(status_.max_skew, frame.skew);
  status_.calibration_problem = problem;
}

void CameraSource::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  Status s;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    s = status_;
    status_.max_skew = 0.0;
  }
  const ros::WallTime now = ros::WallTime::now();
  const double dt = diag_time_.isZero() ? 0.0 : (now - diag_time_).toSec();
  const std::uint64_t new_frames = s.published - diag_published_;
  const std::uint64_t unmatched = s.input.unmatched_left + s.input.unmatched_right;
  const std::uint64_t new_unmatched = unmatched - diag_unmatched_;
  const double rate = dt > 0 ? new_frames / dt : 0.0;
  diag_time_ = now;
  diag_published_ = s.published;
  diag_unmatched_ = unmatched;
  const bool recent_error =
      !s.last_error_time.isZero() && (now - s.last_error_time).toSec() < std::max(dt, kErrorRecentWindow);

  if (!input_) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no input: " + description_);
  } else if (!s.streaming) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "idle: no subscribers, devices closed");
  } else if (s.finished) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "replay finished");
  } else if (!s.open && recent_error) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, s.last_error);  // device gone, or recording unreadable
  } else if (new_frames == 0 && recent_error) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no good pairs: " + s.last_error);
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "streaming");
    if (recent_error) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "bad frames: " + s.last_error);
    // Judge the rate only over a window entirely spent streaming, so subscribing does not raise a false warning.
    const bool full_window = dt > 0 && (now - s.streaming_since).toSec() > dt + 1.0;
    if (full_window && nominal_rate_ > 0 && rate < 0.8 * nominal_rate_) {
      stat.mergeSummaryf(diagnostic_msgs::DiagnosticStatus::WARN, "frame rate %.1f Hz, expected %.1f Hz", rate,
                         nominal_rate_);
    }
    if (new_unmatched > 0 && new_unmatched * 10 > new_frames) {
      stat.mergeSummaryf(diagnostic_msgs::DiagnosticStatus::WARN,
                         "%llu frames without a partner for %llu pairs: cameras at different rates, or "
                         "~pair_tolerance too small",
                         static_cast<unsigned long long>(new_unmatched), static_cast<unsigned long long>(new_frames));
    }
    if (!s.calibration_problem.empty()) {
      stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, s.calibration_problem);
    }
  }
  const bool left_calibrated = left_info_->isCalibrated(), right_calibrated = right_info_->isCalibrated();
  if (input_ && s.streaming && (!left_calibrated || !right_calibrated)) {
    stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "not calibrated: no depth from this pair");
  }

  stat.add("Input", description_);
  stat.add("Frame id", frame_id_);
  stat.add("Encoding", encodingName(encoding_));
  stat.add("Streaming", s.streaming);
  stat.add("Device open", s.open);
  stat.addf("Frame rate (Hz)", "%.2f", rate);
  stat.addf("Expected frame rate (Hz)", "%.2f", nominal_rate_);
  stat.add("Pairs published", s.published);
  stat.addf("Max pair skew (ms)", "%.2f", 1e3 * s.max_skew);
  stat.add("Unmatched left frames", s.input.unmatched_left);
  stat.add("Unmatched right frames", s.input.unmatched_right);
  stat.add("Bad frames", s.input.bad_frames);
  stat.add("Reopens", s.input.reopens);
  stat.add("Errors", s.errors);
  stat.add("Last error", s.last_error);
  stat.add("Left calibrated", left_calibrated);
  stat.add("Right calibrated", right_calibrated);
}

}  // namespace gripper_stereo_driver
