#include "pr2_sim_bullet/scene_generator.h"

#include "pr2_sim_bullet/world.h"

#include <cmath>
#include <random>
#include <string>

namespace pr2_sim_bullet {

namespace {
ObjectDescription make(const std::string& name, ShapeType shape, Eigen::Vector3d size, double mass,
                       Eigen::Vector3d colour) {
  ObjectDescription o;
  o.name = name;
  o.shape = shape;
  o.size = size;
  o.mass = mass;
  o.colour = colour;
  return o;
}

/// Radius of the object's footprint when upright (bounding circle in the table plane).
double footprintRadius(const ObjectDescription& o) {
  return o.shape == ShapeType::kBox || o.shape == ShapeType::kMesh ? 0.5 * std::hypot(o.size.x(), o.size.y())
                                                                   : 0.5 * o.size.x();
}

/// Draws the objects of a scene from the library (with repetition), named uniquely.
std::vector<ObjectDescription> draw(std::mt19937& rng, int count) {
  const std::vector<ObjectDescription> library = householdObjects();
  std::uniform_int_distribution<size_t> pick(0, library.size() - 1);
  std::vector<ObjectDescription> out;
  for (int i = 0; i < count; ++i) {
    ObjectDescription o = library[pick(rng)];
    o.name += "_" + std::to_string(i);
    out.push_back(o);
  }
  return out;
}
}  // namespace

std::vector<ObjectDescription> householdObjects() {
  using V = Eigen::Vector3d;
  // A roll of tape on a 3-inch (7.6 cm) core, which a finger fits into.
  ObjectDescription duct_tape = make("duct_tape", ShapeType::kCylinder, V(0.12, 0.12, 0.05), 0.3, V(0.6, 0.6, 0.6));
  makeHollowCylinder(duct_tape, 0.076);
  return {
      make("soup_can", ShapeType::kCylinder, V(0.065, 0.065, 0.10), 0.305, V(0.8, 0.15, 0.1)),  // paper: 305 g
      make("soda_can", ShapeType::kCylinder, V(0.066, 0.066, 0.122), 0.37, V(0.7, 0.1, 0.1)),
      make("juice_bottle", ShapeType::kBox, V(0.065, 0.045, 0.19), 0.5, V(0.9, 0.55, 0.1)),  // 450 mL
      make("soap_box", ShapeType::kBox, V(0.09, 0.06, 0.035), 0.12, V(0.3, 0.5, 0.9)),
      make("bandaid_box", ShapeType::kBox, V(0.095, 0.08, 0.035), 0.06, V(0.9, 0.9, 0.9)),
      make("tea_box", ShapeType::kBox, V(0.16, 0.075, 0.13), 0.25, V(0.85, 0.7, 0.4)),
      make("spam_can", ShapeType::kBox, V(0.10, 0.06, 0.085), 0.34, V(0.2, 0.3, 0.7)),  // paper: 340 g
      make("eraser", ShapeType::kBox, V(0.13, 0.05, 0.03), 0.05, V(0.2, 0.2, 0.2)),
      duct_tape,
      make("vitamin_bottle", ShapeType::kCylinder, V(0.05, 0.05, 0.09), 0.15, V(0.95, 0.95, 0.8)),
      make("foam_ball", ShapeType::kSphere, V(0.04, 0.04, 0.04), 0.01, V(0.9, 0.9, 0.2)),  // paper: 4 cm
  };
}

SceneDescription generatePacked(uint32_t seed, const GeneratorParams& p) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5 * p.region_size, 0.5 * p.region_size), yaw(-M_PI, M_PI);
  SceneDescription best;
  for (int draw_index = 0; draw_index < std::max(1, p.max_redraws); ++draw_index) {
    SceneDescription scene;
    scene.source = "packed(seed " + std::to_string(seed) + ")";
    scene.table = p.table;
    scene.bin = defaultBin(p.table);
    std::vector<std::pair<Eigen::Vector2d, double>> placed;  // footprint centre and radius
    for (ObjectDescription o : draw(rng, p.objects)) {
      const double r = footprintRadius(o);
      for (int attempt = 0; attempt < p.max_attempts; ++attempt) {
        const Eigen::Vector2d xy = p.region_centre + Eigen::Vector2d(u(rng), u(rng));
        bool clear = true;
        for (const auto& q : placed) clear = clear && (xy - q.first).norm() >= r + q.second + p.gap;
        if (!clear) continue;
        // Upright, resting on the table: a sphere sits on its diameter, the others on their z extent.
        o.pose = Eigen::Translation3d(xy.x(), xy.y(), p.table.height + 0.5 * o.size.z()) *
                 Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ());
        placed.emplace_back(xy, r);
        scene.objects.push_back(o);
        break;
      }
    }
    if (scene.objects.size() > best.objects.size()) best = scene;
    if (static_cast<int>(best.objects.size()) == p.objects) break;
  }
  return best;
}

SceneDescription generatePile(uint32_t seed, const GeneratorParams& p) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5 * p.region_size, 0.5 * p.region_size), unit(-1.0, 1.0);
  SceneDescription scene;
  scene.source = "pile(seed " + std::to_string(seed) + ")";
  scene.table = p.table;
  scene.bin = defaultBin(p.table);
  World world;
  const auto inRegion = [&](const Eigen::Isometry3d& pose) {
    const Eigen::Vector2d d = pose.translation().head<2>() - p.region_centre;
    return pose.translation().z() > p.table.height && d.cwiseAbs().maxCoeff() <= 0.5 * p.region_size + p.spill_margin;
  };
  for (const ObjectDescription& drawn : draw(rng, p.objects)) {
    // An object that bounces or rolls out of the region is dropped again from a new pose; after max_drops tries it
    // is left out, as the clutter benchmarks take away what leaves the workspace.
    for (int drop = 0; drop < p.max_drops; ++drop) {
      ObjectDescription o = drawn;
      // Uniform random orientation: a quaternion drawn uniformly inside the unit ball, normalised.
      Eigen::Vector4d q;
      do {
        q = Eigen::Vector4d(unit(rng), unit(rng), unit(rng), unit(rng));
      } while (q.norm() > 1.0 || q.norm() < 1e-3);
      q.normalize();
      double top = p.table.height;
      for (const ObjectDescription& other : scene.objects) {
        top = std::max(top, other.pose.translation().z() + 0.5 * other.size.norm());
      }
      const Eigen::Vector2d xy = p.region_centre + Eigen::Vector2d(u(rng), u(rng));
      // Above everything so far by the bounding-sphere radius: the drop cannot start in contact.
      o.pose = Eigen::Translation3d(xy.x(), xy.y(), top + p.drop_height + 0.5 * o.size.norm()) *
               Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
      SceneDescription trial = scene;
      trial.objects.push_back(o);
      trial.settle_time = p.pile_settle_time;
      world.load(trial);
      bool all_in = true;
      for (ObjectDescription& placed : trial.objects) {
        placed.pose = world.objectPose(placed.name);
        all_in = all_in && inRegion(placed.pose);
      }
      if (!all_in) continue;
      // The scene is loaded from these poses, without the velocities and contacts they settled with: a can resting
      // against a box can start rolling again from them. Loaded afresh (and settled as long again) it must stay
      // within 1 cm.
      world.load(trial);
      bool still = true;
      for (const ObjectDescription& placed : trial.objects) {
        const Eigen::Isometry3d now = world.objectPose(placed.name);
        still = still && inRegion(now) && (now.translation() - placed.pose.translation()).norm() < 0.01;
      }
      if (still) {
        scene = trial;
        break;
      }
    }
  }
  scene.settle_time = 0.0;
  return scene;
}

}  // namespace pr2_sim_bullet
