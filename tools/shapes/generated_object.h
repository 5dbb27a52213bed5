#pragma once
// An object made by SemGrasp's own builders: its mesh in the class's canonical frame and its
// part boxes computed from the known geometry, ready to be written as a bundled object.
#include <string>
#include <vector>

#include "core/mesh/object_model.h"
#include "core/mesh/triangle_mesh.h"

namespace semgrasp::shapes {

struct GeneratedObject {
  std::string name;         // directory and mesh file name, e.g. "mug_wide"
  std::string objectClass;  // "mug", "phone", "handle", "drill"
  std::string role;         // "source" or "target"
  std::string description;  // one paragraph for ATTRIBUTION.md
  TriangleMesh mesh;        // canonical frame, metres
  std::vector<PartRegion> parts;
};

// Collects the pieces of one object with the parts they belong to, then moves everything into
// the canonical placement (resting on z = 0, bounding-box centre on the z axis).
class ObjectAssembler {
 public:
  // Appends `piece` and grows the box of `part` (if not empty) by the piece's bounds.
  void add(const TriangleMesh& piece, const std::string& part = "");
  // Sets a part box directly (for regions that are not a piece's bounds, like a mug opening).
  void setPart(const std::string& part, const Eigen::AlignedBox3d& box);
  // The current box of `part` (pre-canonical coordinates); empty box if unknown.
  Eigen::AlignedBox3d partBox(const std::string& part) const;
  const TriangleMesh& mesh() const { return mesh_; }

  // Validates the mesh, applies the canonical translation to mesh and parts, names the object.
  GeneratedObject finish(std::string name, std::string objectClass, std::string role,
                         std::string description);

 private:
  PartRegion& partRef(const std::string& part);
  TriangleMesh mesh_;
  std::vector<PartRegion> parts_;  // in insertion order, which the writer keeps
};

}  // namespace semgrasp::shapes
