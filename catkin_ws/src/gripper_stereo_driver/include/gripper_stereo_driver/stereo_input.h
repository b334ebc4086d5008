/**
 * @file stereo_input.h
 * @brief ROS-free sources of raw stereo pairs: two free-running UVC webcams (V4L2) or recorded files (replay).
 *
 * The camera source nodelet owns one StereoInput and calls grab() from its capture thread; everything here is
 * OpenCV only so it can be unit-tested without a camera or a ROS master.
 */
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <atomic>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace gripper_stereo_driver {

/// Seconds on the monotonic clock (std::chrono::steady_clock == CLOCK_MONOTONIC on Linux, the clock V4L2 stamps
/// UVC buffers with). All capture times of this file are on this clock.
double steadyClockSeconds();

/// Output pixel encodings; names are the sensor_msgs::image_encodings strings.
enum class PixelEncoding { kMono8, kBgr8 };

/// "mono8" or "bgr8".
const char* encodingName(PixelEncoding encoding);

/// Parses "mono8" / "bgr8" into @p encoding; returns false (leaving @p encoding alone) for anything else.
bool parseEncoding(const std::string& name, PixelEncoding& encoding);

/**
 * @brief Converts an 8-bit grey, BGR or BGRA image to @p encoding (shares the buffer when no conversion is needed).
 * @return false with a message naming the pixel type in @p error for an empty image or any other type (16-bit PNGs,
 *         two-channel images, floats): those would otherwise be silently rescaled.
 */
bool convertToEncoding(const cv::Mat& in, PixelEncoding encoding, cv::Mat& out, std::string& error);

/// One stereo pair, both images taken at (nominally) the same instant.
struct StereoFrame {
  cv::Mat left;        ///< CV_8UC1 (mono8) or CV_8UC3 (bgr8)
  cv::Mat right;       ///< same size and type as left
  double stamp = 0.0;  ///< capture time of the pair, s on steadyClockSeconds()'s clock; one value for both images
  double skew = 0.0;   ///< |t_left - t_right| of the two exposures (s); 0 for replay
  std::uint64_t sequence = 0;  ///< index of the pair since the input was opened
};

/// Outcome of StereoInput::grab().
enum class GrabStatus {
  kOk,           ///< a pair was delivered
  kError,        ///< no pair; the error string says why. Calling grab() again is the way to recover.
  kEndOfStream,  ///< a non-looping replay has played all its frames
};

/// Counters an input keeps since it was constructed (they survive reopening, so diagnostics see totals).
struct InputStats {
  std::uint64_t pairs = 0;            ///< pairs delivered
  std::uint64_t unmatched_left = 0;   ///< left frames dropped for want of a right partner within the tolerance
  std::uint64_t unmatched_right = 0;  ///< right frames dropped for want of a left partner
  std::uint64_t bad_frames = 0;       ///< frames rejected: unreadable, wrong size or wrong pixel type
  std::uint64_t reopens = 0;          ///< successful opens after a failed attempt or a lost device (it came back)
};

/**
 * @brief A source of stereo pairs.
 *
 * Not thread-safe, except interrupt(): one thread opens, grabs and closes. grab() on a closed input (re)opens it,
 * waiting an increasing backoff between failed attempts, so a caller can simply keep calling grab() and it resumes
 * when the device or the files come back.
 */
class Backoff;

class StereoInput {
 public:
  virtual ~StereoInput() = default;

  /// Opens the source; on failure returns false with a message naming the device or file in @p error.
  virtual bool open(std::string& error) = 0;
  /// Releases devices and files; the next grab() reopens without waiting.
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// Delivers the next pair; may block for up to a frame period (or the reopen backoff while the source is gone).
  virtual GrabStatus grab(StereoFrame& frame, std::string& error) = 0;
  /// Human-readable identity of the source, e.g. "V4L2 /dev/video0 + /dev/video1 640x480 MJPG 30 Hz".
  virtual std::string description() const = 0;
  /// Frame rate the source should deliver (Hz), for diagnostics.
  virtual double nominalRate() const = 0;
  /// Makes the current and all later waits return promptly (for shutdown). Safe from any thread.
  void interrupt() { interrupted_ = true; }
  /// Non-fatal problems noticed since the last call (e.g. a camera that refused the requested frame rate).
  std::vector<std::string> takeWarnings();
  const InputStats& stats() const { return stats_; }

 protected:
  /// Sleeps @p seconds unless interrupted; returns false if interrupted.
  bool sleepFor(double seconds) const;
  /// For grab(): when closed, waits the backoff and opens; false with @p error (and a longer backoff) on failure.
  bool reopenIfClosed(Backoff& backoff, std::string& error);
  bool interrupted() const { return interrupted_; }
  void warn(const std::string& message) { warnings_.push_back(message); }

  InputStats stats_;

 private:
  std::atomic<bool> interrupted_{false};
  std::vector<std::string> warnings_;
};

/**
 * @brief Exponential backoff between reopen attempts: a vanished USB camera is polled quickly at first (a replugged
 * cable is back in a second) and then only every few seconds, so a dead device does not load the CPU or the log.
 */
class Backoff {
 public:
  /// @param initial_s first delay (s, > 0); @param max_s ceiling (s, >= initial_s). Throws std::invalid_argument.
  Backoff(double initial_s, double max_s);
  /// Delay to wait before the next attempt (s): 0 before any failure, then initial_s doubling up to max_s.
  double delay() const;
  /// Records a failed attempt (or a lost device).
  void failed() { ++failures_; }
  /// Records success: no wait before the next attempt, and the next failure starts again from initial_s.
  void reset() { failures_ = 0; }
  /// Failures since the last reset().
  int failures() const { return failures_; }

 private:
  double initial_;
  double max_;
  int failures_ = 0;
};

/**
 * @brief Pairs frames of two free-running cameras by capture time.
 *
 * Frames of each side arrive in time order. The oldest left and right frames are compared: if one is older than the
 * other by more than the tolerance it can never be matched (the other side only gets later) and is dropped and
 * counted; if they are within the tolerance but a queued successor of either side is closer to the other, the
 * earlier one is dropped instead, so each frame is matched to its nearest partner. A pair's stamp is the mean of
 * the two capture times (the best single estimate for both). Pure logic, no clock, no I/O.
 */
class FramePairer {
 public:
  /// @param tolerance_s largest |t_left - t_right| (s, >= 0) accepted as one pair; keep it below half a frame
  ///        period so a frame cannot be within tolerance of two partners; @param max_pending frames kept per side
  ///        while waiting for a partner (>= 1; older ones are dropped and counted). Throws std::invalid_argument.
  explicit FramePairer(double tolerance_s, std::size_t max_pending = 4);

  /// Queues a left frame captured at @p stamp (s). A stamp older than the newest queued one means the camera's
  /// clock restarted (device reopened): the queued frames of that side are dropped and counted.
  void addLeft(const cv::Mat& image, double stamp);
  /// As addLeft(), for the right camera.
  void addRight(const cv::Mat& image, double stamp);
  /// Emits the oldest matched pair into @p frame (left, right, stamp, skew, sequence); false if none is ready yet.
  bool pop(StereoFrame& frame);
  /// Drops all queued frames without counting them (used when the devices are reopened).
  void clear();

  std::size_t pendingLeft() const { return left_.size(); }
  std::size_t pendingRight() const { return right_.size(); }
  std::uint64_t unmatchedLeft() const { return unmatched_left_; }
  std::uint64_t unmatchedRight() const { return unmatched_right_; }
  std::uint64_t pairs() const { return pairs_; }
  double tolerance() const { return tolerance_; }

 private:
  struct Stamped {
    cv::Mat image;
    double stamp;
  };
  void add(std::deque<Stamped>& queue, std::uint64_t& unmatched, const cv::Mat& image, double stamp);

  double tolerance_;
  std::size_t max_pending_;
  std::deque<Stamped> left_;
  std::deque<Stamped> right_;
  std::uint64_t unmatched_left_ = 0;
  std::uint64_t unmatched_right_ = 0;
  std::uint64_t pairs_ = 0;
};

/// Settings of a pair of UVC webcams.
struct V4l2PairConfig {
  std::string left_device = "/dev/video0";   ///< device path; /dev/v4l/by-id/... survives replugging in any order
  std::string right_device = "/dev/video1";  ///< device path of the right camera
  int width = 640;                           ///< px; 0 keeps the driver's choice
  int height = 480;                          ///< px; 0 keeps the driver's choice
  double fps = 30.0;                         ///< requested frame rate (Hz, > 0)
  std::string fourcc = "MJPG";     ///< pixel format; MJPG fits two 640x480@30 streams on one USB 2 bus, YUYV does not
  double exposure_ms = -1.0;       ///< < 0: auto exposure; >= 0: manual exposure time (ms), the same on both cameras
  double pair_tolerance_s = -1.0;  ///< largest left/right capture-time difference (s); < 0: half a frame period
  PixelEncoding encoding = PixelEncoding::kMono8;  ///< output encoding
  double backoff_initial_s = 0.5;                  ///< first wait before reopening a vanished device (s)
  double backoff_max_s = 5.0;                      ///< longest wait between reopen attempts (s)
};

/**
 * @brief Two free-running UVC webcams through OpenCV's V4L2 backend, paired in software by capture time.
 *
 * Both cameras are grab()bed before either frame is decoded (retrieve()), so the two dequeues are as close in time
 * as possible; the pair's times are the drivers' buffer timestamps (CLOCK_MONOTONIC) when both give plausible ones,
 * else the dequeue times. When a grab fails (device unplugged, stream stalled) both devices are closed and grab()
 * reopens them with Backoff; while frames come from only one device or do not pair, grab() returns kError with a
 * message naming the device and the problem.
 */
class V4l2PairInput : public StereoInput {
 public:
  /// Throws std::invalid_argument for an unusable config (non-positive fps, negative size, FOURCC not 4 characters).
  explicit V4l2PairInput(const V4l2PairConfig& config);
  ~V4l2PairInput() override;

  bool open(std::string& error) override;
  void close() override;
  bool isOpen() const override { return open_; }
  GrabStatus grab(StereoFrame& frame, std::string& error) override;
  std::string description() const override;
  double nominalRate() const override { return config_.fps; }
  const FramePairer& pairer() const { return pairer_; }

 private:
  bool openDevice(cv::VideoCapture& capture, const std::string& side, const std::string& device, cv::Size& size,
                  std::string& error);
  /// Closes both devices after @p side stopped delivering; fills @p error.
  GrabStatus lost(const std::string& side, const std::string& device, std::string& error);
  /// Releases both devices, keeping the backoff state (close() also resets it).
  void release();

  V4l2PairConfig config_;
  cv::VideoCapture left_;
  cv::VideoCapture right_;
  cv::Size left_size_;
  cv::Size right_size_;
  FramePairer pairer_;
  Backoff backoff_;
  bool open_ = false;
};

/// Settings of a recorded pair.
struct ReplayConfig {
  /// Left images: a printf pattern with one integer conversion ("/data/left_%04d.png"), a directory (its image
  /// files in natural sort order), or a video file (anything cv::VideoCapture reads).
  std::string left_source;
  std::string right_source;  ///< right images, same forms as left_source
  double rate_hz = 10.0;     ///< playback rate (Hz, > 0); stamps are spaced 1 / rate apart
  bool loop = true;          ///< start again after the last frame instead of ending
  bool realtime = true;      ///< sleep so frames come at rate_hz; false plays as fast as grab() is called
  int start_index = -1;      ///< first index of a pattern; < 0: 0, or 1 if there is no frame 0
  PixelEncoding encoding = PixelEncoding::kMono8;  ///< output encoding
  double backoff_initial_s = 0.5;                  ///< first wait before retrying a failed open (s)
  double backoff_max_s = 5.0;                      ///< longest wait between open retries (s)
};

/**
 * @brief Plays a recorded stereo pair from image sequences or two video files, so tests need no camera.
 *
 * Frame i of the left source pairs with frame i of the right. A missing or undecodable file, a left/right size
 * mismatch or an unsupported pixel type makes that grab() return kError naming the file; the next grab() moves on
 * to the next frame. Stamps are synthetic: one period apart, starting at the open time, on steadyClockSeconds().
 */
class ReplayInput : public StereoInput {
 public:
  /// Throws std::invalid_argument for a non-positive rate.
  explicit ReplayInput(const ReplayConfig& config);

  bool open(std::string& error) override;
  void close() override;
  bool isOpen() const override { return open_; }
  GrabStatus grab(StereoFrame& frame, std::string& error) override;
  std::string description() const override;
  double nominalRate() const override { return config_.rate_hz; }
  /// Frames per loop for image sequences; -1 for videos (unknown until played) or when closed.
  long frameCount() const;

  /// Validates a printf pattern: exactly one %d / %i / %u conversion (flags and width allowed, "%%" escapes).
  static bool validPattern(const std::string& pattern, std::string& error);
  /// Natural order of file names: runs of digits compare by value, so "left_2.png" sorts before "left_10.png".
  static bool naturalLess(const std::string& a, const std::string& b);

 private:
  enum class Kind { kPattern, kDirectory, kVideo };
  struct Source {
    std::string spec;
    Kind kind = Kind::kPattern;
    std::vector<std::string> paths;  ///< kPattern / kDirectory: one path per frame (pattern files may be missing)
    cv::VideoCapture video;          ///< kVideo
  };

  bool classify(const std::string& side, Source& source, std::string& error) const;
  bool openVideo(const std::string& side, Source& source, std::string& error) const;
  enum class ReadResult { kOk, kBad, kEnd };
  /// Reads frame @p index of @p source (the next frame for a video) into @p image; kBad with a message naming the
  /// file in @p error; kEnd when a video has no more frames.
  ReadResult read(const std::string& side, Source& source, std::size_t index, cv::Mat& image, std::string& error) const;
  bool rewind(std::string& error);
  bool endReached() const;
  void release();
  /// Name of frame @p index of @p source for messages: the file, or the video and frame number.
  static std::string frameName(const Source& source, std::size_t index);

  ReplayConfig config_;
  Source left_;
  Source right_;
  Backoff backoff_;
  bool open_ = false;
  bool ended_ = false;
  std::size_t index_ = 0;  ///< next frame within the current loop
  std::uint64_t sequence_ = 0;
  double start_time_ = 0.0;
  double next_due_ = 0.0;
};

}  // namespace gripper_stereo_driver
