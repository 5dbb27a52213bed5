#include "app/gui/main_window.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFile>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <cmath>
#include <cstdio>

#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "widgets/hand_panel.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"

namespace semgrasp::app {

MainWindow::MainWindow(std::shared_ptr<const HandModel> hand, QWidget* parent) : QMainWindow(parent), hand_(std::move(hand)) {
  setWindowTitle("SemGrasp");
  pool_.setMaxThreadCount(1);
  scene_ = new widgets::SceneView(this);
  scene_->setHand(hand_);
  setCentralWidget(scene_);
  handPanel_ = new widgets::HandPanel(hand_, this);
  auto* handDock = new QDockWidget("Hand", this);
  handDock->setObjectName("hand");
  handDock->setWidget(handPanel_);
  addDockWidget(Qt::RightDockWidgetArea, handDock);
  tactile_ = new widgets::TactilePanel(hand_, this);
  auto* tactileDock = new QDockWidget("Tactile", this);
  tactileDock->setObjectName("tactile");
  tactileDock->setWidget(tactile_);
  addDockWidget(Qt::BottomDockWidgetArea, tactileDock);

  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open object…", QKeySequence::Open, this, &MainWindow::chooseObject);
  file->addAction("Save &screenshot…", QKeySequence("Ctrl+Shift+S"), this, &MainWindow::chooseScreenshot);
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
  QMenu* view = menuBar()->addMenu("&View");
  QAction* parts = view->addAction("Part regions");
  parts->setCheckable(true);
  parts->setChecked(true);
  connect(parts, &QAction::toggled, scene_, &widgets::SceneView::setPartsVisible);
  view->addAction("Reset camera", scene_, &widgets::SceneView::resetCamera);
  view->addAction(handDock->toggleViewAction());
  view->addAction(tactileDock->toggleViewAction());

  connect(handPanel_, &widgets::HandPanel::dofsChanged, this, [this](const Eigen::VectorXd& dofs) {
    setHandState(hand_->stateFromDofs(state_.wrist, dofs));
  });
  connect(handPanel_, &widgets::HandPanel::wristChanged, this, [this](const Eigen::Isometry3d& wrist) {
    HandState s = state_;
    s.wrist = wrist;
    setHandState(s);
  });
  connect(handPanel_, &widgets::HandPanel::closeRequested, this, &MainWindow::closeHand);
  connect(handPanel_, &widgets::HandPanel::openRequested, this, &MainWindow::openHand);
  state_ = hand_->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand_->dofs().size())));
  statusBar()->showMessage("Open an object (File > Open) to begin");
  resize(1280, 860);
}

MainWindow::~MainWindow() { pool_.waitForDone(); }

bool MainWindow::openObject(const QString& nameOrPath, bool quiet) {
  try {
    const std::string arg = nameOrPath.toStdString();
    ObjectModel o = loadObject(arg, defaultModelsDir());
    auto world = std::make_shared<const GraspWorld>(hand_, o.mesh, WorldOptions{true, 0.0});
    object_ = std::make_unique<ObjectModel>(std::move(o));
    world_ = std::move(world);
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    if (!quiet) QMessageBox::warning(this, "Cannot open the object", lastError_);
    return false;
  }
  scene_->setObject(*object_);
  setWindowTitle(QString("SemGrasp — %1").arg(QString::fromStdString(object_->info.name)));
  placeHandAtStart();
  statusBar()->showMessage(QString("%1: %2 triangles, class %3")
                               .arg(QString::fromStdString(object_->info.name))
                               .arg(object_->mesh.triangles.size())
                               .arg(QString::fromStdString(object_->info.objectClass.empty() ? "none" : object_->info.objectClass)));
  return true;
}

void MainWindow::placeHandAtStart() {
  // As `semgrasp grasp --approach 20,180 --roll 90`: palm toward the object, fingers open, in contact.
  const Eigen::AlignedBox3d box = object_->mesh.bounds();
  const double radius = 0.5 * box.diagonal().norm();
  HandState s = hand_->stateFromDofs(wristOnViewSphere(*hand_, box.center(), {20.0, 180.0}, radius + 0.12, M_PI / 2),
                                     Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand_->dofs().size())));
  approachToContact(*world_, s, radius + 0.12, 0.5e-3, nullptr);
  beforeClose_ = s;
  setHandState(s);
}

void MainWindow::setHandState(const HandState& state) {
  state_ = state;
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
  showOutcome();
  statusBar()->showMessage(QString("closed: %1 contacts, epsilon %2").arg(outcome_.grasp.contacts.size()).arg(outcome_.quality.epsilon, 0, 'f', 4));
}

void MainWindow::openHand() { setHandState(beforeClose_); }

bool MainWindow::saveScreenshot(const QString& path) {
  // Written beside the target and renamed over it (std::rename replaces atomically on POSIX).
  const QImage image = grab().toImage();
  const QString tmp = path + ".tmp.png";
  if (!image.save(tmp, "PNG") || std::rename(tmp.toLocal8Bit().constData(), path.toLocal8Bit().constData()) != 0) {
    QFile::remove(tmp);
    lastError_ = "cannot write the screenshot " + path;
    return false;
  }
  return true;
}

void MainWindow::chooseObject() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, "Open object", "A bundled object's name (e.g. ycb_025_mug), or leave empty to pick a mesh file:",
                                             QLineEdit::Normal, {}, &ok);
  if (!ok) return;
  if (!name.isEmpty()) {
    openObject(name);
    return;
  }
  const QString file = QFileDialog::getOpenFileName(this, "Open a mesh", {}, "Meshes (*.obj *.stl *.ply *.dae *.gltf *.glb *.off);;All files (*)");
  if (!file.isEmpty()) openObject(file);
}

void MainWindow::chooseScreenshot() {
  const QString file = QFileDialog::getSaveFileName(this, "Save screenshot", "semgrasp.png", "PNG (*.png)");
  if (!file.isEmpty() && !saveScreenshot(file)) QMessageBox::warning(this, "Screenshot", lastError_);
}

}  // namespace semgrasp::app
