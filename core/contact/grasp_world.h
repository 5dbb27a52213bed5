#pragma once
// The hand and one object (and optionally the table, the plane z = tableZ of the object frame)
// with FCL mesh BVHs built once. A GraspWorld is immutable and shared by threads; all queries are
// const. Distances are metres in the object frame.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/mesh_query.h"
#include "core/hand/hand_model.h"

namespace semgrasp {

struct WorldOptions {
  bool table = false;  // objects rest on a table: the plane z = tableZ, solid below
  double tableZ = 0.0;
};

struct LinkDistance {
  double distance = 0.0;                                  // 0 when touching or penetrating
  Eigen::Vector3d linkPoint = Eigen::Vector3d::Zero();    // nearest points, object frame
  Eigen::Vector3d objectPoint = Eigen::Vector3d::Zero();
  bool table = false;                                     // the nearest obstacle is the table
};

// Per-link memory for distanceLowerBound across the steps of one motion (one per link, per thread).
struct DistanceHints {
  std::vector<int> triangles;  // per sample block: its nearest object triangle last time, or -1
  size_t nearestBlock = 0;     // the block that was nearest last time, searched first
};

class GraspWorld {
 public:
  GraspWorld(std::shared_ptr<const HandModel> hand, const TriangleMesh& object, WorldOptions options = {});
  ~GraspWorld();
  GraspWorld(const GraspWorld&) = delete;
  GraspWorld& operator=(const GraspWorld&) = delete;

  const HandModel& hand() const { return *hand_; }
  std::shared_ptr<const HandModel> handPtr() const { return hand_; }
  const MeshQuery& object() const { return *objectQuery_; }
  const WorldOptions& options() const { return options_; }
  // Volume centroid of the object (area centroid if it is not closed) and the largest
  // centroid-to-vertex distance: the torque scale of the grasp wrench space.
  const Eigen::Vector3d& centerOfMass() const { return com_; }
  double maxRadius() const { return maxRadius_; }

  // Distance from one link at the given object-from-link pose to the object (and table).
  LinkDistance linkDistance(int link, const Eigen::Isometry3d& pose) const;
  // True when the link intersects the object, lies entirely inside it, or goes below the table.
  bool linkCollides(int link, const Eigen::Isometry3d& pose) const;
  // A cheap lower bound on linkDistance from the sample blocks' spheres (loose by a few mm).
  // `hints`, if given, carries each block's nearest object triangle and the nearest block from the
  // last call for this link: a link that moved a little then costs a fraction of the search, for
  // the same bound. With `stopBelow`, the search ends once the bound is known to be below it, and
  // the value returned is then only known to be below it, not a bound.
  double distanceLowerBound(int link, const Eigen::Isometry3d& pose, DistanceHints* hints = nullptr,
                            double stopBelow = -1.0) const;
  // FCL intersection test with the object, or any vertex below the table; no containment test
  // (for stepping a link that started outside).
  bool linkTouches(int link, const Eigen::Isometry3d& pose) const;
  // True when the link goes below the table (false when there is no table).
  bool linkBelowTable(int link, const Eigen::Isometry3d& pose) const;
  // Names of colliding links for a whole hand state.
  std::vector<std::string> collidingLinks(const HandState& state) const;
  // The work of every FCL mesh test made in this world so far: its bounding-volume and
  // triangle-pair tests, summed over threads. Each test's count follows from its poses alone, so
  // the sum is the same for the same queries whatever the threads and the machine, and it tracks
  // the time: most of a search's is in these tests (docs/benchmarks.md). The planner budgets its
  // restart by it (semantic_planner.h).
  uint64_t collisionWork() const;

  // Per link: bounding sphere (link frame) and surface samples with outward normals (link frame).
  struct LinkSamples {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0.0;
    std::vector<Eigen::Vector3d> points, normals;  // sorted by block
    // Samples grouped in 10 mm blocks, each with a bounding sphere: a block whose sphere is far
    // from the object is skipped whole.
    struct Block {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      double radius = 0.0;
      size_t first = 0, count = 0;
    };
    std::vector<Block> blocks;
    // The link mesh's vertices grouped the same way (bounding spheres over `vertices`): the table
    // test skips every block whose sphere is clear of it.
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Block> vertexBlocks;
  };
  const LinkSamples& samples(int link) const { return samples_[static_cast<size_t>(link)]; }

 private:
  double tableDistance(int link, const Eigen::Isometry3d& pose, Eigen::Vector3d* lowest) const;
  bool belowTable(int link, const Eigen::Isometry3d& pose) const;
  struct Fcl;
  std::shared_ptr<const HandModel> hand_;
  std::unique_ptr<MeshQuery> objectQuery_;
  std::unique_ptr<Fcl> fcl_;
  WorldOptions options_;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
  double maxRadius_ = 0.0;
  std::vector<LinkSamples> samples_;
};

// Centroid of the enclosed volume (divergence theorem); falls back to the area centroid when the
// mesh encloses no volume.
Eigen::Vector3d meshCentroid(const TriangleMesh& mesh);

}  // namespace semgrasp
