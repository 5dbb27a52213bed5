#pragma once
// Step 2 from a sensor's depth frame, without a window: the frame a person named (its PNG, its
// camera file, the depth scale, the cut), the object cut out of it, and the approach estimate on
// a map, as `semgrasp estimate --depth` makes it (loadFrameView, estimateFromFrame). The main
// window's "Estimate from a depth image…" shows it; "Plan from this frame" hands planStep() to
// the PlanSession, which plans as `plan --depth` does. Tests drive it alone.
#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "core/common/image_png.h"
#include "core/map/affordance_map.h"
#include "core/map/frame_source.h"

namespace semgrasp::app {

// What a plan takes from a frame: the object's view in it and the one-view method that estimates
// from it. The plan estimates again on its own copy of the map, so a map changed since gives no
// stale entry.
struct FrameStep {
  FrameView view;
  std::string method;
  QString frameName;  // the frame's file name, for the plan's summary
};

class FrameSession {
 public:
  // The one-view methods a frame can take (a method's extra views need hand motions): gravity,
  // the default (plan --depth's), first.
  static const std::vector<std::string>& methods();

  // Reads and cuts the frame, then estimates on `map` with `method`. False with `error` (naming
  // the file, or what is missing: the map, a file) when any of it fails; the session then holds
  // what it held.
  bool estimate(const FrameSource& source, std::shared_ptr<const AffordanceMap> map, const std::string& method, QString* error);
  bool hasEstimate() const { return result_.has_value(); }
  void clear() { result_.reset(); }

  // The last estimate's inputs and results (hasEstimate() first).
  const FrameSource& source() const { return result_->source; }
  const std::string& method() const { return result_->method; }
  const DepthFrame& frame() const { return result_->frame.frame; }
  const FrameView& view() const { return result_->frame.view; }
  const ApproachEstimate& approach() const { return result_->estimate; }
  const std::shared_ptr<const AffordanceMap>& map() const { return result_->map; }  // the one estimated on
  double headingDeg() const { return frameHeadingDeg(view(), approach()); }
  QString frameName() const;  // the frame's file name
  RgbImage picture() const;  // the frame in grey, the kept pixels in orange (framePicture)
  // "mug_on_table.png, 640 x 640: 409600 pixels with a depth, 2380 kept; seen from …", the lines
  // `semgrasp estimate --depth` prints, in words.
  QString summary() const;
  FrameStep planStep() const;

 private:
  struct Result {
    FrameSource source;
    std::string method;
    SourcedFrame frame;
    ApproachEstimate estimate;
    std::shared_ptr<const AffordanceMap> map;
  };
  std::optional<Result> result_;
};

}  // namespace semgrasp::app
