#include "core/mesh/object_setup.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/mesh/object_json.h"
#include "core/vocabulary/task_vocabulary.h"

namespace semgrasp {
namespace fs = std::filesystem;

namespace {

std::string classList() {
  std::string s;
  for (const auto& c : taskClasses()) s += (s.empty() ? "" : ", ") + c;
  return s;
}

// `label` names the file the setup is for, so the message says which object is wrong.
void validate(const std::string& label, const std::string& name, const std::string& objectClass, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    std::ostringstream os;
    os << label << ": scale must be a positive finite number (file units -> metres), got " << scale;
    throw InvalidArgument(os.str());
  }
  if (!isSafeObjectName(name)) {
    throw InvalidArgument(label + ": object name '" + name +
                          "' is not a safe directory name (use letters, digits, '_', '.', '-')");
  }
  const auto& known = taskClasses();
  if (!objectClass.empty() && std::find(known.begin(), known.end(), objectClass) == known.end()) {
    throw InvalidArgument(label + ": unknown object class '" + objectClass + "' (known: " + classList() +
                          ", or none)");
  }
}

// Throws unless `target` is absent, empty, or holds an object with `hash` (then only its
// description changes: maps on it still match).
void checkReplaceable(const fs::path& target, const std::string& hash) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return;
  const std::string t = target.string();
  if (!fs::is_directory(target, ec)) throw FileError(t, "exists and is not a directory");
  if (fs::is_empty(target, ec)) return;
  const fs::path json = target / "object.json";
  if (!fs::exists(json, ec)) throw FileError(t, "holds files but no object.json; pass overwrite to write into it");
  std::string held;
  try {
    held = loadObject(json.string(), "").contentHash();
  } catch (const Error& e) {
    throw FileError(t, std::string("holds an object that cannot be read (") + e.what() +
                           "); pass overwrite to replace it");
  }
  if (held != hash) {
    throw FileError(t, "holds a different object (content hash " + held + ", this one " + hash +
                           "); pass overwrite to replace it");
  }
}

}  // namespace

bool isSafeObjectName(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > 200) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
           c == '-';
  });
}

Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d raw = rpyFromRotation(r) * 180.0 / M_PI;
  // Typed angles come back as typed (90, not 89.99999999999999), so a saved object reloads with
  // bitwise the same rotation: the shortest decimal rounding that rebuilds `r` exactly wins.
  for (int digits = 0; digits <= 12; ++digits) {
    const double f = std::pow(10.0, digits);
    const Eigen::Vector3d rounded = ((raw * f).array().round() / f).matrix() + Eigen::Vector3d::Zero();  // no -0
    if (rotationFromRpyDeg(rounded) == r) return rounded;
  }
  return raw;
}

ObjectModel setUpObject(const std::string& meshPath, const ObjectSetup& setup) {
  validate(meshPath, setup.name, setup.objectClass, setup.scale);
  if (!setup.rpyDeg.allFinite()) throw InvalidArgument(meshPath + ": upright rotation (roll, pitch, yaw) must be finite");
  ObjectInfo info;
  info.name = setup.name;
  info.objectClass = setup.objectClass;
  info.meshPath = meshPath;
  info.scale = setup.scale;
  info.rotation = rotationFromRpyDeg(setup.rpyDeg);
  return canonicalObject(std::move(info));
}

void saveObject(const ObjectModel& object, const std::string& dir, bool overwrite) {
  const ObjectInfo& info = object.info;
  validate(info.meshPath, info.name, info.objectClass, info.scale);
  if (!info.rotation.allFinite()) throw InvalidArgument(info.meshPath + ": rotation must be finite");
  std::error_code ec;
  const fs::path source(info.meshPath);
  if (!fs::is_regular_file(source, ec)) throw FileError(info.meshPath, "mesh file to copy is missing");
  const std::string meshFile = source.filename().string();
  if (meshFile == "object.json") throw FileError(info.meshPath, "a mesh file cannot be called object.json");
  const fs::path target = fs::path(dir) / info.name;
  if (!overwrite) checkReplaceable(target, object.contentHash());
  const bool existed = fs::exists(target, ec);
  fs::create_directories(target, ec);
  if (ec) throw FileError(target.string(), "cannot create directory: " + ec.message());

  const fs::path meshCopy = target / meshFile;
  if (!fs::equivalent(source, meshCopy, ec)) writeFileAtomically(meshCopy.string(), readFileBytes(info.meshPath));
  const fs::path json = target / "object.json";
  writeFileAtomically(json.string(), objectJsonText(info, meshFile));

  // The copy must reload as the same geometry; a mesh with side files (.gltf + .bin) or a model
  // not made canonical by its own metadata would not, and a map could never find it again.
  std::string reloaded;
  try {
    reloaded = loadObject(json.string(), "").contentHash();
  } catch (const Error& e) {
    reloaded = std::string("unreadable: ") + e.what();
  }
  if (reloaded != object.contentHash()) {
    if (!existed) fs::remove_all(target, ec);
    throw FileError(json.string(), "the saved object does not reload as the same mesh (content hash " + reloaded +
                                       ", expected " + object.contentHash() +
                                       "); save a single-file mesh (OBJ, STL, PLY, GLB) set up by setUpObject");
  }
}

}  // namespace semgrasp
