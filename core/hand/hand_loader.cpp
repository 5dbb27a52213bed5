// Loading a hand: the URDF (urdfdom) for links, joints and meshes; the SemGrasp sidecar (JSON) for
// what URDF cannot say. Every problem becomes a FileError naming the file.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <urdf_parser/urdf_parser.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/internal/json_int.h"
#include "core/common/internal/json_text.h"
#include "core/geometry/closest_point.h"
#include "core/hand/hand_model.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/object_model.h"

namespace semgrasp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kSidecarVersion = 1;

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized());
  return t;
}

Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// "meshes/x.dae" is relative to the URDF; "package://pkg/meshes/x.dae" to the URDF's folder.
std::string resolveMeshPath(const std::string& filename, const fs::path& urdfDir) {
  std::string rel = filename;
  const std::string pkg = "package://";
  if (rel.rfind(pkg, 0) == 0) {
    rel = rel.substr(pkg.size());
    const size_t slash = rel.find('/');
    rel = slash == std::string::npos ? rel : rel.substr(slash + 1);
  } else if (rel.rfind("file://", 0) == 0) {
    rel = rel.substr(7);
  }
  const fs::path p(rel);
  return (p.is_absolute() ? p : urdfDir / p).string();
}

Eigen::Vector3d vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error(what + " must be an array of 3 numbers");
  Eigen::Vector3d v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!v.allFinite()) throw std::runtime_error(what + " is not finite");
  return v;
}

}  // namespace

class HandModelBuilder {
 public:
  HandModelBuilder(HandModel& m, std::string sidecar) : m_(m), sidecar_(std::move(sidecar)) {}

  void build() {
    const json j = json_io::parseText(readFileBytes(sidecar_), sidecar_);
    try {
      if (j.value("format", "") != "semgrasp-hand") throw std::runtime_error("not a SemGrasp hand sidecar (format)");
      const int version = json_io::wholeNumber(j.at("version"), "version");
      if (version != kSidecarVersion)
        throw std::runtime_error("sidecar version " + std::to_string(version) + " is not supported (this build reads " +
                                 std::to_string(kSidecarVersion) + ")");
      m_.name_ = j.at("name").get<std::string>();
      m_.path_ = sidecar_;
      loadUrdf((fs::path(sidecar_).parent_path() / j.at("urdf").get<std::string>()).string());
      loadPalm(j.at("palm"));
      loadDofs(j.at("dofs"));
      loadEigengrasps(j.at("eigengrasps"));
      if (j.contains("tactile")) loadTactile(j.at("tactile"));
    } catch (const FileError&) {
      throw;
    } catch (const std::exception& e) {
      throw FileError(sidecar_, e.what());
    }
  }

 private:
  void loadUrdf(const std::string& path) {
    if (!fs::exists(path)) throw FileError(path, "no such file (named by the hand sidecar " + sidecar_ + ")");
    const std::string xml = readFileBytes(path);
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    if (!model || !model->getRoot()) throw FileError(path, "not a valid URDF (urdfdom could not parse it)");
    const fs::path dir = fs::path(path).parent_path();
    std::map<std::string, TriangleMesh> meshCache;
    // Breadth-first from the root so that parents precede children in joints_.
    std::vector<urdf::LinkConstSharedPtr> queue{model->getRoot()};
    std::map<std::string, int> linkIdx;
    for (size_t q = 0; q < queue.size(); ++q) {
      const urdf::LinkConstSharedPtr l = queue[q];  // a copy: queue grows below
      HandLink hl;
      hl.name = l->name;
      for (const auto& col : l->collision_array) {
        if (!col || !col->geometry) continue;
        if (col->geometry->type != urdf::Geometry::MESH)
          throw FileError(path, "link " + l->name + ": only mesh collision geometry is supported");
        const auto* mesh = static_cast<const urdf::Mesh*>(col->geometry.get());
        const std::string meshPath = resolveMeshPath(mesh->filename, dir);
        if (!meshCache.count(meshPath)) meshCache[meshPath] = loadMesh(meshPath);
        TriangleMesh part = meshCache[meshPath];
        if (mesh->scale.x != 1.0 || mesh->scale.y != 1.0 || mesh->scale.z != 1.0)
          for (auto& v : part.vertices) v = v.cwiseProduct(Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z));
        part.transform(toIsometry(col->origin));
        hl.mesh.append(part);
      }
      linkIdx[l->name] = static_cast<int>(m_.links_.size());
      m_.links_.push_back(std::move(hl));
      for (const auto& cj : l->child_joints) {
        HandJoint hj;
        hj.name = cj->name;
        hj.parentLink = linkIdx.at(l->name);
        hj.origin = toIsometry(cj->parent_to_joint_origin_transform);
        if (cj->type == urdf::Joint::REVOLUTE) {
          hj.movable = true;
          hj.axis = Eigen::Vector3d(cj->axis.x, cj->axis.y, cj->axis.z).normalized();
          if (!cj->limits) throw FileError(path, "joint " + cj->name + " has no limits");
          hj.lower = cj->limits->lower;
          hj.upper = cj->limits->upper;
          hj.stateIndex = m_.movableCount_++;
        } else if (cj->type != urdf::Joint::FIXED) {
          throw FileError(path, "joint " + cj->name + ": only revolute and fixed joints are supported");
        }
        childOf_[cj->child_link_name] = static_cast<int>(m_.joints_.size());
        if (cj->mimic) mimic_[cj->name] = {cj->mimic->joint_name, cj->mimic->multiplier};
        m_.joints_.push_back(hj);
        queue.push_back(model->getLink(cj->child_link_name));
      }
    }
    for (size_t li = 0; li < m_.links_.size(); ++li) {
      auto it = childOf_.find(m_.links_[li].name);
      m_.links_[li].parentJoint = it == childOf_.end() ? -1 : it->second;
      if (it != childOf_.end()) m_.joints_[static_cast<size_t>(it->second)].childLink = static_cast<int>(li);
    }
  }

  void loadPalm(const json& p) {
    m_.palmLink_ = m_.linkIndex(p.at("link").get<std::string>());
    m_.palmFrame_ = Eigen::Isometry3d::Identity();
    m_.palmFrame_.translate(vec3(p.at("origin"), "palm.origin"));
    if (p.contains("rpy")) m_.palmFrame_.rotate(rpyMatrix(vec3(p.at("rpy"), "palm.rpy")));
    if (m_.palmLink_ != 0) throw std::runtime_error("palm.link must be the URDF root link");
  }

  void loadDofs(const json& dofs) {
    std::vector<int> used(m_.joints_.size(), 0);
    for (const json& d : dofs) {
      HandDof dof;
      dof.name = d.at("name").get<std::string>();
      dof.closes = d.value("closes", false);
      dof.breakaway = d.value("breakaway", false);
      for (const json& jr : d.at("joints")) {
        const int ji = m_.jointIndex(jr.at(0).get<std::string>());
        const double ratio = jr.at(1).get<double>();
        const HandJoint& hj = m_.joints_[static_cast<size_t>(ji)];
        if (!hj.movable) throw std::runtime_error("DOF " + dof.name + ": joint " + hj.name + " is fixed");
        if (!(ratio > 0)) throw std::runtime_error("DOF " + dof.name + ": ratios must be positive");
        if (used[static_cast<size_t>(ji)]++) throw std::runtime_error("joint " + hj.name + " is in two DOFs");
        dof.joints.push_back(ji);
        dof.ratios.push_back(ratio);
      }
      if (dof.joints.empty()) throw std::runtime_error("DOF " + dof.name + " drives no joint");
      checkMimic(dof);
      const HandJoint& first = m_.joints_[static_cast<size_t>(dof.joints.front())];
      dof.lower = first.lower / dof.ratios.front();
      dof.upper = first.upper / dof.ratios.front();
      m_.reported_.push_back(dof.joints.front());
      if (dof.breakaway)
        for (size_t k = 1; k < dof.joints.size(); ++k) m_.reported_.push_back(dof.joints[k]);
      m_.dofs_.push_back(dof);
    }
    for (size_t ji = 0; ji < m_.joints_.size(); ++ji)
      if (m_.joints_[ji].movable && used[ji] == 0)
        throw std::runtime_error("movable joint " + m_.joints_[ji].name + " belongs to no DOF");
  }

  // The URDF's <mimic> must agree with the sidecar's coupling, or the two files describe two hands.
  void checkMimic(const HandDof& dof) {
    const std::string& leader = m_.joints_[static_cast<size_t>(dof.joints.front())].name;
    for (size_t k = 1; k < dof.joints.size(); ++k) {
      const std::string& name = m_.joints_[static_cast<size_t>(dof.joints[k])].name;
      auto it = mimic_.find(name);
      if (it == mimic_.end()) continue;
      const double expect = dof.ratios[k] / dof.ratios.front();
      if (it->second.first != leader || std::abs(it->second.second - expect) > 1e-3)
        throw std::runtime_error("DOF " + dof.name + ": joint " + name + " couples to " + leader + " x " +
                                 std::to_string(expect) + " but the URDF mimics " + it->second.first + " x " +
                                 std::to_string(it->second.second));
    }
  }

  void loadEigengrasps(const json& e) {
    const auto n = static_cast<Eigen::Index>(m_.dofs_.size());
    auto vec = [&](const json& a, const std::string& what) {
      if (!a.is_array() || static_cast<Eigen::Index>(a.size()) != n)
        throw std::runtime_error(what + " must have one value per DOF (" + std::to_string(n) + ")");
      Eigen::VectorXd v(n);
      for (Eigen::Index i = 0; i < n; ++i) v[i] = a[static_cast<size_t>(i)].get<double>();
      return v;
    };
    m_.eigengrasps_.origin = vec(e.at("origin"), "eigengrasps.origin");
    for (const json& a : e.at("axes")) m_.eigengrasps_.axes.push_back(vec(a, "eigengrasps.axes[]"));
  }

  void loadTactile(const json& t) {
    m_.tactile_.thicknessM = t.at("thickness").get<double>();
    m_.tactile_.stiffnessNPerM3 = t.at("stiffness").get<double>();
    m_.tactile_.samplesPerSide = json_io::wholeNumber(t, "samples_per_side", 3);
    if (!(m_.tactile_.thicknessM > 0) || !(m_.tactile_.stiffnessNPerM3 > 0) || m_.tactile_.samplesPerSide < 1)
      throw std::runtime_error("tactile thickness, stiffness and samples_per_side must be positive");
    for (const json& p : t.at("pads")) {
      TactilePad pad;
      pad.name = p.at("name").get<std::string>();
      pad.link = m_.linkIndex(p.at("link").get<std::string>());
      pad.firstCell = static_cast<int>(m_.cells_.size());
      const Eigen::Matrix3d frame = rpyMatrix(p.contains("frame_rpy") ? vec3(p.at("frame_rpy"), "frame_rpy")
                                                                       : Eigen::Vector3d::Zero());
      const Eigen::Vector3d uHint = frame * vec3(p.at("u_axis"), pad.name + ".u_axis");
      const Eigen::Vector3d size = Eigen::Vector3d(p.at("cell_size").at(0).get<double>(),
                                                   p.at("cell_size").at(1).get<double>(), 0.0);
      const TriangleMesh& mesh = m_.links_[static_cast<size_t>(pad.link)].mesh;
      for (const json& c : p.at("cells")) {
        TactileCell cell;
        cell.pad = static_cast<int>(m_.pads_.size());
        cell.link = pad.link;
        // Cell positions come from a drawing, not the mesh: snap each onto the link surface.
        const MeshPoint mp = closestPointOnMesh(mesh, frame * vec3(c, pad.name + " cell"));
        if (mp.distance > 0.015)
          throw std::runtime_error("tactile pad " + pad.name + ": a cell lies " + std::to_string(mp.distance * 1000) +
                                   " mm from the link surface");
        cell.centre = mp.point;
        cell.normal = mp.faceNormal;
        cell.uAxis = (uHint - uHint.dot(cell.normal) * cell.normal).normalized();
        cell.width = size.x();
        cell.height = size.y();
        m_.cells_.push_back(cell);
      }
      pad.cellCount = static_cast<int>(m_.cells_.size()) - pad.firstCell;
      pad.neighbourDistance = 1.6 * std::max(size.x(), size.y());
      m_.pads_.push_back(pad);
    }
  }

  HandModel& m_;
  std::string sidecar_;
  std::map<std::string, int> childOf_;
  std::map<std::string, std::pair<std::string, double>> mimic_;
};

std::shared_ptr<const HandModel> HandModel::load(const std::string& sidecarPath) {
  auto m = std::make_shared<HandModel>();
  HandModelBuilder(*m, sidecarPath).build();
  return m;
}

std::string HandModel::defaultPath() {
  return (fs::path(defaultModelsDir()) / "hands" / "barrett_bh282" / "bh282.hand.json").string();
}

std::shared_ptr<const HandModel> HandModel::loadDefault() { return load(defaultPath()); }

}  // namespace semgrasp
