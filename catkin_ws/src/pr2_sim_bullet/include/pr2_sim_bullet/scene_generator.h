/**
 * @file scene_generator.h
 * @brief Seeded clutter scenes in the style of the simulated clutter-removal benchmarks: "packed" (upright, random
 * yaw, no initial contact) and "pile" (random orientation, dropped into a region, then settled).
 */
#pragma once

#include "pr2_sim_bullet/scene.h"

#include <cstdint>
#include <vector>

namespace pr2_sim_bullet {

/// Household objects of the paper's list as primitives (sizes and masses approximate where the paper gives none).
std::vector<ObjectDescription> householdObjects();

struct GeneratorParams {
  int objects = 5;
  TableDescription table;                                     ///< defaults: 0.75 m high, centred at the origin
  Eigen::Vector2d region_centre = Eigen::Vector2d(0.0, 0.0);  ///< m, on the table
  double region_size = 0.35;                                  ///< m, side of the square region objects go into
  double gap = 0.005;             ///< packed: minimum gap between the objects' bounding circles (m)
  double drop_height = 0.05;      ///< pile: drop height above the highest point of the pile so far (m)
  double pile_settle_time = 1.0;  ///< pile: s simulated after each drop
  int max_attempts = 200;         ///< packed: placement tries per object
  int max_redraws = 20;           ///< packed: fresh draws of the whole scene when not all objects fit
  int max_drops = 5;              ///< pile: drops of one object before it is left out for leaving the region
  double spill_margin = 0.10;     ///< pile: how far beyond the region (m) a settled object may lie
};

/// Packed scene: upright objects at random positions and yaws whose bounding circles keep @p gap apart.
SceneDescription generatePacked(uint32_t seed, const GeneratorParams& params = GeneratorParams());
/// Pile scene: objects dropped one at a time with random orientation over random points of the region, each
/// settled for pile_settle_time before the next; a drop that sends any object out of the region (or off the table),
/// or whose settled pile moves by 1 cm or more when loaded afresh from its poses, is retried, and after max_drops
/// the object is left out. The scene holds the settled poses.
SceneDescription generatePile(uint32_t seed, const GeneratorParams& params = GeneratorParams());

}  // namespace pr2_sim_bullet
