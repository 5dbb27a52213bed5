#pragma once
// "Was this map built on this mesh?" asked one way everywhere a map meets an object (authoring,
// the app's map document and view browser, the map cache, the planner's part prior): by the
// content hash the map recorded of its source's canonical mesh, with one message when it was not.
#include <string>

#include "core/map/affordance_map.h"
#include "core/mesh/object_model.h"

namespace semgrasp {

bool builtOn(const MapMetadata& map, const ObjectModel& object);

// "" when it was; otherwise why not, as a clause that follows the map's name ("x.sgmap: was built
// on another mesh of ..."): both hashes and what to do.
std::string notBuiltOn(const MapMetadata& map, const ObjectModel& object);

// Throws FileError(mapFile, notBuiltOn(...)) unless the map was built on the object.
void requireBuiltOn(const MapMetadata& map, const ObjectModel& object, const std::string& mapFile);

}  // namespace semgrasp
