// Edge wrenches of linearised friction cones (GraspIt!'s conventions, see grasp_quality.h).
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/common/error.h"
#include "core/quality/grasp_quality.h"

namespace semgrasp {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string contactError(size_t i, const std::string& what) {
  std::ostringstream os;
  os << "contact " << i << ": " << what;
  return os.str();
}

void validate(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& com, double maxRadius,
              const QualityParams& p) {
  if (p.frictionEdges < 3 || p.frictionEdges > 256) {
    throw InvalidArgument("frictionEdges must be between 3 and 256 (got " + std::to_string(p.frictionEdges) + ")");
  }
  if (!(std::isfinite(maxRadius) && maxRadius > 0)) {
    throw InvalidArgument("maxRadius must be finite and > 0 (got " + num(maxRadius) + ")");
  }
  if (!finite(com)) throw InvalidArgument("centerOfMass is not finite");
  if (p.softFinger && !(std::isfinite(p.torsionalFriction) && p.torsionalFriction >= 0)) {
    throw InvalidArgument("torsionalFriction must be finite and >= 0 (got " + num(p.torsionalFriction) + ")");
  }
  for (size_t i = 0; i < contacts.size(); ++i) {
    const WrenchContact& c = contacts[i];
    if (!finite(c.position)) throw InvalidArgument(contactError(i, "position is not finite"));
    if (!finite(c.normal)) throw InvalidArgument(contactError(i, "normal is not finite"));
    if (!(c.normal.norm() > 1e-12)) throw InvalidArgument(contactError(i, "normal has zero length"));
    if (!(std::isfinite(c.friction) && c.friction >= 0)) {
      throw InvalidArgument(contactError(i, "friction must be finite and >= 0 (got " + num(c.friction) + ")"));
    }
  }
}

// tX = n x a / |n x a| with a the axis least aligned with n; tY = n x tX (see the header).
void tangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& tX, Eigen::Vector3d& tY) {
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(n[i]) < std::abs(n[k])) k = i;
  }
  tX = n.cross(Eigen::Vector3d::Unit(k)).normalized();
  tY = n.cross(tX);
}

}  // namespace

std::vector<Wrench> contactWrenches(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& centerOfMass,
                                    double maxRadius, const QualityParams& params) {
  validate(contacts, centerOfMass, maxRadius, params);
  const int edges = params.frictionEdges;
  const bool soft = params.softFinger;
  std::vector<Wrench> out;
  out.reserve(contacts.size() * static_cast<size_t>(soft ? 2 * edges : edges));
  for (const WrenchContact& c : contacts) {
    const Eigen::Vector3d n = c.normal.normalized();
    Eigen::Vector3d tX, tY;
    tangentBasis(n, tX, tY);
    const Eigen::Vector3d r = c.position - centerOfMass;
    const Eigen::Vector3d twist = n * (params.torsionalFriction / maxRadius);
    for (int k = 0; k < edges; ++k) {
      const double a = 2.0 * std::numbers::pi * k / edges;
      const Eigen::Vector3d f = n + c.friction * (std::cos(a) * tX + std::sin(a) * tY);
      Wrench w;
      w.head<3>() = f;
      w.tail<3>() = r.cross(f) / maxRadius;
      if (!soft) {
        out.push_back(w);
        continue;
      }
      Wrench w2 = w;
      w.tail<3>() += twist;
      w2.tail<3>() -= twist;
      out.push_back(w);
      out.push_back(w2);
    }
  }
  return out;
}

}  // namespace semgrasp
