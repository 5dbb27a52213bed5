#include "tools/shapes/generated_object.h"

#include <utility>

#include "tools/shapes/mesh_ops.h"

namespace semgrasp::shapes {

PartRegion& ObjectAssembler::partRef(const std::string& part) {
  for (auto& p : parts_) {
    if (p.name == part) return p;
  }
  parts_.push_back(PartRegion{part, Eigen::AlignedBox3d()});
  return parts_.back();
}

void ObjectAssembler::add(const TriangleMesh& piece, const std::string& part) {
  mesh_.append(piece);
  if (!part.empty()) partRef(part).box.extend(piece.bounds());
}

void ObjectAssembler::setPart(const std::string& part, const Eigen::AlignedBox3d& box) {
  partRef(part).box = box;
}

Eigen::AlignedBox3d ObjectAssembler::partBox(const std::string& part) const {
  for (const auto& p : parts_) {
    if (p.name == part) return p.box;
  }
  return Eigen::AlignedBox3d();
}

GeneratedObject ObjectAssembler::finish(std::string name, std::string objectClass, std::string role,
                                        std::string description) {
  GeneratedObject obj;
  obj.name = std::move(name);
  obj.objectClass = std::move(objectClass);
  obj.role = std::move(role);
  obj.description = std::move(description);
  obj.mesh = mesh_;
  validateMesh(obj.mesh, obj.name);
  // The same placement the loader applies (identity rotation), so the written mesh is already
  // canonical and the part boxes written beside it are in the frame the loader produces.
  const Eigen::Vector3d t = makeCanonical(obj.mesh, Eigen::Matrix3d::Identity());
  obj.parts = parts_;
  for (auto& p : obj.parts) p.box.translate(t);
  return obj;
}

}  // namespace semgrasp::shapes
