// Step 2 from a depth frame (estimate --depth, frame_estimate.h): a frame written by render
// --depth-raw and read back picks the same neighbours as the view in memory; a table in the
// frame is cut away, and without the cut it would spoil the feature; refusals name the problem.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <algorithm>
#include <set>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/image_png.h"
#include "core/features/shape_context.h"
#include "core/map/frame_estimate.h"
#include "core/map/map_io.h"
#include "core/mesh/object_model.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

using json = nlohmann::json;

class DepthFrameCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(test::tempDir("depth-frame-cli"));
    map_ = new std::string(*dir_ + "/mug.sgmap");
    ASSERT_EQ(cli::runSemgrasp({"build-map", "ycb_025_mug", "-o", *map_, "--step-deg", "10", "--resolution", "64"}), 0);
  }
  static void TearDownTestSuite() {
    delete map_;
    delete dir_;
  }
  static std::string* dir_;
  static std::string* map_;
};
std::string* DepthFrameCli::dir_ = nullptr;
std::string* DepthFrameCli::map_ = nullptr;

std::set<std::pair<double, double>> neighbourSet(const json& j) {
  std::set<std::pair<double, double>> s;
  for (const auto& n : j.at("neighbours")) s.insert({n.at("lat_deg").get<double>(), n.at("lon_deg").get<double>()});
  return s;
}

TEST_F(DepthFrameCli, AWrittenFramePicksTheNeighboursOfTheViewInMemory) {
  for (const auto& [view, yaw] : std::vector<std::pair<std::string, std::string>>{{"30,60", "40"}, {"50,200", "0"}, {"10,300", "115"}}) {
    SCOPED_TRACE("view " + view + ", yaw " + yaw);
    const std::string png = *dir_ + "/f.png", cam = *dir_ + "/c.json", a = *dir_ + "/a.json", b = *dir_ + "/b.json";
    ASSERT_EQ(cli::runSemgrasp({"render", "--object", "mujoco_mug", "--view", view, "--yaw", yaw, "--resolution", "64", "--output",
                                *dir_ + "/v.png", "--depth-raw", png, "--camera-out", cam}),
              0);
    ASSERT_EQ(cli::runSemgrasp({"estimate", "--map", *map_, "--target", "mujoco_mug", "--view", view, "--yaw", yaw, "--json", a}), 0);
    ASSERT_EQ(cli::runSemgrasp({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--json", b}), 0);
    const json inMemory = json::parse(readFileBytes(a)), fromFrame = json::parse(readFileBytes(b));
    EXPECT_EQ(fromFrame.at("estimate"), inMemory.at("estimate"));
    EXPECT_EQ(neighbourSet(fromFrame), neighbourSet(inMemory));
    // The frame's own view direction is the rendered one (its centre is the visible points', not
    // the mesh's), and the heading is that direction's longitude less the estimate's.
    const double lon = std::stod(view.substr(view.find(',') + 1));
    EXPECT_LT(std::abs(std::remainder(fromFrame.at("view").at("lon_deg").get<double>() - lon, 360.0)), 5.0) << fromFrame.dump();
    EXPECT_LT(std::abs(fromFrame.at("view").at("lat_deg").get<double>() - std::stod(view)), 5.0) << fromFrame.dump();
    EXPECT_NEAR(std::remainder(fromFrame.at("heading_deg").get<double>() - (lon - inMemory.at("estimate").at("lon_deg").get<double>()), 360.0),
                0.0, 5.0);
  }
}

// A sensor sees the table too: fill the view's background with the plane z = 0 where its rays
// meet it. The default cut removes it and the estimate is the object's alone; kept, the table's
// points swamp the feature.
TEST_F(DepthFrameCli, TheTableInTheFrameIsCutAway) {
  const AffordanceMap map = loadMap(*map_);
  const ObjectModel mug = loadObject("mujoco_mug", test::modelsDir());
  auto renderer = makeEmbreeRenderer(mug.mesh);
  const DepthImage view = renderView(*renderer, mug.mesh, {35.0, 120.0}, map.meta.camera);
  const DepthFrame bare = frameOfView(view);
  DepthFrame withTable = bare;
  const SensorCamera& c = bare.camera;
  size_t table = 0;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      float& z = withTable.depthM[static_cast<size_t>(v) * c.width + u];
      if (z > 0.0f) continue;
      const Eigen::Vector3d ray = c.worldFromCamera.linear() * c.pixelRay(u, v);  // world, per unit camera z
      const double t = -c.worldFromCamera.translation().z() / ray.z();
      if (ray.z() < 0.0 && t > 0.0) {
        z = static_cast<float>(t);
        ++table;
      }
    }
  ASSERT_GT(table, 500u) << "the table must fill much of the frame for this test to mean anything";
  const ApproachMethod method;
  const ApproachEstimate alone = estimateFromFrame(map, cutOutObject(bare, {}), method);
  const ApproachEstimate cut = estimateFromFrame(map, cutOutObject(withTable, {}), method);
  EXPECT_EQ(cut.entry, alone.entry);
  FrameCut keepAll;
  keepAll.tableClearanceM = -1.0;
  const FrameView spoiled = cutOutObject(withTable, keepAll);
  EXPECT_GT(spoiled.points.size(), cutOutObject(withTable, {}).points.size() + 500);
  const Feature a = shapeContextOfPoints(cutOutObject(bare, {}).points, map.meta.feature),
                b = shapeContextOfPoints(spoiled.points, map.meta.feature);
  EXPECT_GT(chi2Distance(a.data(), b.data(), static_cast<int>(a.size())), 0.1) << "kept, the table would change the feature";
  FrameCut away;
  away.box = Eigen::AlignedBox3d(Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(6, 6, 6));
  try {
    cutOutObject(withTable, away);
    ADD_FAILURE() << "a cut that keeps nothing must be refused";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("keeps no point"), std::string::npos) << e.what();
  }
}

// A cluttered table: a box stands beside the mug in the frame. Its points change the feature; a
// mask of the mug's pixels (an 8-bit picture, as a segmenter writes one) cuts it away again.
TEST_F(DepthFrameCli, AMaskCutsTheObjectOutOfAClutteredFrame) {
  const AffordanceMap map = loadMap(*map_);
  const ObjectModel mug = loadObject("mujoco_mug", test::modelsDir());
  auto renderer = makeEmbreeRenderer(mug.mesh);
  const DepthFrame bare = frameOfView(renderView(*renderer, mug.mesh, {30.0, 200.0}, map.meta.camera));
  const SensorCamera& c = bare.camera;
  DepthFrame cluttered = bare;
  RgbImage maskImage(c.width, c.height);
  float nearest = 1e9f;
  for (const float z : bare.depthM)
    if (z > 0.0f) nearest = std::min(nearest, z);
  size_t clutter = 0;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      float& z = cluttered.depthM[static_cast<size_t>(v) * c.width + u];
      if (z > 0.0f) {
        maskImage.set(u, v, 255, 255, 255);
      } else if (u < c.width / 5 && v > c.height / 3) {  // the box: a face at the mug's nearest depth, off to one side
        z = nearest;
        ++clutter;
      }
    }
  ASSERT_GT(clutter, 200u);
  const std::string png = *dir_ + "/cl.png", cam = *dir_ + "/cl.json", mask = *dir_ + "/mask.png", clean = *dir_ + "/clean.png";
  writeDepthPng16(png, c.width, c.height, cluttered.depthM, kMillimetre);
  writeDepthPng16(clean, c.width, c.height, bare.depthM, kMillimetre);
  writeSensorCamera(cam, c);
  maskImage.savePng(mask);
  const std::string a = *dir_ + "/ma.json", b = *dir_ + "/mb.json", d = *dir_ + "/md.json";
  ASSERT_EQ(cli::runSemgrasp({"estimate", "--map", *map_, "--depth", clean, "--camera", cam, "--json", a}), 0);
  ASSERT_EQ(cli::runSemgrasp({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--mask", mask, "--json", b}), 0);
  ASSERT_EQ(cli::runSemgrasp({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--json", d}), 0);
  const json alone = json::parse(readFileBytes(a)), masked = json::parse(readFileBytes(b)), spoiled = json::parse(readFileBytes(d));
  EXPECT_EQ(masked.at("kept"), alone.at("kept"));
  EXPECT_EQ(masked.at("estimate"), alone.at("estimate"));
  EXPECT_EQ(neighbourSet(masked), neighbourSet(alone));
  EXPECT_GT(spoiled.at("kept").get<size_t>(), alone.at("kept").get<size_t>() + 200) << "without the mask the box is kept";
  // A mask of another size, one that marks nothing, and a file that is not a PNG are refused.
  RgbImage(c.width / 2, c.height).savePng(*dir_ + "/half.png");
  RgbImage(c.width, c.height).savePng(*dir_ + "/black.png");
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--mask", *dir_ + "/half.png"}, cli::kExitInput,
                            *dir_ + "/half.png: is " + std::to_string(c.width / 2) + " x "));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--mask", *dir_ + "/black.png"}, cli::kExitInput,
                            "inside the mask"));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--mask", cam}, cli::kExitInput,
                            cam + ": is not a PNG file"));
}

// A sensor four times further away than the map's camera sees a flatter perspective; its points
// are moved along the view axis to the map's distance. At the map's own distance they stay.
TEST_F(DepthFrameCli, AFarSensorsPointsAreSeenFromTheMapsDistance) {
  const AffordanceMap map = loadMap(*map_);
  const ObjectModel mug = loadObject("mujoco_mug", test::modelsDir());
  auto renderer = makeEmbreeRenderer(mug.mesh);
  const ViewDirection dir{30.0, 120.0};
  const FrameView near = cutOutObject(frameOfView(renderView(*renderer, mug.mesh, dir, map.meta.camera)), {});
  EXPECT_EQ(atMapDistance(near, map.meta.camera), near.points);
  const Eigen::AlignedBox3d box = mug.mesh.bounds();
  const Eigen::AlignedBox3d wide(box.center() - 2.0 * box.sizes(), box.center() + 2.0 * box.sizes());
  CameraParams fine = map.meta.camera;
  fine.width = fine.height = 512;  // as many pixels on the mug as the map's view has
  const FrameView far = cutOutObject(frameOfView(renderer->render(viewCamera(wide, dir, fine))), {});
  auto meanDepth = [](const std::vector<Eigen::Vector3d>& pts) {
    double z = 0;
    for (const auto& p : pts) z += p.z();
    return z / static_cast<double>(pts.size());
  };
  const std::vector<Eigen::Vector3d> moved = atMapDistance(far, map.meta.camera);
  EXPECT_GT(meanDepth(far.points), 2.5 * meanDepth(near.points));
  EXPECT_NEAR(meanDepth(moved), meanDepth(near.points), 0.1 * meanDepth(near.points));
  // Moved, the far view's feature is nearer the map's own view than as seen.
  const Feature own = shapeContextOfPoints(near.points, map.meta.feature), seen = shapeContextOfPoints(far.points, map.meta.feature),
                fixed = shapeContextOfPoints(moved, map.meta.feature);
  EXPECT_LT(chi2Distance(fixed.data(), own.data(), static_cast<int>(own.size())),
            chi2Distance(seen.data(), own.data(), static_cast<int>(own.size())));
}

TEST_F(DepthFrameCli, RefusesWhatIsNotAFrameOrAUsableCut) {
  const std::string png = *dir_ + "/r.png", cam = *dir_ + "/rc.json";
  ASSERT_EQ(cli::runSemgrasp({"render", "--object", "mujoco_mug", "--view", "30,60", "--output", *dir_ + "/rv.png", "--depth-raw", png,
                              "--camera-out", cam}),
            0);
  EXPECT_TRUE(test::refused({"render", "--object", "mujoco_mug", "--view", "30,60", "--output", *dir_ + "/rv.png", "--depth-raw", png},
                            cli::kExitUsage, "--camera-out"));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png}, cli::kExitUsage, "--camera"));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", *dir_ + "/rv.png", "--camera", cam}, cli::kExitInput, "8-bit"));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png, "--camera", png}, cli::kExitInput, "not valid JSON"));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--depth-range", "2,3"}, cli::kExitInput,
                            "keeps no point"));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--box", "0,0,0,1,1"}, cli::kExitInput, "--box"));
  EXPECT_TRUE(test::refused({"estimate", "--map", *map_, "--depth", png, "--camera", cam, "--method", "multiview"}, cli::kExitInput,
                            "extra views"));
}

}  // namespace
}  // namespace semgrasp
