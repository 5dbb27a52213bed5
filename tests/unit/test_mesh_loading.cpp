#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.h"
#include "core/mesh/mesh_loader.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The problem and the file must both be in the message a user sees.
void expectFileError(const std::string& path, const std::string& problem, double scale = 1.0) {
  try {
    loadMesh(path, scale);
    FAIL() << "expected an error for " << path;
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(MeshLoading, ReadsObjStlAndPlyAlike) {
  const std::string dir = test::tempDir("mesh-formats");
  const TriangleMesh box = test::boxMesh({0, 0, 0}, {0.1, 0.2, 0.3});
  saveObj(box, dir + "/box.obj");
  std::string stl = "solid box\n", ply;
  for (const auto& t : box.triangles) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = box.vertices[t[k]];
      stl += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  write(dir + "/box.stl", stl + "endsolid box\n");
  ply = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nelement face 12\n"
        "property list uchar int vertex_indices\nend_header\n";
  for (const auto& v : box.vertices) ply += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : box.triangles) ply += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  write(dir + "/box.ply", ply);
  for (const std::string f : {"box.obj", "box.stl", "box.ply"}) {
    const TriangleMesh m = loadMesh(dir + "/" + f);
    EXPECT_EQ(m.triangles.size(), 12u) << f;
    EXPECT_NEAR(m.surfaceArea(), box.surfaceArea(), 1e-6) << f;  // text formats round to 6 digits
    EXPECT_TRUE(m.bounds().max().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-6)) << f;
  }
}

TEST(MeshLoading, ScaleConvertsToMetres) {
  const std::string dir = test::tempDir("mesh-scale");
  saveObj(test::boxMesh({0, 0, 0}, {100, 50, 20}), dir + "/mm.obj");
  const TriangleMesh m = loadMesh(dir + "/mm.obj", 0.001);
  EXPECT_NEAR(m.bounds().sizes().x(), 0.1, 1e-12);
}

TEST(MeshLoading, BadFilesGiveClearErrorsNamingTheFile) {
  const std::string dir = test::tempDir("mesh-bad");
  expectFileError(dir + "/missing.obj", "no such file");
  expectFileError(dir, "directory");
  write(dir + "/garbage.stl", "this is not a mesh at all \x01\x02\x03");
  expectFileError(dir + "/garbage.stl", "unreadable");
  write(dir + "/empty.obj", "");
  try {
    loadMesh(dir + "/empty.obj");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/empty.obj"), std::string::npos);
  }
  write(dir + "/nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expectFileError(dir + "/nan.obj", "not finite");
  write(dir + "/flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  expectFileError(dir + "/flat.obj", "degenerate");
  saveObj(test::boxMesh({0, 0, 0}, {100, 50, 20}), dir + "/huge.obj");
  expectFileError(dir + "/huge.obj", "implausibly large");
  expectFileError(dir + "/huge.obj", "scale must be a positive number", -1.0);
}

// Found by fuzz_mesh: assimp 5.2's OFF importer builds a face with no indices from these 31 bytes,
// and its triangulation step then aborts the process. Validating the scene first refuses it.
TEST(MeshLoading, AFaceTheImporterBuiltWrongIsRefusedNotAborted) {
  const std::string dir = test::tempDir("mesh-importer-wrong");
  const char bytes[] = "2 3\0\0md0mv`:\0\0\0md4\n 1 20 0\x89\xff\xdf\x92z";
  std::ofstream(dir + "/face.off", std::ios::binary).write(bytes, sizeof bytes - 1);
  expectFileError(dir + "/face.off", "unreadable mesh: Validation failed");
}

TEST(MeshValidation, DropsZeroAreaTrianglesAndUnusedVertices) {
  TriangleMesh m = test::boxMesh({0, 0, 0}, {1, 1, 1});
  m.vertices.emplace_back(5, 5, 5);  // unused: must not widen the bounds
  m.triangles.emplace_back(0, 0, 1);  // zero area
  validateMesh(m, "test");
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_TRUE(m.bounds().max().isApprox(Eigen::Vector3d(1, 1, 1)));
}

TEST(MeshIdentity, ContentHashFollowsTheGeometry) {
  const TriangleMesh a = test::boxMesh({0, 0, 0}, {1, 1, 1});
  TriangleMesh b = a;
  EXPECT_EQ(a.contentHash(), b.contentHash());
  b.vertices[3].x() += 1e-4;
  EXPECT_NE(a.contentHash(), b.contentHash());
}

}  // namespace
}  // namespace semgrasp
