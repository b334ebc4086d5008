/**
 * @file world.h
 * @brief Bullet physics of a scene: a static table and rigid objects, stepped at a fixed rate, headless.
 */
#pragma once

#include "pr2_sim_bullet/scene.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace pr2_sim_bullet {

/// Physics settings; documented defaults.
struct WorldParams {
  double time_step = 1.0 / 240.0;        ///< s, fixed (determinism: same scene and steps give the same state)
  int solver_iterations = 20;            ///< Bullet sequential-impulse iterations per step
  double gravity = 9.81;                 ///< m/s^2 along -z
  double table_thickness = 0.05;         ///< m
  double max_start_penetration = 0.001;  ///< m; deeper overlaps at load time are an error in the scene
};

/**
 * @brief The simulated world. load() builds a new Bullet world from a scene and swaps it in only if it is valid,
 * so a bad scene leaves the running one untouched.
 */
class World {
 public:
  explicit World(const WorldParams& params = WorldParams());
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Replaces the scene. Throws SceneError (naming the file and the objects) if objects interpenetrate at start;
  /// then the previous scene keeps running. Runs the scene's settle_time afterwards.
  void load(const SceneDescription& scene);
  /// Advances @p steps fixed time steps.
  void step(int steps = 1);
  /// Simulated time since load(), s.
  double time() const;

  const SceneDescription& scene() const;
  std::vector<std::string> objectNames() const;
  /// world_from_object of a named object; throws std::out_of_range for an unknown name.
  Eigen::Isometry3d objectPose(const std::string& name) const;
  Eigen::Vector3d objectLinearVelocity(const std::string& name) const;
  const WorldParams& params() const { return params_; }

 private:
  struct Impl;
  WorldParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pr2_sim_bullet
