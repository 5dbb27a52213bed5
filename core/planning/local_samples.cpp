#include "core/planning/local_samples.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace semgrasp {

void approachOfPalm(const Eigen::Isometry3d& palm, ViewDirection* dir, double* rollDeg) {
  const Eigen::Vector3d toPalm = -palm.linear().col(2);  // the palm looks along +z at the object
  dir->latDeg = std::asin(std::clamp(toPalm.z(), -1.0, 1.0)) * 180.0 / M_PI;
  dir->lonDeg = std::atan2(toPalm.y(), toPalm.x()) * 180.0 / M_PI;
  // viewRotation(dir, roll) = viewRotation(dir, 0) * Rz(roll): read roll off the x axis.
  const Eigen::Matrix3d r = viewRotation(*dir, 0.0).transpose() * palm.linear();
  *rollDeg = std::atan2(r(1, 0), r(0, 0)) * 180.0 / M_PI;
}

SweepPose localSample(const SampleCentre& c, const HandModel& hand, const SampleSpread& s, uint64_t seed, size_t index) {
  if (index == 0) return c.pose;
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ull + index);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SweepPose p = c.pose;
  const double latLo = s.table ? 0.0 : -89.0;
  if (index % 4 == 0) {
    // Every fourth sample is a restart anywhere on the sphere the hand can reach, at any roll:
    // the exemplar's direction is an estimate, and a target may be served only from elsewhere.
    p.direction.latDeg = std::asin(std::uniform_real_distribution<double>(std::sin(latLo * M_PI / 180.0), std::sin(89.0 * M_PI / 180.0))(rng)) *
                         180.0 / M_PI;
    p.direction.lonDeg = 180.0 * u(rng);
    p.rollDeg = 180.0 * u(rng);
  } else {
    const double dirSigma = index % 4 == 1 ? s.nearDirDeg : s.farDirDeg;
    // Steps on the sphere: latitude directly, longitude scaled so that it is an angle on the sphere.
    p.direction.latDeg = std::clamp(p.direction.latDeg + n(rng) * dirSigma, latLo, 89.0);
    const double cosLat = std::max(0.2, std::cos(p.direction.latDeg * M_PI / 180.0));
    p.direction.lonDeg += n(rng) * dirSigma / cosLat;
    p.rollDeg += n(rng) * dirSigma;
  }
  double spreadLo = 0.0, spreadHi = M_PI, flexLo = 0.0, flexHi = 2.4;
  for (const HandDof& d : hand.dofs()) {
    if (d.closes) {
      flexLo = std::max(flexLo, d.lower);
      flexHi = std::min(flexHi, d.upper);
    } else {
      spreadLo = d.lower;
      spreadHi = d.upper;
    }
  }
  p.spreadRad = std::clamp(p.spreadRad + n(rng) * s.postureRad, spreadLo, spreadHi);
  // One in four far samples takes any spread: the exemplar's is one choice of its author, and a
  // stronger family of the same task can need another (the bar's strong hooks from above, 0.8).
  if (s.anySpreadEvery > 0 && index % 4 == 3 && (index / 4) % static_cast<size_t>(s.anySpreadEvery) == 0)
    p.spreadRad = spreadLo + (spreadHi - spreadLo) * 0.5 * (1.0 + u(rng));
  p.flexRad = std::clamp(p.flexRad + n(rng) * s.postureRad, flexLo, flexHi);
  const Eigen::Vector3d j(u(rng) * c.aimHalf.x(), u(rng) * c.aimHalf.y(), u(rng) * c.aimHalf.z());
  p.aim = c.pose.aim + c.aimAxes * j;
  return p;
}

}  // namespace semgrasp
