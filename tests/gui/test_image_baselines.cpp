// The GUI's pictures against stored ones (tests/data/baselines/): the 3-D view of a grasp (mug,
// table, closed hand, part outlines, contacts) and the tactile panel's colours for that grasp.
// Metric: the fraction of pixels whose colour differs by more than 24 of 255 in any channel.
// The budget is derived from what the comparison must catch: a third of the smallest change made by
// removing one thing a person reads in these pictures (the part outlines, the contact markers, the
// tactile colours), so each removal fails it by at least twice; the Removing* tests show that.
// Measured when written (llvmpipe under Xvfb, Debian 12): without the part outlines 1.05 % of the
// pixels change, without the contacts 0.24 % (seen with the hand hidden: from the default camera
// the closed hand covers them), without the tactile colours 1.87 %; budget 0.075 %. The same
// llvmpipe renders the baselines bit for bit (0 % changed).
// Regenerate with SEMGRASP_UPDATE_BASELINES=1 after a deliberate change of the view.
#include <QTest>
#include <gtest/gtest.h>

#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/grasp_outcome.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"

namespace semgrasp {
namespace {

constexpr double kBudget = 0.00075;

struct Shown {
  ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  GraspOutcome grasp;
  Shown() {
    auto hand = test::barrett();
    HandState s = hand->stateFromDofs(wristOnViewSphere(*hand, mug.mesh.bounds().center(), {20, 180}, 0.25, M_PI / 2),
                                      Eigen::VectorXd::Zero(4));
    const GraspWorld world(hand, mug.mesh, {true, 0.0});
    approachToContact(world, s, 0.3, kContactGapM, nullptr);
    grasp = closeAndEvaluate(world, s);
  }
};

enum class Without { Nothing, Parts, Contacts };

// `hand` false: the same view with the hand hidden, where the contacts on the mug can be seen (from
// the default camera the closed hand covers them).
QImage sceneImage(const Shown& shown, Without without, bool hand = true) {
  widgets::SceneView view;
  view.resize(480, 360);
  view.show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setObject(shown.mug);  // with its part outlines
  view.setHand(test::barrett());
  view.setHandState(shown.grasp.grasp.state);
  view.setHandVisible(hand);
  if (without != Without::Contacts) view.setContacts(shown.grasp.grasp.contacts, 0.5);
  if (without == Without::Parts) view.setPartsVisible(false);
  return view.renderToImage().convertToFormat(QImage::Format_RGB32);
}

QImage tactileImage(const Shown& shown, bool coloured) {
  widgets::TactilePanel panel(test::barrett());
  panel.resize(360, 300);
  panel.show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.setReadings(coloured ? shown.grasp.tactile : std::vector<double>(shown.grasp.tactile.size(), 0.0));
  return panel.grab().toImage().convertToFormat(QImage::Format_RGB32);
}

// The stored picture `name` (written first when SEMGRASP_UPDATE_BASELINES=1); the new one goes to
// test-output/ for a person to compare.
QImage baseline(const std::string& name, const QImage& now) {
  const QString path = QString::fromStdString(test::dataDir() + "/baselines/" + name);
  now.save(QString::fromStdString(test::outputDir() + "/" + name));
  if (qEnvironmentVariableIntValue("SEMGRASP_UPDATE_BASELINES") == 1) {
    EXPECT_TRUE(now.save(path));
  }
  const QImage stored(path);
  EXPECT_FALSE(stored.isNull()) << "missing baseline " << path.toStdString();
  return stored;
}

TEST(ImageBaselines, TheGraspViewMatchesItsBaseline) {
  SEMGRASP_NEED_GL_PLATFORM();
  const Shown shown;
  ASSERT_GT(shown.grasp.grasp.contacts.size(), 3u);
  const QImage now = sceneImage(shown, Without::Nothing);
  EXPECT_LT(test::changedFraction(baseline("scene_mug_grasp.png", now), now), kBudget)
      << "compare test-output/scene_mug_grasp.png with the baseline";
}

TEST(ImageBaselines, TheContactsMatchTheirBaseline) {
  SEMGRASP_NEED_GL_PLATFORM();
  const Shown shown;
  const QImage now = sceneImage(shown, Without::Nothing, false);
  EXPECT_LT(test::changedFraction(baseline("contacts_mug_grasp.png", now), now), kBudget)
      << "compare test-output/contacts_mug_grasp.png with the baseline";
}

TEST(ImageBaselines, TheTactileColoursMatchTheirBaseline) {
  SEMGRASP_NEED_GL_PLATFORM();
  const Shown shown;
  const QImage now = tactileImage(shown, true);
  EXPECT_LT(test::changedFraction(baseline("tactile_mug_grasp.png", now), now), kBudget)
      << "compare test-output/tactile_mug_grasp.png with the baseline";
}

// The picture with one thing removed against the stored whole one: it must fail the budget, by twice.
void expectFails(const std::string& name, const QImage& without, const char* what) {
  const double f = test::changedFraction(QImage(QString::fromStdString(test::dataDir() + "/baselines/" + name)), without);
  std::printf("without the %s: %.3f %% of pixels changed\n", what, 100 * f);
  EXPECT_GT(f, 2 * kBudget) << what;
}

TEST(ImageBaselines, RemovingThePartOutlinesFailsTheBaseline) {
  SEMGRASP_NEED_GL_PLATFORM();
  expectFails("scene_mug_grasp.png", sceneImage(Shown(), Without::Parts), "part outlines");
}

TEST(ImageBaselines, RemovingTheContactsFailsTheBaseline) {
  SEMGRASP_NEED_GL_PLATFORM();
  expectFails("contacts_mug_grasp.png", sceneImage(Shown(), Without::Contacts, false), "contacts");
}

TEST(ImageBaselines, RemovingTheTactileColoursFailsTheBaseline) {
  SEMGRASP_NEED_GL_PLATFORM();
  expectFails("tactile_mug_grasp.png", tactileImage(Shown(), false), "tactile colours");
}

}  // namespace
}  // namespace semgrasp
