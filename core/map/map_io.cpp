#include "core/map/map_io.h"

#include <cstring>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/checksum.h"
#include "core/common/error.h"
#include "core/common/internal/json_int.h"

namespace semgrasp {
using nlohmann::json;

namespace {
constexpr char kMagic[8] = {'S', 'E', 'M', 'G', 'R', 'M', 'A', 'P'};
constexpr uint32_t kByteOrderMark = 0x01020304;

template <typename T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void putString(std::string& out, const std::string& s) {
  put<uint64_t>(out, s.size());
  out += s;
}

class Reader {
 public:
  Reader(const std::string& bytes, size_t end, const std::string& path) : b_(bytes), end_(end), path_(path) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::string getString() {
    const auto n = get<uint64_t>();
    need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void getFloats(float* dst, size_t n) {
    need(n * sizeof(float));
    std::memcpy(dst, b_.data() + pos_, n * sizeof(float));
    pos_ += n * sizeof(float);
  }
  size_t remaining() const { return end_ - pos_; }

 private:
  void need(uint64_t n) const {
    if (n > end_ - pos_) throw FileError(path_, "map file is truncated or inconsistent (a section runs past the end)");
  }
  const std::string& b_;
  size_t end_, pos_ = 0;
  const std::string& path_;
};

json metaToJson(const MapMetadata& m) {
  return json{{"object", {{"name", m.objectName}, {"class", m.objectClass}, {"content_hash", m.objectHash}}},
              {"sphere",
               {{"step_deg", m.sphere.stepDeg}, {"lat_min_deg", m.sphere.latMinDeg}, {"lat_max_deg", m.sphere.latMaxDeg},
                {"lon_min_deg", m.sphere.lonMinDeg}, {"lon_max_deg", m.sphere.lonMaxDeg}}},
              {"camera",
               {{"width", m.camera.width}, {"height", m.camera.height}, {"fov_x_deg", m.camera.fovXDeg}, {"fov_y_deg", m.camera.fovYDeg}}},
              {"feature",
               {{"kind", "shape-context-3d"}, {"bins_d", m.feature.binsD}, {"bins_alpha", m.feature.binsAlpha}, {"bins_beta", m.feature.binsBeta}}},
              {"renderer", m.renderer},
              {"program_version", m.programVersion},
              {"created_utc", m.createdUtc},
              {"build_seconds", m.buildSeconds}};
}

MapMetadata metaFromJson(const json& j) {
  MapMetadata m;
  m.objectName = j.at("object").at("name").get<std::string>();
  m.objectClass = j.at("object").at("class").get<std::string>();
  m.objectHash = j.at("object").at("content_hash").get<std::string>();
  const json& s = j.at("sphere");
  m.sphere = {s.at("step_deg").get<double>(), s.at("lat_min_deg").get<double>(), s.at("lat_max_deg").get<double>(),
              s.at("lon_min_deg").get<double>(), s.at("lon_max_deg").get<double>()};
  const json& c = j.at("camera");
  m.camera = {json_io::wholeNumber(c.at("width"), "camera width"), json_io::wholeNumber(c.at("height"), "camera height"), c.at("fov_x_deg").get<double>(), c.at("fov_y_deg").get<double>()};
  const json& f = j.at("feature");
  if (f.at("kind").get<std::string>() != "shape-context-3d") throw Error("unknown feature kind " + f.at("kind").dump());
  m.feature = {json_io::wholeNumber(f.at("bins_d"), "bins_d"), json_io::wholeNumber(f.at("bins_alpha"), "bins_alpha"),
               json_io::wholeNumber(f.at("bins_beta"), "bins_beta")};
  m.renderer = j.at("renderer").get<std::string>();
  m.programVersion = j.at("program_version").get<std::string>();
  m.createdUtc = j.at("created_utc").get<std::string>();
  m.buildSeconds = j.at("build_seconds").get<double>();
  return m;
}
}  // namespace

std::string mapMetadataJson(const MapMetadata& meta) { return metaToJson(meta).dump(2); }

void saveMap(const AffordanceMap& map, const std::string& path) {
  map.validate(path);
  std::string out(kMagic, sizeof kMagic);
  put<uint32_t>(out, kMapFormatVersion);
  put<uint32_t>(out, kByteOrderMark);
  putString(out, metaToJson(map.meta).dump());
  put<uint64_t>(out, map.entries.size());
  put<uint32_t>(out, static_cast<uint32_t>(map.featureSize()));
  for (size_t i = 0; i < map.size(); ++i) {
    put<double>(out, map.entries[i].direction.latDeg);
    put<double>(out, map.entries[i].direction.lonDeg);
    out.append(reinterpret_cast<const char*>(map.feature(i)), sizeof(float) * static_cast<size_t>(map.featureSize()));
  }
  for (const auto& e : map.entries) {
    put<uint32_t>(out, static_cast<uint32_t>(e.grasps.size()));
    for (const GraspRecord& g : e.grasps) putString(out, writeGraspRecord(g));
  }
  put<uint32_t>(out, crc32(out));
  writeFileAtomically(path, out);
}

AffordanceMap loadMap(const std::string& path) {
  const std::string bytes = readFileBytes(path);
  if (bytes.size() < sizeof kMagic + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw FileError(path, "not a SemGrasp map file (wrong magic bytes)");
  }
  uint32_t version = 0, bom = 0;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&bom, bytes.data() + 12, 4);
  if (bom != kByteOrderMark) throw FileError(path, "map file was written with another byte order");
  if (version < kOldestMapFormatVersion || version > kMapFormatVersion) {
    throw FileError(path, "map format version " + std::to_string(version) + " is not supported (this program reads versions " +
                              std::to_string(kOldestMapFormatVersion) + " to " + std::to_string(kMapFormatVersion) +
                              "); rebuild the map with semgrasp build-map");
  }
  if (bytes.size() < 20) throw FileError(path, "map file is truncated");
  const size_t body = bytes.size() - 4;
  uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, 4);
  if (crc32(std::string_view(bytes.data(), body)) != stored) {
    throw FileError(path, "map file is truncated or corrupted (checksum mismatch)");
  }
  Reader r(bytes, body, path);
  r.get<uint64_t>();  // magic
  r.get<uint64_t>();  // version + byte-order mark
  AffordanceMap map;
  try {
    map.meta = metaFromJson(json::parse(r.getString()));
  } catch (const std::exception& e) {
    throw FileError(path, std::string("map metadata is unreadable: ") + e.what());
  }
  const auto n = r.get<uint64_t>();
  const auto dim = r.get<uint32_t>();
  if (dim != static_cast<uint32_t>(map.featureSize())) throw FileError(path, "feature length disagrees with the metadata");
  if (n > r.remaining() / (16 + 4 * static_cast<uint64_t>(dim))) throw FileError(path, "map file is truncated (fewer entries than it declares)");
  map.entries.resize(n);
  map.features.resize(n * dim);
  for (size_t i = 0; i < n; ++i) {
    map.entries[i].direction.latDeg = r.get<double>();
    map.entries[i].direction.lonDeg = r.get<double>();
    r.getFloats(map.features.data() + i * dim, dim);
  }
  // The bags' bytes first, so that a section running past the end is said as such; then each
  // record, read by the one grasp reader.
  std::vector<std::vector<std::pair<std::string, std::string>>> bags(map.entries.size());  // label (format 2), record
  for (auto& bag : bags) {
    const auto count = r.get<uint32_t>();
    for (uint32_t k = 0; k < count; ++k) {
      std::string label = version < 3 ? r.getString() : "";
      bag.emplace_back(std::move(label), r.getString());
    }
  }
  if (r.remaining() != 0) throw FileError(path, "map file has unexpected trailing bytes");
  for (size_t i = 0; i < bags.size(); ++i)
    for (size_t k = 0; k < bags[i].size(); ++k) {
      const std::string which = "grasp " + std::to_string(k) + " of entry " + std::to_string(i);
      const auto& [label, text] = bags[i][k];
      GraspRecord g;
      try {
        g = readGraspRecord(text, path);
      } catch (const FileError& e) {
        throw FileError(path, which + ": " + e.problem());
      }
      if (version < 3) {
        if (g.label != label) throw FileError(path, which + " is labelled '" + label + "' but its record '" + g.label + "'");
        if (g.object.empty()) g.object = map.meta.objectName;  // a semgrasp-sg record left it to its map
      }
      map.entries[i].grasps.push_back(std::move(g));
    }
  map.validate(path);
  map.prepareSearch();
  return map;
}

}  // namespace semgrasp
