/**
 * @file pressure_model.h
 * @brief Simulated PR2 fingertip pressure pads: contact forces to raw int16 counts of the 22 cells per finger.
 */
#pragma once

#include "pr2_sim_bullet/world.h"

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace pr2_sim_bullet {

/// Sensor imperfections of the capacitive pads (design notes section 4: raw counts drift, so the reactive
/// controller zeroes a per-cell baseline before each grasp).
struct PressureParams {
  double baseline_min = 1500;  ///< counts: each cell's untouched reading is drawn once in [min, max]
  double baseline_max = 4000;
  double drift_rate = 5.0;  ///< counts per sqrt(s): random walk of each cell's baseline
  double noise_sd = 4.0;    ///< counts: white noise per reading
  uint32_t seed = 1;
};

/// Raw readings of one sample: [finger][cell], as the PR2's l_finger_tip / r_finger_tip arrays.
using PressureReading = std::array<std::array<int16_t, 22>, 2>;

/**
 * @brief Maps fingertip contacts to cells (reactive_tactile's FingertipLayout geometry; a face contact's force is
 * shared by the cells under its patch), converts newtons to counts
 * with each cell's counts per newton, and adds baseline, drift and noise. Deterministic for a seed.
 */
class PressureModel {
 public:
  explicit PressureModel(const PressureParams& params = PressureParams());
  /// One reading from the contacts of the last physics step; @p dt is the time since the previous reading (drift).
  PressureReading read(const std::vector<FingertipContact>& contacts, double dt);
  /// Force (N) each cell received in the last read(), before conversion: for tests and ground truth.
  const std::array<std::array<double, 22>, 2>& lastForces() const { return forces_; }

 private:
  PressureParams params_;
  std::mt19937 rng_;
  std::array<std::array<double, 22>, 2> baseline_{};
  std::array<std::array<double, 22>, 2> forces_{};
};

}  // namespace pr2_sim_bullet
