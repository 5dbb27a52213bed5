#include "core/contact/grasp_world.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/traversal/collision/mesh_collision_traversal_node.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/distance.h>

#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "core/common/error.h"

namespace semgrasp {

namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
constexpr double kRelErr = 1.0;

std::shared_ptr<Bvh> buildBvh(const TriangleMesh& mesh) {
  auto model = std::make_shared<Bvh>();
  std::vector<fcl::Vector3d> pts(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    tris.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]), static_cast<size_t>(t[2]));
  model->beginModel(static_cast<int>(tris.size()), static_cast<int>(pts.size()));
  model->addSubModel(pts, tris);
  model->endModel();
  return model;
}

// Points spread over the link surface (a barycentric grid per triangle), thinned to one per
// voxel, each with its face normal: the points of a link that can touch something. Vertices alone
// would leave the large flat faces (the palm) unsampled.
// Groups points by 10 mm block (ordered map: deterministic): appends each block, with its
// bounding sphere, and returns the point indices in block order.
std::vector<size_t> blocksOf(const std::vector<Eigen::Vector3d>& points, std::vector<GraspWorld::LinkSamples::Block>& blocks) {
  std::map<std::array<long, 3>, std::vector<size_t>> byBlock;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    byBlock[{std::lround(std::floor(p.x() / 0.01)), std::lround(std::floor(p.y() / 0.01)), std::lround(std::floor(p.z() / 0.01))}]
        .push_back(i);
  }
  std::vector<size_t> order;
  for (const auto& [key, idx] : byBlock) {
    GraspWorld::LinkSamples::Block b;
    b.first = order.size();
    b.count = idx.size();
    Eigen::AlignedBox3d bb;
    for (size_t i : idx) bb.extend(points[i]);
    b.centre = bb.center();
    for (size_t i : idx) {
      b.radius = std::max(b.radius, (points[i] - b.centre).norm());
      order.push_back(i);
    }
    blocks.push_back(b);
  }
  return order;
}

GraspWorld::LinkSamples sampleLink(const TriangleMesh& mesh, double spacing) {
  GraspWorld::LinkSamples s;
  if (mesh.empty()) return s;
  std::map<std::array<long, 3>, size_t> seen;
  const auto& v = mesh.vertices;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = v[static_cast<size_t>(t[0])];
    const Eigen::Vector3d& b = v[static_cast<size_t>(t[1])];
    const Eigen::Vector3d& c = v[static_cast<size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() == 0.0) continue;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int steps = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= steps; ++i)
      for (int k = 0; i + k <= steps; ++k) {
        const Eigen::Vector3d p = a + (b - a) * (double(i) / steps) + (c - a) * (double(k) / steps);
        const std::array<long, 3> key{std::lround(std::floor(p.x() / spacing)), std::lround(std::floor(p.y() / spacing)),
                                      std::lround(std::floor(p.z() / spacing))};
        if (!seen.emplace(key, s.points.size()).second) continue;
        s.points.push_back(p);
        s.normals.push_back(n.normalized());
      }
  }
  const auto reorder = blocksOf(s.points, s.blocks);
  std::vector<Eigen::Vector3d> pts, nrm;
  for (size_t i : reorder) {
    pts.push_back(s.points[i]);
    nrm.push_back(s.normals[i]);
  }
  s.points = std::move(pts);
  s.normals = std::move(nrm);
  for (size_t i : blocksOf(mesh.vertices, s.vertexBlocks)) s.vertices.push_back(mesh.vertices[i]);
  const Eigen::AlignedBox3d box = mesh.bounds();
  s.centre = box.center();
  for (const auto& p : mesh.vertices) s.radius = std::max(s.radius, (p - s.centre).norm());
  return s;
}

}  // namespace

// The hand side (link BVHs and samples) depends on the hand only: built once per HandModel and
// shared by every world made with it, so that a new object costs only its own BVH.
struct HandSide {
  std::vector<std::shared_ptr<Bvh>> links;
  std::vector<GraspWorld::LinkSamples> samples;
};

namespace {
std::shared_ptr<const HandSide> handSide(const HandModel& hand) {
  static std::mutex mutex;
  static std::map<const HandModel*, std::weak_ptr<const HandSide>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto found = cache[&hand].lock()) return found;
  auto side = std::make_shared<HandSide>();
  for (const HandLink& l : hand.links()) {
    side->links.push_back(l.mesh.empty() ? nullptr : buildBvh(l.mesh));
    side->samples.push_back(sampleLink(l.mesh, 0.002));
  }
  cache[&hand] = side;
  return side;
}
}  // namespace

struct GraspWorld::Fcl {
  std::shared_ptr<const HandSide> hand;  // keeps the HandModel's entry alive with this world
  std::vector<std::shared_ptr<Bvh>> links;
  std::shared_ptr<Bvh> object;
  mutable std::atomic<uint64_t> work{0};  // collisionWork()
};

Eigen::Vector3d meshCentroid(const TriangleMesh& mesh) {
  double vol = 0.0, area = 0.0;
  Eigen::Vector3d cv = Eigen::Vector3d::Zero(), ca = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<size_t>(t[2])];
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
    vol += v;
    cv += v * (a + b + c) / 4.0;
    const double ar = 0.5 * (b - a).cross(c - a).norm();
    area += ar;
    ca += ar * (a + b + c) / 3.0;
  }
  const double extent = mesh.bounds().diagonal().norm();
  if (std::abs(vol) > 1e-6 * extent * extent * extent) return cv / vol;
  return area > 0 ? Eigen::Vector3d(ca / area) : Eigen::Vector3d::Zero();
}

GraspWorld::GraspWorld(std::shared_ptr<const HandModel> hand, const TriangleMesh& object, WorldOptions options)
    : hand_(std::move(hand)), fcl_(std::make_unique<Fcl>()), options_(options) {
  if (!hand_) throw InvalidArgument("GraspWorld needs a hand model");
  if (object.empty()) throw InvalidArgument("GraspWorld needs a non-empty object mesh");
  if (!std::isfinite(options_.tableZ)) throw InvalidArgument("table height is not finite");
  objectQuery_ = std::make_unique<MeshQuery>(object);
  fcl_->object = buildBvh(object);
  fcl_->hand = handSide(*hand_);
  fcl_->links = fcl_->hand->links;
  samples_ = fcl_->hand->samples;
  com_ = meshCentroid(object);
  for (const auto& v : object.vertices) maxRadius_ = std::max(maxRadius_, (v - com_).norm());
}

GraspWorld::~GraspWorld() = default;

double GraspWorld::tableDistance(int link, const Eigen::Isometry3d& pose, Eigen::Vector3d* lowest) const {
  const TriangleMesh& mesh = hand_->links()[static_cast<size_t>(link)].mesh;
  // Only the height of each vertex is needed: one row of the pose.
  const Eigen::RowVector3d up = pose.linear().row(2);
  const double z0 = pose.translation().z();
  double best = std::numeric_limits<double>::infinity();
  size_t at = 0;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const double z = up.dot(mesh.vertices[i]) + z0;
    if (z < best) {
      best = z;
      at = i;
    }
  }
  if (lowest && !mesh.vertices.empty()) *lowest = pose * mesh.vertices[at];
  return best - options_.tableZ;
}

bool GraspWorld::belowTable(int link, const Eigen::Isometry3d& pose) const {
  // The link's bounding sphere clear of the table settles it without visiting the vertices.
  const auto& s = samples_[static_cast<size_t>(link)];
  if ((pose * s.centre).z() - s.radius > options_.tableZ) return false;
  // Only the height of each vertex is needed (one row of the pose), and only in blocks whose
  // sphere reaches below the table; the first vertex below settles it.
  const Eigen::RowVector3d up = pose.linear().row(2);
  const double z0 = pose.translation().z() - options_.tableZ;
  for (const auto& b : s.vertexBlocks) {
    if (up.dot(b.centre) + z0 - b.radius >= 0.0) continue;
    for (size_t i = b.first; i < b.first + b.count; ++i)
      if (up.dot(s.vertices[i]) + z0 < 0.0) return true;
  }
  return false;
}

uint64_t GraspWorld::collisionWork() const { return fcl_->work.load(std::memory_order_relaxed); }

LinkDistance GraspWorld::linkDistance(int link, const Eigen::Isometry3d& pose) const {
  LinkDistance out;
  const auto& bvh = fcl_->links[static_cast<size_t>(link)];
  if (!bvh) {
    out.distance = std::numeric_limits<double>::infinity();
    return out;
  }
  // A relative error lets FCL prune early; the result is then an upper bound within a factor
  // (1 + kRelErr) of the true distance, so dividing gives a safe lower bound for advancement.
  fcl::DistanceRequestd req(true, false, kRelErr, 0.0);
  fcl::DistanceResultd res;
  fcl::distance(bvh.get(), pose, fcl_->object.get(), Eigen::Isometry3d::Identity(), req, res);
  out.distance = std::max(0.0, res.min_distance / (1.0 + kRelErr));
  out.linkPoint = res.nearest_points[0];
  out.objectPoint = res.nearest_points[1];
  if (options_.table) {
    Eigen::Vector3d low;
    const double dt = tableDistance(link, pose, &low);
    if (dt < out.distance) {
      out.distance = std::max(0.0, dt);
      out.linkPoint = low;
      out.objectPoint = Eigen::Vector3d(low.x(), low.y(), options_.tableZ);
      out.table = true;
    }
  }
  return out;
}

double GraspWorld::distanceLowerBound(int link, const Eigen::Isometry3d& pose, DistanceHints* hints,
                                      double stopBelow) const {
  // Surface points lie within kCover of some sample (2 mm grid, thinned by 2 mm voxels).
  constexpr double kCover = 0.004;
  const auto& s = samples_[static_cast<size_t>(link)];
  const size_t n = s.blocks.size();
  if (hints) hints->triangles.resize(n, -1);
  const size_t first = hints && hints->nearestBlock < n ? hints->nearestBlock : 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const size_t k = (first + i) % n;  // the last nearest block first: it sets a small radius early
    const auto& b = s.blocks[k];
    const Eigen::Vector3d c = pose * b.centre;
    const double reach = b.radius + kCover;
    const auto mp = objectQuery_->closestPoint(c, std::isfinite(best) ? best + reach : 1e3,
                                               hints ? hints->triangles[k] : -1);
    if (mp) {
      if (hints) hints->triangles[k] = mp->triangle;
      if (mp->distance - reach < best) {
        best = mp->distance - reach;
        if (hints) hints->nearestBlock = k;
      }
    }
    if (options_.table) best = std::min(best, c.z() - options_.tableZ - reach);
    if (best < stopBelow) break;
  }
  return std::max(0.0, best);
}

bool GraspWorld::linkBelowTable(int link, const Eigen::Isometry3d& pose) const {
  return options_.table && !hand_->links()[static_cast<size_t>(link)].mesh.empty() && belowTable(link, pose);
}

bool GraspWorld::linkTouches(int link, const Eigen::Isometry3d& pose) const {
  const auto& bvh = fcl_->links[static_cast<size_t>(link)];
  if (!bvh) return false;
  if (options_.table && belowTable(link, pose)) return true;
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  // FCL's own mesh-mesh traversal (what fcl::collide runs for two OBBRSS meshes), called directly
  // for its counts of tests: the same answer, and the work it took (collisionWork).
  fcl::detail::MeshCollisionTraversalNodeOBBRSS<double> node;
  fcl::detail::initialize(node, *bvh, fcl::Transform3d(pose.matrix()), *fcl_->object, fcl::Transform3d::Identity(), req, res);
  node.enable_statistics = true;
  fcl::detail::collide(&node);
  fcl_->work.fetch_add(static_cast<uint64_t>(node.num_bv_tests) + static_cast<uint64_t>(node.num_leaf_tests),
                       std::memory_order_relaxed);
  return res.isCollision();
}

bool GraspWorld::linkCollides(int link, const Eigen::Isometry3d& pose) const {
  if (hand_->links()[static_cast<size_t>(link)].mesh.empty()) return false;
  if (linkTouches(link, pose)) return true;
  // FCL's mesh-mesh test only finds crossing triangles: a link wholly inside the object does not
  // cross any, so test one of its points for containment.
  const TriangleMesh& mesh = hand_->links()[static_cast<size_t>(link)].mesh;
  return objectQuery_->contains(pose * mesh.vertices.front());
}

std::vector<std::string> GraspWorld::collidingLinks(const HandState& state) const {
  std::vector<std::string> out;
  const auto poses = hand_->linkPoses(state);
  for (size_t l = 0; l < poses.size(); ++l)
    if (linkCollides(static_cast<int>(l), poses[l])) out.push_back(hand_->links()[l].name);
  return out;
}

}  // namespace semgrasp
