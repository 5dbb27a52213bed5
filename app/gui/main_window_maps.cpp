// The main window's map building: the document builds a map of the session object in the
// background (progress and Cancel in the status bar; the window stays usable); and saving a map
// under a new name.
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "core/map/map_io.h"
#include "widgets/view_detail.h"

namespace semgrasp::app {

void MainWindow::startMapBuild(const MapBuildParams& params) {
  if (!doc_->startBuild(session_->sharedObject(), params, &lastError_)) return;
  mapProgress_->setValue(0);
  mapProgress_->show();
  mapCancel_->show();
  mapCancel_->setEnabled(true);
  statusBar()->showMessage(QString("building a map of %1…").arg(QString::fromStdString(session_->object()->info.name)));
}

void MainWindow::mapBuilt() {
  mapProgress_->hide();
  mapCancel_->hide();
  if (!doc_->adoptBuilt({session_->sharedObject(), session_->world()}, &lastError_)) {
    statusBar()->showMessage(lastError_);
    return;
  }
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
  if (doc_->modified() &&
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

void MainWindow::chooseSaveMapAs() {
  if (!doc_->map()) return;
  const QString suggested =
      doc_->path().isEmpty() ? dialogDir() + "/" + QString::fromStdString(doc_->map()->meta.objectName) + ".sgmap" : doc_->path();
  const QString file = QFileDialog::getSaveFileName(this, "Save the map as", suggested, "SemGrasp maps (*.sgmap)");
  if (file.isEmpty()) return;
  noteDialogFile(file);
  if (doc_->saveAs(file, &lastError_)) noteRecent(file);
  else QMessageBox::warning(this, "Save map", lastError_);
}

}  // namespace semgrasp::app
