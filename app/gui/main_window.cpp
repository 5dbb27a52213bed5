#include "app/gui/main_window.h"

#include <QAction>
#include <nlohmann/json.hpp>
#include <QCloseEvent>
#include <QFileInfo>
#include <QPushButton>
#include <QStandardPaths>
#include <QUndoStack>
#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QScreen>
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

#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "app/cli/plan_io.h"
#include "app/gui/map_commands.h"
#include "app/gui/worker_job.h"
#include "core/map/map_io.h"
#include "core/planning/task_constraints.h"
#include "core/semantic/grasp_authoring.h"
#include "core/semantic/semantic_grasp.h"
#include "widgets/database_panel.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/hand_panel.h"
#include "widgets/object_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_browser.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"

namespace semgrasp::app {

MainWindow::MainWindow(std::shared_ptr<const HandModel> hand, QWidget* parent) : QMainWindow(parent), hand_(std::move(hand)) {
  setWindowTitle("SemGrasp");
  pool_.setMaxThreadCount(1);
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
  auto* handDock = new QDockWidget("Hand", this);
  handDock->setObjectName("hand");
  handDock->setWidget(handPanel_);
  addDockWidget(Qt::RightDockWidgetArea, handDock);
  tactile_ = new widgets::TactilePanel(hand_, this);
  auto* tactileDock = new QDockWidget("Tactile", this);
  tactileDock->setObjectName("tactile");
  tactileDock->setWidget(tactile_);
  // Below the hand and its grasps on the right, so the 3-D views keep the window's full height.
  addDockWidget(Qt::RightDockWidgetArea, tactileDock);

  grasps_ = new widgets::GraspListPanel(this);
  auto* graspDock = new QDockWidget("Semantic grasps", this);
  graspDock->setObjectName("grasps");
  graspDock->setWidget(grasps_);
  addDockWidget(Qt::RightDockWidgetArea, graspDock);
  auto* sphereBox = new QWidget(this);
  sphere_ = new widgets::ViewSphereBrowser(sphereBox);
  detail_ = new widgets::ViewDetail(sphereBox);
  auto* snap = new QPushButton("Put the hand on this direction", sphereBox);
  snap->setObjectName("snapHand");
  auto* sphereLayout = new QVBoxLayout(sphereBox);
  sphereLayout->addWidget(sphere_, 1);
  sphereLayout->addWidget(detail_);
  sphereLayout->addWidget(snap);
  auto* sphereDock = new QDockWidget("View sphere", this);
  sphereDock->setObjectName("viewSphere");
  sphereDock->setWidget(sphereBox);
  addDockWidget(Qt::LeftDockWidgetArea, sphereDock);
  connect(sphere_, &widgets::ViewSphereBrowser::entryClicked, this, &MainWindow::selectEntry);
  connect(snap, &QPushButton::clicked, this, [this] { snapHandToEntry(sphere_->selected()); });
  planning_ = new widgets::PlanningPanel(this);
  auto* planDock = new QDockWidget("Planning", this);
  planDock->setObjectName("planning");
  planDock->setWidget(planning_);
  addDockWidget(Qt::LeftDockWidgetArea, planDock);
  tabifyDockWidget(sphereDock, planDock);
  sphereDock->raise();
  connect(planning_, &widgets::PlanningPanel::planRequested, this, &MainWindow::startPlanning);
  connect(planning_->targetBox(), &QComboBox::textActivated, this, &MainWindow::setPlanTarget);
  connect(planning_, &widgets::PlanningPanel::cancelRequested, this, &MainWindow::cancelPlanning);
  connect(planning_, &widgets::PlanningPanel::resultSelected, this, [this](int row) { showResult(row); });
  connect(planning_, &widgets::PlanningPanel::acceptRequested, this, [this](int row) {
    if (!acceptResult(row)) QMessageBox::warning(this, "Accept", lastError_);
  });
  database_ = new widgets::DatabasePanel(this);
  auto* dbDock = new QDockWidget("Database", this);
  dbDock->setObjectName("database");
  dbDock->setWidget(database_);
  addDockWidget(Qt::LeftDockWidgetArea, dbDock);
  tabifyDockWidget(planDock, dbDock);
  sphereDock->raise();
  connect(database_, &widgets::DatabasePanel::previewRequested, this, [this](const DbGrasp& g) {
    if (!previewGrasp(g)) QMessageBox::warning(this, "Preview", lastError_);
  });
  objectPanel_ = new widgets::ObjectPanel(this);
  auto* objectDock = new QDockWidget("Object", this);
  objectDock->setObjectName("object");
  objectDock->setWidget(objectPanel_);
  addDockWidget(Qt::LeftDockWidgetArea, objectDock);
  tabifyDockWidget(dbDock, objectDock);
  sphereDock->raise();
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
  // Written beside the target and renamed over it (std::rename replaces atomically on POSIX).
  const QString tmp = path + ".tmp.png";
  if (image.isNull() || !image.save(tmp, "PNG") || std::rename(tmp.toLocal8Bit().constData(), path.toLocal8Bit().constData()) != 0) {
    QFile::remove(tmp);
    lastError_ = "cannot write the picture " + path;
    return false;
  }
  return true;
}

bool MainWindow::openMap(const QString& path, bool quiet, bool recover) {
  if (mapModified() && !quiet) {
    if (QMessageBox::question(this, "Open map", "The current map has unsaved changes. Discard them?") != QMessageBox::Yes) return false;
  }
  try {
    QString source = path;
    const QString autosave = autosavePath(path);
    if (QFileInfo::exists(autosave) && QFileInfo(autosave).lastModified() > QFileInfo(path).lastModified()) {
      const bool use = quiet ? recover
                             : QMessageBox::question(this, "Recover", QString("%1 has an autosave newer than the map. Recover the "
                                                                              "unsaved changes?").arg(path)) == QMessageBox::Yes;
      if (use) source = autosave;
    }
    auto map = std::make_shared<AffordanceMap>(loadMap(source.toStdString()));
    const ObjectModel object = loadAnyObject(map->meta.objectName);
    if (object.mesh.contentHash() != map->meta.objectHash)
      throw FileError(path.toStdString(), "was built on another mesh of " + map->meta.objectName + " (hash " + map->meta.objectHash +
                                              ", the bundled one is " + object.mesh.contentHash() + ")");
    if (!openObject(QString::fromStdString(map->meta.objectName), quiet)) return false;
    map_ = std::move(map);
    source_ = std::make_shared<const ObjectModel>(*object_);
    sourceWorld_ = world_;
    mapPath_ = path;
    undo_->clear();
    mapDiffersFromFile_ = source != path;  // recovered changes are not in the file yet
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    if (!quiet) QMessageBox::warning(this, "Cannot open the map", lastError_);
    return false;
  }
  mapChanged();
  autosave_->stop();
  detail_->setSource(map_, source_);
  updateCompare();  // the session object is now the source
  if (!grasps_->grasps().empty()) showAuthoredGrasp(0);  // the first grasp, on the hand and the view sphere
  return true;
}

void MainWindow::refreshMapViews() {
  sphere_->setMap(map_);
  QStringList tasks;
  if (map_ && planTargetsClass_ != map_->meta.objectClass) {  // loading every object: once per class
    planTargets_.clear();
    planTargetsClass_ = map_->meta.objectClass;
    // Bundled targets of the class, then the person's own objects of the class (any role).
    for (const std::string& dir : {defaultModelsDir(), userModelsDir().toStdString()}) {
      for (const auto& name : listObjects(dir)) {
        try {
          const ObjectModel o = loadObject(name, dir);
          const bool mine = dir != defaultModelsDir();
          if ((mine || o.info.role == "target") && o.info.objectClass == map_->meta.objectClass && !planTargets_.contains(QString::fromStdString(name)))
            planTargets_ << QString::fromStdString(name);
        } catch (const Error&) {
          continue;  // a broken object is not a target
        }
      }
    }
  }
  if (map_) {
    for (const auto& e : map_->entries)
      for (const auto& g : e.grasps)
        if (!tasks.contains(QString::fromStdString(g.label))) tasks << QString::fromStdString(g.label);
  }
  planning_->setChoices(planTargets_, tasks);
}

void MainWindow::selectEntry(long entry) {
  sphere_->setSelected(entry);
  if (!detail_->showEntry(entry)) statusBar()->showMessage(detail_->errorText());
}

void MainWindow::snapHandToEntry(long entry) {
  if (!map_ || !world_ || entry < 0 || entry >= static_cast<long>(map_->entries.size())) return;
  placeHandOn(map_->entries[static_cast<size_t>(entry)].direction);
}

bool MainWindow::mapModified() const { return map_ && (!undo_->isClean() || mapDiffersFromFile_); }

bool MainWindow::saveMapFile() {
  if (!map_) {
    lastError_ = "no map is open";
    return false;
  }
  if (mapPath_.isEmpty()) {
    lastError_ = "the map has no file yet: use Save map as";
    return false;
  }
  try {
    saveMap(*map_, mapPath_.toStdString());
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  undo_->setClean();
  mapDiffersFromFile_ = false;
  QFile::remove(autosavePath(mapPath_));
  autosave_->stop();
  updateTitle();
  return true;
}

bool MainWindow::authorCurrentGrasp(const QString& label) {
  if (!map_) {
    lastError_ = "open a map first (File > Open map)";
    return false;
  }
  if (!closed_) {
    lastError_ = "close the hand first: only a closed grasp can be saved";
    return false;
  }
  try {
    AffordanceMap trial = *map_;  // authorGrasp adds to a copy; the undo stack makes the real change
    const AuthoredGrasp a = authorGrasp(trial, *object_, *world_, outcome_, beforeClose_, label.toStdString());
    if (!a.ok) {
      lastError_ = QString::fromStdString("not saved: " + a.reason);
      return false;
    }
    undo_->push(new AddGraspCommand(map_, a.entry, trial.entries[a.entry].grasps[a.index], [this] { mapChanged(); }));
    selectEntry(static_cast<long>(a.entry));  // where it went: its depth view and feature
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void MainWindow::mapChanged() {
  std::vector<widgets::GraspRow> rows;
  if (map_)
    for (size_t e = 0; e < map_->entries.size(); ++e)
      for (size_t k = 0; k < map_->entries[e].grasps.size(); ++k) {
        widgets::GraspRow r;
        r.entry = static_cast<long>(e);
        r.index = static_cast<int>(k);
        r.latDeg = map_->entries[e].direction.latDeg;
        r.lonDeg = map_->entries[e].direction.lonDeg;
        r.label = QString::fromStdString(map_->entries[e].grasps[k].label);
        try {
          r.epsilon = fromRecord(map_->entries[e].grasps[k].record, "map").epsilon;
        } catch (const Error&) {
          r.epsilon = 0.0;
        }
        rows.push_back(r);
      }
  grasps_->setGrasps(rows);
  refreshMapViews();
  updateTitle();
  if (mapModified()) autosave_->start();
}

void MainWindow::writeAutosave() {
  if (!mapModified() || mapPath_.isEmpty()) return;  // a new map has no file to sit beside yet
  try {
    saveMap(*map_, autosavePath(mapPath_).toStdString());
  } catch (const std::exception& e) {
    statusBar()->showMessage("autosave failed: " + QString::fromStdString(e.what()));
  }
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

bool MainWindow::previewGrasp(const DbGrasp& g) {
  try {
    const nlohmann::json j = nlohmann::json::parse(g.grasp);
    const auto& w = j.at("wrist");
    const auto& p = w.at("position");
    const auto& q = w.at("quaternion_wxyz");
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
    wrist.linear() = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>())
                         .normalized()
                         .toRotationMatrix();
    wrist.translation() = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    std::vector<double> joints;
    for (int ji : hand_->reportedJoints()) joints.push_back(j.at("joints").at(hand_->joints()[static_cast<size_t>(ji)].name).get<double>());
    if (!object_ || object_->info.name != g.object)
      if (!openObject(QString::fromStdString(g.object), true)) return false;
    const HandState s = hand_->stateFromJoints(wrist, joints);
    beforeClose_ = s;
    setHandState(s);
  } catch (const std::exception& e) {
    lastError_ = QString("grasp %1 in %2: %3").arg(g.id).arg(databasePath_, QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(QString("grasp %1: %2, %3").arg(g.id).arg(QString::fromStdString(g.object), QString::fromStdString(g.label)));
  return true;
}

void MainWindow::chooseMap() {
  const QString file = QFileDialog::getOpenFileName(this, "Open a map", dialogDir(), "SemGrasp maps (*.sgmap);;All files (*)");
  if (file.isEmpty()) return;
  noteDialogFile(file);
  if (openMap(file)) noteRecent(file);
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
