// The map document's autosave without a window: written a few seconds after an edit, beside the
// file and atomically, and every failure said by autosaveFailed, whether the timer or a caller
// asked for it (the window only shows that signal in its status bar).
#include <QFileInfo>
#include <algorithm>
#include <QSignalSpy>
#include <filesystem>
#include <gtest/gtest.h>

#include "app/session/map_document.h"
#include "core/map/map_io.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

size_t firstEntryWithGrasps(const AffordanceMap& map) {
  size_t e = 0;
  while (map.entries.at(e).grasps.empty()) ++e;
  return e;
}

// Nothing but the map and its autosave in `dir`: the atomic writer leaves no temporary behind.
std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& f : std::filesystem::directory_iterator(dir)) names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(MapDocumentAutosave, AnEditIsAutosavedAFewSecondsLater) {
  const std::string dir = test::tempDir("map-document-autosave");
  const QString path = QString::fromStdString(dir + "/mug.sgmap");
  std::filesystem::copy_file(test::dataDir() + "/v1/mug_v1.sgmap", path.toStdString());
  app::MapDocument doc;
  doc.open(loadMap(path.toStdString()), path, false);
  const size_t entry = firstEntryWithGrasps(*doc.map());
  QSignalSpy failed(&doc, &app::MapDocument::autosaveFailed);
  doc.renameGrasp(entry, 0, "pour-tea");
  const QString autosave = app::MapDocument::autosavePath(path);
  EXPECT_FALSE(QFileInfo::exists(autosave)) << "not at once: a few seconds after the edit";
  // The timer's 3 s, and room for a loaded machine.
  for (int i = 0; i < 100 && !QFileInfo::exists(autosave); ++i) failed.wait(100);
  ASSERT_TRUE(QFileInfo::exists(autosave));
  EXPECT_EQ(failed.count(), 0);
  EXPECT_EQ(loadMap(autosave.toStdString()).entries[entry].grasps[0].label, "pour-tea");
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"mug.sgmap", "mug.sgmap.autosave"}));
}

TEST(MapDocumentAutosave, AFailureIsSaidWhoeverAskedForIt) {
  const std::string dir = test::tempDir("map-document-autosave-fails");
  const QString path = QString::fromStdString(dir + "/gone/mug.sgmap");
  app::MapDocument doc;
  doc.open(loadMap(test::dataDir() + "/v1/mug_v1.sgmap"), path, false);  // its folder is not there
  QSignalSpy failed(&doc, &app::MapDocument::autosaveFailed);
  doc.renameGrasp(firstEntryWithGrasps(*doc.map()), 0, "pour-tea");
  QString why;
  EXPECT_FALSE(doc.writeAutosave(&why));
  EXPECT_FALSE(why.isEmpty());
  ASSERT_EQ(failed.count(), 1) << "asked for now";
  EXPECT_EQ(failed.at(0).at(0).toString(), why);
  ASSERT_TRUE(failed.wait(10000)) << "and again by the timer a few seconds after the edit";
  EXPECT_EQ(failed.count(), 2);
  EXPECT_TRUE(doc.modified()) << "the edit is kept";
}

}  // namespace
}  // namespace semgrasp
