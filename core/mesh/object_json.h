#pragma once
// The one writer of object.json (format "semgrasp-object", version 1; read by loadObject), used
// by the app's and the CLI's object set-up (saveObject) and by `semgrasp make-objects`. Written
// by hand rather than by json::dump so that each vector stays on one line and a person can read
// and diff the file.
#include <string>

#include "core/mesh/object_model.h"

namespace semgrasp {

inline constexpr const char* kObjectFormat = "semgrasp-object";
inline constexpr int kObjectVersion = 1;

// The text of `info` described over the mesh file `meshFile` (a name beside object.json): name,
// class, role, scale, the rotation as roll, pitch, yaw in degrees (rpyDegFromRotation, so typed
// angles come back as typed), the part boxes and the attribution. Numbers are written as the
// shortest decimal that reads back bitwise.
std::string objectJsonText(const ObjectInfo& info, const std::string& meshFile);

}  // namespace semgrasp
