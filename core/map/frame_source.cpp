// A sensor's depth frame read and cut as a person names it (frame_source.h).
#include "core/map/frame_source.h"

#include "core/common/error.h"

namespace semgrasp {

namespace {

FrameCut cutOf(const FrameSource& s, const DepthFrame& frame) {
  FrameCut cut;
  if (s.depthRangeM) {
    const auto [nearM, farM] = *s.depthRangeM;
    if (!(nearM >= 0.0) || !(farM > nearM)) throw InvalidArgument("a depth range takes 0 <= near < far (metres)");
    cut.nearM = nearM;
    cut.farM = farM;
  }
  if (s.box) {
    if (!(s.box->min().array() < s.box->max().array()).all())
      throw InvalidArgument("a box (table frame) needs each minimum below its maximum");
    cut.box = *s.box;
  }
  if (!s.maskPng.empty()) cut.mask = readMaskPng(s.maskPng, frame.camera.width, frame.camera.height);
  return cut;
}

}  // namespace

SourcedFrame loadFrameView(const FrameSource& source) {
  SourcedFrame out;
  out.frame = loadDepthFrame(source.depthPng, source.cameraJson, source.metresPerUnit);
  const FrameCut cut = cutOf(source, out.frame);
  try {
    out.view = cutOutObject(out.frame, cut);
  } catch (const InvalidArgument& e) {  // an empty cut: said of the frame it was cut from
    throw InvalidArgument(source.depthPng + ": " + e.what());
  }
  return out;
}

}  // namespace semgrasp
