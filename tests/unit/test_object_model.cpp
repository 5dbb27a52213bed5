#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/object_model.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(ObjectModel, MetadataPutsTheMeshInItsCanonicalFrame) {
  const std::string dir = test::tempDir("object-canonical");
  // A box 40 x 20 x 10 mm, long along file y, lying at an offset: the metadata scales it to
  // metres and turns it 90 deg about z, so it must end long along x, resting on z = 0, centred.
  saveObj(test::boxMesh({10, 30, 5}, {30, 70, 15}), dir + "/box.obj");
  write(dir + "/object.json", R"({"format":"semgrasp-object","version":1,"name":"b","class":"mug","role":"source",
    "mesh":"box.obj","scale":0.001,"rotation_rpy_deg":[0,0,90],
    "parts":{"handle":{"min":[0.01,-0.01,0],"max":[0.02,0.01,0.01]}}})");
  const ObjectModel o = loadObject(dir, test::modelsDir());
  const Eigen::AlignedBox3d b = o.mesh.bounds();
  EXPECT_NEAR(b.sizes().x(), 0.040, 1e-12);
  EXPECT_NEAR(b.sizes().y(), 0.020, 1e-12);
  EXPECT_NEAR(b.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(b.center().x(), 0.0, 1e-12);
  EXPECT_NEAR(b.center().y(), 0.0, 1e-12);
  EXPECT_EQ(o.info.objectClass, "mug");
  EXPECT_EQ(o.info.role, "source");
  ASSERT_NE(o.part("handle"), nullptr);
  EXPECT_NEAR(o.part("handle")->box.max().x(), 0.02, 1e-12);
  EXPECT_EQ(o.part("opening"), nullptr);
  EXPECT_EQ(o.contentHash(), o.mesh.contentHash());
}

TEST(ObjectModel, BareMeshIsTakenAsMetresAndCanonical) {
  const std::string dir = test::tempDir("object-bare");
  saveObj(test::boxMesh({0.01, 0.02, 0.03}, {0.05, 0.06, 0.07}), dir + "/m.obj");
  const ObjectModel o = loadObject(dir + "/m.obj", test::modelsDir());
  EXPECT_LT((o.mesh.bounds().min() - Eigen::Vector3d(0.01, 0.02, 0.03)).norm(), 1e-7) << o.mesh.bounds().min().transpose();
  EXPECT_EQ(o.info.name, "m");
}

// What a grasp file records to find its object again: a name for a bundled object, else the
// absolute path of what was given (a folder, an object.json, a bare mesh), wherever it was given from.
TEST(ObjectModel, ItsSourceLoadsItAgain) {
  const std::string dir = test::tempDir("object-source");
  saveObj(test::boxMesh({0, 0, 0}, {0.04, 0.02, 0.01}), dir + "/m.obj");
  write(dir + "/object.json", R"({"format":"semgrasp-object","version":1,"name":"b","mesh":"m.obj"})");
  EXPECT_EQ(loadObject("ycb_025_mug", test::modelsDir()).info.source, "ycb_025_mug");
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const ObjectModel folder = loadObject(".", test::modelsDir()), file = loadObject("./object.json", test::modelsDir()),
                    bare = loadObject("m.obj", test::modelsDir());
  std::filesystem::current_path(before);
  const std::filesystem::path here = std::filesystem::canonical(dir);  // what the working folder reads as
  EXPECT_EQ(folder.info.source, here.string());
  EXPECT_EQ(file.info.source, (here / "object.json").string());
  EXPECT_EQ(bare.info.source, (here / "m.obj").string());
  for (const ObjectModel* o : {&folder, &file, &bare})
    EXPECT_EQ(loadObject(o->info.source, test::modelsDir()).contentHash(), o->contentHash()) << o->info.source;
}

TEST(ObjectModel, BadDescriptionsNameTheFileAndTheProblem) {
  const std::string dir = test::tempDir("object-bad");
  saveObj(test::boxMesh({0, 0, 0}, {0.1, 0.1, 0.1}), dir + "/box.obj");
  const std::string json = dir + "/object.json";
  auto expectError = [&](const std::string& text, const std::string& problem) {
    write(json, text);
    try {
      loadObject(json, test::modelsDir());
      FAIL() << "no error for " << text;
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  };
  expectError("{ not json", "not valid JSON");
  expectError(R"({"format":"something-else","version":1,"mesh":"box.obj"})", "not a SemGrasp object file");
  expectError(R"({"format":"semgrasp-object","version":7,"mesh":"box.obj"})", "version 7 is not supported");
  expectError(R"({"format":"semgrasp-object","version":1})", "missing \"mesh\"");
  expectError(R"({"format":"semgrasp-object","version":1,"mesh":"nope.obj"})", "no such file");
  expectError(R"({"format":"semgrasp-object","version":1,"mesh":"box.obj","scale":-2})", "\"scale\" must be positive");
  expectError(R"({"format":"semgrasp-object","version":1,"mesh":"box.obj","rotation_rpy_deg":[0,1]})", "array of 3 numbers");
  expectError(R"({"format":"semgrasp-object","version":1,"mesh":"box.obj","parts":{"p":{"min":[1,1,1],"max":[0,0,0]}}})", "min > max");
}

TEST(ObjectModel, UnknownNameListsTheBundledObjects) {
  try {
    loadObject("no_such_object_anywhere", test::modelsDir());
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("no bundled object of that name"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace semgrasp
