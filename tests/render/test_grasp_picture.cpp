// The headless grasp picture: `grasp --image` and `render --grasp` write a PNG showing the hand
// (blue) on the object, with red contacts and coloured tactile cells.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/grasp_scene.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/object_model.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {

TEST(GraspPicture, GraspImageAndRenderFromJson) {
  const std::string dir = test::outputDir();
  std::filesystem::create_directories(dir);
  const std::string json = test::tempDir("grasp-picture") + "/mug.json";
  ASSERT_EQ(cli::runSemgrasp({"grasp", "--object", "ycb_025_mug", "--approach", "20,180", "--roll", "90", "--json", json,
                              "--image", dir + "/grasp_mug.png"}),
            0);
  EXPECT_GT(std::filesystem::file_size(dir + "/grasp_mug.png"), 10000u);
  ASSERT_EQ(cli::runSemgrasp({"render", "--grasp", json, "-o", dir + "/grasp_mug_rendered.png", "--size", "320x240"}), 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/grasp_mug_rendered.png"));
}

// A grasp made on a bare mesh named by a relative path is redrawn from another folder (the file
// keeps the mesh's absolute path), and refused once the mesh there has changed.
TEST(GraspPicture, ABareMeshGraspIsRedrawnFromElsewhereAndRefusedOnAChangedMesh) {
  const std::string dir = test::tempDir("grasp-bare-mesh");
  TriangleMesh cup = loadObject("ycb_025_mug", test::modelsDir()).mesh;
  saveObj(cup, dir + "/cup.obj");
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const int made = cli::runSemgrasp({"grasp", "--object", "cup.obj", "--approach", "20,180", "--roll", "90", "--json", "cup.json"});
  std::filesystem::current_path(before);
  ASSERT_EQ(made, 0);
  const std::string json = dir + "/cup.json";
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc.at("object"), "cup");
  EXPECT_EQ(doc.at("object_source"), (std::filesystem::canonical(dir) / "cup.obj").string());
  ASSERT_EQ(cli::runSemgrasp({"render", "--grasp", json, "-o", dir + "/cup.png", "--size", "320x240"}), 0);
  EXPECT_GT(std::filesystem::file_size(dir + "/cup.png"), 1000u);

  cup.scale(1.1);
  saveObj(cup, dir + "/cup.obj");
  EXPECT_TRUE(test::refused({"render", "--grasp", json, "-o", dir + "/cup2.png"}, 3, "was made on another mesh of cup"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/cup2.png"));
}

TEST(GraspPicture, HandBlueContactsRedTactileYellowToRed) {
  const auto hand = HandModel::loadDefault();
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  const GraspWorld world(hand, mug.mesh, {true, 0.0});
  HandState s = PregraspSpec::onViewSphere(*hand, {20, 180}, mug.mesh.bounds().center(), M_PI / 2, 0.2, Eigen::VectorXd::Zero(4)).moveIn(world);
  const GraspOutcome g = closeAndEvaluate(world, s);
  const Scene scene = graspScene(world, g.grasp.state, g.grasp.contacts, g.tactile);
  const SceneImage img = renderScenePixels(scene, frameScene(scene, graspViewDirection(scene), 400, 300));
  int blue = 0, red = 0, yellowish = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const uint8_t* p = img.at(u, v);
      if (p[2] > p[0] + 40 && p[2] > p[1] + 20) ++blue;
      if (p[0] > 180 && p[1] < 80 && p[2] < 80) ++red;
      if (p[0] > 200 && p[1] > 120 && p[2] < 60) ++yellowish;
    }
  EXPECT_GT(blue, 2000);  // the hand
  EXPECT_GT(red + yellowish, 10);  // contacts and pressed cells
  img.toRgbImage().savePng(test::outputDir() + "/grasp_mug_scene.png");
}

}  // namespace semgrasp
