#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

AffordanceMap smallMap() {
  ObjectModel box;
  box.info.name = "box";
  box.info.objectClass = "test";
  box.mesh = test::boxMesh({-0.04, -0.02, 0}, {0.04, 0.02, 0.1});
  box.contentHash = box.mesh.contentHash();
  MapBuildParams p;
  p.sphere.stepDeg = 15;
  p.sphere.lonMaxDeg = 345;
  p.camera.width = p.camera.height = 32;
  return buildMap(box, p);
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
  m.entries[3].grasps.push_back({"pour-water", std::string("\x00\x01record", 8)});
  m.entries[3].grasps.push_back({"pick", "second"});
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
  EXPECT_EQ(r.entries[3].grasps[0].label, "pour-water");
  EXPECT_EQ(r.entries[3].grasps[0].record, m.entries[3].grasps[0].record);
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
