#pragma once
// The map file: a versioned binary format with a CRC-32 over all its bytes, written atomically.
//   "SEMGRMAP" | u32 version | u32 byte-order mark 0x01020304 | u64 n | metadata JSON
//   | u64 entries | u32 feature length | per entry: f64 lat, f64 lon, feature (f32 x length)
//   | per entry: u32 grasp count, per grasp: u64 n | record (version 2: u64 n | label first)
//   | u32 CRC-32 of everything before it
// Little-endian (the byte-order mark refuses files from a machine of the other order).
#include <string>

#include "core/map/affordance_map.h"

namespace semgrasp {

// Version 3: a grasp is its record alone ("semgrasp-grasp" JSON, core/grasp/grasp_record.h), its
// label inside. Version 2 files (a label, then a "semgrasp-sg" record of the same label) and
// version 1 files (bags always empty) are still read.
constexpr uint32_t kMapFormatVersion = 3;
constexpr uint32_t kOldestMapFormatVersion = 1;

void saveMap(const AffordanceMap& map, const std::string& path);
// Throws FileError naming the file: missing, foreign (not a map), other version, truncated,
// corrupted (checksum), inconsistent.
AffordanceMap loadMap(const std::string& path);

std::string mapMetadataJson(const MapMetadata& meta);  // the metadata as JSON text (also for --json)

}  // namespace semgrasp
