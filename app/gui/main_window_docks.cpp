// The main window's docks: one column on the right (the hand, view sphere, planning, database and
// object panels as tabs above the tactile and grasp panels), collapsed and restored from the View
// menu; and what each one's signals do.
#include <QComboBox>
#include <QDockWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QUndoStack>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "app/gui/main_window.h"
#include "core/common/error.h"
#include "core/semantic/grasp_authoring.h"
#include "widgets/database_panel.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/hand_panel.h"
#include "widgets/object_panel.h"
#include "widgets/parts_editor.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_3d.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp::app {

QDockWidget* MainWindow::addDock(const QString& title, const char* name, QWidget* widget, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);  // saveState and the tests find docks by name
  dock->setWidget(widget);
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::buildDocks() {
  handPanel_ = new widgets::HandPanel(hand_, this);
  addDock("Hand", "hand", handPanel_, Qt::RightDockWidgetArea);
  tactile_ = new widgets::TactilePanel(hand_, this);
  // Below the hand and its grasps on the right, so the 3-D views keep the window's full height.
  addDock("Tactile", "tactile", tactile_, Qt::RightDockWidgetArea);

  grasps_ = new widgets::GraspListPanel(this);
  addDock("Semantic grasps", "grasps", grasps_, Qt::RightDockWidgetArea);
  auto* sphereBox = new QWidget(this);
  sphere3d_ = new widgets::ViewSphere3D(sphereBox);
  sphere_ = new widgets::ViewSphereBrowser(sphereBox);
  detail_ = new widgets::ViewDetail(sphereBox);
  auto* snap = new QPushButton("Put the hand on this direction", sphereBox);
  snap->setObjectName("snapHand");
  // The sphere around the object to orbit, and beside it the same points as a map from above.
  auto* spheres = new QHBoxLayout;
  spheres->addWidget(sphere3d_, 1);
  spheres->addWidget(sphere_, 1);
  auto* sphereLayout = new QVBoxLayout(sphereBox);
  sphereLayout->addLayout(spheres, 1);
  sphereLayout->addWidget(detail_);
  sphereLayout->addWidget(snap);
  addDock("View sphere", "viewSphere", sphereBox, Qt::RightDockWidgetArea);
  connect(sphere_, &widgets::ViewSphereBrowser::entryClicked, this, &MainWindow::selectEntry);
  connect(sphere3d_, &widgets::ViewSphere3D::entryClicked, this, &MainWindow::selectEntry);
  connect(snap, &QPushButton::clicked, this, [this] { snapHandToEntry(sphere_->selected()); });
  planning_ = new widgets::PlanningPanel(this);
  addDock("Planning", "planning", planning_, Qt::RightDockWidgetArea);
  connect(planning_, &widgets::PlanningPanel::planRequested, this,
          [this](const QString& target, const QString& task) { startPlanning(target, task); });
  connect(planning_, &widgets::PlanningPanel::searchRequested, this, &MainWindow::startSearch);
  connect(planning_->targetBox(), &QComboBox::activated, this, [this] {
    if (!setPlanTarget(planning_->target())) planning_->setResults({}, lastError_);
  });
  connect(planning_, &widgets::PlanningPanel::openTargetRequested, this, &MainWindow::chooseTarget);
  connect(planning_, &widgets::PlanningPanel::yawChanged, this, [this](double yawDeg) {
    plans_->setTargetYawDeg(yawDeg);  // the next plan's, and the target beside the source shown so
    updateCompare();
  });
  connect(planning_, &widgets::PlanningPanel::cancelRequested, this, [this] { plans_->cancel(); });
  connect(planning_, &widgets::PlanningPanel::approachRequested, this, [this] { showApproach(); });
  connect(planning_, &widgets::PlanningPanel::frameRequested, this, [this] { showFrameWindow(); });
  connect(planning_, &widgets::PlanningPanel::resultSelected, this, [this](int row) { showResult(row); });
  connect(planning_, &widgets::PlanningPanel::acceptRequested, this, [this](int row) {
    if (!acceptResult(row)) QMessageBox::warning(this, "Accept", lastError_);
  });
  database_ = new widgets::DatabasePanel(this);
  addDock("Database", "database", database_, Qt::RightDockWidgetArea);
  connect(database_, &widgets::DatabasePanel::previewRequested, this, [this](const DbGrasp& g) {
    if (!previewGrasp(g)) QMessageBox::warning(this, "Preview", lastError_);
  });
  auto* objectBox = new QWidget(this);
  objectPanel_ = new widgets::ObjectPanel(objectBox);
  partsEditor_ = new widgets::PartsEditor(objectBox);
  auto* objectLayout = new QVBoxLayout(objectBox);
  objectLayout->addWidget(objectPanel_);
  objectLayout->addWidget(partsEditor_, 1);
  addDock("Object", "object", objectBox, Qt::RightDockWidgetArea);
  connect(partsEditor_, &widgets::PartsEditor::partsChanged, this, [this](const std::vector<PartRegion>& parts) {
    if (!setObjectParts(parts)) QMessageBox::warning(this, "Parts", lastError_);
  });
  connect(objectPanel_, &widgets::ObjectPanel::applyRequested, this, [this](const ObjectSetup& setup) {
    if (!applyObjectSetup(setup)) QMessageBox::warning(this, "Object", lastError_);
  });
  connect(objectPanel_, &widgets::ObjectPanel::saveRequested, this, &MainWindow::chooseSaveObject);
}

void MainWindow::applyDefaultLayout() {
  auto dock = [this](const char* name) { return findChild<QDockWidget*>(name); };
  // One column of panels on the right, so the 3-D views keep the rest of the width: the hand's
  // panel in front of the view sphere, planning, database and object tabs, and below them the
  // tactile pads and the grasp list, which a person reads while moving the hand.
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    d->setFloating(false);
    d->show();
  }
  for (const char* name : {"hand", "tactile", "grasps"}) addDockWidget(Qt::RightDockWidgetArea, dock(name), Qt::Vertical);
  for (const char* name : {"viewSphere", "planning", "database", "object"}) {
    addDockWidget(Qt::RightDockWidgetArea, dock(name));
    tabifyDockWidget(dock("hand"), dock(name));
  }
  dock("hand")->raise();
  hiddenPanels_.clear();
  panelsAction_->setChecked(true);
  resizeDocks({dock("hand")}, {kPanelsPx}, Qt::Horizontal);
  resizeDocks({dock("hand"), dock("tactile"), dock("grasps")}, {kTabbedPanelsPx, kTactilePx, kGraspListPx}, Qt::Vertical);
}

void MainWindow::setPanelsShown(bool shown) {
  if (!shown) {
    hiddenPanels_.clear();
    for (QDockWidget* d : findChildren<QDockWidget*>())
      if (d->isVisible()) {
        hiddenPanels_ << d->objectName();
        d->hide();
      }
  } else {
    for (const QString& name : hiddenPanels_)
      if (auto* d = findChild<QDockWidget*>(name)) d->show();
    hiddenPanels_.clear();
  }
  if (panelsAction_->isChecked() != shown) panelsAction_->setChecked(shown);
}

void MainWindow::connectDocks() {
  connect(grasps_, &widgets::GraspListPanel::addRequested, this, [this](const QString& label) {
    if (!authorCurrentGrasp(label)) QMessageBox::information(this, "Grasp not saved", lastError_);
  });
  connect(grasps_, &widgets::GraspListPanel::rowSelected, this, [this](int row) { showAuthoredGrasp(row); });
  connect(grasps_, &widgets::GraspListPanel::deleteRequested, this, [this](int row) {
    const auto& g = grasps_->grasps()[static_cast<size_t>(row)];
    doc_->deleteGrasp(static_cast<size_t>(g.entry), static_cast<size_t>(g.index));
  });
  connect(grasps_, &widgets::GraspListPanel::renameRequested, this, [this](int row, const QString& label) {
    try {
      checkGraspLabel(label.toStdString());
    } catch (const Error& e) {
      QMessageBox::information(this, "Rename", QString::fromStdString(e.what()));
      return;
    }
    const auto& g = grasps_->grasps()[static_cast<size_t>(row)];
    doc_->renameGrasp(static_cast<size_t>(g.entry), static_cast<size_t>(g.index), label.toStdString());
  });

  connect(handPanel_, &widgets::HandPanel::dofsChanged, this, [this](const Eigen::VectorXd& dofs) {
    session_->setState(hand_->stateFromDofs(session_->state().wrist, dofs));
  });
  connect(handPanel_, &widgets::HandPanel::wristChanged, this, [this](const Eigen::Isometry3d& wrist) {
    HandState s = session_->state();
    s.wrist = wrist;
    session_->setState(s);
  });
  // Dragging a wrist handle in the 3-D view moves the hand like the wrist fields do.
  connect(scene_, &widgets::SceneView::wristDragged, this, [this](const Eigen::Isometry3d& wrist) {
    HandState s = session_->state();
    s.wrist = wrist;
    session_->setState(s);
  });
  connect(handPanel_, &widgets::HandPanel::closeRequested, session_, &GraspSession::close);
  connect(handPanel_, &widgets::HandPanel::openRequested, session_, &GraspSession::open);
}

}  // namespace semgrasp::app
