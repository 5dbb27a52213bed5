#pragma once
// A robot hand loaded from a URDF plus a SemGrasp sidecar (DOF coupling, breakaway, eigengrasps,
// palm frame, tactile cells). Immutable once loaded and shared by threads; the per-use, cheap part
// is HandState. Frames: the wrist pose is object-from-root-link (the hand base, where the arm
// mounts); the approach axis is the palm frame's +z, which for the Barrett is the base's +z.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

struct HandLink {
  std::string name;
  int parentJoint = -1;  // index into joints(), -1 for the root
  TriangleMesh mesh;     // collision geometry in the link frame (URDF collision origin applied)
};

struct HandJoint {
  std::string name;
  int parentLink = -1;
  int childLink = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent-link-from-joint at zero
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            // unit, joint frame
  bool movable = false;                                       // revolute; fixed otherwise
  int stateIndex = -1;                                        // slot in HandState::joints if movable
  double lower = 0.0;
  double upper = 0.0;
};

// One actuated degree of freedom driving one or more joints: joint value = ratio * DOF value.
// With breakaway the first joint (the proximal) may stop on contact while the rest keep closing.
struct HandDof {
  std::string name;
  std::vector<int> joints;  // indices into joints()
  std::vector<double> ratios;
  double lower = 0.0;
  double upper = 0.0;
  bool closes = false;     // auto-grasp drives it towards `upper`
  bool breakaway = false;
};

// One tactile cell: a small patch of a link surface. Frame: centre on the surface, normal
// pointing out of the pad (towards what it would touch), uAxis along the cell's width.
struct TactileCell {
  int pad = -1;
  int link = -1;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // link frame, metres
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d uAxis = Eigen::Vector3d::UnitX();
  double width = 0.0;
  double height = 0.0;
};

struct TactilePad {
  std::string name;
  int link = -1;
  int firstCell = 0;
  int cellCount = 0;
  double neighbourDistance = 0.0;  // cells closer than this belong to one contact patch
};

// Soft-contact model of the pads: a compliant layer of `thickness` on the link surface; where the
// object comes closer than that, the layer is compressed by delta and pushes back with pressure
// stiffness * delta (a linear elastic layer, stiffness = Young's modulus / thickness).
struct TactileModel {
  double thicknessM = 0.003;
  double stiffnessNPerM3 = 3.3e7;  // 0.1 MPa foam over 3 mm
  int samplesPerSide = 3;          // sub-points per cell side for the compressed-area integral
};

struct Eigengrasps {
  Eigen::VectorXd origin;             // DOF values
  std::vector<Eigen::VectorXd> axes;  // each over the DOFs
};

struct HandState {
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();  // object-from-root-link
  Eigen::VectorXd joints;                                    // one per movable joint, radians
};

class HandModel {
 public:
  // Loads the sidecar (JSON) and the URDF it names. Throws FileError naming the file on any problem.
  static std::shared_ptr<const HandModel> load(const std::string& sidecarPath);
  static std::string defaultPath();  // the bundled Barrett BH8-282
  static std::shared_ptr<const HandModel> loadDefault();

  const std::string& name() const { return name_; }
  const std::string& sourcePath() const { return path_; }
  const std::vector<HandLink>& links() const { return links_; }
  const std::vector<HandJoint>& joints() const { return joints_; }  // parents before children
  const std::vector<HandDof>& dofs() const { return dofs_; }
  const Eigengrasps& eigengrasps() const { return eigengrasps_; }
  const std::vector<TactilePad>& tactilePads() const { return pads_; }
  const std::vector<TactileCell>& tactileCells() const { return cells_; }
  const TactileModel& tactileModel() const { return tactile_; }
  int movableCount() const { return movableCount_; }
  int linkIndex(const std::string& name) const;   // throws InvalidArgument listing the names
  int jointIndex(const std::string& name) const;  // throws InvalidArgument listing the names
  // The palm (grasp) frame in the root-link frame: origin at the palm surface centre, +z the
  // approach axis, x and y as the root link's.
  const Eigen::Isometry3d& palmFrame() const { return palmFrame_; }
  int palmLink() const { return palmLink_; }

  // Reported joints: the independent angles (for the Barrett, spread and three proximal/distal
  // pairs: 7), as joint indices. A joint locked to another one (spread of finger 2) is left out.
  const std::vector<int>& reportedJoints() const { return reported_; }

  // Joint values from DOF values with the nominal coupling; clamped to joint limits.
  HandState stateFromDofs(const Eigen::Isometry3d& wrist, const Eigen::VectorXd& dofs) const;
  Eigen::VectorXd dofsOf(const HandState& state) const;  // DOF value of each DOF's first joint
  // Sets the reported joints and fills locked joints from them. Throws InvalidArgument when a value
  // is not finite or outside its limits (by more than 1e-9 rad).
  HandState stateFromJoints(const Eigen::Isometry3d& wrist, const std::vector<double>& reported) const;
  // Throws InvalidArgument for a non-finite wrist or joint values out of range.
  void validate(const HandState& state) const;

  // Object-from-link pose of every link.
  std::vector<Eigen::Isometry3d> linkPoses(const HandState& state) const;

 private:
  friend class HandModelBuilder;
  std::string name_, path_;
  std::vector<HandLink> links_;
  std::vector<HandJoint> joints_;
  std::vector<HandDof> dofs_;
  std::vector<int> reported_;
  Eigengrasps eigengrasps_;
  std::vector<TactilePad> pads_;
  std::vector<TactileCell> cells_;
  TactileModel tactile_;
  Eigen::Isometry3d palmFrame_ = Eigen::Isometry3d::Identity();
  int palmLink_ = 0;
  int movableCount_ = 0;
};

}  // namespace semgrasp
