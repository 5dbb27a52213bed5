#include "tests/gui/gui_support.h"

#include <cmath>
#include <cstdlib>

#include "app/gui/main_window.h"
#include "core/contact/grasp_placement.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "tests/support/test_support.h"

namespace semgrasp::test {

std::string mugMapWithExemplar(app::MainWindow& w, const std::string& name, double stepDeg, int pixels) {
  MapBuildParams p;
  p.sphere.stepDeg = stepDeg;
  p.camera.width = p.camera.height = pixels;
  const std::string path = tempDir("gui-plan-" + name) + "/mug.sgmap";
  saveMap(buildMap(loadObject("ycb_025_mug", modelsDir()), p), path);
  EXPECT_TRUE(w.openMap(QString::fromStdString(path), true)) << w.lastError().toStdString();
  const GraspWorld world(barrett(), w.object()->mesh, {true, 0.0});
  HandState s = barrett()->stateFromDofs(
      wristOnViewSphere(*barrett(), w.object()->mesh.bounds().center(), {5, 270}, 0.25, M_PI / 2), Eigen::VectorXd::Zero(4));
  approachToContact(world, s, 0.3, 0.5e-3, nullptr);
  w.setHandState(s);
  w.closeHand();
  EXPECT_TRUE(w.authorCurrentGrasp("pour-water")) << w.lastError().toStdString();
  EXPECT_TRUE(w.saveMapFile());
  return path;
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

}  // namespace semgrasp::test
