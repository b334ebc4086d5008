#include "grasp_rviz/colour_map.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace grasp_rviz {
namespace {

// Viridis sampled at 9 evenly spaced points (matplotlib's table); linear interpolation between them stays within
// one percent of the full 256-entry map, which is finer than a pressure cell or a cost can be read anyway.
constexpr std::array<std::array<float, 3>, 9> kViridis{{{0.267f, 0.005f, 0.329f},
                                                        {0.283f, 0.141f, 0.458f},
                                                        {0.254f, 0.265f, 0.530f},
                                                        {0.207f, 0.372f, 0.553f},
                                                        {0.164f, 0.471f, 0.558f},
                                                        {0.128f, 0.567f, 0.551f},
                                                        {0.135f, 0.659f, 0.518f},
                                                        {0.478f, 0.821f, 0.318f},
                                                        {0.993f, 0.906f, 0.144f}}};

float clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

}  // namespace

const char* colourMapName(ColourMap map) {
  switch (map) {
    case ColourMap::kViridis:
      return "viridis";
    case ColourMap::kJet:
      return "jet";
    case ColourMap::kGreyscale:
      return "grey";
  }
  return "?";
}

std::vector<ColourMap> colourMaps() { return {ColourMap::kViridis, ColourMap::kJet, ColourMap::kGreyscale}; }

double normalise(double value, double low, double high) {
  if (!std::isfinite(low) || !std::isfinite(high) || !(high > low) || std::isnan(value)) return 0.0;
  return std::clamp((value - low) / (high - low), 0.0, 1.0);
}

Rgb colourAt(ColourMap map, double t) {
  if (std::isnan(t)) t = 0.0;
  const double x = std::clamp(t, 0.0, 1.0);
  switch (map) {
    case ColourMap::kJet:
      // Piecewise-linear jet: each channel a trapezoid peaking a quarter apart.
      return {clamp01(1.5 - std::abs(4.0 * x - 3.0)), clamp01(1.5 - std::abs(4.0 * x - 2.0)),
              clamp01(1.5 - std::abs(4.0 * x - 1.0))};
    case ColourMap::kGreyscale:
      return {static_cast<float>(x), static_cast<float>(x), static_cast<float>(x)};
    case ColourMap::kViridis:
    default: {
      const double pos = x * (kViridis.size() - 1);
      const size_t i = std::min(static_cast<size_t>(pos), kViridis.size() - 2);
      const float f = static_cast<float>(pos - i);
      const auto& a = kViridis[i];
      const auto& b = kViridis[i + 1];
      return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
    }
  }
}

}  // namespace grasp_rviz
