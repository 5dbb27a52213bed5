#include "tools/shapes/mug_builder.h"

#include <algorithm>
#include <cmath>

#include "tools/shapes/primitives.h"
#include "tools/shapes/tube.h"

namespace semgrasp::shapes {
namespace {

// The outer radius r(z), piecewise linear on a finely sampled spline through the outline.
class Outline {
 public:
  explicit Outline(const std::vector<Eigen::Vector2d>& controls) {
    std::vector<Eigen::Vector3d> c3;
    c3.reserve(controls.size());
    for (const auto& c : controls) c3.emplace_back(c.x(), 0.0, c.y());
    for (const auto& p : catmullRom(c3, 16)) pts_.emplace_back(p.x(), p.z());
  }
  double height() const { return pts_.back().y(); }
  double radius(double z) const {
    for (size_t k = 0; k + 1 < pts_.size(); ++k) {
      if (z <= pts_[k + 1].y()) {
        const double t = (z - pts_[k].y()) / (pts_[k + 1].y() - pts_[k].y());
        return pts_[k].x() + std::clamp(t, 0.0, 1.0) * (pts_[k + 1].x() - pts_[k].x());
      }
    }
    return pts_.back().x();
  }

 private:
  std::vector<Eigen::Vector2d> pts_;  // (r, z), z increasing
};

// Wall cross-section walked with the material on the left: floor, fillet, outside up,
// rounded rim, inside down, inner fillet, inner floor to the axis.
std::vector<Eigen::Vector2d> bodyProfile(const Outline& o, double wall, double floor) {
  const double h = o.height(), fillet = 0.003, innerFillet = 0.004;
  const int steps = 32;
  std::vector<Eigen::Vector2d> prof{{0.0, 0.0}};
  for (const auto& q : arc2d({o.radius(0) - fillet, fillet}, fillet, -0.5 * M_PI, 0.0, 4)) {
    prof.push_back(q);
  }
  const double top = h - 0.5 * wall;
  for (int k = 1; k <= steps; ++k) {
    const double z = fillet + (top - fillet) * k / steps;
    prof.emplace_back(o.radius(z), z);
  }
  const Eigen::Vector2d rimCentre(o.radius(top) - 0.5 * wall, top);
  const auto rim = arc2d(rimCentre, 0.5 * wall, 0.0, M_PI, 8);
  prof.insert(prof.end(), rim.begin() + 1, rim.end());
  const double bottom = floor + innerFillet;
  for (int k = steps - 1; k >= 0; --k) {
    const double z = bottom + (top - bottom) * k / steps;
    prof.emplace_back(o.radius(z) - wall, z);
  }
  const Eigen::Vector2d fc(o.radius(bottom) - wall - innerFillet, bottom);
  const auto inner = arc2d(fc, innerFillet, 0.0, -0.5 * M_PI, 4);
  prof.insert(prof.end(), inner.begin() + 1, inner.end());
  prof.emplace_back(0.0, floor);
  return prof;
}

// The handle's centre line in the xz plane: from the upper attachment out and down to the
// lower one, a full D (sin^0.6 keeps the loop wide) with both ends half inside the wall.
std::vector<Eigen::Vector3d> handlePath(const Outline& o, const MugParams& p) {
  std::vector<Eigen::Vector3d> path;
  const int n = 64;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const double s = 0.5 * (1.0 - std::cos(M_PI * t));
    const double z = p.handleTopZ + (p.handleBottomZ - p.handleTopZ) * s;
    const double attach = o.radius(z) - 0.5 * p.wall;
    path.emplace_back(attach + p.handleReach * std::pow(std::sin(M_PI * t), 0.6), 0.0, z);
  }
  return path;
}

}  // namespace

GeneratedObject buildMug(const MugParams& p, std::string name, std::string role,
                         std::string description) {
  const Outline outline(p.outline);
  ObjectAssembler a;
  a.add(lathe(bodyProfile(outline, p.wall, p.floor), p.segments), "body");
  TubeOptions tube;
  tube.radiusN = p.handleHalfWidth;
  tube.radiusB = p.handleHalfThickness;
  tube.normalHint = Eigen::Vector3d::UnitY();
  tube.sides = 24;
  TriangleMesh handle = sweptTube(handlePath(outline, p), tube);
  a.add(handle, "handle");
  // The handle part is what sticks out of the body; its embedded ends do not count.
  Eigen::AlignedBox3d hb = a.partBox("handle");
  hb.min().x() = std::min(outline.radius(p.handleTopZ), outline.radius(p.handleBottomZ));
  a.setPart("handle", hb);
  // Opening: over the inner rim, from 1 cm below the rim top to 3 cm above it.
  const double h = outline.height(), rin = outline.radius(h - 0.5 * p.wall) - p.wall;
  a.setPart("opening", Eigen::AlignedBox3d(Eigen::Vector3d(-rin, -rin, h - 0.01),
                                           Eigen::Vector3d(rin, rin, h + 0.03)));
  return a.finish(std::move(name), "mug", std::move(role), std::move(description));
}

}  // namespace semgrasp::shapes
