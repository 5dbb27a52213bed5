#pragma once
// A sensor's depth frame on the command line, as estimate --depth and plan --depth read it: the
// frame, its camera file and the cut that keeps the object (core/map/frame_estimate.h).
#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/options.h"
#include "core/map/frame_source.h"

namespace semgrasp::cli {

// --depth --camera --depth-scale --depth-range --box --mask; --depth and --camera are required.
Options frameOptions();

// The frame of --depth and --camera at --depth-scale, cut by --depth-range, --box and --mask.
FrameSource frameSourceFrom(const Args& args);

// The object's view in the frame of --depth and --camera, cut as the options say; `camera`, when
// given, receives the frame's camera.
FrameView frameViewFrom(const Args& args, SensorCamera* camera = nullptr);

// What a report says of it: the files, the pixels with a depth and kept, the view direction.
nlohmann::json frameViewJson(const Args& args, const FrameView& view);

}  // namespace semgrasp::cli
