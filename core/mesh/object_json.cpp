#include "core/mesh/object_json.h"

#include <nlohmann/json.hpp>

#include "core/mesh/object_setup.h"

namespace semgrasp {
namespace {

std::string num(double v) { return nlohmann::json(v).dump(); }
std::string str(const std::string& v) { return nlohmann::json(v).dump(); }
std::string vec(const Eigen::Vector3d& v) {
  // Appended piecewise: `"[" + std::string` trips a GCC 12 -Wrestrict false positive.
  std::string out("[");
  out += num(v.x());
  out += ", ";
  out += num(v.y());
  out += ", ";
  out += num(v.z());
  out += "]";
  return out;
}

}  // namespace

std::string objectJsonText(const ObjectInfo& info, const std::string& meshFile) {
  std::string j = "{\n";
  j += std::string("  \"format\": ") + str(kObjectFormat) + ",\n  \"version\": " + std::to_string(kObjectVersion) + ",\n";
  j += "  \"name\": " + str(info.name) + ",\n";
  j += "  \"class\": " + str(info.objectClass) + ",\n";
  j += "  \"role\": " + str(info.role) + ",\n";
  j += "  \"mesh\": " + str(meshFile) + ",\n";
  j += "  \"scale\": " + num(info.scale) + ",\n";
  j += "  \"rotation_rpy_deg\": " + vec(rpyDegFromRotation(info.rotation)) + ",\n";
  j += "  \"parts\": {";
  for (size_t i = 0; i < info.parts.size(); ++i) {
    const PartRegion& p = info.parts[i];
    j += std::string(i == 0 ? "\n" : ",\n") + "    " + str(p.name) + ": {\"min\": " + vec(p.box.min()) +
         ", \"max\": " + vec(p.box.max()) + "}";
  }
  j += info.parts.empty() ? "},\n" : "\n  },\n";
  j += "  \"attribution\": " + str(info.attribution) + "\n}\n";
  return j;
}

}  // namespace semgrasp
