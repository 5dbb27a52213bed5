#include "core/map/map_source.h"

#include "core/common/error.h"

namespace semgrasp {

bool builtOn(const MapMetadata& map, const ObjectModel& object) { return object.contentHash() == map.objectHash; }

std::string notBuiltOn(const MapMetadata& map, const ObjectModel& object) {
  const std::string hash = object.contentHash();
  if (hash == map.objectHash) return "";
  return "was built on another mesh of " + map.objectName + " (content hash " + map.objectHash + "), not on " +
         object.info.name + "'s (" + hash + "); rebuild the map on this object";
}

void requireBuiltOn(const MapMetadata& map, const ObjectModel& object, const std::string& mapFile) {
  if (std::string why = notBuiltOn(map, object); !why.empty()) throw FileError(mapFile, why);
}

}  // namespace semgrasp
