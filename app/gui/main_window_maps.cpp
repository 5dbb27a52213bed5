// The main window's map building: a map of the session object in the background (progress and
// Cancel in the status bar; the window stays usable), and saving a map under a new name.
#include <QComboBox>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <cmath>

#include "app/gui/main_window.h"
#include "app/session/worker_job.h"
#include "core/planning/plan_report.h"
#include "core/map/map_io.h"
#include "core/semantic/semantic_grasp.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/view_detail.h"

namespace semgrasp::app {

bool MainWindow::buildingMap() const { return mapJob_ != nullptr; }

void MainWindow::startMapBuild(const MapBuildParams& params) {
  if (mapJob_) return;
  if (!session_->object()) {
    lastError_ = "open an object first";
    return;
  }
  auto object = std::make_shared<const ObjectModel>(*session_->object());
  // Wake-ups queued to the window's thread: the bar moves and the result is taken there.
  mapJob_ = std::make_unique<WorkerJob<AffordanceMap>>(
      [object, params](const Progress& progress) { return buildMap(*object, params, progress); },
      [this] { QMetaObject::invokeMethod(this, [this] { finishMapBuild(); }, Qt::QueuedConnection); },
      [this] {
        QMetaObject::invokeMethod(this, [this] {
          if (mapJob_) mapProgress_->setValue(static_cast<int>(std::lround(1000.0 * mapJob_->fraction())));
        }, Qt::QueuedConnection);
      });
  mapProgress_->setValue(0);
  mapProgress_->show();
  mapCancel_->show();
  mapCancel_->setEnabled(true);
  statusBar()->showMessage(QString("building a map of %1…").arg(QString::fromStdString(object->info.name)));
}

void MainWindow::cancelMapBuild() {
  if (!mapJob_) return;
  mapJob_->cancel();
  mapCancel_->setEnabled(false);  // the worker stops at its next view
}

bool MainWindow::waitForMapBuild(int timeoutMs) {
  if (!mapJob_) return true;
  QEventLoop loop;
  connect(this, &MainWindow::mapBuildEnded, &loop, &QEventLoop::quit);
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  loop.exec();
  return mapJob_ == nullptr;
}

void MainWindow::finishMapBuild() {
  if (!mapJob_ || !mapJob_->finished()) return;  // a wake-up of a job already taken
  std::unique_ptr<WorkerJob<AffordanceMap>> job = std::move(mapJob_);
  // Whatever follows, the build has ended (a waiting script or test goes on once this returns).
  const struct Ended {
    MainWindow* w;
    ~Ended() { emit w->mapBuildEnded(); }
  } ended{this};
  mapProgress_->hide();
  mapCancel_->hide();
  if (!job->result()) {
    lastError_ = QString::fromStdString(job->error());
    statusBar()->showMessage(job->cancelled() ? QString("map building cancelled") : "map building failed: " + lastError_);
    return;
  }
  // The object may have changed meanwhile: the map belongs to the one it was built on.
  AffordanceMap& built = *job->result();
  if (!session_->object() || session_->object()->mesh.contentHash() != built.meta.objectHash) {
    lastError_ = QString("the map of %1 was built, but the session moved to another object; it was not kept")
                     .arg(QString::fromStdString(built.meta.objectName));
    statusBar()->showMessage(lastError_);
    return;
  }
  doc_->adopt(std::move(built), {std::make_shared<const ObjectModel>(*session_->object()), session_->world()});  // nothing on disk yet
  detail_->setSource(doc_->map(), doc_->source());
  updateCompare();
  statusBar()->showMessage(QString("map of %1: %2 views in %3 s (File > Save map as to keep it)")
                               .arg(QString::fromStdString(doc_->map()->meta.objectName))
                               .arg(doc_->map()->entries.size())
                               .arg(doc_->map()->meta.buildSeconds, 0, 'f', 1));
}

void MainWindow::chooseMapBuild() {
  if (!session_->object()) {
    QMessageBox::information(this, "Build a map", "Open an object first (File > Open object).");
    return;
  }
  if (mapModified() &&
      QMessageBox::question(this, "Build a map", "The current map has unsaved changes. Build a new one and discard them?") !=
          QMessageBox::Yes)
    return;
  QDialog dialog(this);
  dialog.setWindowTitle("Build a map of " + QString::fromStdString(session_->object()->info.name));
  auto* form = new QFormLayout(&dialog);
  auto* step = new QDoubleSpinBox(&dialog);
  step->setObjectName("mapStep");
  step->setRange(1.0, 30.0);
  step->setDecimals(1);
  step->setSuffix("°");
  step->setValue(MapBuildParams{}.sphere.stepDeg);
  auto* renderer = new QComboBox(&dialog);
  renderer->addItems({"embree", "osmesa"});
  auto* views = new QLabel(&dialog);
  auto count = [&] {
    ViewSphereParams sp;
    sp.stepDeg = step->value();
    views->setText(QString("%1 views").arg(sampleViewSphere(sp).size()));
  };
  connect(step, &QDoubleSpinBox::valueChanged, &dialog, count);
  count();
  form->addRow("View-sphere step", step);
  form->addRow("", views);
  form->addRow("Depth renderer", renderer);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  MapBuildParams p;
  p.sphere.stepDeg = step->value();
  p.renderer = parseRendererKind(renderer->currentText().toStdString());
  startMapBuild(p);
}

bool MainWindow::saveMapAs(const QString& path) { return doc_->saveAs(path, &lastError_); }

void MainWindow::chooseSaveMapAs() {
  if (!doc_->map()) return;
  const QString suggested =
      doc_->path().isEmpty() ? dialogDir() + "/" + QString::fromStdString(doc_->map()->meta.objectName) + ".sgmap" : doc_->path();
  const QString file = QFileDialog::getSaveFileName(this, "Save the map as", suggested, "SemGrasp maps (*.sgmap)");
  if (file.isEmpty()) return;
  noteDialogFile(file);
  if (saveMapAs(file)) noteRecent(file);
  else QMessageBox::warning(this, "Save map", lastError_);
}

}  // namespace semgrasp::app
