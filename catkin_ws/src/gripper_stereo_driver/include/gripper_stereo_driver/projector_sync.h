/**
 * @file projector_sync.h
 * @brief Pairing of stereo frames with the projector state at their exposure, routing to the textured or the plain
 * stream, and the projector backends (how the mode is set on the simulator or on a real projector board).
 */
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gripper_stereo_driver {

/// Counters of the projector sync (reported as diagnostics).
struct SyncCounters {
  uint64_t textured = 0;       ///< frames routed to the textured stream (projector lit)
  uint64_t plain = 0;          ///< frames routed to the plain stream (projector dark)
  uint64_t unmatched = 0;      ///< frames for which no state arrived within the timeout (not routed)
  uint64_t dropped = 0;        ///< frames dropped because too many waited for their state
  uint64_t misclassified = 0;  ///< routed frames whose texture energy contradicts their state (if checked)
};

/**
 * @brief Matches frames to projector states by stamp (the camera stamps both with the exposure time; a tolerance
 * absorbs clocks that round differently). Frames wait for their state up to @p timeout (stamp time, s, measured
 * against the newest stamp seen), states wait for their frame the same way. @tparam Frame any copyable handle.
 */
template <class Frame>
class StateMatcher {
 public:
  struct Routed {
    Frame frame;
    bool lit;
  };

  StateMatcher(double tolerance = 0.001, double timeout = 0.5, size_t max_pending = 10)
      : tolerance_ns_(static_cast<int64_t>(tolerance * 1e9)),
        timeout_ns_(static_cast<int64_t>(timeout * 1e9)),
        max_pending_(max_pending) {}

  /// A projector state; appends every frame it completes to @p out.
  void addState(int64_t stamp_ns, bool lit, std::vector<Routed>& out) {
    advance(stamp_ns);
    for (auto it = frames_.begin(); it != frames_.end(); ++it) {
      if (near(it->first, stamp_ns)) {
        out.push_back({it->second, lit});
        frames_.erase(it);
        return;
      }
    }
    states_.emplace_back(stamp_ns, lit);
    while (states_.size() > 4 * max_pending_) states_.pop_front();
  }

  /// A frame; appended to @p out at once if its state is known, else kept until it is.
  void addFrame(int64_t stamp_ns, const Frame& frame, std::vector<Routed>& out) {
    advance(stamp_ns);
    for (auto it = states_.begin(); it != states_.end(); ++it) {
      if (near(it->first, stamp_ns)) {
        out.push_back({frame, it->second});
        states_.erase(it);
        return;
      }
    }
    frames_.emplace_back(stamp_ns, frame);
    if (frames_.size() > max_pending_) {
      frames_.pop_front();
      ++counters_.dropped;
    }
  }

  /// Forgets everything (after a time jump back, e.g. a simulator reset).
  void clear() {
    frames_.clear();
    states_.clear();
    newest_ = INT64_MIN;
  }

  SyncCounters& counters() { return counters_; }
  const SyncCounters& counters() const { return counters_; }
  size_t pendingFrames() const { return frames_.size(); }

 private:
  bool near(int64_t a, int64_t b) const { return (a > b ? a - b : b - a) <= tolerance_ns_; }
  void advance(int64_t stamp_ns) {
    if (stamp_ns > newest_) newest_ = stamp_ns;
    while (!frames_.empty() && frames_.front().first < newest_ - timeout_ns_) {
      frames_.pop_front();
      ++counters_.unmatched;
    }
    while (!states_.empty() && states_.front().first < newest_ - timeout_ns_) states_.pop_front();
  }

  int64_t tolerance_ns_, timeout_ns_;
  size_t max_pending_;
  int64_t newest_ = INT64_MIN;
  std::deque<std::pair<int64_t, Frame>> frames_;
  std::deque<std::pair<int64_t, bool>> states_;
  SyncCounters counters_;
};

/// Projector modes (values of ProjectorState.MODE_*).
enum class ProjectorModeValue : uint8_t { kOff = 0, kOn = 1, kAlternate = 2 };

/**
 * @brief How the projector's mode is set. One implementation per kind of hardware; the ROS layer adds the one that
 * calls the simulator's service.
 */
class ProjectorBackend {
 public:
  virtual ~ProjectorBackend() = default;
  /// Sets the mode; returns false with @p error when the device refused or is gone.
  virtual bool setMode(ProjectorModeValue mode, std::string& error) = 0;
  virtual std::string description() const = 0;
};

/**
 * @brief A projector board on a serial line (e.g. a microcontroller that strobes the laser from the cameras'
 * trigger output). Protocol, one ASCII line each way at the configured baud rate (8N1, no flow control):
 * host sends `MODE <n>\n` (n = 0 off, 1 on, 2 alternate: lit on every other trigger); the board answers
 * `OK <n>\n` or `ERR <text>\n` within the timeout.
 */
class SerialProjectorBackend : public ProjectorBackend {
 public:
  /// @param device e.g. /dev/ttyACM0; @param baud one of 9600, 19200, 38400, 57600, 115200.
  SerialProjectorBackend(std::string device, int baud = 115200, double timeout = 0.5);
  ~SerialProjectorBackend() override;
  bool setMode(ProjectorModeValue mode, std::string& error) override;
  std::string description() const override { return "serial " + device_; }

 private:
  bool open(std::string& error);
  std::string device_;
  int baud_;
  double timeout_;
  int fd_ = -1;
};

}  // namespace gripper_stereo_driver
