#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <tuple>

#include "core/common/atomic_file.h"
#include "core/common/checksum.h"
#include "core/common/error.h"
#include "core/common/program_info.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

AffordanceMap smallMap() {
  MapBuildParams p;
  p.sphere.stepDeg = 15;
  p.sphere.lonMaxDeg = 345;
  p.camera.width = p.camera.height = 32;
  return buildMap(test::boxObject(), p);
}

void expectSaveError(const AffordanceMap& map, const std::string& path, const std::string& problem) {
  try {
    saveMap(map, path);
    FAIL() << "saved: " << problem;
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

void expectLoadError(const std::string& path, const std::string& problem) {
  try {
    loadMap(path);
    FAIL() << "expected an error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(MapFile, RoundTripKeepsEverything) {
  AffordanceMap m = smallMap();
  // Two grasps placed at entry 3, one label with a byte that JSON escapes.
  m.entries[3].grasps.push_back(test::placedGrasp(std::string("pour-water\x01", 11), m.entries[3].direction));
  m.entries[3].grasps.push_back(test::placedGrasp("pick", m.entries[3].direction));
  const std::string path = test::tempDir("map-roundtrip") + "/m.sgmap";
  saveMap(m, path);
  const AffordanceMap r = loadMap(path);
  ASSERT_EQ(r.size(), m.size());
  EXPECT_EQ(r.features, m.features);
  EXPECT_EQ(r.meta.objectName, "box");
  EXPECT_EQ(r.meta.objectHash, m.meta.objectHash);
  EXPECT_EQ(r.meta.sphere.stepDeg, 15);
  EXPECT_EQ(r.meta.camera.width, 32);
  EXPECT_EQ(r.meta.renderer, "embree");
  EXPECT_EQ(r.meta.programVersion, programVersion());
  ASSERT_EQ(r.entries[3].grasps.size(), 2u);
  EXPECT_EQ(r.entries[3].grasps[0].label, std::string("pour-water\x01", 11));
  EXPECT_EQ(writeGraspRecord(r.entries[3].grasps[0]), writeGraspRecord(m.entries[3].grasps[0]));
  EXPECT_EQ(r.entries[3].grasps[1].label, "pick");
  EXPECT_TRUE(r.entries[4].grasps.empty());
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_EQ(e.path().filename(), "m.sgmap") << "no temporary file left behind";
  }
}

TEST(MapFile, DamagedFilesAreRefusedWithAClearError) {
  const std::string dir = test::tempDir("map-damaged");
  const std::string good = dir + "/good.sgmap";
  saveMap(smallMap(), good);
  const std::string bytes = readFileBytes(good);
  expectLoadError(dir + "/missing.sgmap", "cannot open");
  writeFileAtomically(dir + "/trunc.sgmap", bytes.substr(0, bytes.size() / 2));
  expectLoadError(dir + "/trunc.sgmap", "truncated");
  writeFileAtomically(dir + "/tiny.sgmap", bytes.substr(0, 10));
  expectLoadError(dir + "/tiny.sgmap", "not a SemGrasp map");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x40);
  writeFileAtomically(dir + "/flip.sgmap", flipped);
  expectLoadError(dir + "/flip.sgmap", "corrupted");
  std::string version = bytes;
  version[8] = 9;
  writeFileAtomically(dir + "/version.sgmap", version);
  expectLoadError(dir + "/version.sgmap", "version 9 is not supported");
  writeFileAtomically(dir + "/foreign.sgmap", "PK\x03\x04 this is a zip file, not a map at all");
  expectLoadError(dir + "/foreign.sgmap", "not a SemGrasp map");
}

}  // namespace
}  // namespace semgrasp

namespace semgrasp {
namespace {

// A map file's layout, read from a good file, so that each test below breaks one thing and
// recomputes the checksum: the parser's own checks run, not the CRC's.
struct MapLayout {
  std::string body;  // everything before the CRC
  size_t metaLen = 16, meta = 24, count = 0, dim = 0, entries = 0, grasps = 0;
  uint64_t n = 0;
  uint32_t featureLen = 0;
  explicit MapLayout(const std::string& bytes) : body(bytes.substr(0, bytes.size() - 4)) {
    uint64_t len = 0;
    std::memcpy(&len, body.data() + metaLen, 8);
    count = meta + len;
    dim = count + 8;
    entries = dim + 4;
    std::memcpy(&n, body.data() + count, 8);
    std::memcpy(&featureLen, body.data() + dim, 4);
    grasps = entries + n * (16 + 4 * featureLen);
  }
  size_t entry(size_t i) const { return entries + i * (16 + 4 * featureLen); }
  template <typename T>
  void set(size_t at, T v) {
    std::memcpy(body.data() + at, &v, sizeof v);
  }
  std::string sealed() const {
    std::string out = body;
    const uint32_t c = crc32(out);
    out.append(reinterpret_cast<const char*>(&c), 4);
    return out;
  }
};

}  // namespace

TEST(MapFile, ChecksPastTheChecksumNameTheirProblem) {
  const std::string dir = test::tempDir("map-past-crc");
  AffordanceMap m = smallMap();
  m.entries[0].grasps.push_back(test::placedGrasp("pour-water", m.entries[0].direction));
  const std::string good = dir + "/good.sgmap";
  saveMap(m, good);
  const MapLayout base(readFileBytes(good));
  ASSERT_EQ(base.n, m.size());
  ASSERT_EQ(base.featureLen, static_cast<uint32_t>(m.featureSize()));
  int k = 0;
  auto expectRefused = [&](const MapLayout& broken, const std::string& problem) {
    const std::string path = dir + "/case" + std::to_string(k++) + ".sgmap";
    writeFileAtomically(path, broken.sealed());
    expectLoadError(path, problem);
  };
  {  // the sealed copy of a good file loads: the cases below fail for their one change
    const std::string path = dir + "/resealed.sgmap";
    writeFileAtomically(path, base.sealed());
    EXPECT_EQ(loadMap(path).size(), m.size());
  }
  MapLayout l = base;
  l.set<uint64_t>(l.count, base.n + 1);
  expectRefused(l, "fewer entries than it declares");
  l = base;
  l.set<uint64_t>(l.count, uint64_t{1} << 60);  // no allocation of 2^60 entries first
  expectRefused(l, "fewer entries than it declares");
  l = base;
  l.set<uint32_t>(l.dim, base.featureLen + 1);
  expectRefused(l, "feature length disagrees with the metadata");
  l = base;
  l.body[l.meta] = '[';
  expectRefused(l, "map metadata is unreadable");
  for (const auto& [from, to, says] : {std::tuple<std::string, std::string, std::string>{"\"renderer\"", "\"renderex\"", "renderer"},
                                       {"shape-context-3d", "shape-context-4d", "unknown feature kind"},
                                       {"\"step_deg\":15", "\"step_deg\":\"x\"", "map metadata is unreadable"}}) {
    l = base;
    const size_t at = l.body.find(from, l.meta);
    ASSERT_NE(at, std::string::npos) << from;
    if (from.size() == to.size()) {
      l.body.replace(at, from.size(), to);
    } else {  // the metadata grows: its length field grows with it
      l.body.replace(at, from.size(), to);
      l.set<uint64_t>(l.metaLen, base.count - base.meta + to.size() - from.size());
    }
    expectRefused(l, says);
  }
  l = base;
  l.body.insert(l.body.size(), "xyz");
  expectRefused(l, "unexpected trailing bytes");
  l = base;
  l.set<uint32_t>(l.grasps, 1000);  // entry 0 claims 1000 grasps
  expectRefused(l, "a section runs past the end");
  l = base;
  l.set<uint64_t>(l.grasps + 4, uint64_t{1} << 40);  // its record claims a terabyte
  expectRefused(l, "a section runs past the end");
  // The record is read as it loads, and placed where its entry is (both the same length).
  for (const auto& [from, to, says] : {std::tuple<std::string, std::string, std::string>{
                                           "\"format\":\"semgrasp-grasp\"", "\"format\":\"semgrasp-grasx\"", "grasp 0 of entry 0: not a SemGrasp grasp record"},
                                       {"\"lat_deg\":0.0", "\"lat_deg\":9.0", "grasp 0 of entry 0 is not placed at its entry's direction"},
                                       {"\"label\":\"pour-water\"", "\"label\":123456789012", "grasp 0 of entry 0: label must be a string"}}) {
    l = base;
    const size_t at = l.body.find(from, l.grasps);
    ASSERT_NE(at, std::string::npos) << from;
    l.body.replace(at, from.size(), to);
    expectRefused(l, says);
  }
  // What validate() checks: the entries are the sphere's sampling, and features are in [0, 1].
  l = base;
  l.set<uint64_t>(l.count, base.n - 1);
  l.body.erase(l.entry(base.n - 1), 16 + 4 * base.featureLen);
  l.body.erase(l.body.size() - 4);  // the last entry's grasp count
  expectRefused(l, "entries but its sampling gives");
  l = base;
  double lat = 0;
  std::memcpy(&lat, l.body.data() + l.entry(2), 8);
  l.set<double>(l.entry(2), lat + 1.0);
  expectRefused(l, "entry 2 is not at its sampled direction");
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), 2.0f, -0.5f}) {
    l = base;
    l.set<float>(l.entry(5) + 16 + 8, bad);
    expectRefused(l, "feature value out of [0, 1] or not finite");
  }
}

// A bag holds labelled grasps placed at their entry's direction; a map that says otherwise is not
// written.
TEST(MapFile, BagsHoldOnlyLabelledGraspsPlacedAtTheirEntry) {
  const std::string path = test::tempDir("map-bags") + "/m.sgmap";
  AffordanceMap m = smallMap();
  m.entries[3].grasps.push_back(test::placedGrasp("", m.entries[3].direction));
  expectSaveError(m, path, "grasp 0 of entry 3 has no label");
  m.entries[3].grasps.back().label = "pick";
  m.entries[3].grasps.back().placement = test::placedGrasp("pick", m.entries[4].direction).placement;
  expectSaveError(m, path, "grasp 0 of entry 3 is not placed at its entry's direction");
  m.entries[3].grasps.back().placement.reset();
  expectSaveError(m, path, "grasp 0 of entry 3 is not placed at its entry's direction");
  m.entries[3].grasps.back() = test::placedGrasp("pick", m.entries[3].direction);
  saveMap(m, path);
  EXPECT_EQ(loadMap(path).entries[3].grasps.at(0).label, "pick");
}

// Format 2 stored a grasp's label beside its record as well as inside it: a file where the two
// disagree is refused, not read by one of them.
TEST(MapFile, AFormatTwoLabelMustBeItsRecords) {
  const std::string path = test::tempDir("map-format-2") + "/m.sgmap";
  const std::string bytes = readFileBytes(test::dataDir() + "/v1/42e0a78/mug_sg.sgmap");
  MapLayout l(bytes);
  const size_t label = l.body.find("side-grip", l.grasps);
  ASSERT_NE(label, std::string::npos);
  ASSERT_EQ(l.body[label + 9 + 8], '{') << "the label stands before its record's length";
  l.body.replace(label, 9, "side-grab");
  writeFileAtomically(path, l.sealed());
  expectLoadError(path, "is labelled 'side-grab' but its record 'side-grip'");
}

}  // namespace semgrasp
