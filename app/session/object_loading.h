#pragma once
// How the app finds and keeps objects, without a window: any key a person gives (a bundled or
// saved name, an object folder, an object.json, a bare mesh), a bare mesh too large to be in
// metres opened in the first unit that fits, which objects are bundled (and so not to be changed),
// the planning targets of a class, and saving a person's own object so it is found by name.
#include <QString>
#include <QStringList>
#include <optional>
#include <string>

#include "core/mesh/object_model.h"
#include "core/mesh/object_setup.h"

namespace semgrasp::app {

// As loadObject finds it among the bundled and the person's own objects; throws as loadObject.
ObjectModel loadAnyObject(const std::string& nameOrPath);

// A bare mesh opened in millimetres, centimetres or inches, the first whose size fits a graspable
// object; none for a file that is not a mesh or fits in none of them.
struct ScaledMesh {
  ObjectModel object = {};
  QString unit = {};  // "millimetres", "centimetres" or "inches"
  double scale = 1.0;
};
std::optional<ScaledMesh> loadInOtherUnits(const QString& path);

// Bundled objects are as their object.json says; the person's own may be set up again.
bool isBundled(const ObjectModel& object);
// `object`'s mesh file set up again with `setup` (class, scale, upright rotation), keeping its part
// regions (drawn in the canonical frame) and its attribution. Throws as setUpObject.
ObjectModel setUpAgain(const ObjectModel& object, const ObjectSetup& setup);

// The same object, by name and content (not by address: a copy or a reload is the same object).
bool sameObject(const ObjectModel* a, const ObjectModel* b);

// `object` as it stands when planned at `yawDeg` (plan --yaw): its mesh turned about +z by
// yawedMesh, as the planner poses it, and its content hash that mesh's (so it is not the same
// object at another yaw). Each part is the box around the turned part: the part itself at quarter
// turns, a little larger in between (the parts are axis-aligned boxes); it is drawn, never
// checked: the plan checks its grasps on the unturned object. At yaw 0, the object as it is.
ObjectModel yawedObject(const ObjectModel& object, double yawDeg);

// The bundled targets of `objectClass`, then the person's own objects of it (any role), by name.
// Loads every object: callers keep the answer (PlanSession::targetsOfClass).
QStringList listTargetsOfClass(const std::string& objectClass);

// Writes `object` as modelsDir/objects/<name>/object.json and returns it as reloaded from there
// (the copy every later open finds). Throws on a name taken or a folder not writable.
ObjectModel saveAndReload(const ObjectModel& object, const QString& modelsDir);

}  // namespace semgrasp::app
