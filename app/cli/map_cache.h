#pragma once
// The demo's cache of source maps: a map is reused only if it was built from the same mesh with
// the same parameters; otherwise it is rebuilt (with a progress bar) and saved.
#include <string>

#include "core/map/map_builder.h"

namespace semgrasp::cli {

std::string defaultMapCacheDir();  // $XDG_CACHE_HOME/semgrasp/maps or ~/.cache/semgrasp/maps

AffordanceMap cachedMap(const ObjectModel& source, const MapBuildParams& params, const std::string& dir);

}  // namespace semgrasp::cli
