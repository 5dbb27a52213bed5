#include "core/geometry/embree_device.h"

#include "core/common/error.h"

namespace semgrasp {

RTCDevice embreeDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("verbose=0");
    if (d == nullptr) throw Error("Embree unavailable: rtcNewDevice failed");
    return d;
  }();
  return device;
}

}  // namespace semgrasp
