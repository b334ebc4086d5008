/**
 * @file contact_detector.h
 * @brief Contact detection on the fingertip pads: baseline zeroing, margins, drift tracking, debouncing
 * (design notes section 4; thresholds of the PR2 software of the era).
 */
#pragma once

#include "reactive_tactile/fingertip_layout.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace reactive_tactile {

/// Parameters; defaults are the original's where it had them, ours (documented) otherwise.
struct ContactParams {
  int short_reset_samples = 10;      ///< baseline = max of this many samples at a short reset (before each grasp)
  int full_reset_samples = 50;       ///< ... at a full reset (after each open)
  double zero_sample_period = 0.05;  ///< s between the samples a reset uses
  int edge_margin = 125;             ///< counts above baseline for a contact on cells 0-6 (back, sides, tip)
  int pad_margin = 225;              ///< counts above baseline for a contact on the pad cells 7-21
  /// Ours: while a cell is untouched its baseline follows a rising reading at most this fast (counts/s), so slow
  /// drift never reaches the margin while a touch (a step within one sample) does at once.
  double drift_rate = 20.0;
  int debounce = 1;  ///< consecutive samples above threshold that make a contact (1: the first one)
  int release = 2;   ///< consecutive samples below half the margin that end one
};

/// Contacts of one fingertip.
struct FingerContact {
  std::array<bool, kCellsPerFinger> cell{};       ///< debounced contact per cell
  std::array<double, kCellsPerFinger> newtons{};  ///< (reading - baseline) / counts per newton, >= 0
  unsigned regions = 0;                           ///< bit (1 << Region) for every region with a touching cell
  int deepest_row = -1;  ///< pad row nearest the palm (0 tip .. 4 palm) with a touching cell, -1 none
  unsigned columns = 0;  ///< bit per pad column (0 .. 2) with a touching cell
  double force = 0;      ///< N, sum over touching cells
  bool touches(Region r) const { return regions & (1u << static_cast<int>(r)); }
  bool any() const { return regions != 0; }
};

/**
 * @brief Turns raw pressure readings into contacts. Call reset() before a grasp (short) and after an open (full);
 * contacts are reported once the baseline has its samples.
 */
class ContactDetector {
 public:
  enum class Reset { kShort, kFull };

  explicit ContactDetector(const ContactParams& params = ContactParams());

  /// Starts re-zeroing: the next samples (one per zero_sample_period) become the baseline.
  void reset(Reset kind);
  /// True once the baseline is complete.
  bool zeroed() const { return zero_needed_ == 0; }

  /**
   * @brief Feeds one sample (stamp in s). Returns an empty string, or what is wrong with it (wrong cell count,
   * non-monotonic stamp, all cells zero = a hand without sensors); a bad sample changes nothing.
   */
  std::string update(double stamp, const std::vector<int16_t>& left, const std::vector<int16_t>& right);

  const FingerContact& finger(Finger f) const { return contact_[f == Finger::kLeft ? 0 : 1]; }
  bool anyContact() const { return contact_[0].any() || contact_[1].any(); }
  double lastStamp() const { return last_stamp_; }
  int baseline(Finger f, int cell) const { return baseline_[f == Finger::kLeft ? 0 : 1][cell]; }
  const ContactParams& params() const { return params_; }

 private:
  int margin(int cell) const { return cell >= 7 ? params_.pad_margin : params_.edge_margin; }

  ContactParams params_;
  bool have_sample_ = false;
  double last_stamp_ = 0;
  int zero_needed_ = 0;
  double last_zero_stamp_ = -1e300;
  std::array<std::array<double, kCellsPerFinger>, 2> baseline_{};
  std::array<std::array<int, kCellsPerFinger>, 2> above_{}, below_{};
  std::array<FingerContact, 2> contact_{};
};

}  // namespace reactive_tactile
