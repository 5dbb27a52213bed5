#include "core/mesh/object_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/internal/json_int.h"
#include "core/common/internal/json_text.h"
#include "core/mesh/object_json.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/object_setup.h"

namespace semgrasp {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

ObjectModel withSource(ObjectModel object, std::string source) {
  object.info.source = std::move(source);
  return object;
}

std::string absolutePath(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) return p.string();
  a = a.lexically_normal();
  if (!a.has_filename() && a.has_parent_path()) a = a.parent_path();  // "dir/." names dir
  return a.string();
}

Eigen::Vector3d vec3(const json& j, const std::string& file, const std::string& key) {
  if (!j.is_array() || j.size() != 3) throw FileError(file, "\"" + key + "\" must be an array of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[static_cast<size_t>(i)].is_number()) throw FileError(file, "\"" + key + "\" must hold numbers");
    v[i] = j[static_cast<size_t>(i)].get<double>();
  }
  if (!v.allFinite()) throw FileError(file, "\"" + key + "\" is not finite");
  return v;
}

ObjectModel loadFromJson(const fs::path& jsonPath) {
  const std::string file = jsonPath.string();
  const json j = json_io::parseText(readFileBytes(file), file);
  try {
    if (j.value("format", "") != kObjectFormat) throw FileError(file, "not a SemGrasp object file (\"format\" must be \"semgrasp-object\")");
    const int version = json_io::wholeNumber(j, "version", 0);
    if (version != kObjectVersion) {
      throw FileError(file, "object format version " + std::to_string(version) + " is not supported (this program reads version " +
                                std::to_string(kObjectVersion) + ")");
    }
    ObjectInfo info;
    info.name = j.value("name", jsonPath.parent_path().filename().string());
    info.objectClass = j.value("class", "");
    info.role = j.value("role", "");
    info.attribution = j.value("attribution", "");
    if (!j.contains("mesh")) throw FileError(file, "missing \"mesh\" (the mesh file name)");
    info.meshPath = (jsonPath.parent_path() / j.at("mesh").get<std::string>()).string();
    info.scale = j.value("scale", 1.0);
    if (!(info.scale > 0)) throw FileError(file, "\"scale\" must be positive");
    if (j.contains("rotation_rpy_deg")) info.rotation = rotationFromRpyDeg(vec3(j["rotation_rpy_deg"], file, "rotation_rpy_deg"));
    if (j.contains("parts")) {
      for (const auto& [name, p] : j["parts"].items()) {
        PartRegion part{name, Eigen::AlignedBox3d(vec3(p.at("min"), file, name + ".min"), vec3(p.at("max"), file, name + ".max"))};
        if ((part.box.min().array() > part.box.max().array()).any()) throw FileError(file, "part \"" + name + "\" has min > max");
        info.parts.push_back(part);
      }
    }
    return canonicalObject(std::move(info));
  } catch (const FileError&) {
    throw;
  } catch (const std::exception& e) {  // JSON types and ranges
    throw FileError(file, std::string("bad object description: ") + e.what());
  }
}
}  // namespace

const PartRegion* ObjectModel::part(const std::string& name) const {
  for (const auto& p : info.parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

ObjectModel canonicalObject(ObjectInfo info) {
  ObjectModel obj;
  obj.mesh = loadMesh(info.meshPath, info.scale);
  info.translation = makeCanonical(obj.mesh, info.rotation);
  obj.info = std::move(info);
  return obj;
}

Eigen::Vector3d makeCanonical(TriangleMesh& mesh, const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = rotation;
  mesh.transform(r);
  const Eigen::AlignedBox3d b = mesh.bounds();
  const Eigen::Vector3d t(-b.center().x(), -b.center().y(), -b.min().z());
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = t;
  mesh.transform(shift);
  return t;
}

ObjectModel loadObject(const std::string& nameOrPath, const std::string& modelsDir) {
  std::error_code ec;
  const fs::path asGiven(nameOrPath);
  const fs::path bundled = fs::path(modelsDir) / "objects" / nameOrPath / "object.json";
  if (nameOrPath.find('/') == std::string::npos && fs::exists(bundled, ec)) return withSource(loadFromJson(bundled), nameOrPath);
  const fs::path mine = fs::path(userModelsDir()) / "objects" / nameOrPath / "object.json";
  if (nameOrPath.find('/') == std::string::npos && !nameOrPath.empty() && fs::exists(mine, ec))
    return withSource(loadFromJson(mine), nameOrPath);
  if (fs::is_directory(asGiven, ec)) {
    if (!fs::exists(asGiven / "object.json", ec)) throw FileError(nameOrPath, "directory holds no object.json");
    return withSource(loadFromJson(asGiven / "object.json"), absolutePath(asGiven));
  }
  if (asGiven.extension() == ".json") return withSource(loadFromJson(asGiven), absolutePath(asGiven));
  if (!fs::exists(asGiven, ec)) {
    std::string known;
    for (const auto& n : listObjects(modelsDir)) known += (known.empty() ? "" : ", ") + n;
    throw FileError(nameOrPath, "no such file, and no bundled object of that name (bundled: " + known + "), nor one of yours in " +
                                    userModelsDir() + "/objects");
  }
  ObjectModel obj;
  obj.info.name = asGiven.stem().string();
  obj.info.meshPath = nameOrPath;
  obj.info.source = absolutePath(asGiven);
  obj.mesh = loadMesh(nameOrPath, 1.0);
  return obj;
}

std::string userModelsDir() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  const std::string data = xdg != nullptr && *xdg != '\0' ? xdg : std::string(home != nullptr ? home : ".") + "/.local/share";
  return data + "/SemGrasp/SemGrasp";
}

std::vector<std::string> listObjects(const std::string& modelsDir) {
  std::vector<std::string> names;
  std::error_code ec;
  const fs::path dir = fs::path(modelsDir) / "objects";
  if (!fs::is_directory(dir, ec)) return names;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "object.json")) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string defaultModelsDir() {
  if (const char* env = std::getenv("SEMGRASP_MODELS"); env != nullptr && *env != '\0') return env;
  return SEMGRASP_MODEL_DIR;
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  if (std::hypot(r(2, 1), r(2, 2)) > 1e-9) return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
  return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
}

Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpyDeg) {
  const Eigen::Vector3d r = rpyDeg * M_PI / 180.0;
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace semgrasp
