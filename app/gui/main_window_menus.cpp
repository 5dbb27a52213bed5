// The main window's menus (File, Map, Edit, View) and the file choosers behind them.
#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QUndoStack>

#include "app/gui/main_window.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open object…", QKeySequence::Open, this, &MainWindow::chooseObject);
  file->addAction("Open &map…", QKeySequence("Ctrl+M"), this, &MainWindow::chooseMap);
  recentMenu_ = file->addMenu("Open &recent");
  file->addAction("&Save map", QKeySequence::Save, this, [this] {
    if (doc_->path().isEmpty()) chooseSaveMapAs();
    else if (!doc_->save(&lastError_)) QMessageBox::warning(this, "Save map", lastError_);
  })->setObjectName("saveMap");
  file->addAction("Save map &as…", QKeySequence::SaveAs, this, &MainWindow::chooseSaveMapAs);
  file->addAction("Save &screenshot…", QKeySequence("Ctrl+Shift+S"), this, [this] { choosePicture(false); });
  file->addAction("Save the 3-D &view as a picture…", QKeySequence("Ctrl+Shift+V"), this, [this] { choosePicture(true); });
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
  QMenu* mapMenu = menuBar()->addMenu("M&ap");
  mapMenu->addAction("&Build a map of this object…", QKeySequence("Ctrl+B"), this, &MainWindow::chooseMapBuild);
  QMenu* edit = menuBar()->addMenu("&Edit");
  edit->addAction(doc_->undoStack()->createUndoAction(this, "&Undo"));
  edit->actions().back()->setShortcut(QKeySequence::Undo);
  edit->addAction(doc_->undoStack()->createRedoAction(this, "&Redo"));
  edit->actions().back()->setShortcut(QKeySequence::Redo);
  QMenu* view = menuBar()->addMenu("&View");
  partsAction_ = view->addAction("Part regions");
  partsAction_->setCheckable(true);
  partsAction_->setChecked(true);
  connect(partsAction_, &QAction::toggled, scene_, &widgets::SceneView::setPartsVisible);
  connect(partsAction_, &QAction::toggled, compare_, &widgets::SceneView::setPartsVisible);
  QAction* fit = view->addAction("&Fit view", QKeySequence(Qt::Key_F), this, &MainWindow::fitView);
  fit->setObjectName("fitView");
  view->addAction("Reset camera", scene_, &widgets::SceneView::resetCamera);
  wristAction_ = view->addAction("Wrist handles");
  wristAction_->setObjectName("wristHandles");
  wristAction_->setCheckable(true);
  wristAction_->setChecked(true);
  connect(wristAction_, &QAction::toggled, scene_, &widgets::SceneView::setWristHandlesVisible);
  scene_->setWristHandlesVisible(true);
  compareAction_ = view->addAction("Plan counterpart beside the view");
  compareAction_->setCheckable(true);
  compareAction_->setChecked(true);
  connect(compareAction_, &QAction::toggled, this, &MainWindow::updateCompare);
  view->addSeparator();
  panelsAction_ = view->addAction("&Panels");
  panelsAction_->setObjectName("panels");
  panelsAction_->setCheckable(true);
  panelsAction_->setChecked(true);
  panelsAction_->setShortcut(QKeySequence("Ctrl+Shift+F"));
  connect(panelsAction_, &QAction::toggled, this, &MainWindow::setPanelsShown);
  for (const char* name : {"hand", "tactile", "grasps", "viewSphere", "planning", "database", "object"})
    view->addAction(findChild<QDockWidget*>(name)->toggleViewAction());
  QAction* restore = view->addAction("&Restore the default layout", this, &MainWindow::applyDefaultLayout);
  restore->setObjectName("defaultLayout");

}

void MainWindow::fitView() {
  scene_->fitView();
  if (!compare_->parentWidget()->isHidden()) compare_->fitView();
}

void MainWindow::chooseObject() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, "Open object", "A bundled object's name (e.g. ycb_025_mug), or leave empty to pick a mesh file:",
                                             QLineEdit::Normal, {}, &ok);
  if (!ok) return;
  if (!name.isEmpty()) {
    if (openObject(name)) noteRecent(name);
    return;
  }
  const QString file =
      QFileDialog::getOpenFileName(this, "Open a mesh", dialogDir(), "Meshes (*.obj *.stl *.ply *.dae *.gltf *.glb *.off);;All files (*)");
  if (file.isEmpty()) return;
  noteDialogFile(file);
  if (openObject(file)) noteRecent(file);
}

void MainWindow::choosePicture(bool viewOnly) {
  const QString file = QFileDialog::getSaveFileName(this, viewOnly ? "Save the 3-D view" : "Save a screenshot",
                                                    dialogDir() + (viewOnly ? "/semgrasp-view.png" : "/semgrasp.png"), "PNG (*.png)");
  if (file.isEmpty()) return;
  noteDialogFile(file);
  if (!(viewOnly ? saveViewPicture(file) : saveScreenshot(file))) QMessageBox::warning(this, "Picture", lastError_);
}

}  // namespace semgrasp::app
