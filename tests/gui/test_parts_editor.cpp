// PartsEditor on any platform (no GL): parts shown in millimetres, edits in the table become
// boxes in metres, bad edits (not a number, min above max, a repeated name) are refused with a
// message and change nothing, add and remove, and bundled objects' parts are read-only.
#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>

#include "widgets/parts_editor.h"

namespace semgrasp::widgets {
namespace {

PartRegion box(const std::string& name, Eigen::Vector3d lo, Eigen::Vector3d hi) { return {name, Eigen::AlignedBox3d(lo, hi)}; }

TEST(PartsEditor, EditsBecomeBoxesInMetres) {
  PartsEditor editor;
  editor.setParts({box("opening", {-0.04, -0.04, 0.10}, {0.04, 0.04, 0.13})}, true);
  ASSERT_EQ(editor.table()->rowCount(), 1);
  EXPECT_EQ(editor.table()->item(0, 0)->text(), "opening");
  EXPECT_EQ(editor.table()->item(0, 6)->text(), "130.0") << "max z in mm";
  std::vector<PartRegion> seen;
  QObject::connect(&editor, &PartsEditor::partsChanged, [&](const std::vector<PartRegion>& p) { seen = p; });
  QSignalSpy spy(&editor, &PartsEditor::partsChanged);
  editor.table()->item(0, 3)->setText("95");  // min z, as a person types it
  ASSERT_EQ(spy.count(), 1);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_DOUBLE_EQ(seen[0].box.min().z(), 0.095);
  EXPECT_DOUBLE_EQ(seen[0].box.max().z(), 0.13);
  editor.table()->item(0, 0)->setText("grip");
  EXPECT_EQ(spy.count(), 2);
  EXPECT_EQ(editor.parts()[0].name, "grip");
}

TEST(PartsEditor, BadEditsAreRefusedAndChangeNothing) {
  PartsEditor editor;
  editor.setParts({box("grip", {0, 0, 0}, {0.02, 0.02, 0.05}), box("body", {0, 0, 0.05}, {0.03, 0.03, 0.1})}, true);
  QSignalSpy spy(&editor, &PartsEditor::partsChanged);
  editor.table()->item(0, 1)->setText("30");  // min x 30 mm above max x 20 mm
  EXPECT_EQ(spy.count(), 0);
  EXPECT_TRUE(editor.message().contains("min must be below")) << editor.message().toStdString();
  EXPECT_EQ(editor.table()->item(0, 1)->text(), "0.0") << "the table shows what is kept";
  EXPECT_DOUBLE_EQ(editor.parts()[0].box.min().x(), 0.0);
  editor.table()->item(0, 2)->setText("ten");
  EXPECT_EQ(spy.count(), 0);
  EXPECT_TRUE(editor.message().contains("not a number")) << editor.message().toStdString();
  editor.table()->item(1, 0)->setText("grip");
  EXPECT_EQ(spy.count(), 0);
  EXPECT_TRUE(editor.message().contains("already a part named grip")) << editor.message().toStdString();
  EXPECT_EQ(editor.parts()[1].name, "body");
  editor.table()->item(1, 0)->setText("   ");
  EXPECT_EQ(spy.count(), 0);
  EXPECT_TRUE(editor.message().contains("needs a name"));
}

TEST(PartsEditor, AddRemoveAndReadOnly) {
  PartsEditor editor;
  editor.setParts({}, true);
  editor.setNewPartBox(Eigen::AlignedBox3d(Eigen::Vector3d(-0.01, -0.01, 0), Eigen::Vector3d(0.01, 0.01, 0.1)));
  QSignalSpy spy(&editor, &PartsEditor::partsChanged);
  editor.addButton()->click();
  ASSERT_EQ(editor.parts().size(), 1u);
  EXPECT_EQ(editor.parts()[0].name, "part1");
  EXPECT_DOUBLE_EQ(editor.parts()[0].box.max().z(), 0.1) << "around the object at first";
  EXPECT_FALSE(editor.removeButton()->isEnabled()) << "nothing selected";
  editor.table()->selectRow(0);
  EXPECT_TRUE(editor.removeButton()->isEnabled());
  editor.removeButton()->click();
  EXPECT_TRUE(editor.parts().empty());
  EXPECT_EQ(spy.count(), 2);
  editor.setParts({box("grip", {0, 0, 0}, {0.02, 0.02, 0.05})}, false);
  EXPECT_FALSE(editor.addButton()->isEnabled());
  EXPECT_FALSE(editor.table()->item(0, 1)->flags() & Qt::ItemIsEditable);
  editor.addPart("x", Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()));
  EXPECT_EQ(editor.parts().size(), 1u) << "read-only: nothing added";
  EXPECT_EQ(spy.count(), 2) << "setParts never emits";
}

}  // namespace
}  // namespace semgrasp::widgets
