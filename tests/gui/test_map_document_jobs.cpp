// The map document's own work, without a window: opening a map file with its source (and
// refusing one built on another mesh), building a new map in the background and adopting it only
// on the object it was built on, Cancel, and authoring a closed grasp through the undo stack.
#include <QSignalSpy>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "app/session/grasp_session.h"
#include "app/session/map_document.h"
#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "core/features/shape_context.h"
#include "core/map/map_io.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

MapBuildParams coarse(double stepDeg) { return test::coarseMapParams(stepDeg, 32); }

TEST(MapDocumentJobs, OpensAFileWithItsOwnSourceAndRefusesAnotherMesh) {
  const std::string dir = test::tempDir("map-document-open");
  const QString path = QString::fromStdString(dir + "/mug.sgmap");
  AffordanceMap map = test::coarseMugMapWithExemplar(30.0, 32);
  saveMap(map, path.toStdString());
  app::MapDocument doc;
  QString error;
  ASSERT_TRUE(doc.openFile(path, false, test::barrett(), &error)) << error.toStdString();
  ASSERT_NE(doc.source(), nullptr);
  EXPECT_EQ(doc.source()->info.name, "ycb_025_mug") << "found by the map's object name";
  EXPECT_EQ(doc.source()->mesh.contentHash(), map.meta.objectHash);
  ASSERT_NE(doc.sourceWorld(), nullptr) << "the document builds its source's world itself";
  EXPECT_EQ(doc.path(), path);
  EXPECT_FALSE(doc.modified());
  const auto source = doc.source();
  // A map whose recorded mesh is not the bundled one is refused, naming both hashes; nothing changes.
  map.meta.objectHash = "0000";
  const QString other = QString::fromStdString(dir + "/other.sgmap");
  saveMap(map, other.toStdString());
  EXPECT_FALSE(doc.openFile(other, false, test::barrett(), &error));
  EXPECT_TRUE(error.contains("another mesh")) << error.toStdString();
  EXPECT_TRUE(error.contains("0000")) << error.toStdString();
  EXPECT_EQ(doc.path(), path);
  EXPECT_EQ(doc.source(), source);
  EXPECT_FALSE(doc.openFile(QString::fromStdString(dir + "/missing.sgmap"), false, test::barrett(), &error));
  EXPECT_TRUE(error.contains("missing.sgmap")) << error.toStdString();
}

// An entry's depth view, as buildMap rendered it (the same renderer and camera give the same
// feature bit for bit), and none for a map of another mesh.
TEST(MapDocumentJobs, RendersAnEntrysViewOfItsSourceAsTheMapWasBuilt) {
  app::MapDocument doc;
  auto mug = std::make_shared<const ObjectModel>(loadObject("ycb_025_mug", test::modelsDir()));
  const AffordanceMap map = buildMap(*mug, coarse(30.0));
  EXPECT_FALSE(doc.entryView(map, 0).has_value()) << "no source open";
  doc.adopt(AffordanceMap(map), {mug, nullptr});
  const size_t entry = map.size() / 2;
  const std::optional<DepthImage> view = doc.entryView(map, entry);
  ASSERT_TRUE(view.has_value());
  EXPECT_GT(view->hitCount(), 0u);
  const Feature f = shapeContext(*view, map.meta.feature);
  for (int i = 0; i < map.featureSize(); ++i) ASSERT_EQ(f[static_cast<size_t>(i)], map.feature(entry)[i]) << "bin " << i;
  AffordanceMap other = map;
  other.meta.objectHash = "0000";
  EXPECT_FALSE(doc.entryView(other, entry).has_value()) << "a map of another mesh";
}

TEST(MapDocumentJobs, BuildsInTheBackgroundAndAdoptsOnlyOnTheObjectItWasBuiltOn) {
  auto mug = std::make_shared<const ObjectModel>(loadObject("ycb_025_mug", test::modelsDir()));
  auto other = std::make_shared<const ObjectModel>(loadObject("mujoco_mug", test::modelsDir()));
  auto world = app::makeSessionWorld(test::barrett(), mug->mesh);
  app::MapDocument doc;
  QString error;
  EXPECT_FALSE(doc.startBuild(nullptr, coarse(30.0), &error));
  EXPECT_TRUE(error.contains("open an object")) << error.toStdString();
  QSignalSpy ended(&doc, &app::MapDocument::buildEnded);
  QSignalSpy progressed(&doc, &app::MapDocument::buildProgressed);
  ASSERT_TRUE(doc.startBuild(mug, coarse(20.0), &error)) << error.toStdString();
  EXPECT_TRUE(doc.building());
  EXPECT_FALSE(doc.startBuild(mug, coarse(20.0), &error)) << "one build at a time";
  EXPECT_EQ(doc.map(), nullptr) << "the document is untouched while it builds";
  ASSERT_TRUE(doc.waitForBuild(120000));
  EXPECT_FALSE(doc.building());
  EXPECT_EQ(ended.count(), 1);
  EXPECT_GE(progressed.count(), 1) << "progress arrives without polling";
  // The person moved to another object meanwhile: not kept, and the message names the built one.
  EXPECT_FALSE(doc.adoptBuilt({other, nullptr}, &error));
  EXPECT_TRUE(error.contains("ycb_025_mug")) << error.toStdString();
  EXPECT_EQ(doc.map(), nullptr);
  EXPECT_FALSE(doc.adoptBuilt({mug, world}, &error)) << "the refused map is gone";
  // Built again and adopted on its own object: a new map, unsaved, owning that source and world.
  ASSERT_TRUE(doc.startBuild(mug, coarse(20.0), &error)) << error.toStdString();
  ASSERT_TRUE(doc.waitForBuild(120000));
  ASSERT_TRUE(doc.adoptBuilt({mug, world}, &error)) << error.toStdString();
  ASSERT_NE(doc.map(), nullptr);
  EXPECT_EQ(doc.map()->meta.objectHash, mug->mesh.contentHash());
  EXPECT_EQ(doc.source(), mug);
  EXPECT_EQ(doc.sourceWorld(), world);
  EXPECT_TRUE(doc.modified());
  EXPECT_TRUE(doc.path().isEmpty());
  // Cancelled part way: nothing to adopt, the map that was there stays.
  const AffordanceMap* before = doc.map().get();
  ASSERT_TRUE(doc.startBuild(mug, coarse(1.0), &error));  // about 32000 views: long enough to be cancelled
  doc.cancelBuild();
  ASSERT_TRUE(doc.waitForBuild(60000));
  EXPECT_FALSE(doc.adoptBuilt({mug, world}, &error));
  EXPECT_TRUE(error.contains("cancelled")) << error.toStdString();
  EXPECT_EQ(doc.map().get(), before);
}

TEST(MapDocumentJobs, AuthorsOnlyAClosedGraspAndUndoesIt) {
  app::MapDocument doc;
  app::GraspSession s(test::barrett());
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  s.setObject(mug);
  QString error;
  EXPECT_FALSE(doc.authorClosedGrasp(s, "pour-water", &error).has_value());
  EXPECT_TRUE(error.contains("open a map")) << error.toStdString();
  MapBuildParams p = coarse(10.0);
  p.camera.width = p.camera.height = 64;
  doc.adopt(buildMap(mug, p), {s.sharedObject(), s.world()});
  EXPECT_FALSE(doc.authorClosedGrasp(s, "pour-water", &error).has_value());
  EXPECT_TRUE(error.contains("close the hand")) << error.toStdString();
  // The bundled pour-water exemplar's approach (as gui_support's map), closed.
  HandState h = PregraspSpec::onViewSphere(*test::barrett(), {5, 270}, mug.mesh.bounds().center(), M_PI / 2, 0.25, Eigen::VectorXd::Zero(4)).moveIn(*s.world());
  s.setPregrasp(h);
  s.close();
  ASSERT_TRUE(s.closed());
  const std::optional<size_t> entry = doc.authorClosedGrasp(s, "pour-water", &error);
  ASSERT_TRUE(entry.has_value()) << error.toStdString();
  ASSERT_EQ(doc.map()->entries[*entry].grasps.size(), 1u);
  EXPECT_EQ(doc.map()->entries[*entry].grasps[0].label, "pour-water");
  // The stored grasp gives back the closed hand (its wrist to a micrometre: the record's precision).
  const HandState back = doc.graspState(*entry, 0, *test::barrett());
  EXPECT_LT((back.wrist.translation() - s.state().wrist.translation()).norm(), 1e-6);
  EXPECT_THROW(doc.graspState(*entry, 5, *test::barrett()), std::out_of_range);
  doc.undoStack()->undo();
  EXPECT_TRUE(doc.map()->entries[*entry].grasps.empty()) << "authored through the undo stack";
  EXPECT_FALSE(doc.authorClosedGrasp(s, "Not A Label", &error).has_value());
  EXPECT_FALSE(error.isEmpty());
}

}  // namespace
}  // namespace semgrasp
