#pragma once
// The process's one Embree device (internal: include from .cpp files only). Devices are heavy and
// thread-safe; scenes are per mesh. Throws Error if Embree cannot start.
#include <embree3/rtcore.h>

namespace semgrasp {

RTCDevice embreeDevice();

}  // namespace semgrasp
