#include "grasp_adjust/gripper_model.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace grasp_adjust {

std::array<Eigen::Vector3f, 8> Box::corners() const {
  std::array<Eigen::Vector3f, 8> c;
  for (int i = 0; i < 8; ++i) {
    c[i] = Eigen::Vector3f((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(), (i & 4) ? max.z() : min.z());
  }
  return c;
}

Box Box::inflated(float margin) const {
  Box b = *this;
  b.min.array() -= margin;
  b.max.array() += margin;
  return b;
}

bool Box::intersectsSegment(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
  // The segment is a + t (b - a), t in [0, 1]; each axis's slab narrows the range of t inside the box. Along an axis
  // the segment does not move, the inverse is infinite and the slab gives (-inf, inf) when a lies within it, an
  // empty range when outside; a on the slab's face gives 0 * inf = NaN, which std::max and std::min below pass over
  // (their first argument wins a comparison with NaN): no constraint, as a closed box wants. removeHandPoints runs
  // the same arithmetic over blocks of points.
  const Eigen::Vector3f inv_d = (b - a).cwiseInverse();
  float t_in = 0.f, t_out = 1.f;
  for (int i = 0; i < 3; ++i) {
    const float t0 = (min[i] - a[i]) * inv_d[i], t1 = (max[i] - a[i]) * inv_d[i];
    t_in = std::max(t_in, std::min(t0, t1));
    t_out = std::min(t_out, std::max(t0, t1));
  }
  return t_in <= t_out;
}

const char* boxName(BoxId id) {
  switch (id) {
    case BoxId::kPalm:
      return "palm";
    case BoxId::kLeftFinger:
      return "left_finger";
    case BoxId::kRightFinger:
      return "right_finger";
    case BoxId::kSpace:
      return "space";
    case BoxId::kTarget:
      return "target";
  }
  return "unknown";
}

namespace {
Box makeBox(float x0, float y0, float z0, float x1, float y1, float z1) {
  Box b;
  b.min = Eigen::Vector3f(x0, y0, z0);
  b.max = Eigen::Vector3f(x1, y1, z1);
  return b;
}

Eigen::Vector3f readVector(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence() || node.size() != 3) {
    throw ModelError(where + ": expected a list of three numbers [x, y, z]");
  }
  Eigen::Vector3f v;
  for (int i = 0; i < 3; ++i) {
    try {
      v[i] = node[i].as<float>();
    } catch (const YAML::Exception&) {
      throw ModelError(where + "[" + std::to_string(i) + "]: not a number");
    }
    if (!std::isfinite(v[i])) throw ModelError(where + "[" + std::to_string(i) + "]: not finite");
  }
  return v;
}
}  // namespace

GripperModel::GripperModel() {
  boxes_[static_cast<int>(BoxId::kPalm)] = makeBox(0.040f, -0.0755f, -0.026f, 0.138f, 0.0755f, 0.026f);
  boxes_[static_cast<int>(BoxId::kLeftFinger)] = makeBox(0.138f, 0.0425f, -0.0115f, 0.185f, 0.0755f, 0.0115f);
  boxes_[static_cast<int>(BoxId::kRightFinger)] = makeBox(0.138f, -0.0755f, -0.0115f, 0.185f, -0.0425f, 0.0115f);
  boxes_[static_cast<int>(BoxId::kSpace)] = makeBox(0.138f, -0.0405f, -0.0115f, 0.185f, 0.0405f, 0.0115f);
  boxes_[static_cast<int>(BoxId::kTarget)] = makeBox(0.145f, -0.020f, -0.008f, 0.175f, 0.020f, 0.008f);
}

GripperModel GripperModel::fromYamlFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ModelError(path + ": cannot open the gripper model file");
  } catch (const YAML::Exception& e) {
    throw ModelError(path + ": malformed YAML: " + e.what());
  }
  std::ostringstream text;
  text << root;
  return fromYamlString(text.str(), path);
}

GripperModel GripperModel::fromYamlString(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ModelError(source + ": malformed YAML: " + e.what());
  }
  GripperModel model;
  if (root.IsNull()) return model;
  if (!root.IsMap()) throw ModelError(source + ": expected a map of box names to {min, max}");
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key == "max_opening") {
      try {
        model.max_opening_ = entry.second.as<double>();
      } catch (const YAML::Exception&) {
        throw ModelError(source + ": max_opening: not a number");
      }
      if (!(model.max_opening_ > 0.0 && std::isfinite(model.max_opening_))) {
        throw ModelError(source + ": max_opening: must be a positive finite number of metres");
      }
      continue;
    }
    if (key == "sight") {
      if (!entry.second.IsMap())
        throw ModelError(source + ": sight: expected a map of palm, left_finger, right_finger");
      for (const auto& link : entry.second) {
        const std::string name = link.first.as<std::string>();
        int k = -1;
        for (int i = 0; i < 3; ++i) {
          if (name == boxName(static_cast<BoxId>(i))) k = i;
        }
        if (k < 0) throw ModelError(source + ": sight: unknown link '" + name + "' (palm, left_finger, right_finger)");
        const std::string where = source + ": sight." + name;
        model.sight_[k].min = readVector(link.second["min"], where + ".min");
        model.sight_[k].max = readVector(link.second["max"], where + ".max");
        model.has_sight_[k] = true;
      }
      continue;
    }
    int id = -1;
    for (int i = 0; i < kNumBoxes; ++i) {
      if (key == boxName(static_cast<BoxId>(i))) id = i;
    }
    if (id < 0) {
      throw ModelError(source + ": unknown box '" + key + "' (palm, left_finger, right_finger, space, target)");
    }
    const std::string where = source + ": " + key;
    model.boxes_[id].min = readVector(entry.second["min"], where + ".min");
    model.boxes_[id].max = readVector(entry.second["max"], where + ".max");
  }
  const std::string problem = model.validate();
  if (!problem.empty()) throw ModelError(source + ": " + problem);
  return model;
}

const Box& GripperModel::sightBox(BoxId id) const {
  const int k = static_cast<int>(id);
  if (k < 0 || k > 2) throw std::invalid_argument("sightBox: only the palm and the fingers hide what lies behind them");
  return has_sight_[k] ? sight_[k] : boxes_[k];
}

void GripperModel::setBox(BoxId id, const Box& box) {
  GripperModel copy = *this;
  copy.boxes_[static_cast<int>(id)] = box;
  const std::string problem = copy.validate();
  if (!problem.empty()) throw ModelError(problem);
  *this = copy;
}

std::string GripperModel::validate() const {
  const auto problem = [](const Box& b, const std::string& name) -> std::string {
    if (!b.min.allFinite() || !b.max.allFinite()) return name + ": corners must be finite";
    if ((b.max.array() <= b.min.array()).any()) return name + ": max must exceed min on every axis";
    return {};
  };
  for (int i = 0; i < kNumBoxes; ++i) {
    const std::string p = problem(boxes_[i], boxName(static_cast<BoxId>(i)));
    if (!p.empty()) return p;
  }
  for (int i = 0; i < 3; ++i) {
    const std::string p =
        has_sight_[i] ? problem(sight_[i], std::string("sight.") + boxName(static_cast<BoxId>(i))) : "";
    if (!p.empty()) return p;
  }
  const Box& space = box(BoxId::kSpace);
  const Box& target = box(BoxId::kTarget);
  if ((target.min.array() < space.min.array()).any() || (target.max.array() > space.max.array()).any()) {
    return "target: must lie inside the space box";
  }
  return {};
}

Eigen::Vector3f GripperModel::palmFrontCentre() const {
  const Box& palm = box(BoxId::kPalm);
  const Eigen::Vector3f c = palm.centre();
  return Eigen::Vector3f(palm.max.x(), c.y(), c.z());
}

Box GripperModel::bounds() const {
  Box b = boxes_[0];
  for (const Box& other : boxes_) {
    b.min = b.min.cwiseMin(other.min);
    b.max = b.max.cwiseMax(other.max);
  }
  return b;
}

float GripperModel::radiusAbout(const Eigen::Vector3f& pivot) const {
  float r = 0.f;
  for (const Eigen::Vector3f& c : bounds().corners()) r = std::max(r, (c - pivot).norm());
  return r;
}

unsigned GripperModel::classify(const Eigen::Vector3f& p_g) const {
  unsigned mask = 0;
  for (int i = 0; i < kNumBoxes; ++i) {
    if (boxes_[i].contains(p_g)) mask |= 1u << i;
  }
  return mask;
}

std::vector<int> GripperModel::pointsInBox(const std::vector<Eigen::Vector3f>& points_world,
                                           const Eigen::Isometry3f& world_from_gripper, BoxId id) const {
  const Eigen::Isometry3f gripper_from_world = world_from_gripper.inverse();
  std::vector<int> inside;
  const Box& b = box(id);
  for (size_t i = 0; i < points_world.size(); ++i) {
    if (b.contains(gripper_from_world * points_world[i])) inside.push_back(static_cast<int>(i));
  }
  return inside;
}

}  // namespace grasp_adjust
