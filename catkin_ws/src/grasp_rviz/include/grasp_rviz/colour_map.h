/**
 * @file colour_map.h
 * @brief Colour maps shared by the rviz displays and the grasp tester's markers (ROS-free).
 */
#pragma once

#include <string>
#include <vector>

namespace grasp_rviz {

/// Linear RGB, each channel 0..1.
struct Rgb {
  float r = 0.f, g = 0.f, b = 0.f;
};

/// The maps offered in the displays' "Colour map" option.
enum class ColourMap {
  kViridis = 0,   ///< perceptually uniform, readable in grey print (the default)
  kJet = 1,       ///< blue-cyan-yellow-red, as in the PR2's own pressure tools
  kGreyscale = 2  ///< black to white
};

/// Name shown in rviz ("viridis", "jet", "grey").
const char* colourMapName(ColourMap map);
/// All maps, in enum order (for rviz enum properties).
std::vector<ColourMap> colourMaps();

/**
 * @brief Colour of @p t on @p map; t is clamped to 0..1 and NaN gives the map's low end, so a bad reading can never
 * draw as a full-scale one.
 */
Rgb colourAt(ColourMap map, double t);

/**
 * @brief Where @p value sits between @p low and @p high (0..1, clamped). A degenerate range (high <= low, or
 * non-finite bounds) maps everything to 0.
 */
double normalise(double value, double low, double high);

}  // namespace grasp_rviz
