// The map document on its own, without a window: open, edit through the undo stack, the modified
// state, the autosave beside the file, save and save-as (tests/data/v1's map as the file).
#include <QFileInfo>
#include <QSignalSpy>
#include <QUndoStack>
#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>

#include "app/session/map_document.h"
#include "core/common/error.h"
#include "core/map/map_io.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

TEST(MapDocument, EditsUndoAutosaveAndSaveWithoutAWindow) {
  const std::string dir = test::tempDir("map-document");
  const QString path = QString::fromStdString(dir + "/mug.sgmap");
  std::filesystem::copy_file(test::dataDir() + "/v1/mug_v1.sgmap", path.toStdString());
  app::MapDocument doc;
  QSignalSpy changed(&doc, &app::MapDocument::changed);
  EXPECT_FALSE(doc.modified()) << "no map, nothing to lose";
  doc.open(loadMap(path.toStdString()), path, false);
  EXPECT_EQ(changed.count(), 1);
  EXPECT_FALSE(doc.modified());
  size_t entry = 0;
  while (doc.map()->entries[entry].grasps.empty()) ++entry;
  const GraspRecord original = doc.map()->entries[entry].grasps[0];

  doc.renameGrasp(entry, 0, "pour-tea");
  EXPECT_TRUE(doc.modified());
  EXPECT_EQ(doc.map()->entries[entry].grasps[0].label, "pour-tea");
  QString why;
  ASSERT_TRUE(doc.writeAutosave(&why)) << why.toStdString();
  EXPECT_TRUE(QFileInfo::exists(app::MapDocument::autosavePath(path)));
  EXPECT_EQ(loadMap(app::MapDocument::autosavePath(path).toStdString()).entries[entry].grasps[0].label, "pour-tea");
  EXPECT_EQ(loadMap(path.toStdString()).entries[entry].grasps[0].label, original.label) << "the file itself is untouched";

  doc.undoStack()->undo();
  EXPECT_FALSE(doc.modified());
  EXPECT_EQ(writeGraspRecord(doc.map()->entries[entry].grasps[0]), writeGraspRecord(original)) << "undo restores the record";
  doc.undoStack()->redo();
  doc.deleteGrasp(entry, 0);
  EXPECT_TRUE(doc.map()->entries[entry].grasps.empty());
  EXPECT_EQ(changed.count(), 5);  // open, rename, undo, redo, delete

  ASSERT_TRUE(doc.save(&why)) << why.toStdString();
  EXPECT_FALSE(doc.modified());
  EXPECT_FALSE(QFileInfo::exists(app::MapDocument::autosavePath(path))) << "a save removes the autosave";
  EXPECT_TRUE(loadMap(path.toStdString()).entries[entry].grasps.empty());

  const QString other = QString::fromStdString(dir + "/copy.sgmap");
  doc.undoStack()->undo();
  ASSERT_TRUE(doc.saveAs(other, &why)) << why.toStdString();
  EXPECT_EQ(doc.path(), other);
  EXPECT_EQ(loadMap(other.toStdString()).entries[entry].grasps.size(), 1u);

  // A path that cannot be written: refused with the reason, nothing else changes.
  doc.renameGrasp(entry, 0, "again");
  EXPECT_FALSE(doc.saveAs(QString::fromStdString(dir + "/no/such/dir/x.sgmap"), &why));
  EXPECT_FALSE(why.isEmpty());
  EXPECT_EQ(doc.path(), other);
  EXPECT_TRUE(doc.modified());
}

TEST(MapDocument, ANewMapIsModifiedAndHasNoAutosave) {
  app::MapDocument doc;
  doc.adopt(loadMap(test::dataDir() + "/v1/mug_v1.sgmap"));
  EXPECT_TRUE(doc.modified()) << "nothing on disk yet";
  EXPECT_TRUE(doc.path().isEmpty());
  QString why;
  EXPECT_FALSE(doc.save(&why));
  EXPECT_NE(why.toStdString().find("Save map as"), std::string::npos) << why.toStdString();
  EXPECT_TRUE(doc.writeAutosave(&why)) << "no file to sit beside: nothing written, nothing failed";
}

TEST(MapDocument, OwnsItsSourceObjectAndWorld) {
  app::MapDocument doc;
  EXPECT_EQ(doc.source(), nullptr);
  auto mug = std::make_shared<const ObjectModel>(loadObject("ycb_025_mug", test::modelsDir()));
  auto world = std::make_shared<const GraspWorld>(test::barrett(), mug->mesh, WorldOptions{true, 0.0});
  doc.open(loadMap(test::dataDir() + "/v1/mug_v1.sgmap"), "mug.sgmap", false, {mug, world});
  EXPECT_EQ(doc.source(), mug);
  EXPECT_EQ(doc.sourceWorld(), world);
  // New part regions: a new object of the same mesh, the world kept, the caller's copy untouched.
  doc.setSourceParts({PartRegion{"opening", Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones() * 0.01)}});
  ASSERT_EQ(doc.source()->info.parts.size(), 1u);
  EXPECT_EQ(doc.source()->contentHash(), mug->contentHash());
  EXPECT_EQ(doc.sourceWorld(), world);
  EXPECT_NE(mug->info.parts.size(), 1u);
  doc.adopt(loadMap(test::dataDir() + "/v1/mug_v1.sgmap"));
  EXPECT_EQ(doc.source(), nullptr) << "another map, another source";
}

// The app shows a grasp of the map with its joints taken by name, whatever order its record lists
// them in; one it lacks is named, with the map.
TEST(MapDocument, AGraspsHandTakesItsJointsByName) {
  const std::string dir = test::tempDir("map-document-joints");
  const HandModel& hand = *test::barrett();
  AffordanceMap map = loadMap(test::dataDir() + "/v1/42e0a78/mug_sg.sgmap");
  size_t entry = 0;
  while (map.entries[entry].grasps.empty()) ++entry;
  GraspRecord& g = map.entries[entry].grasps[0];
  const HandState asAuthored = hand.stateFromJoints(g.wrist.isometry(), g.joints);  // written in the hand's order
  std::reverse(g.jointNames.begin(), g.jointNames.end());
  std::reverse(g.joints.begin(), g.joints.end());
  const std::string backwards = dir + "/backwards.sgmap";
  saveMap(map, backwards);
  app::MapDocument doc;
  doc.open(loadMap(backwards), QString::fromStdString(backwards), false);
  EXPECT_EQ(doc.graspState(entry, 0, hand).joints, asAuthored.joints);
  g.jointNames.pop_back();
  g.joints.pop_back();
  const std::string shorter = dir + "/shorter.sgmap";
  saveMap(map, shorter);
  doc.open(loadMap(shorter), QString::fromStdString(shorter), false);
  try {
    doc.graspState(entry, 0, hand);
    ADD_FAILURE() << "a grasp without bh_j11_joint was shown";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(shorter), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no value for joint bh_j11_joint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace semgrasp
