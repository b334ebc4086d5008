#include "pr2_sim_bullet/pressure_model.h"

#include <reactive_tactile/fingertip_layout.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace pr2_sim_bullet {

namespace {
const reactive_tactile::FingertipLayout& layoutOf(int finger) {
  return reactive_tactile::FingertipLayout::get(finger == 0 ? reactive_tactile::Finger::kLeft
                                                            : reactive_tactile::Finger::kRight);
}
}  // namespace

PressureModel::PressureModel(const PressureParams& params) : params_(params), rng_(params.seed) {
  std::uniform_real_distribution<double> base(params_.baseline_min,
                                              std::max(params_.baseline_min, params_.baseline_max));
  for (auto& finger : baseline_) {
    for (double& b : finger) b = base(rng_);
  }
}

PressureReading PressureModel::read(const std::vector<FingertipContact>& contacts, double dt) {
  for (auto& f : forces_) f.fill(0.0);
  // A flat face pressed on the pad is reported by Bullet as the corners of the contact patch. The pad feels the
  // whole patch: group the contacts by finger, touching body and face (the cell class whose normal they match),
  // and share each group's force equally among the facing cells whose centres lie inside the patch grown by half
  // a cell. A point or line contact (a patch smaller than a cell) lands on its nearest cell.
  struct Patch {
    int finger = 0;
    std::string body;
    Eigen::Vector3f normal;
    Eigen::AlignedBox3f box;
    double force = 0;
  };
  std::vector<Patch> patches;
  for (const FingertipContact& c : contacts) {
    if (c.finger < 0 || c.finger > 1 || !(c.force > 0)) continue;
    const auto& layout = layoutOf(c.finger);
    const Eigen::Vector3f p = c.point.cast<float>();
    const int nearest = layout.cellAt(p, c.normal.cast<float>());
    if (nearest < 0) continue;  // off every sensing surface (e.g. the proximal link)
    const Eigen::Vector3f face = layout.cell(nearest).normal;
    auto it = std::find_if(patches.begin(), patches.end(), [&](const Patch& q) {
      return q.finger == c.finger && q.body == c.body && q.normal.dot(face) > 0.99f;
    });
    if (it == patches.end()) {
      patches.push_back(Patch{c.finger, c.body, face, Eigen::AlignedBox3f(p), 0.0});
      it = patches.end() - 1;
    }
    it->box.extend(p);
    it->force += c.force;
  }
  for (const Patch& patch : patches) {
    const auto& layout = layoutOf(patch.finger);
    std::vector<int> under;
    for (const reactive_tactile::Cell& cell : layout.cells()) {
      if (cell.normal.dot(patch.normal) < 0.99f) continue;
      const float grow = 0.5f * cell.size.maxCoeff() + 0.0005f;
      Eigen::AlignedBox3f grown = patch.box;
      grown.min().array() -= grow;
      grown.max().array() += grow;
      if (grown.contains(cell.centre)) under.push_back(cell.index);
    }
    if (under.empty()) under.push_back(layout.cellAt(patch.box.center(), patch.normal, 1.0f));
    for (int i : under) forces_[patch.finger][i] += patch.force / under.size();
  }
  std::normal_distribution<double> unit(0.0, 1.0);
  const double walk = params_.drift_rate * std::sqrt(std::max(0.0, dt));
  PressureReading out;
  for (int f = 0; f < 2; ++f) {
    const auto& layout = layoutOf(f);
    for (int i = 0; i < 22; ++i) {
      baseline_[f][i] += walk * unit(rng_);
      const double counts = baseline_[f][i] + layout.toCounts(i, forces_[f][i]) + params_.noise_sd * unit(rng_);
      // The sensor's int16 range saturates like the hardware instead of wrapping.
      out[f][i] = static_cast<int16_t>(std::clamp(std::round(counts), -32768.0, 32767.0));
    }
  }
  return out;
}

}  // namespace pr2_sim_bullet
