#include "reactive_tactile/contact_detector.h"

#include <algorithm>
#include <cmath>

namespace reactive_tactile {

ContactDetector::ContactDetector(const ContactParams& params) : params_(params) {
  params_.short_reset_samples = std::max(1, params_.short_reset_samples);
  params_.full_reset_samples = std::max(1, params_.full_reset_samples);
  params_.debounce = std::max(1, params_.debounce);
  params_.release = std::max(1, params_.release);
  reset(Reset::kFull);
}

void ContactDetector::reset(Reset kind) {
  zero_needed_ = kind == Reset::kShort ? params_.short_reset_samples : params_.full_reset_samples;
  last_zero_stamp_ = -1e300;
  for (auto& f : baseline_) f.fill(-1e300);  // max over the coming samples
  for (auto& f : above_) f.fill(0);
  for (auto& f : below_) f.fill(0);
  contact_ = {};
}

std::string ContactDetector::update(double stamp, const std::vector<int16_t>& left, const std::vector<int16_t>& right) {
  if (left.size() != kCellsPerFinger || right.size() != kCellsPerFinger) {
    return "expected " + std::to_string(kCellsPerFinger) + " cells per fingertip, got " + std::to_string(left.size()) +
           " (left) and " + std::to_string(right.size()) + " (right)";
  }
  if (!std::isfinite(stamp)) return "sample stamp is not finite";
  if (have_sample_ && stamp <= last_stamp_) {
    return "non-monotonic stamps: " + std::to_string(stamp) + " s after " + std::to_string(last_stamp_) + " s";
  }
  const bool all_zero = std::all_of(left.begin(), left.end(), [](int16_t v) { return v == 0; }) &&
                        std::all_of(right.begin(), right.end(), [](int16_t v) { return v == 0; });
  if (all_zero) return "all fingertip cells read zero: a hand without pressure sensors?";
  const double dt = have_sample_ ? stamp - last_stamp_ : 0.0;
  have_sample_ = true;
  last_stamp_ = stamp;
  const std::vector<int16_t>* readings[2] = {&left, &right};

  if (zero_needed_ > 0) {
    if (stamp - last_zero_stamp_ >= params_.zero_sample_period - 1e-9) {
      for (int f = 0; f < 2; ++f) {
        for (int i = 0; i < kCellsPerFinger; ++i) {
          baseline_[f][i] = std::max(baseline_[f][i], static_cast<double>((*readings[f])[i]));
        }
      }
      last_zero_stamp_ = stamp;
      --zero_needed_;
    }
    return {};
  }

  for (int f = 0; f < 2; ++f) {
    const FingertipLayout& layout = FingertipLayout::get(f == 0 ? Finger::kLeft : Finger::kRight);
    FingerContact& fc = contact_[f];
    fc.regions = 0;
    fc.deepest_row = -1;
    fc.columns = 0;
    fc.force = 0;
    for (int i = 0; i < kCellsPerFinger; ++i) {
      const double value = (*readings[f])[i];
      double& base = baseline_[f][i];
      const double excess = value - base;
      if (excess > margin(i)) {
        below_[f][i] = 0;
        if (++above_[f][i] >= params_.debounce) fc.cell[i] = true;
      } else {
        above_[f][i] = 0;
        if (excess < 0.5 * margin(i) && ++below_[f][i] >= params_.release) fc.cell[i] = false;
      }
      if (!fc.cell[i]) {
        // Drift: an untouched cell's baseline follows the reading down at once and up at a bounded rate.
        base = value < base ? value : std::min(value, base + params_.drift_rate * dt);
      }
      fc.newtons[i] = std::max(0.0, layout.toNewtons(i, value - base));
      if (!fc.cell[i]) continue;
      const Cell& cell = layout.cell(i);
      fc.regions |= 1u << static_cast<int>(cell.region);
      fc.force += fc.newtons[i];
      if (cell.region == Region::kPad) {
        fc.deepest_row = std::max(fc.deepest_row, cell.row);
        fc.columns |= 1u << cell.column;
      }
    }
  }
  return {};
}

}  // namespace reactive_tactile
