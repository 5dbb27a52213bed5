#pragma once
// Objects for trials, not bundled: shapes no bundled object has and no rule of the part prior was
// drawn from (a knob, a lever on a wide rose, a cabinet pull on a backplate, a longer bar and
// lever, and a mug, a handset and a drill of other proportions). `semgrasp make-objects --trial`
// writes them as object folders; docs/method.md measures the part prior on them.
#include <string>
#include <vector>

#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

// In a fixed order: handles, then a mug, a handset and a drill.
std::vector<std::string> trialObjectNames();

// Throws InvalidArgument naming the known trial objects if `name` is not one of them.
GeneratedObject buildTrialObject(const std::string& name);

}  // namespace semgrasp::shapes
