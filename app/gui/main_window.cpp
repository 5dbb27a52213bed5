#include "app/gui/main_window.h"

#include <QAction>
#include <QBuffer>
#include <QCloseEvent>
#include <QPushButton>
#include <QUndoStack>
#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QScreen>
#include <QStandardPaths>
#include <QSplitter>
#include <QVBoxLayout>
#include <QDockWidget>
#include <QFileDialog>
#include <QFile>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/cli/plan_io.h"
#include "app/cli/sweep_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "app/gui/map_commands.h"
#include "app/gui/worker_job.h"
#include "core/semantic/grasp_authoring.h"
#include "widgets/database_panel.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/hand_panel.h"
#include "widgets/object_panel.h"
#include "widgets/parts_editor.h"
#include "widgets/planning_panel.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_browser.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"

namespace semgrasp::app {

MainWindow::MainWindow(std::shared_ptr<const HandModel> hand, QWidget* parent) : QMainWindow(parent), hand_(std::move(hand)) {
  setWindowTitle("SemGrasp");
  pool_.setMaxThreadCount(1);
  searchParams_ = cli::tableCeilingSweep();
  // The session's view, and beside it the plan's counterpart (main_window_compare.cpp).
  views_ = new QSplitter(Qt::Horizontal, this);
  auto captioned = [this](QLabel*& label, const char* name) {
    auto* box = new QWidget(views_);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    label = new QLabel(box);
    label->setObjectName(QString(name) + "Caption");
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // a long caption must not widen the window
    label->setWordWrap(true);
    auto* view = new widgets::SceneView(box);
    view->setObjectName(name);
    view->setHand(hand_);
    layout->addWidget(label);
    layout->addWidget(view, 1);
    return view;
  };
  scene_ = captioned(mainLabel_, "sessionView");
  compare_ = captioned(compareLabel_, "compareView");
  views_->addWidget(scene_->parentWidget());
  views_->addWidget(compare_->parentWidget());
  compare_->parentWidget()->hide();  // until there is a counterpart to show
  setCentralWidget(views_);
  handPanel_ = new widgets::HandPanel(hand_, this);
  auto* handDock = addDock("Hand", "hand", handPanel_, Qt::RightDockWidgetArea);
  tactile_ = new widgets::TactilePanel(hand_, this);
  // Below the hand and its grasps on the right, so the 3-D views keep the window's full height.
  auto* tactileDock = addDock("Tactile", "tactile", tactile_, Qt::RightDockWidgetArea);

  grasps_ = new widgets::GraspListPanel(this);
  auto* graspDock = addDock("Semantic grasps", "grasps", grasps_, Qt::RightDockWidgetArea);
  auto* sphereBox = new QWidget(this);
  sphere_ = new widgets::ViewSphereBrowser(sphereBox);
  detail_ = new widgets::ViewDetail(sphereBox);
  auto* snap = new QPushButton("Put the hand on this direction", sphereBox);
  snap->setObjectName("snapHand");
  auto* sphereLayout = new QVBoxLayout(sphereBox);
  sphereLayout->addWidget(sphere_, 1);
  sphereLayout->addWidget(detail_);
  sphereLayout->addWidget(snap);
  auto* sphereDock = addDock("View sphere", "viewSphere", sphereBox, Qt::LeftDockWidgetArea);
  connect(sphere_, &widgets::ViewSphereBrowser::entryClicked, this, &MainWindow::selectEntry);
  connect(snap, &QPushButton::clicked, this, [this] { snapHandToEntry(sphere_->selected()); });
  planning_ = new widgets::PlanningPanel(this);
  auto* planDock = addDock("Planning", "planning", planning_, Qt::LeftDockWidgetArea);
  tabifyDockWidget(sphereDock, planDock);
  connect(planning_, &widgets::PlanningPanel::planRequested, this, &MainWindow::startPlanning);
  connect(planning_, &widgets::PlanningPanel::searchRequested, this, &MainWindow::startSearch);
  connect(planning_->targetBox(), &QComboBox::textActivated, this, &MainWindow::setPlanTarget);
  connect(planning_, &widgets::PlanningPanel::cancelRequested, this, &MainWindow::cancelPlanning);
  connect(planning_, &widgets::PlanningPanel::resultSelected, this, [this](int row) { showResult(row); });
  connect(planning_, &widgets::PlanningPanel::acceptRequested, this, [this](int row) {
    if (!acceptResult(row)) QMessageBox::warning(this, "Accept", lastError_);
  });
  database_ = new widgets::DatabasePanel(this);
  auto* dbDock = addDock("Database", "database", database_, Qt::LeftDockWidgetArea);
  tabifyDockWidget(planDock, dbDock);
  connect(database_, &widgets::DatabasePanel::previewRequested, this, [this](const DbGrasp& g) {
    if (!previewGrasp(g)) QMessageBox::warning(this, "Preview", lastError_);
  });
  auto* objectBox = new QWidget(this);
  objectPanel_ = new widgets::ObjectPanel(objectBox);
  partsEditor_ = new widgets::PartsEditor(objectBox);
  auto* objectLayout = new QVBoxLayout(objectBox);
  objectLayout->addWidget(objectPanel_);
  objectLayout->addWidget(partsEditor_, 1);
  auto* objectDock = addDock("Object", "object", objectBox, Qt::LeftDockWidgetArea);
  connect(partsEditor_, &widgets::PartsEditor::partsChanged, this, [this](const std::vector<PartRegion>& parts) {
    if (!setObjectParts(parts)) QMessageBox::warning(this, "Parts", lastError_);
  });
  tabifyDockWidget(dbDock, objectDock);
  sphereDock->raise();  // the view sphere's tab in front
  connect(objectPanel_, &widgets::ObjectPanel::applyRequested, this, [this](const ObjectSetup& setup) {
    if (!applyObjectSetup(setup)) QMessageBox::warning(this, "Object", lastError_);
  });
  connect(objectPanel_, &widgets::ObjectPanel::saveRequested, this, &MainWindow::chooseSaveObject);
  jobPoll_ = new QTimer(this);
  jobPoll_->setInterval(50);
  connect(jobPoll_, &QTimer::timeout, this, &MainWindow::pollJobs);
  mapProgress_ = new QProgressBar(this);
  mapProgress_->setObjectName("mapProgress");
  mapProgress_->setRange(0, 1000);
  mapProgress_->setMaximumWidth(220);
  mapProgress_->setFormat("map %p%");
  mapCancel_ = new QPushButton("Cancel", this);
  mapCancel_->setObjectName("cancelMapBuild");
  statusBar()->addPermanentWidget(mapProgress_);
  statusBar()->addPermanentWidget(mapCancel_);
  mapProgress_->hide();
  mapCancel_->hide();
  connect(mapCancel_, &QPushButton::clicked, this, &MainWindow::cancelMapBuild);
  setDatabasePath(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/grasps.db");
  undo_ = new QUndoStack(this);
  connect(undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
  autosave_ = new QTimer(this);
  autosave_->setSingleShot(true);
  autosave_->setInterval(3000);  // a few seconds after the last edit
  connect(autosave_, &QTimer::timeout, this, &MainWindow::writeAutosave);
  connect(grasps_, &widgets::GraspListPanel::addRequested, this, [this](const QString& label) {
    if (!authorCurrentGrasp(label)) QMessageBox::information(this, "Grasp not saved", lastError_);
  });
  connect(grasps_, &widgets::GraspListPanel::rowSelected, this, [this](int row) { showAuthoredGrasp(row); });
  connect(grasps_, &widgets::GraspListPanel::deleteRequested, this, [this](int row) {
    const auto& g = grasps_->grasps()[static_cast<size_t>(row)];
    undo_->push(new DeleteGraspCommand(map_, static_cast<size_t>(g.entry), static_cast<size_t>(g.index), [this] { mapChanged(); }));
  });
  connect(grasps_, &widgets::GraspListPanel::renameRequested, this, [this](int row, const QString& label) {
    try {
      checkGraspLabel(label.toStdString());
    } catch (const Error& e) {
      QMessageBox::information(this, "Rename", QString::fromStdString(e.what()));
      return;
    }
    const auto& g = grasps_->grasps()[static_cast<size_t>(row)];
    undo_->push(new RenameGraspCommand(map_, static_cast<size_t>(g.entry), static_cast<size_t>(g.index), label.toStdString(),
                                       [this] { mapChanged(); }));
  });

  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open object…", QKeySequence::Open, this, &MainWindow::chooseObject);
  file->addAction("Open &map…", QKeySequence("Ctrl+M"), this, &MainWindow::chooseMap);
  recentMenu_ = file->addMenu("Open &recent");
  file->addAction("&Save map", QKeySequence::Save, this, [this] {
    if (mapPath_.isEmpty()) chooseSaveMapAs();
    else if (!saveMapFile()) QMessageBox::warning(this, "Save map", lastError_);
  });
  file->addAction("Save map &as…", QKeySequence::SaveAs, this, &MainWindow::chooseSaveMapAs);
  file->addAction("Save &screenshot…", QKeySequence("Ctrl+Shift+S"), this, [this] { choosePicture(false); });
  file->addAction("Save the 3-D &view as a picture…", QKeySequence("Ctrl+Shift+V"), this, [this] { choosePicture(true); });
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
  QMenu* mapMenu = menuBar()->addMenu("M&ap");
  mapMenu->addAction("&Build a map of this object…", QKeySequence("Ctrl+B"), this, &MainWindow::chooseMapBuild);
  QMenu* edit = menuBar()->addMenu("&Edit");
  edit->addAction(undo_->createUndoAction(this, "&Undo"));
  edit->actions().back()->setShortcut(QKeySequence::Undo);
  edit->addAction(undo_->createRedoAction(this, "&Redo"));
  edit->actions().back()->setShortcut(QKeySequence::Redo);
  QMenu* view = menuBar()->addMenu("&View");
  partsAction_ = view->addAction("Part regions");
  partsAction_->setCheckable(true);
  partsAction_->setChecked(true);
  connect(partsAction_, &QAction::toggled, scene_, &widgets::SceneView::setPartsVisible);
  connect(partsAction_, &QAction::toggled, compare_, &widgets::SceneView::setPartsVisible);
  view->addAction("Reset camera", scene_, &widgets::SceneView::resetCamera);
  wristAction_ = view->addAction("Wrist handles");
  wristAction_->setCheckable(true);
  wristAction_->setChecked(true);
  connect(wristAction_, &QAction::toggled, scene_, &widgets::SceneView::setWristHandlesVisible);
  scene_->setWristHandlesVisible(true);
  compareAction_ = view->addAction("Plan counterpart beside the view");
  compareAction_->setCheckable(true);
  compareAction_->setChecked(true);
  connect(compareAction_, &QAction::toggled, this, [this](bool on) {
    compareEnabled_ = on;
    updateCompare();
  });
  view->addAction(handDock->toggleViewAction());
  view->addAction(tactileDock->toggleViewAction());
  view->addAction(graspDock->toggleViewAction());
  view->addAction(sphereDock->toggleViewAction());
  view->addAction(planDock->toggleViewAction());
  view->addAction(dbDock->toggleViewAction());
  view->addAction(objectDock->toggleViewAction());

  connect(handPanel_, &widgets::HandPanel::dofsChanged, this, [this](const Eigen::VectorXd& dofs) {
    setHandState(hand_->stateFromDofs(state_.wrist, dofs));
  });
  connect(handPanel_, &widgets::HandPanel::wristChanged, this, [this](const Eigen::Isometry3d& wrist) {
    HandState s = state_;
    s.wrist = wrist;
    setHandState(s);
  });
  // Dragging a wrist handle in the 3-D view moves the hand like the wrist fields do.
  connect(scene_, &widgets::SceneView::wristDragged, this, [this](const Eigen::Isometry3d& wrist) {
    HandState s = state_;
    s.wrist = wrist;
    setHandState(s);
  });
  connect(handPanel_, &widgets::HandPanel::closeRequested, this, &MainWindow::closeHand);
  connect(handPanel_, &widgets::HandPanel::openRequested, this, &MainWindow::openHand);
  state_ = hand_->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand_->dofs().size())));
  statusBar()->showMessage("Open an object (File > Open) to begin");
  // Room for the session's view and its plan counterpart side by side, within the screen.
  const QRect screenRect = screen()->availableGeometry();
  resize(std::min(1600, screenRect.width()), std::min(1000, screenRect.height()));
  resizeDocks({sphereDock, handDock}, {340, 430}, Qt::Horizontal);  // the 3-D view keeps the most room
  restoreSettings();
}

QDockWidget* MainWindow::addDock(const QString& title, const char* name, QWidget* widget, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);  // saveState and the tests find docks by name
  dock->setWidget(widget);
  addDockWidget(area, dock);
  return dock;
}

MainWindow::~MainWindow() {
  cancelPlanning();
  waitForPlanning(60000);
  pool_.waitForDone();
  // The undo stack (a child) dies after our members and signals cleanChanged as it goes.
  undo_->disconnect(this);
  autosave_->stop();
}

bool MainWindow::openObject(const QString& nameOrPath, bool quiet) {
  try {
    adoptObject(loadAnyObject(nameOrPath.toStdString()));
  } catch (const std::exception& e) {
    if (openMeshInOtherUnits(nameOrPath)) return true;
    lastError_ = QString::fromStdString(e.what());
    if (!quiet) QMessageBox::warning(this, "Cannot open the object", lastError_);
    return false;
  }
  return true;
}

void MainWindow::placeHandAtStart() {
  // As `semgrasp grasp --approach 20,180 --roll 90`: palm toward the object, fingers open, in contact.
  placeHandOn({20.0, 180.0});
}

void MainWindow::placeHandOn(const ViewDirection& dir) {
  const Eigen::AlignedBox3d box = object_->mesh.bounds();
  const double radius = 0.5 * box.diagonal().norm();
  HandState s = hand_->stateFromDofs(wristOnViewSphere(*hand_, box.center(), dir, radius + 0.12, M_PI / 2),
                                     Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand_->dofs().size())));
  approachToContact(*world_, s, radius + 0.12, 0.5e-3, nullptr);
  beforeClose_ = s;
  setHandState(s);
}

void MainWindow::setHandState(const HandState& state) {
  state_ = state;
  closed_ = false;
  evaluate();
}

void MainWindow::evaluate() {
  if (world_) {
    GraspEvalParams live = params_;
    live.quality.computeVolume = false;
    outcome_ = evaluateState(*world_, state_, live);
  }
  showOutcome();
  scheduleVolume();
}

void MainWindow::scheduleVolume() {
  const unsigned generation = ++generation_;
  volumePending_ = world_ && outcome_.quality.epsilon > 0.0;
  if (!volumePending_) return;
  pool_.clear();  // a queued job for an older state is no longer wanted
  pool_.start([this, generation, world = world_, contacts = outcome_.grasp.contacts, params = params_] {
    const GraspQuality q = contactQuality(*world, contacts, params);
    QMetaObject::invokeMethod(
        this,
        [this, generation, q] {
          if (generation != generation_) return;  // the hand moved on meanwhile
          outcome_.quality.volume = q.volume;
          volumePending_ = false;
          handPanel_->setQuality(outcome_.quality.epsilon, q.volume, QString::fromStdString(outcome_.quality.reason));
        },
        Qt::QueuedConnection);
  });
}

void MainWindow::showOutcome() {
  scene_->setHandState(state_);
  scene_->setContacts(world_ ? outcome_.grasp.contacts : std::vector<Contact>{}, params_.friction);
  if (world_) tactile_->setReadings(outcome_.tactile);
  handPanel_->setDofs(hand_->dofsOf(state_));
  handPanel_->setWrist(state_.wrist);
  handPanel_->setQuality(outcome_.quality.epsilon, outcome_.quality.volume, QString::fromStdString(outcome_.quality.reason));
}

void MainWindow::closeHand() {
  if (!world_) return;
  beforeClose_ = state_;
  outcome_ = closeAndEvaluate(*world_, state_, params_);
  state_ = outcome_.grasp.state;
  ++generation_;  // the close computed the volume itself
  volumePending_ = false;
  closed_ = true;
  showOutcome();
  statusBar()->showMessage(QString("closed: %1 contacts, epsilon %2").arg(outcome_.grasp.contacts.size()).arg(outcome_.quality.epsilon, 0, 'f', 4));
}

void MainWindow::openHand() { setHandState(beforeClose_); }

bool MainWindow::saveScreenshot(const QString& path) { return savePng(grab().toImage(), path); }

bool MainWindow::saveViewPicture(const QString& path) { return savePng(scene_->renderToImage(), path); }

bool MainWindow::savePng(const QImage& image, const QString& path) {
  // Encoded in memory, then written as every other file is (atomically, kill-safe).
  QByteArray png;
  QBuffer buffer(&png);
  if (image.isNull() || !buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) {
    lastError_ = "cannot encode the picture " + path;
    return false;
  }
  try {
    writeFileAtomically(path.toStdString(), std::string_view(png.constData(), static_cast<size_t>(png.size())));
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void MainWindow::updateTitle() {
  QString t = "SemGrasp";
  if (object_) t += " — " + QString::fromStdString(object_->info.name);
  if (map_) t += " — " + (mapPath_.isEmpty() ? QString("new map") : QFileInfo(mapPath_).fileName()) + (mapModified() ? " *" : "");
  setWindowTitle(t);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (mapModified()) {
    const QString name = mapPath_.isEmpty() ? QString("the new map") : QFileInfo(mapPath_).fileName();
    const auto answer = QMessageBox::question(this, "Unsaved changes", "Save the changes to " + name + "?",
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save && mapPath_.isEmpty()) chooseSaveMapAs();
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && (mapPath_.isEmpty() || !saveMapFile()))) {
      event->ignore();
      return;
    }
    // Discard keeps the autosave, so a regretted discard can still be recovered.
  }
  saveSettings();
  event->accept();
}

void MainWindow::setDatabasePath(const QString& path) {
  databasePath_ = path;
  database_->setDatabase(path);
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
