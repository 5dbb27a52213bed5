// TactilePanel on the offscreen platform: the Barrett's 96 cells laid out from the hand model,
// readings shown in colour, and the hovered cell named.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QImage>
#include <QMouseEvent>
#include <algorithm>
#include <cmath>

#include "core/hand/hand_model.h"
#include "tests/support/test_support.h"
#include "widgets/tactile_panel.h"

namespace semgrasp::widgets {
namespace {

// Counts qWarning calls, to check that refused input is reported.
int gWarnings = 0;
void countWarnings(QtMsgType type, const QMessageLogContext&, const QString&) {
  if (type == QtWarningMsg) ++gWarnings;
}

using test::barrett;

TEST(TactilePanel, LaysOutEveryCellInsideWithoutOverlap) {
  TactilePanel panel(barrett());
  panel.resize(600, 240);
  const auto& cells = barrett()->tactileCells();
  ASSERT_EQ(cells.size(), 96u);
  for (int i = 0; i < 96; ++i) {
    const QRectF r = panel.cellRect(i);
    ASSERT_FALSE(r.isEmpty()) << i;
    EXPECT_TRUE(QRectF(panel.rect()).contains(r)) << "cell " << i << " leaves the widget";
    for (int j = 0; j < i; ++j)
      EXPECT_FALSE(r.intersects(panel.cellRect(j))) << i << " overlaps " << j;
    // One scale (pixels per metre of cell) for every pad. Palm cells, 11 mm apart, are drawn at the
    // full fill; fingertip cells may be drawn smaller where the model's cells crowd (the rounded
    // tip) but never larger, nor collapsed to slivers. 1e-9: rounding only.
    const double palmScale = panel.cellRect(0).width() / cells[0].width;
    const double su = r.width() / cells[i].width, sv = r.height() / cells[i].height;
    if (cells[i].pad == 0) {
      EXPECT_NEAR(su, palmScale, 1e-9 * palmScale) << i;
      EXPECT_NEAR(sv, palmScale, 1e-9 * palmScale) << i;
    }
    EXPECT_LE(su, palmScale * (1 + 1e-9)) << i;
    EXPECT_LE(sv, palmScale * (1 + 1e-9)) << i;
    EXPECT_GT(std::min(su, sv), 0.25 * palmScale) << i;
  }
  // Pads side by side, left to right; the palm grid is wide, each fingertip grid tall.
  auto bounds = [&](const TactilePad& pad) {
    QRectF b;
    for (int i = pad.firstCell; i < pad.firstCell + pad.cellCount; ++i)
      b = b.united(panel.cellRect(i));
    return b;
  };
  const auto& pads = barrett()->tactilePads();
  ASSERT_EQ(pads.size(), 4u);
  for (size_t p = 0; p + 1 < pads.size(); ++p)
    EXPECT_LT(bounds(pads[p]).right(), bounds(pads[p + 1]).left());
  EXPECT_GT(bounds(pads[0]).width(), bounds(pads[0]).height());
  for (size_t p = 1; p < pads.size(); ++p)
    EXPECT_GT(bounds(pads[p]).height(), 2 * bounds(pads[p]).width());
}

TEST(TactilePanel, CountsLocatesAndNamesActiveCells) {
  TactilePanel panel(barrett());
  panel.resize(600, 240);
  std::vector<double> r(96, 0.0);
  r[3] = 0.5;    // palm cell 3
  r[30] = 2.0;   // finger1_tip cell 6
  r[55] = 1.23;  // finger2_tip cell 7
  panel.setReadings(r);
  EXPECT_EQ(panel.activeCells(), 3);
  EXPECT_DOUBLE_EQ(panel.reading(55), 1.23);
  for (int i = 0; i < 96; ++i) EXPECT_EQ(panel.cellAt(panel.cellRect(i).center()), i);
  EXPECT_EQ(panel.cellAt(QPointF(1, 1)), -1);
  EXPECT_EQ(panel.cellText(55), "finger2_tip cell 7: 1.23 N");
  EXPECT_EQ(panel.cellText(3), "palm cell 3: 0.50 N");
  EXPECT_EQ(panel.cellText(30), "finger1_tip cell 6: 2.00 N");
  EXPECT_EQ(panel.cellText(80), "finger3_tip cell 8: 0.00 N");
}

TEST(TactilePanel, RefusesWrongSizeOrNonFiniteReadings) {
  TactilePanel panel(barrett());
  std::vector<double> r(96, 0.0);
  r[10] = 1.0;
  panel.setReadings(r);
  gWarnings = 0;
  const QtMessageHandler previous = qInstallMessageHandler(countWarnings);
  panel.setReadings(std::vector<double>(95, 3.0));
  std::vector<double> bad(96, 3.0);
  bad[40] = std::nan("");
  panel.setReadings(bad);
  qInstallMessageHandler(previous);
  EXPECT_EQ(gWarnings, 2);
  EXPECT_EQ(panel.readings(), r);
  EXPECT_EQ(panel.activeCells(), 1);
}

TEST(TactilePanel, DrawsForceAsYellowToRed) {
  TactilePanel panel(barrett());
  panel.resize(600, 240);
  std::vector<double> r(96, 0.0);
  r[55] = 5.0;  // full scale: red
  r[20] = 2.5;  // half scale: orange
  panel.setReadings(r);
  auto colourAt = [&](int cell) {
    return panel.grab().toImage().pixelColor(panel.cellRect(cell).center().toPoint());
  };
  const QColor full = colourAt(55), half = colourAt(20), idle = colourAt(56);
  EXPECT_NE(full, idle);
  // The ramp runs (255, 255, 0) to (255, 0, 0); +-2 allows for rounding of 255 * t.
  EXPECT_EQ(full, QColor(255, 0, 0));
  EXPECT_EQ(half.red(), 255);
  EXPECT_NEAR(half.green(), 128, 2);
  EXPECT_EQ(half.blue(), 0);
  EXPECT_EQ(idle.red(), idle.green());  // grey
  EXPECT_EQ(idle.green(), idle.blue());
  EXPECT_GT(idle.red(), 150);  // light
  panel.setFullScale(2.5);     // now 2.5 N saturates too
  EXPECT_EQ(colourAt(20), QColor(255, 0, 0));
}

TEST(TactilePanel, HoverNamesTheCellInTheStatusLine) {
  TactilePanel panel(barrett());
  panel.resize(600, 240);
  std::vector<double> r(96, 0.0);
  r[55] = 1.23;
  panel.setReadings(r);
  EXPECT_EQ(panel.statusText(), "1 of 96 cells active, peak 1.23 N, total 1.23 N");
  const QPointF at = panel.cellRect(55).center();
  QMouseEvent move(QEvent::MouseMove, at, panel.mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QCoreApplication::sendEvent(&panel, &move);
  EXPECT_EQ(panel.hoveredCell(), 55);
  EXPECT_EQ(panel.statusText(), "finger2_tip cell 7: 1.23 N");
  QEvent leave(QEvent::Leave);
  QCoreApplication::sendEvent(&panel, &leave);
  EXPECT_EQ(panel.hoveredCell(), -1);
}

}  // namespace
}  // namespace semgrasp::widgets
