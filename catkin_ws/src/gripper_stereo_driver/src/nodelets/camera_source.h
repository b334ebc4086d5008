#pragma once

#include "gripper_stereo_driver/stereo_input.h"

#include <camera_info_manager/camera_info_manager.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace gripper_stereo_driver {

/**
 * @brief The gripper stereo camera on real hardware (two UVC webcams) or from a recording.
 *
 * Publishes `left/image_raw`, `right/image_raw`, `left/camera_info`, `right/camera_info` (image_transport camera
 * publishers; one stamp on all four messages of a pair, and the left optical frame `~frame_id` on all of them, as
 * image_geometry's StereoCameraModel requires). Calibrations come from camera_info_manager, one per side under the
 * namespaces `left` and `right`, which also serves `left/set_camera_info` and `right/set_camera_info` for
 * camera_calibration's stereo mode. A capture thread grabs only while someone subscribes; with no subscriber the
 * devices are closed. Problems (a device that vanished, unpairable cameras, bad files, a size that does not match
 * the calibration) are logged throttled, naming the problem, and reported on /diagnostics; capture resumes by itself
 * when good data returns.
 *
 * Parameters (all private, read once at start):
 * - `~input` (string, "v4l2"): "v4l2" for two UVC webcams, "replay" for recorded files.
 * - `~encoding` (string, "mono8"): output encoding, "mono8" or "bgr8". Grey by default: the stereo matcher and the
 *   texture classifier work on grey, and it halves the bandwidth through the nodelet chain.
 * - `~frame_id` (string, "r_gripper_stereo_left_optical_frame"): the left optical frame, on both images and infos.
 * - `~left_camera_name`, `~right_camera_name` (string, "gripper_stereo_left" / "gripper_stereo_right"):
 *   camera_info_manager names; must match `camera_name` in the calibration files.
 * - `~left_camera_info_url`, `~right_camera_info_url` (string, ""): calibration URLs (file:///..., package://...);
 *   "" is camera_info_manager's default, ~/.ros/camera_info/<camera_name>.yaml.
 * - v4l2: `~left_device` (string, "/dev/video0"), `~right_device` (string, "/dev/video1"), `~width` (int, px, 640;
 *   0 = driver default), `~height` (int, px, 480; 0 = driver default), `~fps` (double, Hz, 30), `~fourcc` (string,
 *   "MJPG"; "" = driver default), `~exposure` (double, ms, -1 = auto), `~pair_tolerance` (double, s, -1 = half a
 *   frame period, 1/(2 fps)).
 * - replay: `~left_source`, `~right_source` (string, required: printf pattern such as .../left_%04d.png, a directory
 *   or a video file), `~rate` (double, Hz, 10), `~loop` (bool, true), `~start_index` (int, -1 = 0 or 1).
 * - `~reopen_backoff_max` (double, s, 5): longest wait between attempts to reopen a vanished device or recording.
 */
class CameraSource {
 public:
  CameraSource(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Stops and joins the capture thread (interrupting a replay wait or a reopen backoff), then releases the devices.
  ~CameraSource();

  CameraSource(const CameraSource&) = delete;
  CameraSource& operator=(const CameraSource&) = delete;

 private:
  /// What the capture thread tells the diagnostics (guarded by status_mutex_).
  struct Status {
    bool streaming = false;  ///< someone subscribes, so the thread grabs
    bool open = false;
    bool finished = false;  ///< a non-looping replay has ended
    std::uint64_t published = 0;
    std::uint64_t errors = 0;
    InputStats input;
    std::string last_error;
    ros::WallTime last_error_time;
    ros::WallTime last_frame_time;
    ros::WallTime streaming_since;
    double max_skew = 0.0;            ///< largest pair skew since the last diagnostics update (s)
    std::string calibration_problem;  ///< non-empty while a calibration does not fit the images
  };

  std::unique_ptr<StereoInput> makeInput();
  void captureLoop();
  bool wanted() const;
  void publish(const StereoFrame& frame);
  /// Copies @p manager's calibration for a @p size image; names a size mismatch in @p problem.
  sensor_msgs::CameraInfoPtr cameraInfo(camera_info_manager::CameraInfoManager& manager, const std::string& side,
                                        const cv::Size& size, std::string& problem);
  ros::Time toRosTime(double steady_stamp) const;
  void reportError(const std::string& error);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  std::string input_kind_;
  std::string frame_id_;
  PixelEncoding encoding_ = PixelEncoding::kMono8;

  std::unique_ptr<camera_info_manager::CameraInfoManager> left_info_;
  std::unique_ptr<camera_info_manager::CameraInfoManager> right_info_;
  image_transport::ImageTransport it_;
  image_transport::CameraPublisher left_pub_;
  image_transport::CameraPublisher right_pub_;

  diagnostic_updater::Updater updater_;
  ros::WallTimer diagnostics_timer_;
  std::uint64_t diag_published_ = 0;  ///< published count at the last diagnostics update (diagnostics thread only)
  std::uint64_t diag_unmatched_ = 0;
  ros::WallTime diag_time_;

  std::unique_ptr<StereoInput> input_;  ///< used by the capture thread only (and interrupt() at shutdown)
  std::string description_;
  double nominal_rate_ = 0.0;
  std::map<std::string, ros::WallTime> logged_errors_;  ///< when each distinct error was last logged (capture thread)
  bool in_error_ = false;  ///< an error was logged and no good pair has come since (capture thread only)

  mutable std::mutex status_mutex_;
  Status status_;

  std::atomic<bool> running_{true};
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace gripper_stereo_driver
