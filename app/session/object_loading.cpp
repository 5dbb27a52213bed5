#include "app/session/object_loading.h"

#include <QDir>
#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "core/mesh/object_setup.h"

namespace semgrasp::app {

ObjectModel loadAnyObject(const std::string& nameOrPath) { return loadObject(nameOrPath, defaultModelsDir()); }

std::optional<ScaledMesh> loadInOtherUnits(const QString& path) {
  const std::filesystem::path file = path.toStdString();
  if (!std::filesystem::is_regular_file(file) || file.extension() == ".json") return std::nullopt;
  std::string name = file.stem().string();
  for (char& c : name)
    if (!isSafeObjectName(std::string(1, c))) c = '_';
  for (const auto& [scale, unit] : {std::pair{0.001, "millimetres"}, {0.01, "centimetres"}, {0.0254, "inches"}}) {
    try {
      return ScaledMesh{.object = setUpObject(file.string(), ObjectSetup{.name = name, .objectClass = "", .scale = scale}), .unit = unit, .scale = scale};
    } catch (const Error&) {
      continue;  // too large or too small in this unit too
    }
  }
  return std::nullopt;
}

ObjectModel yawedObject(const ObjectModel& object, double yawDeg) {
  ObjectModel turned = object;
  if (yawDeg == 0.0) return turned;
  turned.mesh = yawedMesh(object.mesh, yawDeg);
  const Eigen::Isometry3d turn(Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  for (PartRegion& part : turned.info.parts) part.box = part.box.transformed(turn);
  return turned;
}

bool isBundled(const ObjectModel& object) { return object.info.meshPath.rfind(defaultModelsDir(), 0) == 0; }

ObjectModel setUpAgain(const ObjectModel& object, const ObjectSetup& setup) {
  ObjectModel set = setUpObject(object.info.meshPath, setup);
  set.info.parts = object.info.parts;
  set.info.attribution = object.info.attribution;
  return set;
}

bool sameObject(const ObjectModel* a, const ObjectModel* b) {
  return a && b && a->info.name == b->info.name && a->contentHash() == b->contentHash();
}

QStringList listTargetsOfClass(const std::string& objectClass) {
  QStringList targets;
  for (const std::string& dir : {defaultModelsDir(), userModelsDir()}) {
    const bool mine = dir != defaultModelsDir();
    for (const auto& name : listObjects(dir)) {
      try {
        const ObjectModel o = loadObject(name, dir);
        if ((mine || o.info.role == "target") && o.info.objectClass == objectClass && !targets.contains(QString::fromStdString(name)))
          targets << QString::fromStdString(name);
      } catch (const Error&) {
        continue;  // a broken object is not a target
      }
    }
  }
  return targets;
}

ObjectModel saveAndReload(const ObjectModel& object, const QString& modelsDir) {
  const QString dir = modelsDir + "/objects";
  QDir().mkpath(dir);
  saveObject(object, dir.toStdString());
  return loadObject(object.info.name, modelsDir.toStdString());
}

}  // namespace semgrasp::app
