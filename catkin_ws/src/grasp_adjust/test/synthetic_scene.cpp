#include "synthetic_scene.h"

#include <cmath>
#include <limits>
#include <random>

namespace grasp_adjust {
namespace testing {

Shape boxOnTable(double x, double y, double yaw, const Eigen::Vector3d& size, double table_height) {
  Shape s;
  s.type = Shape::kBox;
  s.size = size;
  s.pose = Eigen::Translation3d(x, y, table_height + 0.5 * size.z()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return s;
}

Shape cylinderOnTable(double x, double y, double d, double h, double table_height) {
  Shape s;
  s.type = Shape::kCylinder;
  s.size = Eigen::Vector3d(d, d, h);
  s.pose = Eigen::Isometry3d(Eigen::Translation3d(x, y, table_height + 0.5 * h));
  return s;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-6) x = z.cross(Eigen::Vector3d::UnitY());
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Ray (o + t d) against an axis-aligned box centred at 0 with half extents h (slab method); nearest t > 0.
double hitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h) {
  double t0 = -kInf, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > h[i]) return kInf;
      continue;
    }
    double a = (-h[i] - o[i]) / d[i], b = (h[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1 || t1 <= 0) return kInf;
  return t0 > 0 ? t0 : kInf;
}

/// Ray against a z-axis cylinder of radius r and half height hz centred at 0: side and caps.
double hitCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double hz) {
  double best = kInf;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12) {
    const double b = 2 * (o.x() * d.x() + o.y() * d.y());
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      if (t > 0 && std::abs(o.z() + t * d.z()) <= hz) best = t;
    }
  }
  if (std::abs(d.z()) > 1e-12) {
    for (double cap : {hz, -hz}) {
      const double t = (cap - o.z()) / d.z();
      if (t > 0 && t < best) {
        const Eigen::Vector3d p = o + t * d;
        if (p.x() * p.x() + p.y() * p.y() <= r * r) best = t;
      }
    }
  }
  return best;
}
}  // namespace

pcl::PointCloud<pcl::PointXYZ> renderCloud(const Scene& scene, const Eigen::Isometry3d& world_from_optical, int width,
                                           int height, double focal_px, double max_range, double noise_sigma,
                                           unsigned seed) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.width = width;
  cloud.height = height;
  cloud.is_dense = false;
  cloud.resize(static_cast<size_t>(width) * height);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma);
  const Eigen::Vector3d origin = world_from_optical.translation();
  std::vector<Eigen::Isometry3d> shape_from_world;
  for (const Shape& s : scene.shapes) shape_from_world.push_back(s.pose.inverse());
  const double cx = 0.5 * (width - 1), cy = 0.5 * (height - 1);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d ray_c((u - cx) / focal_px, (v - cy) / focal_px, 1.0);
      const Eigen::Vector3d d = world_from_optical.linear() * ray_c;
      double best = kInf;  // in units of ray_c, so that t is the optical depth z
      if (scene.has_table && std::abs(d.z()) > 1e-12) {
        const double t = (scene.table_height - origin.z()) / d.z();
        if (t > 0) best = t;
      }
      for (size_t k = 0; k < scene.shapes.size(); ++k) {
        const Shape& s = scene.shapes[k];
        const Eigen::Vector3d o = shape_from_world[k] * origin;
        const Eigen::Vector3d dl = shape_from_world[k].linear() * d;
        const double t = s.type == Shape::kBox ? hitBox(o, dl, 0.5 * s.size)
                                               : hitCylinder(o, dl, 0.5 * s.size.x(), 0.5 * s.size.z());
        best = std::min(best, t);
      }
      pcl::PointXYZ& p = cloud.at(u, v);
      if (best < kInf && best * ray_c.norm() <= max_range) {
        const double z = best + (noise_sigma > 0 ? noise(rng) : 0.0);
        p.x = static_cast<float>(ray_c.x() * z);
        p.y = static_cast<float>(ray_c.y() * z);
        p.z = static_cast<float>(z);
      } else {
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
      }
    }
  }
  return cloud;
}

Eigen::Isometry3d topGrasp(const Eigen::Vector3d& pivot, double yaw, const Eigen::Vector3d& pivot_g) {
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d gx(0, 0, -1), gy(std::cos(yaw), std::sin(yaw), 0);
  g.linear().col(0) = gx;
  g.linear().col(1) = gy;
  g.linear().col(2) = gx.cross(gy);
  g.translation() = pivot - g.linear() * pivot_g;
  return g;
}

Eigen::Isometry3d sideGrasp(const Eigen::Vector3d& pivot, double heading, const Eigen::Vector3d& pivot_g) {
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d gx(std::cos(heading), std::sin(heading), 0), gz(0, 0, 1);
  g.linear().col(0) = gx;
  g.linear().col(1) = gz.cross(gx);
  g.linear().col(2) = gz;
  g.translation() = pivot - g.linear() * pivot_g;
  return g;
}

Scene clutteredTabletop() {
  Scene scene;
  scene.table_height = 0.0;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, 0.3, Eigen::Vector3d(0.06, 0.12, 0.08)));
  scene.shapes.push_back(cylinderOnTable(0.10, 0.06, 0.065, 0.10));
  scene.shapes.push_back(boxOnTable(-0.09, 0.08, -0.5, Eigen::Vector3d(0.05, 0.05, 0.03)));
  scene.shapes.push_back(cylinderOnTable(-0.06, -0.10, 0.05, 0.12));
  scene.shapes.push_back(boxOnTable(0.09, -0.09, 1.1, Eigen::Vector3d(0.04, 0.10, 0.05)));
  return scene;
}

}  // namespace testing
}  // namespace grasp_adjust
