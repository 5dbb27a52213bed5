#pragma once
// Grasp stability (SPEC section 6): the L1 grasp wrench space (GWS) of a set of contacts, its
// epsilon quality (radius of the largest origin-centred ball inside it) and its volume, with
// GraspIt!'s conventions so that values compare:
//   - every contact pushes with unit normal force; a Coulomb cone of friction mu is linearised by
//     E edges f_k = n + mu (cos(2 pi k / E) tX + sin(2 pi k / E) tY), k = 0..E-1;
//   - wrench = (f, (p - com) x f / maxRadius), so force and torque parts are both dimensionless;
//   - GWS = convex hull (qhull) of the union of all edge wrenches; epsilon = distance from the
//     origin to the nearest facet hyperplane when the origin is inside, else 0.
// Tangent basis (fixes the rotation of each edge polygon, so it is part of the result): tX is
// n x a normalised, where a is the coordinate axis least aligned with n (smallest |n_i|, the
// lowest index on ties), and tY = n x tX.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace semgrasp {

using Wrench = Eigen::Matrix<double, 6, 1>;  // (force, torque / maxRadius)

struct WrenchContact {  // one contact, object frame, metres
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // into the object (the force's direction); normalised here
  double friction = 0.5;                              // Coulomb mu, >= 0
};

struct QualityParams {
  int frictionEdges = 8;  // linearised cone edges, 3..256 (GraspIt!: 8 for point contacts)
  // Soft finger: the contact also resists a moment about its normal of up to
  // torsionalFriction * (normal force), so torsionalFriction is a length in metres (e.g. the
  // contact patch radius times mu). Modelled independently of the tangential cone: each edge
  // wrench is taken with torsional moment +tau and -tau, giving 2E wrenches per contact.
  bool softFinger = false;
  double torsionalFriction = 0.0;  // metres, >= 0; used when softFinger
  bool computeVolume = true;       // the volume needs the whole hull: most of the cost
};

struct GraspQuality {
  double epsilon = 0.0;       // L1 GWS ball radius; 0 if the origin is not strictly inside
  double volume = 0.0;        // 6-D hull volume; 0 if degenerate or not requested
  bool forceClosure = false;  // origin strictly inside the hull
  // Empty when epsilon > 0 (and the volume, if requested, was computed); otherwise why, e.g.
  // "fewer than 2 contacts", "wrenches span only 5 of 6 dimensions", "origin outside the grasp
  // wrench space", "qhull failed: ...".
  std::string reason;
  int wrenchCount = 0;  // distinct wrenches that define the hull (exact duplicates removed)
};

// The edge wrenches of every contact, E per contact (2E for soft fingers), contact by contact.
// Throws InvalidArgument on NaN/inf, a zero-length normal, negative friction, maxRadius <= 0,
// or frictionEdges outside 3..256.
std::vector<Wrench> contactWrenches(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& centerOfMass,
                                    double maxRadius, const QualityParams& params);

// epsilon and volume of the contacts' GWS. maxRadius: the largest centre-of-mass-to-vertex
// distance of the object (metres). Degenerate or failed hulls never throw: they return
// epsilon 0 with a reason. Deterministic: the same input gives bitwise the same output.
GraspQuality evaluateGraspQuality(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& centerOfMass,
                                  double maxRadius, const QualityParams& params = {});

// The same for any wrench set (the hull of the points themselves). Throws InvalidArgument if a
// wrench is not finite.
GraspQuality wrenchSetQuality(const std::vector<Wrench>& wrenches, bool computeVolume = true);

}  // namespace semgrasp
