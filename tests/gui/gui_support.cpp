#include "tests/gui/gui_support.h"

#include <QTest>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/gui/main_window.h"
#include "app/session/grasp_session.h"
#include "app/session/plan_session.h"
#include "core/contact/pregrasp_spec.h"
#include "core/common/atomic_file.h"
#include "core/semantic/grasp_authoring.h"
#include "core/contact/grasp_placement.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "core/map/view_estimate.h"
#include "core/render/depth_frame.h"
#include "tests/support/test_support.h"

namespace semgrasp::test {

void showAtSize(QWidget& w, int width, int height) {
  w.resize(width, height);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
}

void showAtDefaultSize(QWidget& w) { showAtSize(w, 1600, 1000); }

MapBuildParams coarseMapParams(double stepDeg, int pixels) {
  MapBuildParams p;
  p.sphere.stepDeg = stepDeg;
  p.camera.width = p.camera.height = pixels;
  return p;
}

AffordanceMap coarseMugMapWithExemplar(double stepDeg, int pixels) {
  const ObjectModel mug = loadObject("ycb_025_mug", modelsDir());
  AffordanceMap map = buildMap(mug, coarseMapParams(stepDeg, pixels));
  app::GraspSession s(barrett());
  s.setObject(mug);
  HandState h = PregraspSpec::onViewSphere(*barrett(), {5, 270}, mug.mesh.bounds().center(), M_PI / 2, 0.25, Eigen::VectorXd::Zero(4)).moveIn(*s.world());
  s.setPregrasp(h);
  s.close();
  const AuthoredGrasp a = authorGrasp(map, *s.object(), *s.world(), s.outcome(), s.beforeClose(), "pour-water");
  EXPECT_TRUE(a.ok) << a.reason;
  return map;
}

std::string folderMugTarget(const std::string& dir) {
  const std::string folder = dir + "/my_mug";
  std::filesystem::create_directories(folder);
  const std::string bundled = modelsDir() + "/objects/mug_wide";
  std::filesystem::copy_file(bundled + "/mug_wide.obj", folder + "/mug_wide.obj");
  std::string json = readFileBytes(bundled + "/object.json");
  const std::string name = "\"name\": \"mug_wide\"";
  json.replace(json.find(name), name.size(), "\"name\": \"my_mug\"");
  writeFileAtomically(folder + "/object.json", json);
  return folder;
}

std::string bareMugScan(const std::string& dir) {
  const std::string path = dir + "/my_scan.obj";
  std::filesystem::copy_file(modelsDir() + "/objects/mug_wide/mug_wide.obj", path);
  return path;
}

std::string bareMugScanInMillimetres(const std::string& dir) {
  const std::string path = dir + "/my_scan_mm.obj";
  std::ifstream in(modelsDir() + "/objects/mug_wide/mug_wide.obj");
  std::ofstream out(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) {
      std::istringstream v(line.substr(2));
      double x = 0, y = 0, z = 0;
      v >> x >> y >> z;
      out << "v " << 1000.0 * x << ' ' << 1000.0 * y << ' ' << 1000.0 * z << '\n';
    } else {
      out << line << '\n';
    }
  }
  return path;
}

std::string lyingBoxObj(const std::string& dir) {
  const std::string path = dir + "/lying_box.obj";
  std::ofstream f(path);
  for (int i = 0; i < 8; ++i) f << "v " << (i & 1 ? 120 : 0) << ' ' << (i & 2 ? 40 : 0) << ' ' << (i & 4 ? 40 : 0) << '\n';
  const int q[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  for (const auto& v : q) f << "f " << v[0] << ' ' << v[1] << ' ' << v[2] << "\nf " << v[0] << ' ' << v[2] << ' ' << v[3] << '\n';
  return path;
}

std::string mugMapWithExemplar(app::MainWindow& w, const std::string& name, double stepDeg, int pixels) {
  const std::string path = tempDir("gui-plan-" + name) + "/mug.sgmap";
  saveMap(buildMap(loadObject("ycb_025_mug", modelsDir()), coarseMapParams(stepDeg, pixels)), path);
  EXPECT_TRUE(w.openMap(QString::fromStdString(path), true)) << w.lastError().toStdString();
  const GraspWorld world(barrett(), w.session()->object()->mesh, {true, 0.0});
  HandState s = PregraspSpec::onViewSphere(*barrett(), {5, 270}, w.session()->object()->mesh.bounds().center(), M_PI / 2, 0.25, Eigen::VectorXd::Zero(4)).moveIn(world);
  w.session()->setState(s);
  w.session()->close();
  EXPECT_TRUE(w.authorCurrentGrasp("pour-water")) << w.lastError().toStdString();
  QString why;
  EXPECT_TRUE(w.document()->save(&why)) << why.toStdString();
  return path;
}

std::string openMugMapToPlan(app::MainWindow& w, const std::string& name) {
  showAtDefaultSize(w);
  const std::string path = mugMapWithExemplar(w, name);
  w.planSession()->setPlannerParams(quickPlan());
  return path;
}

std::string savedMugMapWithExemplar(const std::string& name) {
  app::MainWindow source(barrett());
  return mugMapWithExemplar(source, name);
}

double changedFraction(const QImage& a, const QImage& b, int tol) {
  if (a.size() != b.size() || a.isNull()) return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  long changed = 0;
  for (int r = 0; r < x.height(); ++r)
    for (int c = 0; c < x.width(); ++c) {
      const QRgb p = x.pixel(c, r), q = y.pixel(c, r);
      changed += std::abs(qRed(p) - qRed(q)) > tol || std::abs(qGreen(p) - qGreen(q)) > tol || std::abs(qBlue(p) - qBlue(q)) > tol;
    }
  return static_cast<double>(changed) / (static_cast<double>(x.width()) * x.height());
}

double bluishFraction(const QImage& image) {
  const QImage x = image.convertToFormat(QImage::Format_RGB32);
  long blue = 0;
  for (int r = 0; r < x.height(); ++r)
    for (int c = 0; c < x.width(); ++c) {
      const QRgb p = x.pixel(c, r);
      blue += qBlue(p) > qRed(p) + 40 && qBlue(p) > qGreen(p) + 15;
    }
  return static_cast<double>(blue) / (static_cast<double>(x.width()) * x.height());
}

FrameSource shippedMugFrame() {
  const std::string dir = SEMGRASP_FRAMES_DIR;
  return {.depthPng = dir + "/mug_on_table.png",
          .cameraJson = dir + "/mug_on_table.json",
          .box = Eigen::AlignedBox3d(Eigen::Vector3d(-0.07, -0.08, 0.0), Eigen::Vector3d(0.07, 0.08, 0.15))};
}

FrameSource renderedMugFrame(const std::string& dir, const ViewDirection& from, const CameraParams& camera) {
  const ObjectModel mug = loadObject("mujoco_mug", modelsDir());
  auto renderer = makeDepthRenderer(RendererKind::Embree, mug.mesh);
  const DepthFrame frame = frameOfView(renderView(*renderer, mug.mesh, from, camera));
  const FrameSource s{.depthPng = dir + "/frame.png", .cameraJson = dir + "/frame.json"};
  writeDepthPng16(s.depthPng, frame.camera.width, frame.camera.height, frame.depthM, s.metresPerUnit);
  writeSensorCamera(s.cameraJson, frame.camera);
  return s;
}

std::string eightBitPng(const std::string& dir) {
  const std::string path = dir + "/eight_bit.png";
  RgbImage(640, 640, 90, 90, 90).savePng(path);
  return path;
}

std::string cameraWithoutFx(const std::string& dir) {
  std::string json = readFileBytes(shippedMugFrame().cameraJson);
  const std::string fx = "\"fx\"";
  json.replace(json.find(fx), fx.size(), "\"focal_x\"");  // the field is still there, under a name the format does not know
  const std::string path = dir + "/no_fx.json";
  writeFileAtomically(path, json);
  return path;
}

long orangePixels(const QImage& picture) {
  const QImage x = picture.convertToFormat(QImage::Format_RGB32);
  long n = 0;
  for (int r = 0; r < x.height(); ++r)
    for (int c = 0; c < x.width(); ++c) n += qRed(x.pixel(c, r)) != qBlue(x.pixel(c, r));
  return n;
}

std::string untimedRecord(const std::string& record) {
  nlohmann::json j = nlohmann::json::parse(record);
  j.erase("seconds");
  j.erase("seconds_detail");
  return j.dump();
}

PlannerParams quickPlan() {
  PlannerParams p;
  p.samples = 800;
  p.iterations = 800;
  p.robustCandidates = 2;
  return p;
}

PlannerParams withoutStepThree(PlannerParams p) {
  p.samples = 0;
  p.iterations = 1;
  p.chains = 1;
  return p;
}

SweepParams sideSearch() {
  SweepParams p;
  p.grid.latDeg = {15.0};
  p.grid.lonStepDeg = 90.0;
  p.grid.rollDeg = {90.0, 270.0};
  p.grid.spreadRad = {0.0};
  p.grid.flexRad = {0.0, 0.6};
  return p;
}

}  // namespace semgrasp::test
