#pragma once
// Writes a generated object as a bundled object directory: <dir>/<name>/ with the mesh
// (<name>.obj), object.json (format "semgrasp-object" version 1) and ATTRIBUTION.md.
// The bytes depend only on the geometry, so regenerating gives identical files.
#include <string>

#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

// Creates the directory if needed; every file is written atomically. Returns the directory.
std::string writeGeneratedObject(const GeneratedObject& obj, const std::string& dir);

// The object.json text (exposed for tests).
std::string objectJsonText(const GeneratedObject& obj);

}  // namespace semgrasp::shapes
