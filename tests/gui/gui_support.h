#pragma once
// Helpers for the GUI tests: the platform check for tests with a 3-D view, and image measures.
#include <QGuiApplication>
#include <QImage>
#include <QWidget>
#include <gtest/gtest.h>

#include <string>

#include "core/map/affordance_map.h"
#include "core/map/frame_source.h"
#include "core/map/map_builder.h"
#include "core/planning/grasp_sweep.h"
#include "core/planning/semantic_planner.h"

namespace semgrasp::app {
class MainWindow;
}

// QOpenGLWidget needs a real GL platform; under Qt's offscreen platform it would crash.
#define SEMGRASP_NEED_GL_PLATFORM()                                                                          \
  do {                                                                                                       \
    if (QGuiApplication::platformName() != "xcb")                                                           \
      FAIL() << "this test draws a 3-D view and needs an X display: run it under xvfb-run (the platform is " \
             << QGuiApplication::platformName().toStdString() << ")";                                       \
  } while (false)

namespace semgrasp::test {

// `w` at `width` x `height`, shown and exposed (call inside ASSERT_NO_FATAL_FAILURE).
void showAtSize(QWidget& w, int width, int height);
// The same at the app's default 1600 x 1000.
void showAtDefaultSize(QWidget& w);

// Fraction of pixels whose colour differs by more than `tol` (0-255, any channel) between two
// images of the same size (1 if the sizes differ).
double changedFraction(const QImage& a, const QImage& b, int tol = 24);

// A map of the source mug (coarse by default, fast to build) holding the bundled pour-water
// exemplar (approach 5, 270, roll 90), authored in the window and saved; returns its path.
std::string mugMapWithExemplar(app::MainWindow& w, const std::string& name, double stepDeg = 10.0, int pixels = 64);
// The set-up of a test that plans in the window: `w` shown at its default size, that map opened
// in it, and the planner on quickPlan()'s budget. Returns the map's path.
std::string openMugMapToPlan(app::MainWindow& w, const std::string& name);
// The same map made in a window of its own that is closed again, for tests that start the app
// from a command line on it. Returns its path.
std::string savedMugMapWithExemplar(const std::string& name);

// Map-building parameters for a coarse, fast map: a sphere at `stepDeg`, views of `pixels` square.
MapBuildParams coarseMapParams(double stepDeg, int pixels);

// The same source map built without a window: the pour-water exemplar closed by a GraspSession
// and authored into it (for the windowless sessions' tests).
AffordanceMap coarseMugMapWithExemplar(double stepDeg = 10.0, int pixels = 64);

// Targets a person brings, made from the bundled mug_wide: an object folder dir/my_mug (its
// object.json renamed my_mug, so no bundled name finds it) and a bare mesh dir/my_scan.obj (no
// class, no parts). Each returns its path.
std::string folderMugTarget(const std::string& dir);
std::string bareMugScan(const std::string& dir);
// The same scan in millimetres, as scanners often write it: dir/my_scan_mm.obj.
std::string bareMugScanInMillimetres(const std::string& dir);

// Writes dir/lying_box.obj: a 120 x 40 x 40 mm box along x, a "mug" drawn on its side in mm.
std::string lyingBoxObj(const std::string& dir);

// The frame shipped with the repo (resources/frames/mug_on_table: the MuJoCo mug turned 90° beside
// a box on a table, about 1 m away, with a Kinect's noise) cut by the README's box around the mug.
FrameSource shippedMugFrame();
// The MuJoCo mug as it stands (yaw 0) rendered at `camera` from `from`, written as a sensor's
// frame: dir/frame.png and dir/frame.json. Returns the frame with no cut.
FrameSource renderedMugFrame(const std::string& dir, const ViewDirection& from, const CameraParams& camera);
// Files that are not what a frame needs: an 8-bit colour PNG (dir/eight_bit.png) and a copy of
// the shipped camera file without "fx" (dir/no_fx.json). Each returns its path.
std::string eightBitPng(const std::string& dir);
std::string cameraWithoutFx(const std::string& dir);
// Pixels of a framePicture in the kept pixels' orange (red unlike blue; grey and black have them equal).
long orangePixels(const QImage& picture);

// Fraction of pixels that are the hand's blue (b well above r and g).
double bluishFraction(const QImage& image);

// A stored grasp record (DbGrasp::grasp) without the keys that time its closing ("seconds",
// "seconds_detail"): the rest is the same, digit for digit, for the same grasp closed again.
std::string untimedRecord(const std::string& record);

// A smaller planner budget than Table 1's, enough for stable pour-water grasps on the mugs: the
// GUI tests are about the app and its sessions, not the planner's reach.
PlannerParams quickPlan();
// `p` with step 3 kept to nothing (no samples, one annealing step in one chain): no hand closes,
// for tests of step 2 or of a plan that finds nothing.
PlannerParams withoutStepThree(PlannerParams p = {});
// A search of a few side approaches (lat 15°, every 90° of longitude, rolls 90 and 270°, flex 0
// and 0.6): small enough for a test, and it finds fitting pour-water grasps on the mugs.
SweepParams sideSearch();

}  // namespace semgrasp::test
