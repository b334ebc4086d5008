/**
 * @file common.h
 * @brief What the stereo nodelets share: CameraInfo conversion, fresh output images, and synchronised, lazily
 * subscribed inputs that name what is missing or out of step.
 */
#pragma once

#include "gripper_stereo_driver/rectifier.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <boost/bind/bind.hpp>

#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace gripper_stereo_driver {

/// The calibration fields of a CameraInfo (binning and ROI must be unset: the chain works on full frames).
CameraCalibration toCalibration(const sensor_msgs::CameraInfo& info);

/// Sizes @p msg's data for the given size and encoding and points @p view (a cv::Mat header) straight into it.
void initImage(sensor_msgs::Image& msg, const std_msgs::Header& header, const std::string& encoding, int rows, int cols,
               int cv_type, cv::Mat& view);

/// A fresh image message of the given size and encoding, and a cv::Mat header writing straight into its data.
sensor_msgs::ImagePtr newImage(const std_msgs::Header& header, const std::string& encoding, int rows, int cols,
                               int cv_type, cv::Mat& view);

/// A read-only cv::Mat over an image message's data (no copy); empty with @p error if the layout is inconsistent.
cv::Mat viewOf(const sensor_msgs::Image& image, std::string& error);

/**
 * @brief Four inputs paired by stamp (ApproximateTime, so inputs that are out of step are seen and reported rather
 * than silently dropped), subscribed only while wanted, with the arrival time of each input for diagnostics.
 */
template <class M0, class M1, class M2, class M3>
class SyncedInputs {
 public:
  using Callback = std::function<void(const boost::shared_ptr<const M0>&, const boost::shared_ptr<const M1>&,
                                      const boost::shared_ptr<const M2>&, const boost::shared_ptr<const M3>&)>;

  /// @param max_stamp_difference s; pairs whose stamps differ by more are rejected with a throttled error.
  SyncedInputs(ros::NodeHandle nh, std::array<std::string, 4> topics, int queue_size, double max_stamp_difference,
               std::string owner, Callback callback)
      : nh_(nh),
        topics_(std::move(topics)),
        queue_size_(queue_size),
        max_difference_(max_stamp_difference),
        owner_(std::move(owner)),
        callback_(std::move(callback)) {
    s0_.registerCallback(boost::function<void(const boost::shared_ptr<const M0>&)>([this](const auto&) { seen(0); }));
    s1_.registerCallback(boost::function<void(const boost::shared_ptr<const M1>&)>([this](const auto&) { seen(1); }));
    s2_.registerCallback(boost::function<void(const boost::shared_ptr<const M2>&)>([this](const auto&) { seen(2); }));
    s3_.registerCallback(boost::function<void(const boost::shared_ptr<const M3>&)>([this](const auto&) { seen(3); }));
  }

  void subscribe() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (subscribed_) return;
    for (auto& t : seen_) t = ros::WallTime();
    s0_.subscribe(nh_, topics_[0], queue_size_);
    s1_.subscribe(nh_, topics_[1], queue_size_);
    s2_.subscribe(nh_, topics_[2], queue_size_);
    s3_.subscribe(nh_, topics_[3], queue_size_);
    sync_ = std::make_unique<Sync>(Policy(queue_size_), s0_, s1_, s2_, s3_);
    sync_->registerCallback(boost::bind(&SyncedInputs::paired, this, boost::placeholders::_1, boost::placeholders::_2,
                                        boost::placeholders::_3, boost::placeholders::_4));
    subscribed_ = true;
  }

  void unsubscribe() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!subscribed_) return;
    s0_.unsubscribe();
    s1_.unsubscribe();
    s2_.unsubscribe();
    s3_.unsubscribe();
    sync_.reset();
    subscribed_ = false;
  }

  bool subscribed() const { return subscribed_; }
  const std::array<std::string, 4>& topics() const { return topics_; }

  /// Adds the inputs' state to a diagnostic status: WARN naming the inputs not seen for @p window while others are.
  void report(diagnostic_updater::DiagnosticStatusWrapper& stat, double window = 2.0) {
    std::lock_guard<std::mutex> lock(seen_mutex_);
    const ros::WallTime now = ros::WallTime::now();
    std::string missing;
    bool any = false;
    for (int i = 0; i < 4; ++i) {
      const bool fresh = !seen_[i].isZero() && (now - seen_[i]).toSec() < window;
      any |= fresh;
      if (!fresh) missing += (missing.empty() ? "" : ", ") + nh_.resolveName(topics_[i]);
      stat.add("input " + topics_[i],
               seen_[i].isZero() ? "never" : std::to_string((now - seen_[i]).toSec()) + " s ago");
    }
    stat.add("out of step pairs", out_of_step_);
    const bool out_of_step = !last_out_of_step_.isZero() && (now - last_out_of_step_).toSec() < window;
    if (!subscribed_) {
      stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::OK, "idle (no subscribers)");
    } else if (any && !missing.empty()) {
      stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::ERROR, "no data on " + missing);
      ROS_ERROR_THROTTLE(5.0, "%s: inputs arrive but nothing on %s", owner_.c_str(), missing.c_str());
    } else if (!any) {
      stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "waiting for input");
    }
    if (out_of_step)
      stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::ERROR,
                        "unsynchronised inputs (stamps " + std::to_string(last_spread_ * 1e3) + " ms apart)");
  }

 private:
  using Policy = message_filters::sync_policies::ApproximateTime<M0, M1, M2, M3>;
  using Sync = message_filters::Synchronizer<Policy>;

  void seen(int i) {
    std::lock_guard<std::mutex> lock(seen_mutex_);
    seen_[i] = ros::WallTime::now();
  }

  void paired(const boost::shared_ptr<const M0>& a, const boost::shared_ptr<const M1>& b,
              const boost::shared_ptr<const M2>& c, const boost::shared_ptr<const M3>& d) {
    const ros::Time t[4] = {a->header.stamp, b->header.stamp, c->header.stamp, d->header.stamp};
    double spread = 0;
    for (int i = 1; i < 4; ++i) spread = std::max(spread, std::abs((t[i] - t[0]).toSec()));
    if (spread > max_difference_) {
      {
        std::lock_guard<std::mutex> lock(seen_mutex_);
        ++out_of_step_;
        last_out_of_step_ = ros::WallTime::now();
        last_spread_ = spread;
      }
      ROS_ERROR_THROTTLE(2.0, "%s: unsynchronised inputs: stamps of %s, %s, %s, %s differ by %.1f ms (max %.1f ms)",
                         owner_.c_str(), topics_[0].c_str(), topics_[1].c_str(), topics_[2].c_str(), topics_[3].c_str(),
                         spread * 1e3, max_difference_ * 1e3);
      return;
    }
    callback_(a, b, c, d);
  }

  ros::NodeHandle nh_;
  std::array<std::string, 4> topics_;
  int queue_size_;
  double max_difference_;
  std::string owner_;
  Callback callback_;
  std::mutex mutex_, seen_mutex_;
  bool subscribed_ = false;
  message_filters::Subscriber<M0> s0_;
  message_filters::Subscriber<M1> s1_;
  message_filters::Subscriber<M2> s2_;
  message_filters::Subscriber<M3> s3_;
  std::unique_ptr<Sync> sync_;
  std::array<ros::WallTime, 4> seen_{};
  uint64_t out_of_step_ = 0;
  ros::WallTime last_out_of_step_;
  double last_spread_ = 0;
};

/**
 * @brief Health of one stage of the chain: frames done and rejected, and the last problem (cleared by the next good
 * frame), reported as a throttled error and in the stage's diagnostics. Not thread-safe: callers hold their lock.
 */
class StageHealth {
 public:
  explicit StageHealth(std::string name) : name_(std::move(name)) {}
  /// A rejected frame: counts it and logs @p problem (throttled), naming the stage and its namespace.
  void fail(const ros::NodeHandle& nh, const std::string& problem) {
    ++rejected_;
    last_error_ = problem;
    ROS_ERROR_THROTTLE(2.0, "%s (%s): %s", name_.c_str(), nh.getNamespace().c_str(), problem.c_str());
  }
  void succeeded() {
    ++frames_;
    last_error_.clear();
  }
  /// OK with @p working, ERROR with the last problem if the latest frame was rejected; frame counts.
  void report(diagnostic_updater::DiagnosticStatusWrapper& stat, const std::string& working) const {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, working);
    if (!last_error_.empty()) stat.mergeSummary(diagnostic_msgs::DiagnosticStatus::ERROR, last_error_);
    stat.add("frames", frames_);
    stat.add("rejected frames", rejected_);
  }

 private:
  std::string name_;
  std::string last_error_;
  uint64_t frames_ = 0, rejected_ = 0;
};

/// Publishes @p updater's diagnostics once a second of wall time (also while the simulated clock is paused).
inline ros::WallTimer startDiagnostics(ros::NodeHandle& nh, diagnostic_updater::Updater& updater) {
  return nh.createWallTimer(ros::WallDuration(1.0), [&updater](const ros::WallTimerEvent&) { updater.force_update(); });
}

/// Reads a parameter, falling back to (and reporting) the default when the value fails @p valid.
template <class T, class Valid>
T checkedParam(ros::NodeHandle& pnh, const std::string& name, T fallback, Valid valid, const char* requirement) {
  T value = fallback;
  pnh.param(name, value, fallback);
  if (!valid(value)) {
    ROS_ERROR("%s/%s: must be %s; using the default", pnh.getNamespace().c_str(), name.c_str(), requirement);
    return fallback;
  }
  return value;
}

}  // namespace gripper_stereo_driver
