#pragma once
// The objects SemGrasp generates itself (written by `semgrasp make-objects` into
// models/objects/): their names and builders with fixed parameters, so every run gives the
// same geometry.
#include <string>
#include <vector>

#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

// In a fixed order: mugs, phones, handles, drills.
std::vector<std::string> generatedObjectNames();

// Throws InvalidArgument naming the known objects if `name` is not one of them.
GeneratedObject buildGeneratedObject(const std::string& name);

}  // namespace semgrasp::shapes
